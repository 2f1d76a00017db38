/**
 * Every reproducer of the issue 8 fuzz sweep, run through the real binary: exit code 2, exactly
 * one short `error:` line on stderr, nothing on stdout, and peak memory well under 1.5 GB.
 * (No wall-clock assertion: a hang shows as the child's timeout, which fails the test.)
 */
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { interlacedBombPng, repeatedScanJpeg, tallStripPng } from '../fuzz/bad-files';
import { yarnlabProcess } from './run-yarnlab';

const dir = mkdtempSync(join(tmpdir(), 'yarnlab-bad-'));
const README = readFileSync(join(import.meta.dirname, '..', '..', '..', 'README.md'), 'utf8');
/** The README's example spec (the first json block), as the sweep used it. */
const B = join(dir, 'B.json');
writeFileSync(B, /```json\n([\s\S]*?)```/.exec(README)![1]);
const write = (name: string, content: string | Buffer): string => {
  const path = join(dir, name);
  writeFileSync(path, content);
  return path;
};
const sample = join(import.meta.dirname, '..', '..', '..', 'public', 'samples', 'cotton.jpg');

const MAX_LINE = 'error: '.length + 300;
const MAX_RSS = 1.5 * 1024 ** 3;

async function expectOneLine(args: string[], pattern: RegExp): Promise<void> {
  const r = await yarnlabProcess(args, { timeoutMs: 30_000 });
  expect(r.stderr).toMatch(pattern);
  expect(r.code).toBe(2);
  expect(r.stdout).toBe('');
  expect(r.stderr.endsWith('\n')).toBe(true);
  expect(r.stderr.slice(0, -1)).not.toMatch(/[\n\r]/);
  expect(r.stderr.length).toBeLessThanOrEqual(MAX_LINE + 1);
  expect(r.maxRssBytes).toBeLessThan(MAX_RSS);
}

const nullSpec = (): string => write('null.json', 'null');

describe('issue 8 reproducers: one sentence, exit 2', () => {
  it.concurrent('build of a file holding null', () => expectOneLine(['build', nullSpec()], /^error: the spec must be a JSON object, got null\.\n$/));
  it.concurrent('render of a file holding null', () => expectOneLine(['render', nullSpec(), '--out', join(dir, 'null.png')], /^error: the spec must be a JSON object, got null\.\n$/));
  it.concurrent('--set with a gap in an array', () => expectOneLine(['build', B, '--set', 'yarns[3].id=b'], /^error: .*yarns\[3\] is past the end of yarns \(1 entry\)/));
  it.concurrent('--set __proto__.0', () => expectOneLine(['build', B, '--set', '__proto__.0=3'], /^error: .*"__proto__" is not a spec key/));
  it.concurrent('--set __proto__.X', () => expectOneLine(['build', B, '--set', '__proto__.X=1'], /^error: .*"__proto__" is not a spec key/));
  it.concurrent('--set constructor.prototype', () => expectOneLine(['build', B, '--set', 'constructor.prototype.polluted=1'], /^error: .*"constructor" is not a spec key/));
  it.concurrent('--set yarns[1000000000]', () => expectOneLine(['build', B, '--set', 'yarns[1000000000].id=x'], /^error: .*far past the end/));
  it.concurrent('--set yarns[4294967295]', () => expectOneLine(['build', B, '--set', 'yarns[4294967295].id=x'], /^error: .*far past the end/));
  it.concurrent('a 10,000-deep array plus --set', () => {
    const deep = write('deep.json', `{"version":1,"chart":${'['.repeat(10_000)}${']'.repeat(10_000)}}`);
    return expectOneLine(['build', deep, '--set', 'wales=3'], /^error: chart(\[0\])+ nests deeper than the 16 levels a spec may have\.\n$/);
  });
  it.concurrent('a key holding a newline', () => expectOneLine(['build', B, '--set', 'bad\nkey=1'], /^error: key "bad\\nkey" is not a known key/));
  it.concurrent('a JSON syntax error V8 gives no position for', () => {
    const bad = write('bad.json', '{\n  "version": 1,\n  "wales": x\n}');
    return expectOneLine(['build', bad], /^error: .*bad\.json is not valid JSON: line 3, column 12: unexpected character "x"\.\n$/);
  });
  it.concurrent('an unknown flag', () => expectOneLine(['build', B, '--frobnicate'], /^error: build has no option "--frobnicate"; see yarnlab build --help\.\n$/));
  it.concurrent('a 20 MB unknown key', () => {
    const huge = write('huge-key.json', `{"version":1,"${'k'.repeat(20 * 1024 * 1024)}":1}`);
    return expectOneLine(['build', huge], /^error: .*huge-key\.json is 20\.0 MB; spec files up to 4 MB are read\.\n$/);
  });
  it.concurrent('a 3 MB unknown key', () => {
    const big = write('big-key.json', `{"version":1,"${'k'.repeat(3 * 1024 * 1024)}":1}`);
    return expectOneLine(['build', big], /^error: key "k+…" is not a known key \(known: version/);
  });
  it.concurrent('a 20 MB preset name', () => {
    const huge = write('huge-preset.json', `{"version":1,"chart":{"preset":"${'p'.repeat(20 * 1024 * 1024)}"}}`);
    return expectOneLine(['build', huge], /^error: .*spec files up to 4 MB are read\.\n$/);
  });
  it.concurrent('a 3 MB preset name', () => {
    const big = write('big-preset.json', `{"version":1,"chart":{"preset":"${'p'.repeat(3 * 1024 * 1024)}"}}`);
    return expectOneLine(['build', big], /^error: chart\.preset must be one of "jersey".*got "p+…"\.\n$/);
  });
  it.concurrent('--out under a missing folder is made', async () => {
    const out = join(dir, 'new', 'deeper', 'fabric.obj');
    const r = await yarnlabProcess(['build', B, '--set', 'wales=2', '--set', 'courses=2', '--out', out]);
    expect(r.code).toBe(0);
    expect(readFileSync(out, 'utf8')).toMatch(/^o /m);
  });
  it.concurrent('--out on a folder', () => {
    mkdirSync(join(dir, 'folder.obj'));
    return expectOneLine(['build', B, '--out', join(dir, 'folder.obj')], /^error: --out .*folder\.obj is a folder; give a file name inside it\.\n$/);
  });
  it.concurrent('--out under a file', () => expectOneLine(['build', B, '--out', join(B, 'x.obj')], /^error: (--out .*B\.json is a file, not a folder|cannot use .*: a part of the path is a file, not a folder)\.\n$/));
  it.concurrent('maps --out on an existing file', () => expectOneLine(['maps', sample, '--out', B], /^error: --out .*B\.json is a file; give a folder for the maps\.\n$/));
  it.concurrent('maps --out under /proc (hung in a recursive mkdir)', () => expectOneLine(['maps', sample, '--out', '/proc/yarnlab-maps'], /^error: --out \/proc\/yarnlab-maps: cannot make the folder/));
  it.concurrent('build --out under /proc', () => expectOneLine(['build', B, '--out', '/proc/yarnlab.obj'], /^error: --out \/proc\/yarnlab\.obj: cannot write there/));
  it.concurrent('render --out under /proc fails before any browser starts', () => expectOneLine(['render', B, '--out', '/proc/yarnlab.png'], /^error: --out \/proc\/yarnlab\.png: cannot write there/));
  // 2000 courses of 2000 loops of 24 samples and one point more, and the 1999 selvedge turns (9 points each)
  it.concurrent('build 2000 × 2000 --dump centerlines is refused up front', () =>
    expectOneLine(['build', B, '--set', 'wales=2000', '--set', 'courses=2000', '--dump', 'centerlines'], /^error: --dump centerlines: the fabric has up to 96,591,991 centerline points, over the 20,000,000 a dump prints/));
  it.concurrent('build 2000 × 2000 still builds (replicated stats)', async () => {
    const r = await yarnlabProcess(['build', B, '--set', 'wales=2000', '--set', 'courses=2000', '--stats']);
    expect(r.code).toBe(0);
    expect(JSON.parse(r.stdout)).toMatchObject({ loops: 4_000_000, replicated: true });
  });
  it.concurrent('a 1 × 50,000,000 PNG (exactly 50 MP)', () => expectOneLine(['maps', write('tall.png', tallStripPng()), '--out', join(dir, 'tall')], /^error: tall\.png declares 1×50000000 pixels, a side longer than the 16,384 pixels/));
  it.concurrent('an interlaced PNG that inflates far past its size', () => expectOneLine(['maps', write('bomb.png', interlacedBombPng()), '--out', join(dir, 'bomb')], /^error: bomb\.png is a corrupt PNG: its pixel data inflates beyond the 2000×2000 pixels it declares\.\n$/));
  it.concurrent('a JPEG that repeats its scan 3,000 times', () => expectOneLine(['maps', write('scans.jpg', repeatedScanJpeg(3000)), '--out', join(dir, 'scans')], /^error: scans\.jpg is a JPEG with 3000 scans, over the 64 a photo may have/));
  it.concurrent('no command', () => expectOneLine([], /^error: no command given/));
});

describe('found by the review of the hardening: one sentence, exit 2', () => {
  it.concurrent('100,000 unclosed "[" (the JSON error locator recursed per level)', () => {
    const deep = write('deep-open.json', '['.repeat(100_000));
    return expectOneLine(['build', deep], /^error: .*deep-open\.json is not valid JSON: line 1, column 17: it nests deeper than the 16 levels a spec may have\.\n$/);
  });
  it.concurrent('50,000 unclosed objects', () => {
    const deep = write('deep-objects.json', '{"a":'.repeat(50_000) + 'x');
    return expectOneLine(['build', deep], /^error: .*deep-objects\.json is not valid JSON: line 1, column 81: it nests deeper than the 16 levels/);
  });
  it.concurrent('a spec file with a UTF-8 byte-order mark builds', async () => {
    const bom = write('bom.json', '\ufeff' + readFileSync(B, 'utf8'));
    const r = await yarnlabProcess(['build', bom, '--set', 'wales=2', '--set', 'courses=2']);
    expect(r.code).toBe(0);
  });
  it.concurrent('a file holding null plus --set', () => expectOneLine(['build', nullSpec(), '--set', 'wales=3'], /^error: the spec must be a JSON object, got null\.\n$/));
  it.concurrent('--set with an empty name', () => expectOneLine(['build', B, '--set', 'loop..width=3'], /^error: --set "loop\.\.width=3": a name is missing between the dots of the key\.\n$/));
  it.concurrent('--set with a leading dot', () => expectOneLine(['build', B, '--set', '.wales=3'], /^error: --set ".wales=3": a name is missing/));
  it.concurrent('a boolean flag given a value', () => expectOneLine(['build', B, '--stats=yes'], /^error: build --stats takes no value; see yarnlab build --help\.\n$/));
  it.concurrent('many --set flags on a large spec stay fast (one copy of the document)', async () => {
    const big = write('big-chart.json', JSON.stringify({ version: 1, wales: 8, courses: 8, chart: { rows: Array.from({ length: 200 }, () => 'kp'.repeat(100)) } }));
    const sets = Array.from({ length: 400 }, (_, i) => ['--set', `seed=${i}`]).flat();
    const r = await yarnlabProcess(['build', big, ...sets], { timeoutMs: 30_000 });
    expect(r.code, r.stderr).toBe(0);
  });
});
