/**
 * Bad and unusual photo input (issue 3, item 13): every refusal is one clear sentence (a
 * PhotoError naming the file), comes fast and before a large allocation; 16-bit, grayscale,
 * cut-out and CMYK photos work.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { encode as encodeJpeg } from 'jpeg-js';
import { PNG, type ColorType } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { analyzeYarnPhoto } from '../../../src/image/analyze-yarn-photo';
import { decodePhotoFile } from '../../../src/image/decode-node';
import { readImageHeader } from '../../../src/image/image-header';
import { PhotoError } from '../../../src/image/photo-error';
import { syntheticYarnPhoto } from '../../../samples/synthetic-photo/synthetic-yarn-photo';
import type { RgbaImage } from '../../../src/yarn/appearance';

const FIXTURES = join(import.meta.dirname, '..', '..', 'fixtures', 'photos');

const photo = syntheticYarnPhoto({ seed: 41, width: 480, height: 320, coreDiameterPx: 36, twistPeriodPx: 54, fuzzLength: 0.8, fuzzDensity: 50, angleDeg: 9 });

function pngBytes(img: RgbaImage, colorType: ColorType = 6, bitDepth: 8 | 16 = 8): Uint8Array {
  const png = new PNG({ width: img.width, height: img.height, colorType, bitDepth, inputColorType: 6, inputHasAlpha: true });
  if (bitDepth === 16) {
    const d16 = new Uint16Array(img.data.length);
    for (let i = 0; i < d16.length; i++) d16[i] = img.data[i] * 257;
    png.data = Buffer.from(d16.buffer);
  } else {
    png.data = Buffer.from(img.data.buffer, img.data.byteOffset, img.data.byteLength);
  }
  return new Uint8Array(PNG.sync.write(png, { colorType, bitDepth, inputColorType: 6, inputHasAlpha: true }));
}

function jpegBytes(img: RgbaImage, quality = 90): Uint8Array {
  const out = encodeJpeg({ width: img.width, height: img.height, data: img.data }, quality);
  return new Uint8Array(out.data.buffer, out.data.byteOffset, out.data.byteLength);
}

/** A one-sentence PhotoError whose message matches. */
function refuses(fn: () => unknown, pattern: RegExp): void {
  let err: unknown;
  try {
    fn();
  } catch (e) {
    err = e;
  }
  expect(err, 'expected a PhotoError').toBeInstanceOf(PhotoError);
  const message = (err as Error).message;
  expect(message).toMatch(pattern);
  expect(message.split('\n')).toHaveLength(1);
  expect(message).toMatch(/\.$/);
}

/** A PNG with a valid signature and IHDR declaring w×h, and no pixel data worth the name. */
function bombPng(w: number, h: number): Uint8Array {
  const b = new Uint8Array(8 + 25 + 12);
  b.set([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const v = new DataView(b.buffer);
  v.setUint32(8, 13);
  b.set([0x49, 0x48, 0x44, 0x52], 12);
  v.setUint32(16, w);
  v.setUint32(20, h);
  b[24] = 8;
  b[25] = 6;
  return b;
}

describe('photo bad input', () => {
  it('refuses bytes that are not an image', () => {
    refuses(() => decodePhotoFile(new TextEncoder().encode('{"version":1,"kind":"weft-knit"}'), 'spec.json'), /spec\.json is not a PNG, JPEG or WebP image/);
  });

  it('refuses a zero-byte file', () => {
    refuses(() => decodePhotoFile(new Uint8Array(0), 'empty.png'), /empty\.png is empty \(0 bytes\)/);
  });

  it('refuses a truncated PNG, a truncated IHDR and a truncated JPEG', () => {
    const png = pngBytes(photo.image);
    refuses(() => decodePhotoFile(png.subarray(0, png.length >> 1), 'half.png'), /half\.png is a truncated or corrupt PNG/);
    refuses(() => decodePhotoFile(png.subarray(0, 20), 'ihdr.png'), /ihdr\.png is a truncated or corrupt PNG \(no complete IHDR header\)/);
    const jpg = jpegBytes(photo.image);
    refuses(() => decodePhotoFile(jpg.subarray(0, Math.floor(jpg.length * 0.6)), 'half.jpg'), /half\.jpg is a truncated JPEG/);
    refuses(() => decodePhotoFile(jpg.subarray(0, 40), 'head.jpg'), /head\.jpg is a truncated or corrupt JPEG/);
  });

  it('refuses a huge declared size from the header, before decoding (decompression bomb)', () => {
    refuses(() => decodePhotoFile(bombPng(100_000, 100_000), 'bomb.png'), /bomb\.png declares 100000×100000 pixels \(10000\.0 MP\), over the 50 MP limit/);
    // a JPEG whose frame header declares 60000×60000
    const jpg = jpegBytes({ width: 8, height: 8, data: new Uint8ClampedArray(256).fill(128) });
    const sof = jpg.findIndex((v, i) => v === 0xff && jpg[i + 1] === 0xc0);
    const big = jpg.slice();
    new DataView(big.buffer).setUint16(sof + 5, 60000);
    new DataView(big.buffer).setUint16(sof + 7, 60000);
    refuses(() => decodePhotoFile(big, 'bomb.jpg'), /bomb\.jpg declares 60000×60000 pixels .* over the 50 MP limit/);
  });

  it('refuses WebP (browser only), GIF and other formats by name', () => {
    const webp = new Uint8Array(30);
    webp.set(new TextEncoder().encode('RIFF'), 0);
    webp.set(new TextEncoder().encode('WEBPVP8X'), 8);
    webp.set([99, 0, 0, 49, 0, 0], 24);
    expect(readImageHeader(webp, 'a.webp')).toMatchObject({ format: 'webp', width: 100, height: 50 });
    refuses(() => decodePhotoFile(webp, 'a.webp'), /a\.webp is a WebP image, which only the browser version decodes/);
    refuses(() => decodePhotoFile(new TextEncoder().encode('GIF89a\u0010\u0000\u0010\u0000'), 'a.gif'), /a\.gif is a GIF file; use a PNG or JPEG photo/);
  });

  it('refuses a blank photo (no yarn), light or dark, with uneven lighting', () => {
    for (const background of ['light', 'dark'] as const) {
      const { image } = syntheticYarnPhoto({ seed: 3, width: 480, height: 320, coreDiameterPx: 4, fuzzLength: 0, angleDeg: 0, background, lightingGradient: 1, backgroundTexture: 0.8 });
      // paint the thin yarn over with background rows from above it
      for (let y = 150; y < 170; y++) image.data.copyWithin(y * 480 * 4, (y - 40) * 480 * 4, (y - 39) * 480 * 4);
      refuses(() => analyzeYarnPhoto(image, { name: `blank-${background}.jpg` }), /shows no yarn/);
    }
  });

  it('refuses several yarns: crossing, and side by side', () => {
    const a = syntheticYarnPhoto({ seed: 3, width: 480, height: 320, coreDiameterPx: 30, angleDeg: 20 }).image;
    const b = syntheticYarnPhoto({ seed: 4, width: 480, height: 320, coreDiameterPx: 30, angleDeg: -35, fuzzLength: 0 }).image;
    const crossing = { width: 480, height: 320, data: a.data.map((v, i) => Math.min(v, b.data[i])) };
    refuses(() => analyzeYarnPhoto(crossing, { name: 'two.jpg' }), /two\.jpg seems to show several yarns/);
    const shifted = { width: 480, height: 320, data: a.data.map((v, i) => Math.min(v, a.data[(i + 110 * 480 * 4) % a.data.length])) };
    refuses(() => analyzeYarnPhoto(shifted, { name: 'pair.jpg' }), /pair\.jpg seems to show several yarns/);
  });

  it('refuses a photo of a knitted fabric, saying it seems to show one', () => {
    const bytes = readFileSync(join(import.meta.dirname, '../../fixtures/photos/knitted-jersey.jpg'));
    refuses(() => analyzeYarnPhoto(decodePhotoFile(bytes, 'jersey.jpg'), { name: 'jersey.jpg' }), /^jersey\.jpg seems to show a fabric, a coil or a ball of yarn \(yarn over \d+ % of it\), not one strand/);
  });

  // a real machine-knitted swatch filling the frame (tests/fixtures/photos/README.md): before, "shows
  // no yarn: nothing in it stands out from the background", which blamed the wrong thing
  it('refuses a real photo of a knitted swatch filling the frame, saying it is one texture edge to edge', () => {
    const bytes = readFileSync(join(import.meta.dirname, '../../fixtures/photos/real-cable-swatch.jpg'));
    refuses(() => analyzeYarnPhoto(decodePhotoFile(bytes, 'swatch.jpg'), { name: 'swatch.jpg' }), /^swatch\.jpg seems to be filled edge to edge with one texture \(a fabric, a yarn so close that neither of its edges shows, or a patterned background\)/);
  });

  it('refuses a coil of rope (five strands side by side)', () => {
    const D = 80;
    const coil = [-2, -1, 1, 2].map((k) => ({ kind: 'yarn' as const, b: k * (D + 6), size: D, color: [0.75, 0.4, 0.3] as [number, number, number] }));
    const { image } = syntheticYarnPhoto({ seed: 5, width: 1200, height: 800, coreDiameterPx: D, twistPeriodPx: 100, fuzzLength: 0.3, angleDeg: 8, neighbours: coil });
    refuses(() => analyzeYarnPhoto(image, { name: 'coil.jpg' }), /^coil\.jpg seems to show (a fabric, a coil or a ball of yarn|several yarns)/);
  });

  // (before, a coil 20 px beside the yarn and wider than it was measured as the yarn: core 90 px, period 117)
  it.each([
    ['a coil wider than the yarn, 20 px beside it', 20, 90],
    ['a yarn half as thick, 20 px beside it', 20, 40],
    ['a yarn as thick, 60 px beside it', 60, 80],
  ])('refuses two strands side by side along the whole yarn: %s', (_name, gap, size) => {
    const D = 80;
    const { image } = syntheticYarnPhoto({ seed: 5, width: 1200, height: 800, coreDiameterPx: D, twistPeriodPx: 100, fuzzLength: 0.6, angleDeg: 8, neighbours: [{ kind: 'yarn', b: -(D / 2 + size / 2 + gap), size, color: [0.75, 0.4, 0.3] }] });
    refuses(() => analyzeYarnPhoto(image, { name: 'coil.jpg' }), /coil\.jpg seems to show several yarns/);
  });

  it('refuses a fully transparent PNG', () => {
    const clear = { width: 64, height: 48, data: new Uint8ClampedArray(64 * 48 * 4) };
    const image = decodePhotoFile(pngBytes(clear), 'clear.png');
    refuses(() => analyzeYarnPhoto(image, { name: 'clear.png' }), /clear\.png is fully transparent/);
  });

  it('reads 16-bit and grayscale PNGs and measures the yarn in them', () => {
    const truth = photo.truth.coreDiameterPx;
    for (const [label, bytes] of [
      ['rgba16', pngBytes(photo.image, 6, 16)],
      ['gray8', pngBytes(photo.image, 0, 8)],
      ['gray16', pngBytes(photo.image, 0, 16)],
    ] as const) {
      const header = readImageHeader(bytes, label);
      expect(header).toMatchObject({ format: 'png', width: 480, height: 320 });
      const image = decodePhotoFile(bytes, label);
      expect(image.data.length).toBe(480 * 320 * 4);
      const { report } = analyzeYarnPhoto(image, { name: label });
      expect(Math.abs(report.coreDiameterPx / truth - 1), label).toBeLessThan(0.08);
    }
  });

  it('reads a cut-out PNG (yarn on a transparent background) from its alpha', () => {
    const cut = new Uint8ClampedArray(photo.image.data);
    const bg = photo.image.data.slice(0, 4);
    for (let i = 0; i < cut.length; i += 4) {
      const d = Math.abs(cut[i] - bg[0]) + Math.abs(cut[i + 1] - bg[1]) + Math.abs(cut[i + 2] - bg[2]);
      cut[i + 3] = Math.min(255, Math.max(0, (d - 20) * 3));
    }
    const image = decodePhotoFile(pngBytes({ width: 480, height: 320, data: cut }), 'cutout.png');
    const { report } = analyzeYarnPhoto(image, { name: 'cutout.png' });
    expect(report.score).toBe('alpha');
    expect(Math.abs(report.coreDiameterPx / photo.truth.coreDiameterPx - 1)).toBeLessThan(0.15);
  });

  it('converts a CMYK (YCCK, Adobe marker) JPEG and refuses one without the marker', () => {
    const cmyk = new Uint8Array(readFileSync(join(FIXTURES, 'cmyk-yarn.jpg')));
    expect(readImageHeader(cmyk, 'cmyk.jpg')).toMatchObject({ format: 'jpeg', components: 4, adobeTransform: 2 });
    const image = decodePhotoFile(cmyk, 'cmyk.jpg');
    const rgb = decodePhotoFile(new Uint8Array(readFileSync(join(FIXTURES, 'rgb-yarn-half.jpg'))), 'rgb.jpg');
    let diff = 0;
    for (let i = 0; i < rgb.data.length; i += 4) for (let c = 0; c < 3; c++) diff += Math.abs(image.data[i + c] - rgb.data[i + c]);
    expect(diff / ((rgb.data.length / 4) * 3)).toBeLessThan(4); // same colours as the RGB twin
    expect(analyzeYarnPhoto(image, { name: 'cmyk.jpg' }).report.periodPx).toBeGreaterThan(0);
    // strip the APP14 "Adobe" segment: the ink convention is then unknown
    const at = cmyk.findIndex((v, i) => v === 0xff && cmyk[i + 1] === 0xee);
    const len = (cmyk[at + 2] << 8) | cmyk[at + 3];
    const bare = new Uint8Array(cmyk.length - 2 - len);
    bare.set(cmyk.subarray(0, at));
    bare.set(cmyk.subarray(at + 2 + len), at);
    refuses(() => decodePhotoFile(bare, 'bare-cmyk.jpg'), /bare-cmyk\.jpg is a CMYK JPEG without Adobe's colour marker/);
  });

  it('refuses option values out of range', () => {
    refuses(() => analyzeYarnPhoto(photo.image, { threshold: 300 }), /threshold must be a number from 0 to 255/);
    refuses(() => analyzeYarnPhoto(photo.image, { pxPerMm: -1 }), /scale must be a positive number/);
    refuses(() => analyzeYarnPhoto(photo.image, { crop: { x: 400, y: 0, width: 200, height: 100 } }), /must lie inside the 480×320 photo/);
  });
});
