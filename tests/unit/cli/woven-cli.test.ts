/**
 * The woven inputs of `yarnlab build` (DESIGN.md "CLI"): a WIF draft and a pattern image. The
 * interlacement dump of each WIF fixture equals a drawdown computed here straight from the WIF
 * text (no shared code); the centerline dump's colours are the WIF's thread colours; a pattern
 * PNG weaves one weft per colour region, its top row the last pick; --set changes a region's
 * weave. Bad input exits 2 with one line on stderr beginning "error:" that names the WIF section
 * and line; forgivable WIF problems are warnings and the build goes on.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { namedWeave, type Weave } from '../../../src/fabric/woven/weaves';
import { yarnlabProcess } from './run-yarnlab';
import { tintedHex } from '../../../src/fabric/centerline-dump';
import { TINTED_BASE } from '../../../src/fabric/woven/draft-spec';
import { appearanceById } from '../../../src/image/appearance-registry';

const WIF_DIR = join(import.meta.dirname, '../../fixtures/wif');
const TWILL = join(import.meta.dirname, '../../fixtures/woven/twill.wif');
const FIXTURES = ['8452.wif', 'liftplan with defaults.wif', 'treadles with defaults and private sections.wif'].map((n) => join(WIF_DIR, n));
const dir = mkdtempSync(join(tmpdir(), 'yarnlab-woven-cli-'));
const yarnlab = (...args: string[]) => yarnlabProcess(args);

/** The [name] section's key=value lines (keys upper-cased), with their 1-based line numbers. */
function section(text: string, name: string): Map<string, { value: string; line: number }> {
  const out = new Map<string, { value: string; line: number }>();
  let inside = false;
  text.replace(/\r/g, '').split('\n').forEach((raw, i) => {
    const t = raw.trim();
    const header = /^\[(.*)\]$/.exec(t);
    if (header) inside = header[1].trim().toUpperCase() === name;
    else if (inside && !t.startsWith(';')) {
      const eq = t.indexOf('=');
      if (eq > 0 && !out.has(t.slice(0, eq).trim().toUpperCase())) out.set(t.slice(0, eq).trim().toUpperCase(), { value: t.slice(eq + 1).trim(), line: i + 1 });
    }
  });
  return out;
}

const numbers = (v: string | undefined): number[] => (v ?? '').split(',').map(Number).filter((n) => n > 0);

/** The drawdown straight from the text: rising shed, shafts from a liftplan or tie-up ∘ treadling. */
function naiveDrawdown(text: string): { ends: number; picks: number; raised: number[][] } {
  const ends = Number(section(text, 'WARP').get('THREADS')!.value);
  const picks = Number(section(text, 'WEFT').get('THREADS')!.value);
  const threading = section(text, 'THREADING');
  const liftplan = section(text, 'LIFTPLAN');
  const tieup = section(text, 'TIEUP');
  const treadling = section(text, 'TREADLING');
  const raised: number[][] = [];
  for (let p = 1; p <= picks; p++) {
    const lifted = liftplan.size > 0 ? numbers(liftplan.get(String(p))?.value) : numbers(treadling.get(String(p))?.value).flatMap((t) => numbers(tieup.get(String(t))?.value));
    const row: number[] = [];
    for (let e = 1; e <= ends; e++) row.push(numbers(threading.get(String(e))?.value).some((s) => lifted.includes(s)) ? 1 : 0);
    raised.push(row);
  }
  return { ends, picks, raised };
}

/** Each thread's colour as the WIF gives it: the side's Color, or its own in [WARP COLORS] / [WEFT COLORS]. */
function threadColours(text: string, side: 'WARP' | 'WEFT'): Array<[number, number, number]> {
  const table = section(text, 'COLOR TABLE');
  const rgb = (index: string): [number, number, number] => (table.get(index.trim())?.value.split(',').map(Number) as [number, number, number] | undefined) ?? [128, 128, 128];
  const count = Number(section(text, side).get('THREADS')!.value);
  const base = section(text, side).get('COLOR');
  const own = section(text, `${side} COLORS`);
  return Array.from({ length: count }, (_, i) => {
    const o = own.get(String(i + 1))?.value;
    return o ? rgb(o) : base ? rgb(base.value) : [128, 128, 128];
  });
}

function hexRgb(hex: string): number[] {
  return [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
}

/**
 * A thread's yarn is the white cotton tinted to its colour: a yarn cannot be brighter than the
 * fibre it is spun from, so a channel above the cotton's own mean comes out at that mean
 * (src/fabric/woven/draft-spec.ts); at or below it, the WIF's colour exactly.
 */
const COTTON_MAX = hexRgb(tintedHex(appearanceById(TINTED_BASE).meanColor, '#ffffff'));

function expectColour(got: string, wif: readonly number[], what: string): void {
  expect(got, what).toMatch(/^#[0-9a-f]{6}$/);
  const want = wif.map((c, i) => Math.min(c, COTTON_MAX[i]));
  const worst = Math.max(...hexRgb(got).map((c, i) => Math.abs(c - want[i])));
  expect(worst, `${what}: ${got} for WIF colour ${want.join(',')}`).toBeLessThanOrEqual(2);
}

interface DumpYarn {
  id: string;
  role: string;
  color: string;
  radius: number;
  points: Array<[number, number, number]>;
}

/** A bad input's whole stderr: exactly one line, beginning "error:". */
function expectOneError(result: { code: number; stdout: string; stderr: string }, pattern: RegExp): void {
  expect(result.code, result.stderr).toBe(2);
  expect(result.stdout).toBe('');
  const lines = result.stderr.split('\n').filter((l) => l !== '');
  expect(lines, result.stderr).toHaveLength(1);
  expect(lines[0]).toMatch(/^error: /);
  expect(lines[0]).toMatch(pattern);
}

/** Line number (1-based) of the first line of `text` equal to `line` after the header `[name]`. */
function lineOf(text: string, name: string, line: string): number {
  const lines = text.split('\n');
  const start = lines.findIndex((l) => l.trim() === `[${name}]`);
  return lines.findIndex((l, i) => i > start && l.trim() === line) + 1;
}

function writeWif(name: string, text: string): string {
  const path = join(dir, name);
  writeFileSync(path, text);
  return path;
}

describe.concurrent('yarnlab build draft.wif', () => {
  it.each(FIXTURES)('--dump interlacement of %s is its drawdown', async (path) => {
    const { code, stdout, stderr } = await yarnlab('build', path, '--dump', 'interlacement');
    expect(code, stderr).toBe(0);
    expect(JSON.parse(stdout)).toEqual(naiveDrawdown(readFileSync(path, 'utf8')));
  });

  it.each([...FIXTURES, TWILL])('--dump centerlines of %s: warps and wefts in the WIF\'s colours', async (path) => {
    const text = readFileSync(path, 'utf8');
    const { code, stdout, stderr } = await yarnlab('build', path, '--dump', 'centerlines');
    expect(code, stderr).toBe(0);
    // the clean draft (the bad-input tests' base) reads without a warning
    if (path === TWILL) expect(stderr).toBe('');
    const yarns = (JSON.parse(stdout) as { yarns: DumpYarn[] }).yarns;
    expect(new Set(yarns.map((y) => y.role))).toEqual(new Set(['warp', 'weft']));
    const warpColours = threadColours(text, 'WARP');
    const weftColours = threadColours(text, 'WEFT');
    const warps = yarns.filter((y) => y.role === 'warp');
    const wefts = yarns.filter((y) => y.role === 'weft');
    expect(warps).toHaveLength(warpColours.length);
    // the dump lists the ends left to right
    warps.forEach((y, e) => expectColour(y.color, warpColours[e], `end ${e + 1}`));
    if (wefts.length === weftColours.length) wefts.forEach((y, p) => expectColour(y.color, weftColours[p], `pick ${p + 1}`));
    else {
      // one weft colour: one shuttle, the whole weft one yarn
      expect(new Set(weftColours.map((c) => c.join(','))).size).toBe(1);
      expect(wefts).toHaveLength(1);
      expectColour(wefts[0].color, weftColours[0], 'the weft');
    }
  });

  it('warnings (forgiven problems) go to stderr with their section and line, and the build goes on', async () => {
    const path = FIXTURES[1];
    const { code, stdout, stderr } = await yarnlab('build', path, '--stats');
    expect(code).toBe(0);
    expect(JSON.parse(stdout).kind).toBe('woven');
    expect(stderr).toContain(`warning: ${path}: [THREADING] line 37: "3" has no "=" and is ignored.\n`);
    expect(stderr.split('\n').filter((l) => l !== '').every((l) => l.startsWith('warning: '))).toBe(true);
  });
});

describe.concurrent('yarnlab build draft.wif: bad input', () => {
  const base = readFileSync(TWILL, 'utf8');

  it.each(['THREADING', 'WEFT'])('no [%s] section', async (name) => {
    const text = base.replace(new RegExp(`\\[${name}\\][^[]*`), '');
    const path = writeWif(`no-${name.toLowerCase()}.wif`, text);
    expectOneError(await yarnlab('build', path), new RegExp(`: the WIF file has no \\[${name}\\] section, which a draft needs\\.$`));
  });

  it('no [TREADLING] and no [LIFTPLAN]', async () => {
    const path = writeWif('no-treadling.wif', base.replace(/\[TREADLING\][^[]*/, ''));
    expectOneError(await yarnlab('build', path), /neither a \[LIFTPLAN\] nor a \[TIEUP\] with a \[TREADLING\]/);
  });

  it('[WARP] Threads=3 with 8 threading entries: an error at the first end past the count', async () => {
    const text = base.replace('[WARP]\nThreads=8', '[WARP]\nThreads=3');
    const path = writeWif('threads-3.wif', text);
    expectOneError(await yarnlab('build', path), new RegExp(`\\[THREADING\\] line ${lineOf(text, 'THREADING', '4=4')}: end 4 is beyond \\[WARP\\] Threads=3; the counts disagree\\.$`));
  });

  it('a shaft beyond [WEAVING] Shafts', async () => {
    const text = base.replace('\n2=2\n3=3\n4=4\n5=1', '\n2=9\n3=3\n4=4\n5=1');
    const path = writeWif('shaft-9.wif', text);
    expectOneError(await yarnlab('build', path), new RegExp(`\\[THREADING\\] line ${lineOf(text, 'THREADING', '2=9')}: end 2 uses 9, but \\[WEAVING\\] Shafts=4\\.$`));
  });

  it('a treadle beyond [WEAVING] Treadles', async () => {
    const text = base.replace('[TREADLING]\n1=1', '[TREADLING]\n1=6');
    const path = writeWif('treadle-6.wif', text);
    expectOneError(await yarnlab('build', path), new RegExp(`\\[TREADLING\\] line ${lineOf(text, 'TREADLING', '1=6')}: pick 1 uses 6, but \\[WEAVING\\] Treadles=4\\.$`));
  });

  it('a count that is not a number', async () => {
    const text = base.replace('[WEFT]\nThreads=8', '[WEFT]\nThreads=eight');
    const path = writeWif('threads-x.wif', text);
    expectOneError(await yarnlab('build', path), new RegExp(`\\[WEFT\\] line ${lineOf(text, 'WEFT', 'Threads=eight')}: THREADS must be a whole number 1–10000, got "eight"\\.$`));
  });

  it('garbage in a shaft list', async () => {
    const text = base.replace('[TIEUP]\n1=1,2', '[TIEUP]\n1=1,two');
    const path = writeWif('tieup-garbage.wif', text);
    expectOneError(await yarnlab('build', path), new RegExp(`\\[TIEUP\\] line ${lineOf(text, 'TIEUP', '1=1,two')}: "two" is not a number\\.$`));
  });

  it('a file of garbage lines (no sections at all)', async () => {
    const path = writeWif('garbage.wif', 'GIF89a\u0001\u0002 not a draft\n<<<>>>\n===\n');
    expectOneError(await yarnlab('build', path), /garbage\.wif: the WIF file has no \[WEAVING\] section/);
  });

  it('an unknown colour index is a warning naming the section and line; the thread is grey', async () => {
    const text = base.replace('[WEFT]\nThreads=8\nColor=3', '[WEFT]\nThreads=8\nColor=42');
    const path = writeWif('colour-42.wif', text);
    const { code, stdout, stderr } = await yarnlab('build', path, '--dump', 'centerlines');
    expect(code, stderr).toBe(0);
    const lines = stderr.split('\n').filter((l) => l !== '');
    expect(lines).toEqual([`warning: ${path}: [WEFT] line ${lineOf(text, 'WEFT', 'Color=42')}: colour 42 is not in [COLOR TABLE]; grey is used.`]);
    const wefts = (JSON.parse(stdout) as { yarns: DumpYarn[] }).yarns.filter((y) => y.role === 'weft');
    expect(wefts).toHaveLength(1);
    expectColour(wefts[0].color, [128, 128, 128], 'the weft');
  });

  it('a line without "=" is a warning, not an error', async () => {
    const text = base.replace('[TIEUP]\n', '[TIEUP]\nthis line is garbage\n');
    const path = writeWif('no-equals.wif', text);
    const { code, stderr } = await yarnlab('build', path, '--stats');
    expect(code).toBe(0);
    expect(stderr.split('\n').filter((l) => l !== '')).toEqual([`warning: ${path}: [TIEUP] line ${lineOf(text, 'TIEUP', 'this line is garbage')}: "this line is garbage" has no "=" and is ignored.`]);
  });
});

/** A PNG of the given size whose pixel colours come from `colour(x, y)` (RGBA, top row y = 0). */
function writePng(name: string, width: number, height: number, colour: (x: number, y: number) => [number, number, number, number]): string {
  const png = new PNG({ width, height });
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const c = colour(x, y);
      for (let k = 0; k < 4; k++) png.data[4 * (y * width + x) + k] = c[k];
    }
  }
  const path = join(dir, name);
  writeFileSync(path, PNG.sync.write(png));
  return path;
}

describe.concurrent('yarnlab build pattern.png', () => {
  // 12 × 9: red top-left, blue top-right (image rows 0–4), yellow below (rows 5–8)
  const W = 12;
  const H = 9;
  const RED: [number, number, number, number] = [200, 30, 30, 255];
  const BLUE: [number, number, number, number] = [30, 60, 200, 255];
  const YELLOW: [number, number, number, number] = [200, 180, 40, 255];
  const regionAt = (x: number, y: number): 'a' | 'b' | 'c' => (y < 5 ? (x < 6 ? 'a' : 'b') : 'c');
  const colourOf = { a: RED, b: BLUE, c: YELLOW };
  const pattern = writePng('three.png', W, H, (x, y) => colourOf[regionAt(x, y)]);
  const weave = (name: string): Weave => namedWeave(name) as Weave;
  /** raised[p][e] for end e, pick p (pick 0 the bottom image row) with each region's weave. */
  const expected = (weaves: Record<'a' | 'b' | 'c', string>): number[][] =>
    Array.from({ length: H }, (_, p) =>
      Array.from({ length: W }, (_, e) => {
        const w = weave(weaves[regionAt(e, H - 1 - p)]);
        return w.cells[(p % w.picks) * w.ends + (e % w.ends)] < 0 ? 1 : 0;
      }),
    );

  it('--stats --dump interlacement: woven, ends = width, picks = height, plain in every region', async () => {
    const { code, stdout, stderr } = await yarnlab('build', pattern, '--stats', '--dump', 'interlacement');
    expect(code, stderr).toBe(0);
    const [interlacement, stats] = stdout.trim().split('\n').map((l) => JSON.parse(l));
    expect(interlacement).toEqual({ ends: W, picks: H, raised: expected({ a: 'plain', b: 'plain', c: 'plain' }) });
    expect(stats.kind).toBe('woven');
    expect(stats.loops).toBe(W * H);
    // one weft per region and one yarn per end
    expect(stats.yarns).toBe(3 + W);
  });

  it('--set regions.key.a.weave="twill 2/1" weaves region a (red) in twill, the others still plain', async () => {
    const { code, stdout, stderr } = await yarnlab('build', pattern, '--dump', 'interlacement', '--set', 'regions.key.a.weave=twill 2/1');
    expect(code, stderr).toBe(0);
    expect(JSON.parse(stdout).raised).toEqual(expected({ a: 'twill 2/1', b: 'plain', c: 'plain' }));
  });

  it('--dump centerlines: one weft per region in its colour, the image\'s top row the last pick', async () => {
    const { code, stdout } = await yarnlab('build', pattern, '--dump', 'centerlines');
    expect(code).toBe(0);
    const yarns = (JSON.parse(stdout) as { yarns: DumpYarn[] }).yarns;
    const wefts = yarns.filter((y) => y.role === 'weft');
    const warps = yarns.filter((y) => y.role === 'warp');
    expect(warps).toHaveLength(W);
    expect(wefts).toHaveLength(3);
    const sy = Math.max(...warps[0].points.map((q) => q[1])) / (H - 1);
    for (const [s, w] of (['a', 'b', 'c'] as const).map((s, i) => [s, wefts[i]] as const)) {
      expectColour(w.color, colourOf[s], `region ${s}`);
      const ys = w.points.map((q) => q[1] / sy);
      // a and b on picks 4–8 (image rows 4–0), c on picks 0–3
      const [lo, hi] = s === 'c' ? [0, 3] : [4, 8];
      expect(Math.min(...ys), `region ${s}`).toBeGreaterThanOrEqual(lo - 1e-3);
      expect(Math.max(...ys), `region ${s}`).toBeLessThanOrEqual(hi + 1e-3);
    }
  });

  it('a PNG that is entirely transparent: exit 2, one sentence', async () => {
    const path = writePng('transparent.png', 8, 8, () => [0, 0, 0, 0]);
    expectOneError(await yarnlab('build', path), /transparent\.png has no usable colour regions: every pixel is transparent\.$/);
  });

  it('a PNG of 40 colours: exit 2, one sentence', async () => {
    // 8 × 5 blocks of 10 × 10 pixels, each its own colour on a 4-level RGB grid (far apart in CIELAB)
    const levels = [0, 85, 170, 255];
    const palette = Array.from({ length: 64 }, (_, i) => [levels[i & 3], levels[(i >> 2) & 3], levels[i >> 4]]).filter((_, i) => i % 8 !== 7).slice(0, 40);
    expect(palette).toHaveLength(40);
    const path = writePng('forty.png', 80, 50, (x, y) => [...palette[Math.floor(y / 10) * 8 + Math.floor(x / 10)], 255] as [number, number, number, number]);
    expectOneError(await yarnlab('build', path), /forty\.png has (at least )?\d+ distinct colours after merging near-identical shades, more than the 15 region colours a pattern may use \(a weft yarn each, besides the warp\)/);
  });
});
