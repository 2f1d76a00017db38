import { SpecError } from '../../spec-error';
import type { StitchSource } from '../knit-topology';
import { stitchAt, type CableCross, type StitchChart } from './stitch-chart';

/** A cable cross that the fabric's right edge cuts: its chart row (0 = bottom), its chart columns, and the wales it starts at. */
export interface CutCable {
  row: number;
  column: number;
  half: number;
  wale: number;
}

/** What a cable cut by the fabric's edge does: knitted plain (the default, said in a notice), or an error (`chart.cutCables: "error"`). */
export type CutCables = 'plain' | 'error';

/**
 * The chart repeated over a fabric of `wales` × `courses` (wale 0 of course 0 is the chart's
 * bottom-left cell), cut at whole stitches: a chart wider than the fabric loses its right part.
 * Half a cross cannot be knitted, so a cable that the right edge would cut is knitted plain
 * (its cells are knit stitches: only the cross goes), or, with `cutCables` "error", is an error
 * naming the chart row and columns.
 */
export function tiledChart(chart: StitchChart, wales: number, courses: number, cutCables: CutCables = 'plain'): StitchSource {
  const cut = cutCables === 'error' ? cutCablesOf(chart, wales)[0] : undefined;
  if (cut) throw cutCableError(chart, cut, wales);
  const perRow: CableCross[][] = [];
  for (let row = 0; row < chart.height; row++) {
    const list: CableCross[] = [];
    for (let start = 0; start < wales; start += chart.width) {
      for (const cross of chart.cables[row] ?? []) {
        const column = start + cross.column;
        // only whole crosses: one the edge cuts (cutCablesOf) is knitted plain
        if (column + 2 * cross.half <= wales) list.push({ ...cross, column });
      }
    }
    perRow.push(list);
  }
  return {
    wales,
    courses,
    stitchAt: (course, wale) => stitchAt(chart, course, wale),
    cablesAt: (course) => perRow[course % chart.height],
  };
}

/** The crosses the fabric's right edge cuts (only its last repeat of the chart can be cut). */
export function cutCablesOf(chart: StitchChart, wales: number): CutCable[] {
  const out: CutCable[] = [];
  const start = Math.floor((wales - 1) / chart.width) * chart.width;
  for (let row = 0; row < chart.height; row++) {
    for (const cross of chart.cables[row] ?? []) {
      const wale = start + cross.column;
      if (wale < wales && wale + 2 * cross.half > wales) out.push({ row, column: cross.column, half: cross.half, wale });
    }
  }
  return out;
}

/**
 * The designer's and the CLI's short notice where the fabric's edge cuts the chart, or null: a
 * chart wider than the whole fabric, and cut cables (which chart rows and wales, knitted plain,
 * and how to keep them).
 */
export function chartEdgeNotice(chart: StitchChart, wales: number): string | null {
  const wider = chart.width > wales ? `The chart is ${chart.width} stitches wide and the fabric ${wales} wales: only its first ${wales} stitches are knitted.` : null;
  const cables = cutCablesNotice(chart, wales);
  return wider && cables ? `${wider} ${cables}` : (wider ?? cables);
}

function cutCablesNotice(chart: StitchChart, wales: number): string | null {
  const cut = cutCablesOf(chart, wales);
  if (cut.length === 0) return null;
  const rows = [...new Set(cut.map((c) => c.row + 1))].sort((a, b) => a - b);
  const from = Math.min(...cut.map((c) => c.wale)) + 1;
  const crosses = cut.length === 1 ? 'A cable cross' : `${cut.length} cable crosses`;
  return `${crosses} at wale ${from}–${wales} (chart row${rows.length > 1 ? 's' : ''} ${rows.join(', ')} from the bottom) would run off the fabric's edge, so ${cut.length === 1 ? 'it is' : 'they are'} knitted plain; make wales a multiple of the chart width ${chart.width} to keep ${cut.length === 1 ? 'it' : 'them'}.`;
}

function cutCableError(chart: StitchChart, cut: CutCable, wales: number): SpecError {
  const i = chart.height - 1 - cut.row;
  return new SpecError(
    `chart.rows[${i}]`,
    `chart.rows[${i}] (chart row ${cut.row + 1} from the bottom), columns ${cut.column + 1}–${cut.column + 2 * cut.half}: the cable runs off the fabric's edge at wale ${wales}; make wales a multiple of the chart width ${chart.width} or move the cable (or leave out "cutCables": "error" to knit it plain).`,
  );
}
