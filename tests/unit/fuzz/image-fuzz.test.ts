/**
 * Fuzzing photo decoding (issue 8 item 6): headers, truncated and mutated PNG and JPEG files.
 * Every outcome is a decoded image of the declared size or a PhotoError of one short line —
 * never another exception, never a hang (which would show as the test's timeout).
 */
import { fc, test } from '@fast-check/vitest';
import { encode as encodeJpeg } from 'jpeg-js';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { decodePhotoFile, interlacedBytes } from '../../../src/image/decode-node';
import { pngFile, repeatedScanJpeg } from './bad-files';
import { readImageHeader } from '../../../src/image/image-header';
import { PhotoError } from '../../../src/image/photo-error';
import { syntheticYarnPhoto } from '../../../samples/synthetic-photo/synthetic-yarn-photo';
import { fuzzRuns, isOneLine } from './fuzz-settings';

const photo = syntheticYarnPhoto({ seed: 7, width: 64, height: 40, coreDiameterPx: 12, twistPeriodPx: 18, fuzzLength: 0.6, fuzzDensity: 30, angleDeg: 4 }).image;

function png(interlace: boolean): Uint8Array {
  const p = new PNG({ width: photo.width, height: photo.height });
  p.data = Buffer.from(photo.data.buffer, photo.data.byteOffset, photo.data.byteLength);
  const bytes = PNG.sync.write(p, { colorType: 6 });
  if (!interlace) return new Uint8Array(bytes);
  // the same file with IHDR's interlace flag set: its data no longer matches (a mutation pngjs must survive)
  const copy = new Uint8Array(bytes);
  copy[28] = 1;
  return copy;
}
const FILES: Record<string, Uint8Array> = {
  png: png(false),
  'png-interlace-flag': png(true),
  jpeg: new Uint8Array(encodeJpeg({ width: photo.width, height: photo.height, data: photo.data }, 85).data),
};

function decodesOrRefuses(bytes: Uint8Array, name: string): void {
  try {
    const img = decodePhotoFile(bytes, name);
    expect(img.data.length).toBe(img.width * img.height * 4);
  } catch (err) {
    if (!(err instanceof PhotoError)) throw new Error(`not a PhotoError: ${err instanceof Error ? err.stack : String(err)}`, { cause: err });
    if (!isOneLine(err.message)) throw new Error(`not one short line: ${JSON.stringify(err.message.slice(0, 400))}`, { cause: err });
  }
}

const kind = fc.constantFrom(...Object.keys(FILES));

describe('photo decoding fuzz', () => {
  test.prop([kind, fc.nat()], fuzzRuns(200))('truncated files', (k, cut) => {
    const file = FILES[k];
    decodesOrRefuses(file.subarray(0, cut % file.length), `${k}.bin`);
  });

  test.prop([kind, fc.array(fc.tuple(fc.nat(), fc.integer({ min: 0, max: 255 })), { minLength: 1, maxLength: 8 })], fuzzRuns(300))('files with bytes overwritten', (k, edits) => {
    const file = FILES[k].slice();
    for (const [at, value] of edits) file[at % file.length] = value;
    decodesOrRefuses(file, `${k}.bin`);
  });

  test.prop([kind, fc.nat(), fc.uint8Array({ minLength: 1, maxLength: 64 })], fuzzRuns(200))('files with bytes inserted', (k, at, insert) => {
    const file = FILES[k];
    const i = at % file.length;
    decodesOrRefuses(new Uint8Array([...file.subarray(0, i), ...insert, ...file.subarray(i)]), `${k}.bin`);
  });

  // mostly small sizes (each large one within the limits is a real decode of up to 50 MP)
  const side = fc.oneof({ weight: 4, arbitrary: fc.integer({ min: 0, max: 1500 }) }, { weight: 1, arbitrary: fc.integer({ min: 0, max: 2 ** 32 - 1 }) });
  test.prop([fc.constantFrom('png', 'jpeg'), side, side], fuzzRuns(200))('declared sizes from 0 to 2³²−1', (k, width, height) => {
    const file = FILES[k].slice();
    const view = new DataView(file.buffer);
    if (k === 'png') {
      view.setUint32(16, width);
      view.setUint32(20, height);
    } else {
      const sof = file.findIndex((v, i) => v === 0xff && file[i + 1] === 0xc0);
      view.setUint16(sof + 5, height & 0xffff);
      view.setUint16(sof + 7, width & 0xffff);
    }
    decodesOrRefuses(file, `${k}.bin`);
  });

  test.prop([fc.constantFrom([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], [0xff, 0xd8, 0xff], [0x52, 0x49, 0x46, 0x46, 0, 0, 0, 0, 0x57, 0x45, 0x42, 0x50], [0x47, 0x49, 0x46, 0x38], []), fc.uint8Array({ maxLength: 200 })], fuzzRuns(300))(
    'headers: a magic number and random bytes',
    (magic, rest) => {
      const bytes = new Uint8Array([...magic, ...rest]);
      try {
        readImageHeader(bytes, 'random.bin');
      } catch (err) {
        expect(err).toBeInstanceOf(PhotoError);
        expect(isOneLine((err as Error).message)).toBe(true);
      }
      decodesOrRefuses(bytes, 'random.bin');
    },
  );
});

describe('interlaced PNGs', () => {
  /** A genuine Adam7 PNG of w × h RGBA pixels, pixel (x, y) = (x·20, y·30 mod 256, x + y, 255). */
  function adam7(w: number, h: number): { bytes: Buffer; pixel: (x: number, y: number) => number[] } {
    const pixel = (x: number, y: number): number[] => [(x * 20) % 256, (y * 30) % 256, x + y, 255];
    const passes = [[0, 0, 8, 8], [4, 0, 8, 8], [0, 4, 4, 8], [2, 0, 4, 4], [0, 2, 2, 4], [1, 0, 2, 2], [0, 1, 1, 2]];
    const raw: number[] = [];
    for (const [x0, y0, dx, dy] of passes) {
      if (x0 >= w) continue;
      for (let y = y0; y < h; y += dy) {
        raw.push(0); // filter: none
        for (let x = x0; x < w; x += dx) raw.push(...pixel(x, y));
      }
    }
    expect(raw.length).toBe(interlacedBytes(w, h, 32));
    return { bytes: pngFile(w, h, Uint8Array.from(raw), { interlace: 1 }), pixel };
  }

  it.each([
    [1, 1],
    [5, 3],
    [9, 9],
    [17, 6],
  ])('decodes a genuine %i × %i Adam7 PNG pixel for pixel (the inflate cap lets it through)', (w, h) => {
    const { bytes, pixel } = adam7(w, h);
    const img = decodePhotoFile(new Uint8Array(bytes), 'adam7.png');
    expect([img.width, img.height]).toEqual([w, h]);
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) expect(Array.from(img.data.subarray(4 * (y * w + x), 4 * (y * w + x) + 4))).toEqual(pixel(x, y));
  });
});

describe('progressive JPEG work', () => {
  it('refuses scans × pixels beyond the decode budget before decoding, and decodes a small many-scan file', () => {
    const jpeg = new Uint8Array(repeatedScanJpeg(50)); // 50 scans (under the 64-scan cap) of a 96 × 64 image
    expect(decodePhotoFile(jpeg, 'small.jpg').width).toBe(96); // 50 × 0.006 MP: well within the budget
    const big = jpeg.slice();
    const sof = big.findIndex((v, i) => v === 0xff && big[i + 1] === 0xc0);
    new DataView(big.buffer).setUint16(sof + 5, 3000);
    new DataView(big.buffer).setUint16(sof + 7, 4000); // declares 12 MP: 50 scans × 12 MP = 600 > 500
    expect(() => decodePhotoFile(big, 'big.jpg')).toThrow(/^big\.jpg is a progressive JPEG of 12\.0 MP in 50 scans, too slow to decode here/);
  });
});
