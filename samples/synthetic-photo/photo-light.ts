import { createRng, type Rng } from '../../src/image/prng';

/** Light and colour of a synthetic photo: linear ↔ sRGB, the scene's key light, and seeded streams per layer. */
export type Rgb = [number, number, number];

export function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}

/** linear 0..1 → sRGB 0..255 (float), 4096 steps. */
export const LIN_TO_SRGB = (() => {
  const t = new Float32Array(4097);
  for (let i = 0; i <= 4096; i++) {
    const c = i / 4096;
    t[i] = 255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055);
  }
  return t;
})();

/** Independent streams per layer, so e.g. changing the noise leaves the hairs where they were. */
export function layerRng(seed: number, layer: number): Rng {
  return createRng((Math.imul(Math.floor(seed) | 0, 0x2c1b3c6d) ^ Math.imul(layer + 1, 0x297a2d39)) >>> 0);
}

/** Key light of the scene in photo coordinates (x right, y down, z toward the camera): upper left. */
export const LIGHT_PHOTO: Rgb = (() => {
  const v: Rgb = [-0.42, -0.58, 0.7];
  const n = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / n, v[1] / n, v[2] / n];
})();
