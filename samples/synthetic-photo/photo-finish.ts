import { encode as encodeJpeg } from 'jpeg-js';
import type { RgbaImage } from '../../src/yarn/appearance';

/* The finish of a synthetic photo: lens softness, defocus and camera shake, and the JPEG round trip. */

/** In-place horizontal [1 2 1]/4 blur of a linear RGB buffer (edges clamped). */
export function blurRows121(buf: Float32Array, W: number, H: number): void {
  const row = new Float32Array(W * 3);
  for (let y = 0; y < H; y++) {
    const o = y * W * 3;
    row.set(buf.subarray(o, o + W * 3));
    for (let x = 0; x < W; x++) {
      const l = (x > 0 ? x - 1 : 0) * 3;
      const r = (x < W - 1 ? x + 1 : W - 1) * 3;
      const q = o + x * 3;
      buf[q] = 0.25 * (row[l] + row[r]) + 0.5 * row[x * 3];
      buf[q + 1] = 0.25 * (row[l + 1] + row[r + 1]) + 0.5 * row[x * 3 + 1];
      buf[q + 2] = 0.25 * (row[l + 2] + row[r + 2]) + 0.5 * row[x * 3 + 2];
    }
  }
}

/** jpeg-js returns a Node Buffer whenever `module` exists; give it a Uint8Array stand-in in a browser. */
export function encodeJpegBytes(img: RgbaImage, quality: number): Uint8Array {
  const g = globalThis as { Buffer?: unknown };
  const shim = g.Buffer === undefined;
  if (shim) g.Buffer = { from: (x: ArrayLike<number>) => Uint8Array.from(x) };
  try {
    const out = encodeJpeg({ width: img.width, height: img.height, data: img.data }, quality);
    return new Uint8Array(out.data.buffer, out.data.byteOffset, out.data.byteLength);
  } finally {
    if (shim) delete g.Buffer;
  }
}

/**
 * Defocus (a Gaussian of σ `defocusPx`, as three box blurs each way) and camera shake (a box
 * `motionPx` long along the photo's x), in place on a linear RGB buffer, edges clamped.
 */
export function defocusAndShake(buf: Float32Array, W: number, H: number, defocusPx: number, motionPx: number): void {
  if (defocusPx > 0) {
    // three boxes of width w have the variance of a Gaussian of σ when w² = 12σ²/3 + 1
    const r = Math.max(1, Math.round((Math.sqrt(4 * defocusPx * defocusPx + 1) - 1) / 2));
    for (let pass = 0; pass < 3; pass++) {
      boxAlong(buf, W, H, r, true);
      boxAlong(buf, W, H, r, false);
    }
  }
  if (motionPx >= 1) boxAlong(buf, W, H, Math.round(motionPx / 2), true);
}

/** A box of 2r + 1 along rows (`alongX`) or columns, running sums. */
function boxAlong(buf: Float32Array, W: number, H: number, r: number, alongX: boolean): void {
  const n = alongX ? W : H;
  const lines = alongX ? H : W;
  const step = alongX ? 3 : 3 * W;
  const line = new Float32Array(n * 3);
  for (let l = 0; l < lines; l++) {
    const o = alongX ? l * W * 3 : l * 3;
    for (let i = 0; i < n; i++) for (let c = 0; c < 3; c++) line[i * 3 + c] = buf[o + i * step + c];
    for (let c = 0; c < 3; c++) {
      let sum = 0;
      for (let i = -r; i <= r; i++) sum += line[Math.min(n - 1, Math.max(0, i)) * 3 + c];
      for (let i = 0; i < n; i++) {
        buf[o + i * step + c] = sum / (2 * r + 1);
        sum += line[Math.min(n - 1, i + r + 1) * 3 + c] - line[Math.max(0, i - r) * 3 + c];
      }
    }
  }
}
