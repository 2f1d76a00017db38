import { chartOf } from './chart/chart-spec';

/**
 * The relaxed corrections of the n/n crosses (stitch-loops.ts CableShape.offsets, ropeOffsets,
 * latticeOffsets; index n), from scripts/relax-cable-offsets.ts. They are data, ~27 KB
 * gzipped, and only a chart with a cable needs them, so they load apart from the code
 * (cable-table-data.ts): Node entries (the CLI, the bench, scripts, the tests' setup) and the
 * build worker import that module, the page loads it when a spec has a cross (loadCableTables),
 * and the embed's first download stays within its budget. A cross built before they are in
 * is an error, never a cross without its corrections.
 */
export interface CableTableFiles {
  /** the lone tables. */
  lone: Record<string, number[] | undefined>;
  /** rope and lattice tables, as their difference from the size's lone table, to 0.001 (a few µm of a loop). */
  rope: Record<string, number[] | undefined>;
  lattice: Record<string, number[] | undefined>;
}

/** Filled in place by installCableTables (CableShape keeps these arrays). */
export const CROSS_OFFSETS: (Float64Array | undefined)[] = new Array<undefined>(7).fill(undefined);
export const ROPE_OFFSETS: (Float64Array | undefined)[] = new Array<undefined>(7).fill(undefined);
export const LATTICE_OFFSETS: (Float64Array | undefined)[] = new Array<undefined>(7).fill(undefined);

let installed = false;

export function installCableTables(files: CableTableFiles): void {
  for (let n = 0; n < 7; n++) {
    const lone = files.lone[n];
    CROSS_OFFSETS[n] = lone && Float64Array.from(lone);
    const rope = files.rope[n];
    ROPE_OFFSETS[n] = rope && ropeTable(CROSS_OFFSETS[n], rope);
    const lattice = files.lattice[n];
    LATTICE_OFFSETS[n] = lattice && ropeTable(CROSS_OFFSETS[n], lattice);
  }
  installed = true;
}

export function cableTablesInstalled(): boolean {
  return installed;
}

/** A rope (or lattice) table from its size's lone table and the difference stored. */
export function ropeTable(lone: ArrayLike<number> | undefined, diff: ArrayLike<number>): Float64Array {
  return Float64Array.from(diff, (d, i) => (lone?.[i] ?? 0) + d);
}

/** Loads and installs the tables (once; later calls resolve at once). */
export async function loadCableTables(): Promise<void> {
  if (!installed) await import('./cable-table-data');
}

/** Whether building `spec` needs the tables: a weft knit whose chart has a cross. */
export function needsCableTables(spec: { kind: string; chart?: { rows: readonly string[] } }): boolean {
  if (spec.kind !== 'weft-knit' || !spec.chart) return false;
  return chartOf(spec.chart).cables.some((row) => row !== undefined && row.length > 0);
}
