import { describe, expect, it } from 'vitest';
import { median } from '../../../bench/stats';
import {
  formatCount,
  formatMB,
  formatMs,
  formatRatio,
  loopByLoopTubeGeometry,
  markdownTable,
  PAPER_TABLE1,
  ratio,
  TABLE1_HEADER,
  table1Markdown,
  table1MemoryLine,
  table1Row,
  table1TargetLines,
  type Table1Measurement,
} from '../../../bench/table1-format';

// The bench's pure parts only: no timing is measured or asserted here.

describe('median', () => {
  it('takes the middle value of an odd count and the mean of the two middle ones of an even count', () => {
    expect(median([5, 1, 3])).toBe(3);
    expect(median([4, 1, 3, 2])).toBe(2.5);
    expect(median([7])).toBe(7);
    expect(median([])).toBeNaN();
  });

  it('does not reorder its input', () => {
    const xs = [3, 1, 2];
    median(xs);
    expect(xs).toEqual([3, 1, 2]);
  });
});

describe('loopByLoopTubeGeometry', () => {
  it('matches the loop-by-loop builds of Table 1 (vertices and GPU bytes)', () => {
    // the stats of the loop-by-loop builds, 24 samples per loop, 8 radial segments
    expect(loopByLoopTubeGeometry(20, 20, 24, 8)).toMatchObject({ vertices: 86_580, bytes: 4_613_760 });
    expect(loopByLoopTubeGeometry(50, 50, 24, 8)).toMatchObject({ vertices: 540_450, bytes: 28_814_400 });
    expect(loopByLoopTubeGeometry(100, 100, 24, 8)).toMatchObject({ vertices: 2_160_900, indices: 3_840_000 * 3, bytes: 115_228_800 });
  });

  it('gives the 1000 × 1000 fabric the vertex count the spec refuses', () => {
    const g = loopByLoopTubeGeometry(1000, 1000, 24, 8);
    expect(g.vertices).toBe(216_009_000);
    expect(g.bytes).toBe(216_009_000 * 32 + 384_000_000 * 3 * 4);
  });
});

describe('ratios and number formats', () => {
  it('divides, or gives null for a missing or non-positive denominator', () => {
    expect(ratio(3627, 312)).toBeCloseTo(11.625, 6);
    expect(ratio(null, 2)).toBeNull();
    expect(ratio(2, null)).toBeNull();
    expect(ratio(2, 0)).toBeNull();
  });

  it('formats milliseconds to about three significant digits', () => {
    expect(formatMs(0.9123)).toBe('0.912');
    expect(formatMs(9.123)).toBe('9.12');
    expect(formatMs(91.23)).toBe('91.2');
    expect(formatMs(3627.4)).toBe('3,627');
    expect(formatMs(null)).toBe('—');
  });

  it('formats factors, MB and counts', () => {
    expect(formatRatio(0.4567)).toBe('×0.46');
    expect(formatRatio(3.14)).toBe('×3.1');
    expect(formatRatio(1169.6)).toBe('×1,170');
    expect(formatRatio(null)).toBe('—');
    expect(formatMB(1_181_312)).toBe('1.18');
    expect(formatMB(28_814_400)).toBe('28.8');
    expect(formatMB(11_520_288_000)).toBe('11,520');
    expect(formatMB(960)).toBe('0.00096');
    expect(formatMB(0)).toBe('0');
    expect(formatCount(8_001_000)).toBe('8,001,000');
  });
});

describe('markdownTable', () => {
  it('pads cells, left-aligns the first column, right-aligns the rest and escapes pipes', () => {
    const t = markdownTable(['size', 'ms'], [['20×20', '1.5'], ['a|b', '10']]);
    expect(t).toBe(['| size  |  ms |', '|:------|----:|', '| 20×20 | 1.5 |', '| a\\|b  |  10 |', ''].join('\n'));
  });

  it('refuses a row of the wrong width', () => {
    expect(() => markdownTable(['a', 'b'], [['1']])).toThrow(/1 cells, the header 2/);
  });
});

function measurement(n: number, over: Partial<Table1Measurement> = {}): Table1Measurement {
  const g = loopByLoopTubeGeometry(n, n, 24, 8);
  return {
    wales: n,
    courses: n,
    controlPoints: (8 * n + 1) * n,
    loopByLoopBuilt: true,
    loopByLoopNote: null,
    loopByLoopMs: 100,
    loopByLoopVertices: g.vertices,
    loopByLoopBytes: g.bytes,
    replicatedMs: 4,
    replicatedColdMs: 8,
    replicatedVertices: g.vertices + 1000,
    storedVertices: 21_870,
    tile: { wales: 6, courses: 6 },
    instances: 323,
    replicatedBytes: 1_181_312,
    instanceBytes: 323 * 64,
    ...over,
  };
}

describe('Table 1 rows', () => {
  it('adds the paper numbers and the four ratios', () => {
    const r = table1Row(measurement(100));
    expect(r.size).toBe('100×100');
    expect(r.paperLoopByLoopMs).toBe(3627);
    expect(r.paperReplicatedMs).toBe(312);
    expect(r.paperOverOursLoopByLoop).toBeCloseTo(36.27, 6);
    expect(r.paperOverOursReplicated).toBeCloseTo(78, 6);
    expect(r.oursLoopByLoopOverReplicated).toBeCloseTo(25, 6);
    expect(r.paperLoopByLoopOverReplicated).toBeCloseTo(3627 / 312, 6);
    expect(r.controlPoints).toBe(PAPER_TABLE1[100].controlPoints);
  });

  it('leaves the paper and loop-by-loop ratios empty at 1000 × 1000, which the paper has not and the spec refuses', () => {
    const r = table1Row(measurement(1000, { loopByLoopBuilt: false, loopByLoopNote: 'not built: over the vertex limit', loopByLoopMs: null, instances: 28_223 }));
    expect(r.paperLoopByLoopMs).toBeNull();
    expect(r.paperOverOursReplicated).toBeNull();
    expect(r.oursLoopByLoopOverReplicated).toBeNull();
    const md = table1Markdown([r]);
    expect(md).toContain('not built: over the vertex limit');
    expect(md).toContain('11,520 (would need)');
    expect(md).toContain('8,001,000');
  });

  it('prints one header row, a rule and one line per size, every line with the same number of cells', () => {
    const md = table1Markdown([20, 50, 100].map((n) => table1Row(measurement(n))));
    const lines = md.trimEnd().split('\n');
    expect(lines).toHaveLength(5);
    for (const l of lines) expect(l.split(/(?<!\\)\|/).length - 2).toBe(TABLE1_HEADER.length);
    expect(lines[4]).toContain('3,627');
    expect(lines[4]).toContain('×25');
  });

  it('judges the 100 × 100 and 1000 × 1000 targets', () => {
    const lines = table1TargetLines([table1Row(measurement(20)), table1Row(measurement(100, { replicatedMs: 4 })), table1Row(measurement(1000, { replicatedMs: 60, loopByLoopMs: null }))]);
    expect(lines).toHaveLength(2);
    expect(lines[0]).toMatch(/^replicated 100×100: 4\.00 ms \(target ≤ 10 ms, met/);
    expect(lines[1]).toMatch(/^replicated 1000×1000: 60\.0 ms \(target ≤ 50 ms, NOT met/);
  });
});

describe('table1MemoryLine', () => {
  it('splits replicated GPU bytes into the stored mesh and the instance matrices', () => {
    const line = table1MemoryLine([table1Row(measurement(100)), table1Row(measurement(1000, { instances: 28_223, instanceBytes: 28_223 * 64, replicatedBytes: 1_160_640 + 28_223 * 64 }))]);
    expect(line).toBe('replicated GPU geometry: 100×100 1.16 MB mesh + 0.021 MB for 323 matrices; 1000×1000 1.16 MB mesh + 1.81 MB for 28,223 matrices');
  });
});
