/**
 * The panel's stitch chart: the preset select (#stitch), a textarea of chart rows (#chart-rows)
 * the user types or pastes into, and a symbol legend beside it (README "Stitch charts").
 * Picking a preset fills the textarea with its rows; editing the text makes the chart the
 * typed rows, and the select follows (the preset the rows spell, else "custom chart"). The
 * panel does not check the rows: the spec parser does, and the controller shows its one
 * sentence (row and column) in #message while the last good fabric stays — and the user's text
 * stays in the textarea (TextDraft).
 */
import { CHART_PRESETS, CHART_PRESET_NAMES } from '../fabric/weft-knit/chart/chart-presets';
import type { ChartPreset } from '../fabric/weft-knit/chart/chart-presets';
import type { ChartSpecValue, WeftKnitSpec } from '../fabric/spec-types';
import { chartOf } from '../fabric/weft-knit/chart/chart-spec';
import { chartEdgeNotice } from '../fabric/weft-knit/chart/tiled-chart';
import { TextDraft } from './text-draft-editor';

/** the stitch select's value for a chart that is not one of the presets. */
export const CUSTOM_CHART = 'custom';

const LEGEND: readonly [string, string][] = [
  ['k . |', 'knit'],
  ['p -', 'purl'],
  ['t', 'tuck'],
  ['s', 'miss (float)'],
  ['RR…', 'cable, right'],
  ['LL…', 'cable, left'],
];

/** Chart text → rows as a spec holds them: one per non-blank line, whitespace removed. */
export function chartRows(text: string): string[] {
  return text
    .split(/\r?\n/)
    .map((line) => line.replace(/\s+/g, ''))
    .filter((line) => line.length > 0);
}

function presetOf(rows: readonly string[]): ChartPreset | null {
  const text = rows.join('\n');
  return CHART_PRESET_NAMES.find((n) => CHART_PRESETS[n].join('\n') === text) ?? null;
}

export class ChartEditor {
  private readonly select: HTMLSelectElement;
  private readonly textarea: HTMLTextAreaElement;
  private readonly draft: TextDraft;
  /** says when the fabric's edge cuts a cable, knitted plain (tiled-chart.ts chartEdgeNotice). */
  private readonly notice: HTMLParagraphElement;

  constructor(parent: HTMLElement, private readonly onChange: () => void) {
    const row = document.createElement('div');
    row.className = 'row';
    row.innerHTML = '<label for="stitch">Stitch</label>';
    this.select = document.createElement('select');
    Object.assign(this.select, { id: 'stitch', name: 'stitch' });
    for (const n of CHART_PRESET_NAMES) this.select.add(new Option(n, n));
    this.select.add(new Option('custom chart', CUSTOM_CHART));
    row.append(this.select);

    const label = document.createElement('label');
    label.htmlFor = 'chart-rows';
    label.className = 'block-label';
    label.textContent = 'Chart (top row first)';
    const editor = document.createElement('div');
    editor.className = 'chart-editor';
    this.textarea = document.createElement('textarea');
    Object.assign(this.textarea, { id: 'chart-rows', name: 'chart-rows', rows: 4, spellcheck: false, wrap: 'off' });
    this.textarea.setAttribute('autocapitalize', 'off');
    this.textarea.setAttribute('aria-describedby', 'chart-legend');
    const legend = document.createElement('dl');
    legend.id = 'chart-legend';
    legend.className = 'chart-legend';
    legend.setAttribute('aria-label', 'Stitch symbols');
    for (const [symbols, meaning] of LEGEND) {
      const dt = document.createElement('dt');
      dt.textContent = symbols;
      const dd = document.createElement('dd');
      dd.textContent = meaning;
      legend.append(dt, dd);
    }
    editor.append(this.textarea, legend);
    const hint = document.createElement('p');
    hint.className = 'hint';
    hint.textContent = 'A run of 2n R or L cells is an n/n cable cross (RRRR = 2/2). The chart repeats over the fabric.';
    this.notice = document.createElement('p');
    Object.assign(this.notice, { id: 'chart-notice', className: 'hint notice', hidden: true });
    this.notice.setAttribute('role', 'status');
    parent.append(row, label, editor, this.notice, hint);

    this.draft = new TextDraft(this.textarea, (text) => chartRows(text).join('\n'));
    this.select.addEventListener('input', () => {
      const v = this.select.value;
      if (v !== CUSTOM_CHART) this.showRows(CHART_PRESETS[v as ChartPreset], true);
      this.onChange();
    });
    this.textarea.addEventListener('input', () => {
      this.select.value = presetOf(chartRows(this.textarea.value)) ?? CUSTOM_CHART;
      this.onChange();
    });
  }

  /** Shows a spec's chart (the user's pending draft stays when the spec only brings the old rows back). */
  reflect(chart: ChartSpecValue): void {
    this.showRows(chart.rows, false);
    if (chartRows(this.textarea.value).join('\n') === chart.rows.join('\n')) {
      this.select.value = chart.preset ?? presetOf(chart.rows) ?? CUSTOM_CHART;
    }
  }

  /** A panel edit was applied: its rows are the accepted ones now. */
  accept(chart: ChartSpecValue): void {
    this.draft.accept(chart.rows.join('\n'));
  }

  /** The notice for the fabric on screen: a chart its edge cuts, cables knitted plain there (with "cutCables": "error" those are refused instead). */
  showNotice(spec: WeftKnitSpec): void {
    const text = chartEdgeNotice(chartOf(spec.chart), spec.wales);
    this.notice.textContent = text ?? '';
    this.notice.hidden = text === null;
  }

  /** Puts the chart of the controls into `spec` (a loaded spec's "cutCables" stays). */
  write(spec: WeftKnitSpec): void {
    const rows = chartRows(this.textarea.value);
    const preset = this.select.value === CUSTOM_CHART ? null : this.select.value;
    const strict = spec.chart?.cutCables === 'error' ? { cutCables: 'error' as const } : {};
    // a spec document names the preset only when there is one ({ rows } alone is a user chart);
    // with both keys the parser keeps the name only if the rows are the preset's.
    spec.chart = (preset === null ? { rows, ...strict } : { preset, rows, ...strict }) as ChartSpecValue;
  }

  private showRows(rows: readonly string[], replace: boolean): void {
    const text = rows.join('\n');
    if (replace) this.draft.set(text);
    else this.draft.show(text);
    this.textarea.rows = Math.min(10, Math.max(3, chartRows(this.textarea.value).length));
  }
}
