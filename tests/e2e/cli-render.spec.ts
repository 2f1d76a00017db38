import { execFile } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { compareWithExistingGolden, describeDiff } from './golden';

const run = promisify(execFile);
const BIN = join(import.meta.dirname, '..', '..', 'bin', 'yarnlab.mjs');

test.describe('yarnlab render (puppeteer-core + the built embed page)', () => {
  test('renders a spec to a PNG of the requested size, side view with VSM shadows', async () => {
    test.setTimeout(180_000);
    const dir = mkdtempSync(join(tmpdir(), 'yarnlab-render-'));
    const spec = join(dir, 'spec.json');
    writeFileSync(spec, JSON.stringify({ version: 1, kind: 'weft-knit', wales: 6, courses: 5, yarns: [{ id: 'a', model: 'grooved-ribbon', coreDiameter: 1 }] }));
    const out = join(dir, 'shot.png');
    const { stdout } = await run(process.execPath, [BIN, 'render', spec, '--out', out, '--width', '320', '--height', '240', '--view', 'side', '--lighting', 'vsm'], { timeout: 170_000 });
    const stats = JSON.parse(stdout);
    expect(stats.loops).toBe(30);
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([320, 240]);
    // Not blank: the fabric covers a visible share of the frame with varied shading.
    const lum = new Set<number>();
    for (let i = 0; i < png.data.length; i += 4) lum.add((png.data[i] + png.data[i + 1] + png.data[i + 2]) >> 3);
    expect(lum.size).toBeGreaterThan(20);
  });

  test('renders the same picture as the page: Fig. 8c through the CLI matches its golden', async () => {
    test.setTimeout(180_000);
    const dir = mkdtempSync(join(tmpdir(), 'yarnlab-render-'));
    const spec = join(dir, 'fig8c.json');
    // the spec of figures.spec.ts's fig8c-fabric-front, at the browser tests' 480 × 360 viewport
    writeFileSync(spec, JSON.stringify({ version: 1, wales: 6, courses: 5, yarns: [{ id: 'a', model: 'grooved-ribbon', coreDiameter: 1, fuzzWidth: 0.9, appearance: 'builtin:red' }], mesh: { samplesPerLoop: 32, radialSegments: 8 }, render: { view: 'front', lighting: 'vsm' } }));
    const out = join(dir, 'fig8c.png');
    await run(process.execPath, [BIN, 'render', spec, '--out', out, '--width', '480', '--height', '360'], { timeout: 170_000 });
    const shot = readFileSync(out);
    const r = compareWithExistingGolden('fig8c-fabric-front', shot);
    expect(r.match, describeDiff('CLI render of fig8c-fabric-front', r)).toBe(true);
    // and the CLI's picture is not any picture: the side view of the same fabric does not match
    const side = join(dir, 'fig8c-side.png');
    await run(process.execPath, [BIN, 'render', spec, '--out', side, '--width', '480', '--height', '360', '--view', 'side'], { timeout: 170_000 });
    expect(compareWithExistingGolden('fig8c-fabric-front', readFileSync(side)).match).toBe(false);
  });

  test('renders a fabric knitted from its own chart rows (a user chart, not a preset)', async () => {
    test.setTimeout(180_000);
    const dir = mkdtempSync(join(tmpdir(), 'yarnlab-render-'));
    const spec = join(dir, 'own-chart.json');
    // (the spec reader normalizes a user chart to "preset": null, which the page reads again)
    writeFileSync(spec, JSON.stringify({ version: 1, kind: 'weft-knit', wales: 12, courses: 8, chart: { rows: ['pkkkkp', 'pkkkkp', 'pRRRRp', 'pkkkkp'] } }));
    const out = join(dir, 'shot.png');
    const { stdout } = await run(process.execPath, [BIN, 'render', spec, '--out', out, '--width', '240', '--height', '180'], { timeout: 170_000 });
    expect(JSON.parse(stdout).loops).toBe(96);
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([240, 180]);
  });

  test('bad input exits 2 with one error line', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'yarnlab-render-'));
    const spec = join(dir, 'spec.json');
    writeFileSync(spec, JSON.stringify({ version: 1, wales: 0 }));
    const err = await run(process.execPath, [BIN, 'render', spec, '--out', join(dir, 'x.png')]).catch((e) => e);
    expect(err.code).toBe(2);
    expect(err.stderr).toBe('error: wales must be an integer 1–2000, got 0.\n');
    const err2 = await run(process.execPath, [BIN, 'render', spec, '--out', join(dir, 'x.png'), '--view', 'top']).catch((e) => e);
    expect(err2.code).toBe(2);
  });

  test('batch: a folder and a file, two views, one browser; a progress line per image; the same spec gives the same bytes anywhere in a batch and alone', async () => {
    test.setTimeout(240_000);
    const dir = mkdtempSync(join(tmpdir(), 'yarnlab-batch-'));
    const specs = join(dir, 'specs');
    mkdirSync(specs);
    const jersey = JSON.stringify({ version: 1, kind: 'weft-knit', wales: 6, courses: 5 });
    writeFileSync(join(specs, 'a.json'), jersey);
    writeFileSync(join(specs, 'b.json'), JSON.stringify({ version: 1, kind: 'weft-knit', wales: 8, courses: 5, chart: { preset: 'rib-1x1' } }));
    writeFileSync(join(specs, 'notes.txt'), 'not a spec');
    writeFileSync(join(dir, 'z.json'), jersey); // a copy of a, rendered last
    const out = join(dir, 'shots');
    const size = ['--width', '120', '--height', '90'];
    const { stdout, stderr } = await run(process.execPath, [BIN, 'render', specs, join(dir, 'z.json'), '--out', out, '--view', 'front,side', ...size], { timeout: 230_000 });
    const names = ['a-front.png', 'a-side.png', 'b-front.png', 'b-side.png', 'z-front.png', 'z-side.png'];
    expect(readdirSync(out).sort()).toEqual(names);
    const lines = stdout.trim().split('\n').map((l) => JSON.parse(l));
    expect(lines.map((l) => [l.file, l.view, l.stats.loops])).toEqual(names.map((n, i) => [join(out, n), i % 2 ? 'side' : 'front', n.startsWith('b') ? 40 : 30]));
    const progress = stderr.split('\n').filter((l) => l.startsWith('['));
    expect(progress.map((l) => l.split(' ')[0])).toEqual(['[1/6]', '[2/6]', '[3/6]', '[4/6]', '[5/6]', '[6/6]']);
    const bytes = (n: string) => readFileSync(join(out, n));
    expect(bytes('z-front.png').equals(bytes('a-front.png'))).toBe(true);
    expect(bytes('z-side.png').equals(bytes('a-side.png'))).toBe(true);
    expect(bytes('a-side.png').equals(bytes('a-front.png'))).toBe(false);
    // b alone, in a fresh browser, is the same picture as b after a in the batch
    const alone = join(dir, 'b-alone.png');
    await run(process.execPath, [BIN, 'render', join(specs, 'b.json'), '--out', alone, ...size], { timeout: 170_000 });
    expect(readFileSync(alone).equals(bytes('b-front.png'))).toBe(true);
  });

  test('batch: a bad spec stops it before anything is rendered, with its one sentence; --out must be a folder', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'yarnlab-batch-'));
    writeFileSync(join(dir, 'a.json'), JSON.stringify({ version: 1, kind: 'weft-knit', wales: 6, courses: 5 }));
    writeFileSync(join(dir, 'b.json'), JSON.stringify({ version: 1, kind: 'weft-knit', wales: 6, courses: 5, render: { view: 'top' } }));
    const out = join(dir, 'shots');
    const err = await run(process.execPath, [BIN, 'render', dir, '--out', out]).catch((e) => e);
    expect(err.code).toBe(2);
    expect(err.stderr).toBe(`error: ${join(dir, 'b.json')}: render.view must be one of "front", "back", "side", "iso", got "top".\n`);
    expect(existsSync(out)).toBe(false);
    const err2 = await run(process.execPath, [BIN, 'render', join(dir, 'a.json'), '--view', 'front,iso', '--out', join(dir, 'x.png')]).catch((e) => e);
    expect([err2.code, err2.stderr]).toEqual([2, `error: render of several specs or views writes one PNG each: --out ${join(dir, 'x.png')} must be a folder.\n`]);
    const empty = join(dir, 'empty');
    mkdirSync(empty);
    const err3 = await run(process.execPath, [BIN, 'render', empty, '--out', out]).catch((e) => e);
    expect([err3.code, err3.stderr]).toEqual([2, `error: ${empty} holds no spec files (.json or .wif).\n`]);
  });
});
