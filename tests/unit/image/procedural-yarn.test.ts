import { describe, expect, it } from 'vitest';
import {
  BUILTIN_YARNS,
  PROCEDURAL_YARN_DEFAULTS,
  builtinAppearance,
  createProceduralYarn,
  isBuiltinAppearance,
} from '../../../src/image/procedural-yarn';
import { linearToSrgb } from '../../../src/image/pbr-maps';
import type { RgbaImage, YarnAppearance, YarnMaps } from '../../../src/yarn/appearance';

const MAP_NAMES: (keyof YarnMaps)[] = ['albedo', 'opacity', 'roughness', 'metalness', 'height', 'normal', 'ao'];

const defaults = createProceduralYarn();

function at(img: RgbaImage, x: number, y: number, c = 0): number {
  return img.data[(y * img.width + x) * 4 + c];
}

/** Mean absolute difference between columns a and b over all rows and the given channels. */
function columnDiff(img: RgbaImage, a: number, b: number, channels: number[]): number {
  let s = 0;
  for (let y = 0; y < img.height; y++) for (const c of channels) s += Math.abs(at(img, a, y, c) - at(img, b, y, c));
  return s / (img.height * channels.length);
}

function expectSeamless(img: RgbaImage, channels: number[]): void {
  const w = img.width;
  const seam = columnDiff(img, w - 1, 0, channels);
  let interior = 0;
  for (let x = 0; x + 1 < w; x++) interior += columnDiff(img, x, x + 1, channels);
  interior /= w - 1;
  expect(seam).toBeLessThanOrEqual(1.5 * interior);
}

/** Rows lying wholly inside the centred core band [(1−k)/2·H, (1+k)/2·H]. */
function coreRows(app: YarnAppearance): [number, number] {
  const h = app.maps.opacity.height;
  return [Math.ceil(((1 - app.coreRatio) / 2) * h), Math.floor(((1 + app.coreRatio) / 2) * h) - 1];
}

describe('createProceduralYarn: geometry and map conventions', () => {
  it('defaults to a 512×256 tile of aspect 2 with the default core ratio', () => {
    expect(PROCEDURAL_YARN_DEFAULTS.lengthPx).toBe(512);
    expect(PROCEDURAL_YARN_DEFAULTS.widthPx).toBe(256);
    expect(defaults.aspect).toBe(2);
    expect(defaults.coreRatio).toBe(PROCEDURAL_YARN_DEFAULTS.coreRatio);
    for (const name of MAP_NAMES) {
      const m = defaults.maps[name];
      expect(m.width, name).toBe(512);
      expect(m.height, name).toBe(256);
      expect(m.data.length, name).toBe(512 * 256 * 4);
      expect(m.data, name).toBeInstanceOf(Uint8ClampedArray);
    }
  });

  it('keeps every map in its channel convention', () => {
    const { albedo, opacity, roughness, metalness, height, normal, ao } = defaults.maps;
    const bad: string[] = [];
    for (let i = 0; i < albedo.data.length; i += 4) {
      if (albedo.data[i + 3] !== 255 || normal.data[i + 3] !== 255) bad.push(`alpha of albedo/normal at pixel ${i / 4}`);
      const a = opacity.data[i];
      if (opacity.data[i + 1] !== a || opacity.data[i + 2] !== a || opacity.data[i + 3] !== a) bad.push(`opacity pixel ${i / 4}`);
      for (const gray of [roughness, metalness, height, ao]) {
        const v = gray.data[i];
        if (gray.data[i + 1] !== v || gray.data[i + 2] !== v || gray.data[i + 3] !== 255) bad.push(`gray pixel ${i / 4}`);
      }
    }
    expect(bad.slice(0, 5)).toEqual([]);
    // cloth: rough (G), not metallic (B)
    let minRough = 255;
    for (let i = 1; i < roughness.data.length; i += 4) minRough = Math.min(minRough, roughness.data[i]);
    expect(minRough / 255).toBeGreaterThan(0.6);
    for (let i = 2; i < metalness.data.length; i += 4) expect(metalness.data[i]).toBe(0);
  });

  it('decodes the normal map to unit vectors, flat far from the yarn', () => {
    const n = defaults.maps.normal;
    let worst = 0;
    let minZ = 1;
    for (let i = 0; i < n.data.length; i += 4) {
      const v = [n.data[i], n.data[i + 1], n.data[i + 2]].map((c) => c / 127.5 - 1);
      worst = Math.max(worst, Math.abs(Math.hypot(v[0], v[1], v[2]) - 1));
      minZ = Math.min(minZ, v[2]);
    }
    expect(worst).toBeLessThan(0.015);
    expect(minZ).toBeGreaterThan(0);
    expect([at(n, 10, 0, 0), at(n, 10, 0, 1), at(n, 10, 0, 2)]).toEqual([128, 128, 255]);
  });

  it('reports the opacity-weighted mean colour in linear RGB', () => {
    const red = builtinAppearance('builtin:red');
    expect(red.meanColor[0]).toBeGreaterThan(5 * red.meanColor[1]);
    const srgb = defaults.meanColor.map(linearToSrgb);
    PROCEDURAL_YARN_DEFAULTS.color.forEach((c, i) => expect(Math.abs(srgb[i] - c)).toBeLessThan(0.15));
  });
});

describe('createProceduralYarn: determinism', () => {
  it('gives identical bytes for the same seed and different ones for another seed', () => {
    const again = createProceduralYarn();
    for (const name of MAP_NAMES) expect(Buffer.from(again.maps[name].data).equals(Buffer.from(defaults.maps[name].data)), name).toBe(true);
    expect(again.id).toBe(defaults.id);
    const other = createProceduralYarn({ seed: PROCEDURAL_YARN_DEFAULTS.seed + 1 });
    expect(Buffer.from(other.maps.albedo.data).equals(Buffer.from(defaults.maps.albedo.data))).toBe(false);
    expect(Buffer.from(other.maps.opacity.data).equals(Buffer.from(defaults.maps.opacity.data))).toBe(false);
    expect(other.id).not.toBe(defaults.id);
  });
});

describe('createProceduralYarn: tile layout', () => {
  const all: [string, YarnAppearance][] = [['defaults', defaults], ...Object.keys(BUILTIN_YARNS).map((id) => [id, builtinAppearance(id)] as [string, YarnAppearance])];

  it.each(all)('%s repeats seamlessly along x', (_name, app) => {
    expectSeamless(app.maps.albedo, [0, 1, 2]);
    expectSeamless(app.maps.opacity, [0]);
    expectSeamless(app.maps.height, [0]);
    expectSeamless(app.maps.normal, [0, 1]);
  });

  it.each(all)('%s has a fully opaque core band and empty first and last rows', (_name, app) => {
    const op = app.maps.opacity;
    const [y0, y1] = coreRows(app);
    expect(y1 - y0 + 1).toBeGreaterThanOrEqual(Math.floor(app.coreRatio * op.height) - 1);
    for (let y = y0; y <= y1; y++) for (let x = 0; x < op.width; x++) if (at(op, x, y) !== 255) throw new Error(`core pixel ${x},${y} is ${at(op, x, y)}`);
    for (let x = 0; x < op.width; x++) {
      expect(at(op, x, 0)).toBe(0);
      expect(at(op, x, op.height - 1)).toBe(0);
    }
  });

  it.each(all)('%s: the fully opaque rows match coreRatio (Eq. 3–4: fuzz and ply bumps are only partly opaque)', (_name, app) => {
    const op = app.maps.opacity;
    let full = 0;
    for (let y = 0; y < op.height; y++) {
      let s = 0;
      for (let x = 0; x < op.width; x++) s += at(op, x, y);
      if (s / op.width >= 0.99 * 255) full++;
    }
    expect(full / op.height).toBeGreaterThanOrEqual(app.coreRatio - 2 / op.height);
    expect(full / op.height).toBeLessThanOrEqual(app.coreRatio * 1.06 + 2 / op.height);
  });

  it('leaves the background transparent beyond the fuzz reach, albedo there the mean colour', () => {
    const o = { coreRatio: 0.3, fuzzLength: 0.35, seed: 5 };
    const app = createProceduralYarn(o);
    const { opacity, albedo } = app.maps;
    const H = opacity.height;
    const R = (o.coreRatio * H) / 2;
    const reach = R * 1.08 + o.fuzzLength * 2 * R + 2;
    let fuzzSeen = 0;
    const mean = app.meanColor.map((c) => Math.round(linearToSrgb(c) * 255));
    for (let y = 0; y < H; y++) {
      const d = Math.abs(y + 0.5 - H / 2);
      for (let x = 0; x < opacity.width; x++) {
        const a = at(opacity, x, y);
        if (d > reach) {
          if (a !== 0) throw new Error(`pixel ${x},${y} beyond the fuzz reach has opacity ${a}`);
          for (let c = 0; c < 3; c++) {
            if (Math.abs(at(albedo, x, y, c) - mean[c]) > 1) throw new Error(`background albedo at ${x},${y} is not the mean colour`);
          }
        } else if (d > R * 1.1 && a > 0) {
          fuzzSeen++;
        }
      }
    }
    expect(fuzzSeen).toBeGreaterThan(500); // there is fuzz between the core and the reach
  });

  it('shows the ply twist: the height along the centre line peaks at plies × twist cycles per tile', () => {
    const o = { plies: 3, twistPerTile: 2 };
    const app = createProceduralYarn(o);
    const h = app.maps.height;
    const y = h.height >> 1;
    const row = Array.from({ length: h.width }, (_, x) => at(h, x, y));
    const power = (k: number): number => {
      let re = 0;
      let im = 0;
      row.forEach((v, x) => {
        re += v * Math.cos((2 * Math.PI * k * x) / h.width);
        im += v * Math.sin((2 * Math.PI * k * x) / h.width);
      });
      return re * re + im * im;
    };
    const target = o.plies * o.twistPerTile;
    for (let k = 1; k < 64; k++) if (k !== target) expect(power(k), `k=${k}`).toBeLessThan(power(target));
  });
});

describe('createProceduralYarn: options', () => {
  it('rejects a twist that would not repeat, naming the option', () => {
    expect(() => createProceduralYarn({ twistPerTile: 1.5 })).toThrow(/twistPerTile/);
    expect(() => createProceduralYarn({ coreRatio: 1.2 })).toThrow(/coreRatio/);
  });

  it('builds other tile sizes', () => {
    const app = createProceduralYarn({ lengthPx: 256, widthPx: 64, fuzzLength: 0.5 });
    expect(app.aspect).toBe(4);
    for (const name of MAP_NAMES) expect([app.maps[name].width, app.maps[name].height]).toEqual([256, 64]);
    expectSeamless(app.maps.albedo, [0, 1, 2]);
  });
});

describe('built-in yarns', () => {
  it('has the three named presets, each built and cached once', () => {
    for (const id of ['builtin:fuzzy', 'builtin:smooth', 'builtin:red']) {
      expect(isBuiltinAppearance(id)).toBe(true);
      const app = builtinAppearance(id);
      expect(app.id).toBe(id);
      expect(app.label).toBe(BUILTIN_YARNS[id].label);
      expect(builtinAppearance(id)).toBe(app);
    }
  });

  it('the fuzzy preset is hairier than the smooth one', () => {
    const fuzzShare = (app: YarnAppearance): number => {
      const op = app.maps.opacity;
      const [y0, y1] = coreRows(app);
      let s = 0;
      let n = 0;
      for (let y = 0; y < op.height; y++) {
        if (y >= y0 - 8 && y <= y1 + 8) continue;
        for (let x = 0; x < op.width; x++) s += at(op, x, y);
        n += op.width;
      }
      return s / (255 * n);
    };
    expect(fuzzShare(builtinAppearance('builtin:fuzzy'))).toBeGreaterThan(3 * fuzzShare(builtinAppearance('builtin:smooth')));
  });

  it('rejects unknown ids with one sentence naming the id', () => {
    expect(isBuiltinAppearance('builtin:nope')).toBe(false);
    expect(isBuiltinAppearance('toString')).toBe(false);
    expect(() => builtinAppearance('builtin:nope')).toThrow(/"builtin:nope"/);
  });
});
