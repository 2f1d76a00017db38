/**
 * `yarnlab maps` (DESIGN.md "CLI"): the seven maps and yarn.json for a photo, and bad input as
 * one `error:` line with exit code 2.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { syntheticYarnPhoto } from '../../../samples/synthetic-photo/synthetic-yarn-photo';
import { yarnlabProcess } from './run-yarnlab';

const ROOT = join(import.meta.dirname, '..', '..', '..');
const PHOTO = join(ROOT, 'tests', 'fixtures', 'photos', 'imagemagick-yarn.jpg');

const yarnlab = (...args: string[]) => yarnlabProcess(args);

const dir = mkdtempSync(join(tmpdir(), 'yarnlab-maps-'));

describe('yarnlab maps', () => {
  it('writes the seven maps and yarn.json', async () => {
    const out = join(dir, 'maps');
    const { code, stdout, stderr } = await yarnlab('maps', PHOTO, '--out', out, '--px-per-mm', '40');
    expect(stderr).toBe('');
    expect(code).toBe(0);
    const yarn = JSON.parse(readFileSync(join(out, 'yarn.json'), 'utf8'));
    expect(JSON.parse(stdout)).toEqual(yarn);
    for (const key of ['width', 'height', 'threshold', 'periodPx', 'opacityRatioA', 'fuzzRatioC', 'coreRatio', 'coreDiameterPx', 'angleDeg', 'crop', 'autoThreshold']) {
      expect(yarn, key).toHaveProperty(key);
    }
    expect(yarn.coreDiameterMm).toBeCloseTo(yarn.coreDiameterPx / 40, 3);
    // how far to trust it: this photo is fit for use (no warning above)
    expect(['good', 'usable']).toContain(yarn.quality.verdict);
    expect(Array.isArray(yarn.quality.reasons)).toBe(true);
    expect(yarn.threshold).toBe(yarn.autoThreshold);
    for (const name of ['albedo', 'opacity', 'roughness', 'metalness', 'height', 'normal', 'ao']) {
      const png = PNG.sync.read(readFileSync(join(out, `${name}.png`)));
      expect([png.width, png.height], name).toEqual([yarn.width, yarn.height]);
    }
  });

  it('a poor photo is still written (exit 0), with a warning line per reason on stderr', async () => {
    // a yarn only 10 px across
    const { image } = syntheticYarnPhoto({ seed: 40, width: 600, height: 400, coreDiameterPx: 10, twistPeriodPx: 30, fuzzLength: 0.5, angleDeg: 4 });
    const file = join(dir, 'thin.png');
    const png = new PNG({ width: image.width, height: image.height });
    png.data = Buffer.from(image.data);
    writeFileSync(file, PNG.sync.write(png));
    const out = join(dir, 'thin');
    const { code, stderr } = await yarnlab('maps', file, '--out', out);
    expect(code).toBe(0);
    const yarn = JSON.parse(readFileSync(join(out, 'yarn.json'), 'utf8'));
    expect(yarn.quality.verdict).toBe('poor');
    expect(stderr.trimEnd().split('\n')).toEqual(yarn.quality.reasons.map((r: string) => `warning: thin.png: ${r}`));
    expect(stderr).toMatch(/^warning: thin\.png: The core is only 10 px across: take the photo closer, or at a higher resolution\.$/m);
  });

  it('takes a manual threshold', async () => {
    const { code, stdout } = await yarnlab('maps', PHOTO, '--out', join(dir, 't'), '--threshold', '50');
    expect(code).toBe(0);
    expect(JSON.parse(stdout).threshold).toBe(50);
  });

  it('refuses bad input with one error line and exit code 2', async () => {
    const text = join(dir, 'notes.png');
    writeFileSync(text, 'these are not pixels');
    const cases: [string[], RegExp][] = [
      [['maps', text, '--out', join(dir, 'x')], /notes\.png is not a PNG, JPEG or WebP image/],
      [['maps', join(dir, 'missing.jpg'), '--out', join(dir, 'x')], /cannot read .*missing\.jpg: no such file/],
      [['maps', PHOTO], /maps needs --out <dir>/],
      [['maps', PHOTO, '--out', join(dir, 'x'), '--threshold', '300'], /--threshold must be a number from 0 to 255/],
      [['maps', PHOTO, '--out', join(dir, 'x'), '--px-per-mm', '0'], /--px-per-mm must be a positive number/],
      // a photo of a knitted fabric, not of one strand: refused, saying what it seems to show
      [['maps', join(import.meta.dirname, '../../fixtures/photos/knitted-jersey.jpg'), '--out', join(dir, 'x')], /knitted-jersey\.jpg seems to show a fabric, a coil or a ball of yarn/],
      [['maps', join(import.meta.dirname, '../../fixtures/photos/real-cable-swatch.jpg'), '--out', join(dir, 'x')], /real-cable-swatch\.jpg seems to be filled edge to edge with one texture/],
    ];
    for (const [args, pattern] of cases) {
      const { code, stderr } = await yarnlab(...args);
      expect(code, args.join(' ')).toBe(2);
      expect(stderr).toMatch(/^error: /);
      expect(stderr.split('\n')[0]).toMatch(pattern);
    }
    // a photo with no yarn: one line
    const blank = new PNG({ width: 120, height: 80 });
    blank.data.fill(200);
    writeFileSync(join(dir, 'blank.png'), PNG.sync.write(blank));
    const { code, stderr } = await yarnlab('maps', join(dir, 'blank.png'), '--out', join(dir, 'x'));
    expect(code).toBe(2);
    expect(stderr.trimEnd().split('\n')).toHaveLength(1);
    expect(stderr).toMatch(/^error: blank\.png shows no yarn/);
  });
});
