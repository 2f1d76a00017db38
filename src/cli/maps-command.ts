/**
 * `yarnlab maps <photo.png|jpg> --out <dir> [--threshold 0-255] [--px-per-mm N]` (DESIGN.md):
 * a yarn photo → the seven PBR maps of §3.1 of the fuzzy-yarn paper as PNGs plus yarn.json
 * (the core diameter of §3.2, Eq. 1–4, the repeat period, the angle, the crop and T).
 * Bad input — not an image, truncated, too large, no yarn, several yarns — is one `error:`
 * line and exit code 2; the header is checked before any pixel is decoded.
 */
import { open, stat, writeFile } from 'node:fs/promises';
import { basename, join } from 'node:path';
import { parseArgs } from 'node:util';
import { encodePng } from './png-encode';
import { quoteUserText } from '../math/user-text';
import { analyzeYarnPhoto, type AnalyzeYarnPhotoOptions } from '../image/analyze-yarn-photo';
import { decodePhotoFile } from '../image/decode-node';
import { MAX_PHOTO_FILE_BYTES } from '../image/image-header';
import type { YarnMaps } from '../yarn/appearance';
import { UsageError, argsError } from './cli-error';
import { prepareOutputFolder } from './output-path';


const MAP_FILES: Record<keyof YarnMaps, string> = {
  albedo: 'albedo.png',
  opacity: 'opacity.png',
  roughness: 'roughness.png',
  metalness: 'metalness.png',
  height: 'height.png',
  normal: 'normal.png',
  ao: 'ao.png',
};

function number(text: string | undefined, flag: string, ok: (n: number) => boolean, want: string): number | undefined {
  if (text === undefined) return undefined;
  const n = Number(text);
  if (text.trim() === '' || !Number.isFinite(n) || !ok(n)) throw new UsageError(`${flag} must be ${want}, got ${quoteUserText(text)}.`);
  return n;
}

function parseCrop(text: string | undefined): AnalyzeYarnPhotoOptions['crop'] {
  if (text === undefined) return undefined;
  const parts = text.split(',').map((p) => Number(p.trim()));
  if (parts.length !== 4 || parts.some((p) => !Number.isFinite(p) || p < 0)) {
    throw new UsageError(`--crop must be x,y,width,height in photo pixels, got ${quoteUserText(text)}.`);
  }
  return { x: parts[0], y: parts[1], width: parts[2], height: parts[3] };
}

async function readPhoto(file: string): Promise<Uint8Array> {
  let size: number;
  try {
    const s = await stat(file);
    if (!s.isFile()) throw new UsageError(`${file} is not a file.`);
    size = s.size;
  } catch (err) {
    if (err instanceof UsageError) throw err;
    throw new UsageError(`cannot read ${file}: ${(err as NodeJS.ErrnoException).code === 'ENOENT' ? 'no such file' : (err as Error).message}.`);
  }
  if (size > MAX_PHOTO_FILE_BYTES) {
    throw new UsageError(`${file} is ${(size / 1024 / 1024).toFixed(0)} MB; photos up to ${MAX_PHOTO_FILE_BYTES / 1024 / 1024} MB are read.`);
  }
  let handle: Awaited<ReturnType<typeof open>>;
  try {
    handle = await open(file, 'r');
  } catch (err) {
    throw new UsageError(`cannot read ${file} (${(err as NodeJS.ErrnoException).code ?? 'unknown error'}).`);
  }
  try {
    const bytes = new Uint8Array(size);
    let off = 0;
    while (off < size) {
      const { bytesRead } = await handle.read(bytes, off, size - off, off);
      if (bytesRead === 0) break;
      off += bytesRead;
    }
    return bytes.subarray(0, off);
  } finally {
    await handle.close();
  }
}

export async function mapsCommand(args: string[]): Promise<number> {
  let parsed: ReturnType<typeof parseArgs>;
  try {
    parsed = parseArgs({
      args,
      options: { out: { type: 'string' }, threshold: { type: 'string' }, 'px-per-mm': { type: 'string' }, tex: { type: 'string' }, angle: { type: 'string' }, crop: { type: 'string' } },
      allowPositionals: true,
      strict: true,
    });
  } catch (err) {
    throw argsError('maps', err);
  }
  const { values, positionals } = parsed;
  if (positionals.length !== 1) throw new UsageError(`expected one photo (photo.png or photo.jpg), got ${positionals.length}; see yarnlab maps --help.`);
  const out = values.out as string | undefined;
  if (!out) throw new UsageError('maps needs --out <dir>; see yarnlab maps --help.');
  const file = positionals[0];
  const options: AnalyzeYarnPhotoOptions = {
    name: basename(file),
    threshold: number(values.threshold as string | undefined, '--threshold', (n) => n >= 0 && n <= 255, 'a number from 0 to 255'),
    pxPerMm: number(values['px-per-mm'] as string | undefined, '--px-per-mm', (n) => n > 0, 'a positive number of pixels per mm'),
    tex: number(values.tex as string | undefined, '--tex', (n) => n > 0, 'a positive yarn count in tex'),
    angleDeg: number(values.angle as string | undefined, '--angle', (n) => Math.abs(n) <= 360, 'an angle in degrees'),
    crop: parseCrop(values.crop as string | undefined),
  };
  const bytes = await readPhoto(file);
  await prepareOutputFolder(out);
  // a photo the pipeline cannot use throws PhotoError: main prints its one sentence, exit code 2
  const t0 = performance.now();
  const image = decodePhotoFile(bytes, basename(file));
  const t1 = performance.now();
  const result = analyzeYarnPhoto(image, options);
  const t2 = performance.now();
  Object.assign(result.report, { decodeMs: Math.round(t1 - t0), analyzeMs: Math.round(t2 - t1) });
  const maps = result.appearance.maps;
  await Promise.all((Object.keys(MAP_FILES) as (keyof YarnMaps)[]).map((k) => writeFile(join(out, MAP_FILES[k]), encodePng(maps[k]))));
  const yarn = { source: basename(file), maps: MAP_FILES, ...result.report };
  await writeFile(join(out, 'yarn.json'), JSON.stringify(yarn, null, 2) + '\n');
  // a poor result is still written (exit 0), with why on stderr
  if (result.report.quality.verdict === 'poor') for (const reason of result.report.quality.reasons) process.stderr.write(`warning: ${basename(file)}: ${reason}\n`);
  process.stdout.write(JSON.stringify(yarn) + '\n');
  return 0;
}
