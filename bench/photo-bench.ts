/**
 * `npm run bench`, photo part (issue 3, item 12): a 12 MP yarn photo → all PBR maps and the core
 * diameter (analyzeYarnPhoto), single thread, median of a few runs after a warm-up. Decoding is
 * excluded from that time and reported on its own (jpeg-js decode of the same photo as JPEG).
 * Target: ≤ 1.5 s on this machine.
 */
import { decodePhotoFile } from '../src/image/decode-node';
import { analyzeYarnPhoto } from '../src/image/analyze-yarn-photo';
import { syntheticYarnPhoto } from '../samples/synthetic-photo/synthetic-yarn-photo';
import { medianMs } from './stats';

export interface PhotoBenchResult {
  photo: string;
  megapixels: number;
  runs: number;
  /** median analyzeYarnPhoto time: locate, straighten, crop, period, Eq. 1–4, tile, seven maps. */
  mapsMs: number;
  /** median JPEG decode time of the same photo (excluded from mapsMs). */
  decodeJpegMs: number;
  targetMs: number;
  mapSize: string;
  coreDiameterPx: number;
  trueCoreDiameterPx: number;
  periodPx: number;
  truePeriodPx: number;
}

export const PHOTO_BENCH_TARGET_MS = 1500;

export function runPhotoBench(options: { runs?: number } = {}): PhotoBenchResult {
  const runs = options.runs ?? 5;
  const width = 4000;
  const height = 3000;
  const { image, truth, jpeg } = syntheticYarnPhoto({
    seed: 7,
    width,
    height,
    coreDiameterPx: 150,
    twistPeriodPx: 230,
    fuzzLength: 1.2,
    fuzzDensity: 45,
    angleDeg: 17,
    jpegQuality: 90,
  });
  const bytes = jpeg as Uint8Array;
  let result = analyzeYarnPhoto(image);
  const mapsMs = medianMs(runs, () => {
    result = analyzeYarnPhoto(image);
  });
  const decodeJpegMs = medianMs(Math.min(runs, 3), () => {
    decodePhotoFile(bytes, 'bench.jpg');
  });
  const r = result.report;
  return {
    photo: `${width}×${height} synthetic yarn photo (JPEG q90, ${(bytes.length / 1e6).toFixed(1)} MB)`,
    megapixels: (width * height) / 1e6,
    runs,
    mapsMs: Math.round(mapsMs),
    decodeJpegMs: Math.round(decodeJpegMs),
    targetMs: PHOTO_BENCH_TARGET_MS,
    mapSize: `${r.width}×${r.height}`,
    coreDiameterPx: r.coreDiameterPx,
    trueCoreDiameterPx: truth.coreDiameterPx,
    periodPx: r.periodPx,
    truePeriodPx: truth.periodPx,
  };
}

export function printPhotoBench(p: PhotoBenchResult): void {
  process.stdout.write(
    `Yarn photo → maps (${p.photo}), single thread, median of ${p.runs} runs after a warm-up:\n` +
      `  maps ${p.mapsMs} ms (target ≤ ${p.targetMs} ms${p.mapsMs <= p.targetMs ? ', met' : ', NOT met'}), decode excluded: JPEG decode ${p.decodeJpegMs} ms\n` +
      `  ${p.mapSize} maps; core diameter ${p.coreDiameterPx} px (true ${p.trueCoreDiameterPx}), period ${p.periodPx} px (true ${p.truePeriodPx})\n`,
  );
}
