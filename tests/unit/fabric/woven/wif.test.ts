/**
 * WIF import (issue 10 item 2, first part: the reader and the drawdown). Three real files from
 * weaving programs (tests/fixtures/wif/SOURCES.md): each reads with its counts, colours and
 * warnings, and its drawdown equals an independent straightforward computation written here from
 * the standard (sections scanned with a regular expression, no shared code). Bad input is one
 * sentence naming the section and line; forgivable problems are warnings.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseSpec } from '../../../../src/fabric/spec';
import type { WovenSpec } from '../../../../src/fabric/spec-types';
import { DRAFT_FLATNESS, TINTED_BASE, wifSpecDocument } from '../../../../src/fabric/woven/draft-spec';
import { drawdown, readWif } from '../../../../src/fabric/woven/wif/wif-draft';
import { spacingOverWidth } from '../../../../src/fabric/woven/woven-geometry';
import { REGISTERED_APPEARANCES, appearanceById } from '../../../../src/image/appearance-registry';

const FIXTURES = join(import.meta.dirname, '../../../fixtures/wif');
const fixture = (name: string): string => readFileSync(join(FIXTURES, name), 'utf8');

/** The drawdown straight from the text: rising shed, shafts from a liftplan or tie-up ∘ treadling. */
function naiveDrawdown(text: string): number[][] {
  const section = (name: string): Map<number, number[]> => {
    const m = new RegExp(`^\\[${name}\\][^\\n]*\\n([\\s\\S]*?)(?=^\\[|(?![\\s\\S]))`, 'im').exec(text.replace(/\r/g, ''));
    const out = new Map<number, number[]>();
    for (const line of (m?.[1] ?? '').split('\n')) {
      const kv = /^\s*(\d+)\s*=(.*)$/.exec(line);
      if (kv) out.set(Number(kv[1]), kv[2].split(',').map(Number).filter((n) => n > 0));
    }
    return out;
  };
  const value = (name: string, key: string): string => new RegExp(`^\\[${name}\\][\\s\\S]*?^${key}=(.*)$`, 'im').exec(text.replace(/\r/g, ''))![1].trim();
  const ends = Number(value('WARP', 'Threads'));
  const picks = Number(value('WEFT', 'Threads'));
  const threading = section('THREADING');
  const liftplan = section('LIFTPLAN');
  const tieup = section('TIEUP');
  const treadling = section('TREADLING');
  const rows: number[][] = [];
  for (let p = 1; p <= picks; p++) {
    const lifted = liftplan.size > 0 ? liftplan.get(p) ?? [] : (treadling.get(p) ?? []).flatMap((t) => tieup.get(t) ?? []);
    const row: number[] = [];
    for (let e = 1; e <= ends; e++) row.push((threading.get(e) ?? []).some((s) => lifted.includes(s)) ? 1 : 0);
    rows.push(row);
  }
  return rows;
}

const rowsOf = (raised: Uint8Array, ends: number): number[][] => Array.from({ length: raised.length / ends }, (_, p) => Array.from(raised.subarray(p * ends, (p + 1) * ends)));

describe('WIF fixtures', () => {
  it.each(['8452.wif', 'liftplan with defaults.wif', 'treadles with defaults and private sections.wif'])('%s: the drawdown is the straightforward one', (name) => {
    const text = fixture(name);
    const d = readWif(text);
    expect(rowsOf(drawdown(d), d.ends)).toEqual(naiveDrawdown(text));
  });

  it('a sinking shed turns every threaded end over, unthreaded ends staying under the weft', () => {
    const text = fixture('8452.wif');
    const rising = readWif(text);
    const sinking = readWif(text.replace('Rising Shed=yes', 'Rising Shed=no'));
    expect(sinking.risingShed).toBe(false);
    const up = drawdown(rising);
    const down = drawdown(sinking);
    for (let i = 0; i < up.length; i++) expect(down[i]).toBe(rising.threading[i % rising.ends].length > 0 ? 1 - up[i] : 0);
  });

  it('8452.wif (Handweaving.net, 28 shafts, 47 treadles): counts, colours, sett in mm', () => {
    const d = readWif(fixture('8452.wif'));
    expect([d.ends, d.picks, d.shafts, d.risingShed]).toEqual([84, 100, 28, true]);
    expect(d.warpColors[0]).toEqual([0, 101, 0]);
    expect(d.weftColors[0]).toEqual([255, 255, 255]);
    expect(d.warpSpacing[0]).toBeCloseTo(0.185, 9);
    expect(d.warpThickness[0]).toBeCloseTo(0.213, 9);
    const raised = drawdown(d);
    const share = raised.reduce((s, v) => s + v, 0) / raised.length;
    expect(share).toBeGreaterThan(0.2); // a real weave: both faces show
    expect(share).toBeLessThan(0.8);
  });

  it('liftplan with defaults.wif (Fiberworks): forgiving, with a warning for each sloppy line', () => {
    const d = readWif(fixture('liftplan with defaults.wif'));
    expect([d.ends, d.picks, d.shafts]).toEqual([4, 6, 4]);
    // "3 " has no "=" (ignored) and end 4 is not listed: both unthreaded; "5=0" lies past the 4 ends
    expect(d.threading).toEqual([[3], [2], [], []]);
    expect(d.warnings).toContain('[THREADING] line 38: end 5 is beyond [WARP] Threads=4 and lists nothing; ignored.');
    expect(d.shed.slice(0, 4)).toEqual([[1, 2, 4], [], [], [3, 4]]);
    expect(d.warnings.some((w) => /^line 1: text before the first section is ignored/.test(w))).toBe(true);
    expect(d.warnings.some((w) => /^\[CONTENTS\] line \d+: "COLOR TABLE" is given again/.test(w))).toBe(true);
    expect(d.warnings.some((w) => /^\[THREADING\] line \d+: "3" has no "=" and is ignored\.$/.test(w))).toBe(true);
  });

  it('treadles with defaults and private sections.wif: treadle 0 and empty values are none, per-thread colours and spacing', () => {
    const d = readWif(fixture('treadles with defaults and private sections.wif'));
    expect([d.ends, d.picks]).toEqual([5, 6]);
    expect(d.threading).toEqual([[], [], [4], [], [1]]);
    expect(d.warpColors.map((c) => c.join(','))).toEqual(['0,255,0', '0,0,255', '0,255,0', '0,255,0', '255,0,0']);
    expect(d.weftColors[2]).toEqual([150, 50, 255]);
    expect(d.warpSpacing[1]).toBeCloseTo(1.59, 9);
    expect(d.warpSpacing[0]).toBeCloseTo(2.12, 9);
  });
});

describe('WIF bad input: one sentence naming the section and line', () => {
  const base = fixture('liftplan with defaults.wif');
  it.each([
    [base.replace(/\[WEAVING\][\s\S]*?\n\n/, ''), 'the WIF file has no [WEAVING] section, which a draft needs.'],
    [base.replace('Threads=4', 'Threads=x'), /^\[WARP\] line \d+: THREADS must be a whole number 1–10000, got "x"\.$/],
    [base.replace('2=2\n', '2=9\n'), /^\[THREADING\] line \d+: end 2 uses 9, but \[WEAVING\] Shafts=4\.$/],
    [base.replace('1=3\n', '7=3\n'), /^\[THREADING\] line \d+: end 7 is beyond \[WARP\] Threads=4; the counts disagree\.$/],
    [base.replace('[LIFTPLAN]', '[NOT A LIFTPLAN]'), 'the WIF file has neither a [LIFTPLAN] nor a [TIEUP] with a [TREADLING]; one of them says which shafts each pick moves.'],
  ])('%#', (text, message) => {
    expect(() => readWif(text)).toThrow(message);
  });

  it('an unknown colour index is a warning, and the thread gets its side\'s colour', () => {
    const d = readWif(base.replace('Color=2', 'Color=42'));
    expect(d.warnings).toContain('[WEFT] line 59: colour 42 is not in [COLOR TABLE]; grey is used.');
    expect(d.weftColors[0]).toEqual([128, 128, 128]);
  });
});

describe('a WIF draft as a spec: the draft sett is kept', () => {
  const doc = (name: string): { spec: WovenSpec; warnings: string[] } => {
    const warnings: string[] = [];
    const d = wifSpecDocument(readWif(fixture(name)), name, appearanceById(TINTED_BASE).meanColor, warnings);
    return { spec: parseSpec(d, REGISTERED_APPEARANCES) as WovenSpec, warnings };
  };

  it('8452 (0.213 mm yarns set 0.185 mm apart, a dense cloth): woven at 0.185 mm in flattened yarns, the weaver told', () => {
    const { spec, warnings } = doc('8452.wif');
    expect(spec.warp.spacing).toBe(0.185);
    expect(spec.weft.spacing).toBe(0.185);
    for (const y of spec.yarns) {
      expect(y.flatness).toBe(DRAFT_FLATNESS);
      // the widest that clears at this sett (woven-clearance.test.ts measures it), and covers most of it
      expect(y.coreDiameter * spacingOverWidth(DRAFT_FLATNESS)).toBeLessThanOrEqual(0.185 + 1e-9);
      expect(y.coreDiameter / 0.185).toBeGreaterThan(0.68);
    }
    expect(warnings).toEqual(['[WARP]/[WEFT] Spacing: round yarns of these thicknesses cannot lie 0.185 mm between ends and 0.185 mm between picks; they are woven at the draft\'s sett, pressed flat (thickness 0.4 of the width) and at most 0.131 mm wide.']);
  });

  it('a draft whose round yarns fit its sett keeps them round at that sett, without a warning', () => {
    const { spec, warnings } = doc('liftplan with defaults.wif');
    expect(spec.warp.spacing).toBe(2.12);
    expect(spec.yarns.every((y) => y.flatness === undefined)).toBe(true);
    expect(warnings).toEqual([]);
  });
});
