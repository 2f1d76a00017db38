import { encode as encodeJpeg } from 'jpeg-js';
import type { RgbaImage } from '../../src/yarn/appearance';

/* The finish of a synthetic photo: lens softness and the JPEG round trip. */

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
