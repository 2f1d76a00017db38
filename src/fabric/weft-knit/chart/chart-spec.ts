import { SpecError, describeValue } from '../../spec-error';
import { readObject } from '../../spec-reader';
import { CHART_PRESETS, CHART_PRESET_NAMES, type ChartPreset } from './chart-presets';
import { parseChartRows, type StitchChart } from './stitch-chart';

/**
 * The spec's `chart` key: `{ "preset": "rib-2x2" }` or `{ "rows": ["kkpp", …] }`, and
 * `"cutCables": "error"` for an error where the fabric's edge cuts a cable (by default it is
 * knitted plain, with a notice: tiled-chart.ts).
 */
export interface ChartSpec {
  preset: ChartPreset | null;
  rows: string[];
  cutCables?: 'error';
}

export const DEFAULT_CHART: ChartSpec = { preset: 'jersey', rows: [...CHART_PRESETS.jersey] };

export function readChartSpec(value: unknown): ChartSpec {
  if (value === undefined) return DEFAULT_CHART;
  const o = readObject(value, 'chart', ['preset', 'rows', 'cutCables']);
  if (o.cutCables !== undefined && o.cutCables !== 'plain' && o.cutCables !== 'error') {
    throw new SpecError('chart.cutCables', `chart.cutCables must be "plain" (a cable the fabric's edge cuts is knitted plain) or "error", got ${describeValue(o.cutCables)}.`);
  }
  const strict = o.cutCables === 'error' ? { cutCables: 'error' as const } : {};
  let preset: ChartPreset | null = null;
  // (null: a normalized user chart, as the spec reader writes it, e.g. on its way to the page)
  if (o.preset !== undefined && o.preset !== null) {
    if (typeof o.preset !== 'string' || !(CHART_PRESET_NAMES as string[]).includes(o.preset)) {
      throw new SpecError('chart.preset', `chart.preset must be one of ${CHART_PRESET_NAMES.map((n) => `"${n}"`).join(', ')}, got ${describeValue(o.preset)}.`);
    }
    preset = o.preset as ChartPreset;
    if (o.rows === undefined) return { preset, rows: [...CHART_PRESETS[preset]], ...strict };
  }
  if (o.rows === undefined) throw new SpecError('chart', 'chart needs "preset" or "rows".');
  // Rows may be one text block (a pasted chart) or an array of strings.
  const rows = typeof o.rows === 'string' ? o.rows.split(/\r?\n/).filter((r) => r.trim().length > 0) : o.rows;
  const chart = parseChartRows(rows, 'chart.rows');
  // With both keys (a normalized spec), the rows rule; the preset name stays only if they match it.
  const same = preset !== null && CHART_PRESETS[preset].join('\n') === chart.rows.join('\n');
  return { preset: same ? preset : null, rows: chart.rows, ...strict };
}

export function chartOf(spec: { rows: readonly string[] }): StitchChart {
  return parseChartRows(spec.rows, 'chart.rows');
}
