/**
 * Photos for the browser tests of the photo path, drawn here with pngjs (not with the project's
 * own synthetic generator): a two-ply yarn with a helical twist and a few hairs on a plain,
 * slightly uneven background, and a few kinds of bad input.
 */
import { encode as encodeJpeg } from 'jpeg-js';
import { PNG } from 'pngjs';

export interface DrawnYarnOptions {
  width: number;
  height: number;
  /** yarn axis, degrees counter-clockwise from +x as viewed. */
  angleDeg: number;
  coreDiameterPx: number;
  twistPeriodPx: number;
  /** yarn colour, sRGB 0–255. */
  color: [number, number, number];
  background: [number, number, number];
  hairs: number;
  seed: number;
}

export const DRAWN_YARN_DEFAULTS: DrawnYarnOptions = {
  width: 640,
  height: 400,
  angleDeg: 8,
  coreDiameterPx: 40,
  twistPeriodPx: 56,
  color: [40, 120, 70],
  background: [228, 226, 220],
  hairs: 140,
  seed: 5,
};

function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A PNG of one drawn yarn crossing the whole photo. */
export function drawnYarnPng(options: Partial<DrawnYarnOptions> = {}): Buffer {
  const o = { ...DRAWN_YARN_DEFAULTS, ...options };
  const rnd = mulberry32(o.seed);
  const png = new PNG({ width: o.width, height: o.height });
  const t = (o.angleDeg * Math.PI) / 180;
  const ux = Math.cos(t);
  const uy = -Math.sin(t);
  const cx = o.width / 2;
  const cy = o.height / 2;
  const r = o.coreDiameterPx / 2;
  // yarn coverage per pixel (0..1) and shade
  const cover = new Float32Array(o.width * o.height);
  const shade = new Float32Array(o.width * o.height).fill(1);
  for (let y = 0; y < o.height; y++) {
    for (let x = 0; x < o.width; x++) {
      const dx = x + 0.5 - cx;
      const dy = y + 0.5 - cy;
      const u = dx * ux + dy * uy;
      const v = -dx * uy + dy * ux;
      const i = y * o.width + x;
      const a = Math.min(1, Math.max(0, r + 0.5 - Math.abs(v)));
      if (a <= 0) continue;
      cover[i] = a;
      // two plies: a dark groove along a helix, rounded shading across the core
      const phase = ((u / o.twistPeriodPx + v / (2 * o.coreDiameterPx)) % 0.5 + 0.5) % 0.5;
      const groove = Math.exp(-Math.pow((phase - 0.25) / 0.05, 2));
      const round = Math.sqrt(Math.max(0, 1 - (v / r) * (v / r)));
      shade[i] = (0.55 + 0.45 * round) * (1 - 0.55 * groove);
    }
  }
  // hairs: short strokes leaving the core at random angles
  for (let h = 0; h < o.hairs; h++) {
    const u0 = (rnd() - 0.5) * o.width * 1.2;
    const side = rnd() < 0.5 ? -1 : 1;
    const len = r * (0.3 + 1.2 * rnd());
    const dir = side * (0.4 + 0.8 * rnd());
    for (let s = 0; s < len; s += 0.5) {
      const u = u0 + s * Math.cos(dir) * 0.8;
      const v = side * (r - 1) + side * s * Math.abs(Math.sin(dir));
      const x = Math.round(cx + u * ux - v * uy);
      const y = Math.round(cy + u * uy + v * ux);
      if (x < 0 || y < 0 || x >= o.width || y >= o.height) continue;
      const i = y * o.width + x;
      cover[i] = Math.max(cover[i], 0.6);
    }
  }
  for (let y = 0; y < o.height; y++) {
    for (let x = 0; x < o.width; x++) {
      const i = y * o.width + x;
      const light = 0.94 + 0.06 * (x / o.width) + (rnd() - 0.5) * 0.02;
      for (let c = 0; c < 3; c++) {
        const bg = o.background[c] * light;
        const fg = o.color[c] * shade[i];
        png.data[i * 4 + c] = Math.max(0, Math.min(255, Math.round(bg + (fg - bg) * cover[i])));
      }
      png.data[i * 4 + 3] = 255;
    }
  }
  return PNG.sync.write(png);
}

/** A uniform PNG: a photo with no yarn in it. */
export function blankPng(width = 200, height = 150, rgb: [number, number, number] = [200, 200, 200]): Buffer {
  const png = new PNG({ width, height });
  for (let i = 0; i < width * height; i++) png.data.set([...rgb, 255], i * 4);
  return PNG.sync.write(png);
}

/**
 * A valid PNG signature and IHDR declaring `width`×`height` pixels, followed by nothing: a
 * decompression bomb's header (refused before any pixel is decoded).
 */
export function hugeHeaderPng(width = 100_000, height = 100_000): Buffer {
  const b = Buffer.alloc(8 + 25);
  Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]).copy(b, 0);
  b.writeUInt32BE(13, 8);
  b.write('IHDR', 12, 'latin1');
  b.writeUInt32BE(width, 16);
  b.writeUInt32BE(height, 20);
  b[24] = 8; // bit depth
  b[25] = 6; // RGBA
  return b;
}

/**
 * The JPEG `jpeg` with an EXIF APP1 segment carrying `orientation` inserted after SOI
 * (6 = the stored image must be turned 90° clockwise to display).
 */
export function withExifOrientation(jpeg: Buffer, orientation: number): Buffer {
  const tiff = Buffer.alloc(8 + 2 + 12 + 4);
  tiff.write('MM', 0, 'latin1');
  tiff.writeUInt16BE(42, 2);
  tiff.writeUInt32BE(8, 4);
  tiff.writeUInt16BE(1, 8); // one IFD entry
  tiff.writeUInt16BE(0x0112, 10); // Orientation
  tiff.writeUInt16BE(3, 12); // SHORT
  tiff.writeUInt32BE(1, 14);
  tiff.writeUInt16BE(orientation, 18);
  tiff.writeUInt32BE(0, 22); // no next IFD
  const payload = Buffer.concat([Buffer.from('Exif\0\0', 'latin1'), tiff]);
  const seg = Buffer.alloc(4);
  seg[0] = 0xff;
  seg[1] = 0xe1;
  seg.writeUInt16BE(payload.length + 2, 2);
  return Buffer.concat([jpeg.subarray(0, 2), seg, payload, jpeg.subarray(2)]);
}

/** `png` re-encoded as a baseline JPEG (jpeg-js), for the EXIF orientation test. */
export function pngToJpeg(png: Buffer, quality = 90): Buffer {
  const img = PNG.sync.read(png);
  return Buffer.from(encodeJpeg({ width: img.width, height: img.height, data: img.data }, quality).data);
}
