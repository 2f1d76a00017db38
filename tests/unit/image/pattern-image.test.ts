/**
 * Pattern image → colour regions (paper 001, Methods): one symbol per colour region, one cell per
 * pixel, top row first; JPEG noise, JPEG compression and antialiased edges add no colours; every
 * refusal is one PatternError sentence naming the file.
 */
import { encode as encodeJpeg } from 'jpeg-js';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { readPatternFile } from '../../../src/image/pattern-file';
import { MAX_PATTERN_COLORS, MAX_PATTERN_SIDE, PatternError, quantizePattern, type PatternRegions } from '../../../src/image/pattern-image';
import { createRng } from '../../../src/image/prng';

type Rgb = [number, number, number];
const RED: Rgb = [200, 40, 40];
const BLUE: Rgb = [30, 60, 200];
const CREAM: Rgb = [240, 230, 200];

/** RGBA image from a per-pixel function giving colour (and optional alpha). */
function image(width: number, height: number, at: (x: number, y: number) => Rgb | [number, number, number, number]): Uint8ClampedArray {
  const data = new Uint8ClampedArray(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const c = at(x, y);
      data.set([c[0], c[1], c[2], c.length === 4 ? c[3] : 255], 4 * (y * width + x));
    }
  }
  return data;
}

/** Antialiased image: the colour of each pixel is the 4×4-supersampled mean of `truth`. */
function antialiased(width: number, height: number, palette: Rgb[], truth: (x: number, y: number) => number): Uint8ClampedArray {
  return image(width, height, (x, y) => {
    const acc = [0, 0, 0];
    for (let sy = 0; sy < 4; sy++) for (let sx = 0; sx < 4; sx++) {
      const c = palette[truth(x + (sx + 0.5) / 4, y + (sy + 0.5) / 4)];
      for (let j = 0; j < 3; j++) acc[j] += c[j] / 16;
    }
    return acc.map(Math.round) as Rgb;
  });
}

function hsl(hue: number, s: number, l: number): Rgb {
  const a = s * Math.min(l, 1 - l);
  const f = (n: number): number => {
    const k = (n + hue / 30) % 12;
    return Math.round(255 * (l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1))));
  };
  return [f(0), f(8), f(4)];
}

function withNoise(data: Uint8ClampedArray, amplitude: number, seed: number): Uint8ClampedArray {
  const rng = createRng(seed);
  return data.map((v, i) => (i % 4 === 3 ? v : v + rng.int(2 * amplitude + 1) - amplitude));
}

/** Fraction of cells whose region's colour is nearest the true colour of the pixel centre. */
function agreement(p: PatternRegions, palette: Rgb[], truth: (x: number, y: number) => number): number {
  const rgbOf = (hex: string): Rgb => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)) as Rgb;
  const toTruth = p.colors.map((hex) => {
    const c = rgbOf(hex);
    const d = palette.map((q) => Math.hypot(c[0] - q[0], c[1] - q[1], c[2] - q[2]));
    return d.indexOf(Math.min(...d));
  });
  let same = 0;
  for (let y = 0; y < p.height; y++) {
    for (let x = 0; x < p.width; x++) if (toTruth[p.symbols.indexOf(p.rows[y][x])] === truth(x + 0.5, y + 0.5)) same++;
  }
  return same / (p.width * p.height);
}

function caught(fn: () => unknown): PatternError {
  try {
    fn();
  } catch (err) {
    expect(err).toBeInstanceOf(PatternError);
    const message = (err as Error).message;
    expect(message).not.toMatch(/\n/);
    expect(message.split(/\.\s/).length).toBe(1); // one sentence
    expect(message.endsWith('.')).toBe(true);
    return err as PatternError;
  }
  throw new Error('expected a PatternError');
}

const pngBytes = (data: Uint8ClampedArray, width: number, height: number): Uint8Array => {
  const png = new PNG({ width, height });
  png.data = Buffer.from(data.buffer, data.byteOffset, data.byteLength);
  return new Uint8Array(PNG.sync.write(png));
};

describe('quantizePattern', () => {
  it('gives two-colour blocks two symbols, the exact rows (top row first) and the exact colours', () => {
    const data = image(5, 4, (x, y) => (x < 2 || y === 0 ? RED : BLUE));
    const p = quantizePattern(data, 5, 4, 'blocks.png');
    expect(p).toEqual({ width: 5, height: 4, rows: ['aaaaa', 'aabbb', 'aabbb', 'aabbb'], symbols: ['a', 'b'], colors: ['#c82828', '#1e3cc8'] });
  });

  it('puts the top row of the image first in rows', () => {
    const top = quantizePattern(image(3, 5, (_x, y) => (y < 2 ? [0, 255, 0] : RED)), 3, 5, 'top.png');
    expect(top.rows).toEqual(['aaa', 'aaa', 'bbb', 'bbb', 'bbb']);
    expect(top.colors).toEqual(['#00ff00', '#c82828']);
    const bottom = quantizePattern(image(3, 5, (_x, y) => (y >= 3 ? [0, 255, 0] : RED)), 3, 5, 'bottom.png');
    expect(bottom.rows).toEqual(['aaa', 'aaa', 'aaa', 'bbb', 'bbb']);
    expect(bottom.colors).toEqual(['#c82828', '#00ff00']);
  });

  it('accepts a one-colour image as one region', () => {
    const p = quantizePattern(image(7, 3, () => CREAM), 7, 3, 'plain.png');
    expect(p.symbols).toEqual(['a']);
    expect(p.rows).toEqual(['aaaaaaa', 'aaaaaaa', 'aaaaaaa']);
    expect(p.colors).toEqual(['#f0e6c8']);
  });

  it('adds no colours for antialiased edges (a diagonal edge and a disc), and sends edge cells to the nearer side', () => {
    const palette = [RED, BLUE, CREAM];
    const truth = (x: number, y: number): number => (Math.hypot(x - 44, y - 24) < 11 ? 2 : x < 12 + y * 0.6 ? 0 : 1);
    const p = quantizePattern(antialiased(64, 48, palette, truth), 64, 48, 'aa.png');
    expect(p.symbols).toEqual(['a', 'b', 'c']);
    expect(agreement(p, palette, truth)).toBeGreaterThan(0.98);
    // cells well inside a region are exact
    expect(p.rows[0].slice(0, 10)).toBe('aaaaaaaaaa');
    expect(p.rows[24][44]).toBe(p.symbols[2]);
  });

  it('adds no colours for JPEG-like noise (±6 per channel), and keeps every cell', () => {
    const palette = [RED, BLUE, CREAM];
    const truth = (x: number, y: number): number => (y < 10 ? 0 : x < 20 ? 1 : 2);
    const noisy = withNoise(image(40, 30, (x, y) => palette[truth(x + 0.5, y + 0.5)]), 6, 7);
    const p = quantizePattern(noisy, 40, 30, 'noisy.png');
    expect(p.symbols).toEqual(['a', 'b', 'c']);
    expect(agreement(p, palette, truth)).toBe(1);
    const mean = p.colors.map((hex) => parseInt(hex.slice(1, 3), 16));
    expect(Math.abs(mean[0] - RED[0])).toBeLessThanOrEqual(1);
    // noise and antialiasing together
    const both = quantizePattern(withNoise(antialiased(40, 30, palette, truth), 6, 8), 40, 30, 'both.png');
    expect(both.symbols).toHaveLength(3);
    expect(agreement(both, palette, truth)).toBeGreaterThan(0.98);
  });

  it('reassigns specks (under 0.2 % and 64 pixels) but keeps a lone pixel that is 1 % of a small pattern', () => {
    const specks = new Set([1005, 4321, 7777]);
    const big = quantizePattern(image(100, 100, (x, y) => (specks.has(y * 100 + x) ? [0, 200, 0] : x < 50 ? RED : BLUE)), 100, 100, 'specks.png');
    expect(big.symbols).toEqual(['a', 'b']);
    const small = quantizePattern(image(10, 10, (x, y) => (x === 3 && y === 4 ? [0, 200, 0] : RED)), 10, 10, 'small.png');
    expect(small.symbols).toEqual(['a', 'b']);
    expect(small.rows[4]).toBe('aaabaaaaaa');
  });

  it('gives a real transparent region its own symbol and absorbs stray transparent pixels', () => {
    const data = image(8, 6, (x, y) => (y < 2 ? [0, 0, 0, 0] : x < 4 ? RED : BLUE));
    expect(quantizePattern(data, 8, 6, 'cutout.png').rows).toEqual(['aaaaaaaa', 'aaaaaaaa', 'bbbbcccc', 'bbbbcccc', 'bbbbcccc', 'bbbbcccc']);
    // transparency, not the colour stored under it, makes the region: red under alpha 0 is not red
    const hidden = quantizePattern(image(4, 4, (x) => (x < 2 ? [...RED, 0] : RED)), 4, 4, 'hidden.png');
    expect(hidden.rows).toEqual(['aabb', 'aabb', 'aabb', 'aabb']);
    const stray = quantizePattern(image(100, 100, (x, y) => (x === 70 && y === 70 ? [0, 0, 0, 0] : x < 50 ? RED : BLUE)), 100, 100, 'stray.png');
    expect(stray.symbols).toEqual(['a', 'b']);
  });

  it('is deterministic', () => {
    const data = withNoise(antialiased(30, 20, [RED, BLUE], (x, y) => (x + y < 25 ? 0 : 1)), 6, 3);
    expect(quantizePattern(data, 30, 20, 'x.png')).toEqual(quantizePattern(data.slice(), 30, 20, 'x.png'));
  });

  it('refuses 40 colours naming the count and the cap, and takes them when the cap allows', () => {
    // 10 hues × 4 lightnesses: every pair is well over the merging tolerance apart
    const palette = [0.25, 0.45, 0.65, 0.85].flatMap((l) => [...Array(10).keys()].map((i) => hsl(i * 36, 0.8, l)));
    const data = image(64, 40, (x, y) => palette[Math.floor(y / 8) * 8 + Math.floor(x / 8)]);
    const err = caught(() => quantizePattern(data, 64, 40, 'many.png'));
    expect(err.message).toMatch(/^many\.png /);
    expect(err.message).toContain(' 40 ');
    expect(err.message).toContain(String(MAX_PATTERN_COLORS));
    expect(err.message).toMatch(/posterize/);
    expect(quantizePattern(data, 64, 40, 'many.png', { maxColors: 40 }).symbols).toHaveLength(40);
  });

  it('refuses an all-transparent, an empty and an oversized image', () => {
    expect(caught(() => quantizePattern(image(5, 5, () => [255, 255, 255, 0]), 5, 5, 'clear.png')).message).toMatch(/^clear\.png has no usable colour regions/);
    expect(caught(() => quantizePattern(new Uint8Array(0), 0, 4, 'empty.png')).message).toMatch(/^empty\.png has no usable colour regions/);
    const side = MAX_PATTERN_SIDE + 1;
    expect(caught(() => quantizePattern(new Uint8Array(side * 4), side, 1, 'long.png')).message).toMatch(/long\.png .*2000/);
  });
});

describe('readPatternFile', () => {
  const palette = [RED, BLUE, CREAM];
  const truth = (x: number, y: number): number => (Math.hypot(x - 60, y - 32) < 18 ? 2 : Math.floor(x / 24) % 2);

  it('reads a quality-80 JPEG of 3 colours as 3 regions, ≥ 98 % of cells right', () => {
    const data = antialiased(96, 64, palette, truth);
    const jpeg = encodeJpeg({ data: Buffer.from(data.buffer), width: 96, height: 64 }, 80).data;
    const p = readPatternFile(new Uint8Array(jpeg), 'motif.jpg');
    expect(p.symbols).toEqual(['a', 'b', 'c']);
    expect(agreement(p, palette, truth)).toBeGreaterThanOrEqual(0.98);
    expect(p.colors[0]).toMatch(/^#(c[0-9a-f]|b[8-9a-f]|d[0-7])/); // red's mean stays near 200
  });

  it('reads a PNG exactly, transparent background included', () => {
    const data = image(6, 3, (x, y) => (y === 0 ? [0, 0, 0, 0] : x < 3 ? CREAM : BLUE));
    const p = readPatternFile(pngBytes(data, 6, 3), 'motif.png');
    expect(p.rows).toEqual(['aaaaaa', 'bbbccc', 'bbbccc']);
    expect(p.colors.slice(1)).toEqual(['#f0e6c8', '#1e3cc8']);
  });

  it('turns decoding and size refusals into PatternError', () => {
    expect(caught(() => readPatternFile(new TextEncoder().encode('not an image'), 'notes.txt')).message).toMatch(/^notes\.txt /);
    const wide = pngBytes(new Uint8ClampedArray(2100 * 2 * 4).fill(255), 2100, 2);
    expect(caught(() => readPatternFile(wide, 'wide.png')).message).toMatch(/^wide\.png is 2100×2 pixels.*2000/);
  });
});
