import { describe, expect, it } from 'vitest';
import {
  albedoImage,
  ambientOcclusionFromHeight,
  boxBlur,
  grayImage,
  heightToNormalMap,
  imageChannel,
  linearToSrgb,
  metalnessMap,
  opacityImage,
  roughnessMap,
  ROUGHNESS_DEFAULTS,
  srgbToLinear,
} from '../../../src/image/pbr-maps';
import type { RgbaImage } from '../../../src/yarn/appearance';

function decodeNormal(img: RgbaImage, x: number, y: number): [number, number, number] {
  const i = (y * img.width + x) * 4;
  return [img.data[i] / 127.5 - 1, img.data[i + 1] / 127.5 - 1, img.data[i + 2] / 127.5 - 1];
}

function field(w: number, h: number, f: (x: number, y: number) => number): Float32Array {
  const out = new Float32Array(w * h);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) out[y * w + x] = f(x, y);
  return out;
}

function expectGray(img: RgbaImage, alpha: 'opaque' | 'value'): void {
  for (let i = 0; i < img.data.length; i += 4) {
    const v = img.data[i];
    if (img.data[i + 1] !== v || img.data[i + 2] !== v || img.data[i + 3] !== (alpha === 'opaque' ? 255 : v)) {
      throw new Error(`pixel ${i / 4} is not gray: ${Array.from(img.data.slice(i, i + 4))}`);
    }
  }
}

describe('gray packing', () => {
  it('packs 0..1 into R=G=B with opaque alpha, clamping out-of-range values', () => {
    const img = grayImage(new Float32Array([0, 0.5, 1, -0.2, 1.7]), 5, 1);
    expect(img.width).toBe(5);
    expect(img.height).toBe(1);
    expect(Array.from(img.data)).toEqual([0, 0, 0, 255, 128, 128, 128, 255, 255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255]);
    expect(Array.from(imageChannel(img, 1)).map((v) => Math.round(v * 255))).toEqual([0, 128, 255, 0, 255]);
  });

  it('opacity goes into every channel, alpha included', () => {
    const img = opacityImage(new Float32Array([0, 0.25, 1]), 3, 1);
    expect(Array.from(img.data)).toEqual([0, 0, 0, 0, 64, 64, 64, 64, 255, 255, 255, 255]);
  });

  it('rejects a field of the wrong size', () => {
    expect(() => grayImage(new Float32Array(5), 2, 2)).toThrow(/2×2/);
  });
});

describe('albedo packing', () => {
  it('encodes linear colour as sRGB and fills transparent pixels with the given colour', () => {
    const rgb = new Float32Array([0.5, 0.5, 0.5, 1, 0, 0]);
    const img = albedoImage(rgb, 2, 1, new Float32Array([1, 0]), [0.214, 0.214, 0.214]);
    expect(Array.from(img.data.slice(0, 4))).toEqual([188, 188, 188, 255]);
    // the transparent pixel takes the fill colour (sRGB 128), not its own red
    expect(Array.from(img.data.slice(4, 8))).toEqual([128, 128, 128, 255]);
  });

  it('sRGB transfer functions invert each other', () => {
    for (const c of [0, 0.001, 0.04, 0.2, 0.5, 0.9, 1]) expect(linearToSrgb(srgbToLinear(c))).toBeCloseTo(c, 6);
  });
});

describe('heightToNormalMap', () => {
  it('maps a flat height field to (128, 128, 255)', () => {
    const img = heightToNormalMap(new Float32Array(16 * 8).fill(0.37), 16, 8, 5, true, false);
    for (let i = 0; i < img.data.length; i += 4) expect(Array.from(img.data.slice(i, i + 4))).toEqual([128, 128, 255, 255]);
  });

  it('decodes to unit vectors on a rough field', () => {
    let seed = 7;
    const rnd = (): number => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    const h = field(32, 32, () => rnd());
    const img = heightToNormalMap(h, 32, 32, 4, true, true);
    for (let y = 0; y < 32; y++) {
      for (let x = 0; x < 32; x++) {
        const [nx, ny, nz] = decodeNormal(img, x, y);
        expect(Math.hypot(nx, ny, nz)).toBeGreaterThan(0.985);
        expect(Math.hypot(nx, ny, nz)).toBeLessThan(1.015);
        expect(nz).toBeGreaterThan(0);
      }
    }
  });

  it('tilts away from the rise: height growing to +x gives −x, growing down the rows gives +y (OpenGL, +y up)', () => {
    const a = 0.02;
    const s = 10;
    const alongX = heightToNormalMap(field(16, 16, (x) => a * x), 16, 16, s, false, false);
    const expected = [-s * a, 0, 1].map((c) => c / Math.hypot(s * a, 1));
    const [nx, ny, nz] = decodeNormal(alongX, 8, 8);
    expect(nx).toBeCloseTo(expected[0], 1.7);
    expect(ny).toBeCloseTo(0, 1.7);
    expect(nz).toBeCloseTo(expected[2], 1.7);

    // rows run down the image, so a height rising with the row index falls toward +y: n.y > 0
    const downRows = heightToNormalMap(field(16, 16, (_x, y) => a * y), 16, 16, s, false, false);
    const [mx, my, mz] = decodeNormal(downRows, 8, 8);
    expect(mx).toBeCloseTo(0, 1.7);
    expect(my).toBeCloseTo(-expected[0], 1.7);
    expect(mz).toBeCloseTo(expected[2], 1.7);
  });

  it('tempers the relief where a per-pixel strength scale is given', () => {
    const h = field(16, 8, (x) => 0.05 * x);
    const scale = field(16, 8, (x) => (x < 8 ? 1 : 0));
    const img = heightToNormalMap(h, 16, 8, 10, false, false, scale);
    expect(decodeNormal(img, 4, 4)[0]).toBeLessThan(-0.3);
    expect(Array.from(img.data.slice((4 * 16 + 12) * 4, (4 * 16 + 12) * 4 + 4))).toEqual([128, 128, 255, 255]);
  });

  it('wraps a periodic field seamlessly along x', () => {
    const w = 32;
    const h = field(w, 4, (x) => 0.5 + 0.3 * Math.sin((2 * Math.PI * x) / w));
    const img = heightToNormalMap(h, w, 4, 20, true, false);
    // at x = 0 the slope is the sine's maximum, exactly as at any other phase-equivalent column
    const slope = ((0.3 * 2 * Math.PI) / w) * (Math.sin((2 * Math.PI) / w) / ((2 * Math.PI) / w));
    const [nx] = decodeNormal(img, 0, 2);
    expect(nx).toBeCloseTo(-20 * slope / Math.hypot(20 * slope, 1), 1.7);
  });
});

describe('ambientOcclusionFromHeight', () => {
  it('is white on a flat field and darker in a pit than around it', () => {
    const flat = ambientOcclusionFromHeight(new Float32Array(32 * 32).fill(0.6), 32, 32);
    expectGray(flat, 'opaque');
    expect(flat.data.every((v) => v === 255)).toBe(true);

    const pit = field(64, 64, (x, y) => (Math.hypot(x - 32, y - 32) < 4 ? 0.2 : 0.8));
    const ao = ambientOcclusionFromHeight(pit, 64, 64);
    expectGray(ao, 'opaque');
    expect(ao.data[(32 * 64 + 32) * 4]).toBeLessThan(200);
    expect(ao.data[(5 * 64 + 5) * 4]).toBe(255);
  });
});

describe('roughness and metalness', () => {
  it('cloth: core rough, fuzz rougher, values in every channel', () => {
    const opacity = new Float32Array([1, 1, 0]);
    const core = new Float32Array([1, 0, 0]);
    const img = roughnessMap(opacity, core, 3, 1);
    expectGray(img, 'opaque');
    expect(img.data[0]).toBe(Math.round(ROUGHNESS_DEFAULTS.core * 255));
    expect(img.data[4]).toBe(Math.round(ROUGHNESS_DEFAULTS.fuzz * 255));
    expect(img.data[4]).toBeGreaterThan(img.data[0]);
    expect(img.data[0] / 255).toBeGreaterThan(0.7);
  });

  it('metalness is zero everywhere by default', () => {
    const img = metalnessMap(4, 2);
    expect(img.width).toBe(4);
    expect(img.height).toBe(2);
    expectGray(img, 'opaque');
    for (let i = 0; i < img.data.length; i += 4) expect(img.data[i + 2]).toBe(0);
  });
});

describe('boxBlur', () => {
  it('keeps constants and, wrapping, the total', () => {
    const c = boxBlur(new Float32Array(40).fill(0.3), 8, 5, 2, false, false);
    for (const v of c) expect(v).toBeCloseTo(0.3, 6);
    const spike = new Float32Array(40);
    spike[0] = 1;
    const b = boxBlur(spike, 8, 5, 1, true, true);
    expect(b.reduce((s, v) => s + v, 0)).toBeCloseTo(1, 5);
    expect(b[7]).toBeCloseTo(1 / 9, 6); // wrapped left neighbour of column 0
    // caller-supplied buffers give the same result
    const out = new Float32Array(40);
    expect(boxBlur(spike, 8, 5, 1, true, true, out, new Float32Array(40))).toBe(out);
    expect(Array.from(out)).toEqual(Array.from(b));
    // clamped borders replicate the edge: a ramp stays a ramp in the interior
    const ramp = boxBlur(field(8, 1, (x) => x), 8, 1, 1, false, false);
    expect(ramp[3]).toBeCloseTo(3, 6);
    expect(ramp[0]).toBeCloseTo(1 / 3, 6);
  });
});
