/**
 * Golden-image comparator for the figure tests (pngjs + pixelmatch). A pixel differs when its
 * colour distance exceeds `threshold` (pixelmatch's YIQ metric, 0.1 as in three.js's own
 * screenshot tests); an image matches when at most `maxDiffFraction` of its pixels differ.
 * Goldens live in tests/e2e/goldens/*.png and are written when missing or when UPDATE_GOLDENS=1.
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';

export const GOLDEN_DIR = join(dirname(fileURLToPath(import.meta.url)), 'goldens');

export interface CompareOptions {
  /** per-pixel colour distance above which a pixel counts as different (0..1). */
  threshold: number;
  /** share of differing pixels above which the images do not match. */
  maxDiffFraction: number;
}

export const COMPARE_DEFAULTS: CompareOptions = { threshold: 0.1, maxDiffFraction: 0.005 };

export interface DiffResult {
  diffPixels: number;
  totalPixels: number;
  fraction: number;
  match: boolean;
  /** red-on-grey image of the differing pixels (null when sizes differ). */
  diffPng: Buffer | null;
}

export interface GoldenResult extends DiffResult {
  /** 'created' when the golden was (re)written from this image. */
  status: 'created' | 'compared';
  goldenPath: string;
}

export function diffImages(actual: Buffer, expected: Buffer, options: CompareOptions = COMPARE_DEFAULTS): DiffResult {
  const a = PNG.sync.read(actual);
  const b = PNG.sync.read(expected);
  if (a.width !== b.width || a.height !== b.height) {
    const totalPixels = Math.max(a.width * a.height, b.width * b.height);
    return { diffPixels: totalPixels, totalPixels, fraction: 1, match: false, diffPng: null };
  }
  const diff = new PNG({ width: a.width, height: a.height });
  const diffPixels = pixelmatch(a.data, b.data, diff.data, a.width, a.height, { threshold: options.threshold, includeAA: false });
  const totalPixels = a.width * a.height;
  const fraction = diffPixels / totalPixels;
  return { diffPixels, totalPixels, fraction, match: fraction <= options.maxDiffFraction, diffPng: PNG.sync.write(diff) };
}

export function goldenPath(name: string): string {
  return join(GOLDEN_DIR, `${name}.png`);
}

/** Compares `actual` with the golden `name`, creating it when missing or when UPDATE_GOLDENS=1. */
export function compareWithGolden(name: string, actual: Buffer, options: CompareOptions = COMPARE_DEFAULTS): GoldenResult {
  const path = goldenPath(name);
  if (!existsSync(path) || process.env.UPDATE_GOLDENS === '1') {
    mkdirSync(dirname(path), { recursive: true });
    writeFileSync(path, actual);
    const png = PNG.sync.read(actual);
    const totalPixels = png.width * png.height;
    return { status: 'created', goldenPath: path, diffPixels: 0, totalPixels, fraction: 0, match: true, diffPng: null };
  }
  return { status: 'compared', goldenPath: path, ...diffImages(actual, readFileSync(path), options) };
}

/** Compares with an existing golden without ever writing it (for the negative checks). */
export function compareWithExistingGolden(name: string, actual: Buffer, options: CompareOptions = COMPARE_DEFAULTS): DiffResult {
  return diffImages(actual, readFileSync(goldenPath(name)), options);
}

export function describeDiff(name: string, r: DiffResult, options: CompareOptions = COMPARE_DEFAULTS): string {
  return `${name}: ${r.diffPixels} of ${r.totalPixels} pixels differ (${(r.fraction * 100).toFixed(3)} %, limit ${(options.maxDiffFraction * 100).toFixed(2)} %)`;
}
