/**
 * Table 1 of the fuzzy-yarn paper ("Plain stitch modeling time", §5.3) next to ours: the pure
 * part of `npm run bench`'s Table 1 section (paper numbers, derived sizes, ratios, the Markdown
 * table). bench/table1.ts measures; this file only computes and formats (tests/unit/cli/bench-table.test.ts).
 */

/** Table 1 of the paper: control points, loop-by-loop and replication modelling times (ms). */
export const PAPER_TABLE1: Readonly<Record<number, { controlPoints: number; loopByLoopMs: number; replicatedMs: number }>> = {
  20: { controlPoints: 3220, loopByLoopMs: 163, replicatedMs: 163 },
  50: { controlPoints: 20050, loopByLoopMs: 733, replicatedMs: 185 },
  100: { controlPoints: 80100, loopByLoopMs: 3627, replicatedMs: 312 },
};

/** Issue 4, item 6: replicated build-time targets (ms), by fabric side. */
export const TABLE1_TARGETS_MS: Readonly<Record<number, number>> = { 100: 10, 1000: 50 };

/** Bytes of one vertex on the GPU: position (3 × f32), normal (3 × f32), uv (2 × f32). */
export const VERTEX_BYTES = 32;
/** Bytes of one index (Uint32Array). */
export const INDEX_BYTES = 4;

export interface Table1Row {
  size: string;
  wales: number;
  courses: number;
  controlPoints: number;
  /** whether the loop-by-loop build was run; when false, `loopByLoopNote` says why. */
  loopByLoopBuilt: boolean;
  loopByLoopNote: string | null;
  /** median warm loop-by-loop build (recycled storage), ms; null when not built. */
  loopByLoopMs: number | null;
  /** vertices of the loop-by-loop build (drawn = stored), computed when it was not built. */
  loopByLoopVertices: number;
  /** GPU geometry of the loop-by-loop build (vertex attributes + indices), computed when not built. */
  loopByLoopBytes: number;
  /** median warm replicated build (recycled storage), ms. */
  replicatedMs: number;
  /** median replicated build into fresh memory (pool cleared and off), ms. */
  replicatedColdMs: number;
  /** vertices drawn by the replicated build (instances expanded). */
  replicatedVertices: number;
  /** vertices stored by the replicated build (tile + edge patches). */
  storedVertices: number;
  tile: { wales: number; courses: number } | null;
  instances: number;
  /** GPU geometry of the replicated build: vertex attributes + indices + 64 B per instance matrix. */
  replicatedBytes: number;
  /** the instance-matrix share of replicatedBytes. */
  instanceBytes: number;
  paperLoopByLoopMs: number | null;
  paperReplicatedMs: number | null;
  /** paper ms / our ms, loop by loop and replicated; our and the paper's loop-by-loop / replicated. */
  paperOverOursLoopByLoop: number | null;
  paperOverOursReplicated: number | null;
  oursLoopByLoopOverReplicated: number | null;
  paperLoopByLoopOverReplicated: number | null;
}

/** What bench/table1.ts measures for one size; table1Row adds the paper's numbers and the ratios. */
export type Table1Measurement = Omit<
  Table1Row,
  'size' | 'paperLoopByLoopMs' | 'paperReplicatedMs' | 'paperOverOursLoopByLoop' | 'paperOverOursReplicated' | 'oursLoopByLoopOverReplicated' | 'paperLoopByLoopOverReplicated'
>;

export function table1Row(m: Table1Measurement): Table1Row {
  const paper = m.wales === m.courses ? PAPER_TABLE1[m.wales] : undefined;
  const paperLoopByLoopMs = paper?.loopByLoopMs ?? null;
  const paperReplicatedMs = paper?.replicatedMs ?? null;
  return {
    size: `${m.wales}×${m.courses}`,
    ...m,
    paperLoopByLoopMs,
    paperReplicatedMs,
    paperOverOursLoopByLoop: ratio(paperLoopByLoopMs, m.loopByLoopMs),
    paperOverOursReplicated: ratio(paperReplicatedMs, m.replicatedMs),
    oursLoopByLoopOverReplicated: ratio(m.loopByLoopMs, m.replicatedMs),
    paperLoopByLoopOverReplicated: ratio(paperLoopByLoopMs, paperReplicatedMs),
  };
}

/**
 * Vertices, indices and GPU bytes of a loop-by-loop plain-stitch tube build: one swept mesh per
 * course of W·S + 1 centreline samples × (R + 1) ring points (the ring's seam point is doubled for
 * the uvs), and W·S · R quads of two triangles.
 */
export function loopByLoopTubeGeometry(wales: number, courses: number, samplesPerLoop: number, radialSegments: number): { vertices: number; indices: number; bytes: number } {
  const samples = wales * samplesPerLoop + 1;
  const vertices = courses * samples * (radialSegments + 1);
  const indices = courses * (samples - 1) * radialSegments * 6;
  return { vertices, indices, bytes: vertices * VERTEX_BYTES + indices * INDEX_BYTES };
}

/** a / b, or null when either is missing or b is not positive. */
export function ratio(a: number | null, b: number | null): number | null {
  if (a === null || b === null || !(b > 0) || !Number.isFinite(a)) return null;
  return a / b;
}

const DASH = '—';

/** Milliseconds with about three significant digits: 0.912, 9.12, 91.2, 912, 9 120. */
export function formatMs(ms: number | null): string {
  if (ms === null || !Number.isFinite(ms)) return DASH;
  if (ms < 1) return ms.toFixed(3);
  if (ms < 10) return ms.toFixed(2);
  if (ms < 100) return ms.toFixed(1);
  return Math.round(ms).toLocaleString('en-US');
}

/** A ratio as a factor: ×0.42, ×3.1, ×31, ×3,100. */
export function formatRatio(x: number | null): string {
  if (x === null || !Number.isFinite(x)) return DASH;
  if (x < 1) return `×${x.toFixed(2)}`;
  if (x < 10) return `×${x.toFixed(1)}`;
  return `×${Math.round(x).toLocaleString('en-US')}`;
}

/** Bytes in MB (10⁶ B): 0.00096, 0.021, 1.18, 28.8, 115, 11,520. */
export function formatMB(bytes: number): string {
  const mb = bytes / 1e6;
  if (mb === 0) return '0';
  if (mb < 1) return mb.toPrecision(2);
  if (mb < 10) return mb.toFixed(2);
  if (mb < 100) return mb.toFixed(1);
  return Math.round(mb).toLocaleString('en-US');
}

export function formatCount(n: number): string {
  return n.toLocaleString('en-US');
}

/**
 * A GitHub-flavoured Markdown table, cells padded so it also reads as plain text. `align` per
 * column: 'l' or 'r' (default: first column left, the rest right). Pipes in cells are escaped.
 */
export function markdownTable(header: readonly string[], rows: readonly (readonly string[])[], align?: readonly ('l' | 'r')[]): string {
  const cols = header.length;
  for (const r of rows) if (r.length !== cols) throw new Error(`markdownTable: a row has ${r.length} cells, the header ${cols}.`);
  const esc = (s: string): string => s.replace(/\|/g, '\\|');
  const head = header.map(esc);
  const body = rows.map((r) => r.map(esc));
  const al = header.map((_, i) => align?.[i] ?? (i === 0 ? 'l' : 'r'));
  const widths = head.map((h, i) => Math.max(3, [...h].length, ...body.map((r) => [...r[i]].length)));
  const pad = (s: string, i: number): string => {
    const fill = ' '.repeat(widths[i] - [...s].length);
    return al[i] === 'l' ? s + fill : fill + s;
  };
  const line = (cells: string[]): string => `| ${cells.map(pad).join(' | ')} |`;
  const rule = `|${widths.map((w, i) => (al[i] === 'l' ? ':' + '-'.repeat(w + 1) : '-'.repeat(w + 1) + ':')).join('|')}|`;
  return [line(head), rule, ...body.map(line)].join('\n') + '\n';
}

export const TABLE1_HEADER = [
  'size',
  'control points',
  'vertices LbL',
  'drawn vertices repl.',
  'stored vertices repl.',
  'tile',
  'instances',
  'LbL ms',
  'repl. ms',
  'repl. cold ms',
  'paper LbL ms',
  'paper repl. ms',
  'paper/ours LbL',
  'paper/ours repl.',
  'LbL/repl. ours',
  'LbL/repl. paper',
  'GPU MB LbL',
  'GPU MB repl.',
  'instance matrices MB',
] as const;

/** The Table 1 comparison as Markdown (one row per fabric size). */
export function table1Markdown(rows: readonly Table1Row[]): string {
  const cells = rows.map((r) => [
    r.size,
    formatCount(r.controlPoints),
    formatCount(r.loopByLoopVertices),
    formatCount(r.replicatedVertices),
    formatCount(r.storedVertices),
    r.tile ? `${r.tile.wales}×${r.tile.courses}` : DASH,
    formatCount(r.instances),
    r.loopByLoopBuilt ? formatMs(r.loopByLoopMs) : (r.loopByLoopNote ?? 'not built'),
    formatMs(r.replicatedMs),
    formatMs(r.replicatedColdMs),
    formatMs(r.paperLoopByLoopMs),
    formatMs(r.paperReplicatedMs),
    formatRatio(r.paperOverOursLoopByLoop),
    formatRatio(r.paperOverOursReplicated),
    formatRatio(r.oursLoopByLoopOverReplicated),
    formatRatio(r.paperLoopByLoopOverReplicated),
    r.loopByLoopBuilt ? formatMB(r.loopByLoopBytes) : `${formatMB(r.loopByLoopBytes)} (would need)`,
    formatMB(r.replicatedBytes),
    formatMB(r.instanceBytes),
  ]);
  return markdownTable(TABLE1_HEADER, cells);
}

/** One line per target (issue 4, item 6): the size, our replicated median, the target and whether it is met. */
export function table1TargetLines(rows: readonly Table1Row[]): string[] {
  const lines: string[] = [];
  for (const r of rows) {
    const target = TABLE1_TARGETS_MS[r.wales];
    if (target === undefined || r.wales !== r.courses) continue;
    const met = r.replicatedMs <= target;
    lines.push(`replicated ${r.size}: ${formatMs(r.replicatedMs)} ms (target ≤ ${target} ms${met ? ', met' : ', NOT met'}; cold ${formatMs(r.replicatedColdMs)} ms)`);
  }
  return lines;
}

/**
 * The memory claim of issue 4, item 6: a replicated fabric's stored mesh is O(tile) — the same
 * bytes whatever the fabric's size — and only the 64 B instance matrices grow, with loops / tile.
 */
export function table1MemoryLine(rows: readonly Table1Row[]): string {
  const parts = rows.map((r) => `${r.size} ${formatMB(r.replicatedBytes - r.instanceBytes)} MB mesh + ${formatMB(r.instanceBytes)} MB for ${formatCount(r.instances)} matrices`);
  return `replicated GPU geometry: ${parts.join('; ')}`;
}
