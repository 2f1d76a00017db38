/**
 * The woven mode's weave: a select of the built-in weaves (WOVEN_WEAVE_PRESETS) and a textarea
 * of the interlacement matrix — a row per pick, top row = the last pick of the repeat, "+" where
 * the weft is over the end, "-" where it is under (the warp is up) — with a drawdown beside it
 * (dark: warp up). Picking a weave fills the matrix; typing rows makes the weave those rows and
 * the select follows (the built-in the rows spell, else "custom matrix"). The panel does not
 * check the rows: the spec parser does, naming the row and column at fault, and the typed text
 * stays while the last good cloth does (TextDraft).
 */
import { WOVEN_WEAVE_PRESETS } from '../fabric/woven/presets';
import { namedWeave, weaveRows } from '../fabric/woven/weaves';
import type { WeaveSpec } from '../fabric/spec-types';
import { chartRows } from './chart-editor';
import { TextDraft } from './text-draft-editor';
import type { WeaveDocument } from './woven-document';

/** the weave select's value for rows that are no built-in weave. */
export const CUSTOM_WEAVE = 'custom';

/** The matrix rows of a built-in weave (top row first). */
export function presetRows(name: string): string[] {
  const w = namedWeave(name);
  return typeof w === 'string' ? [] : weaveRows(w);
}

/** The built-in weave (of `names`) these rows are, or null. */
export function presetOfRows(rows: readonly string[], names: readonly string[] = WOVEN_WEAVE_PRESETS): string | null {
  const text = rows.join('\n');
  return names.find((n) => presetRows(n).join('\n') === text) ?? null;
}

/** Options of a weave select: the built-ins, then "custom matrix". */
export function fillWeaveOptions(select: HTMLSelectElement, customLabel = 'custom matrix'): void {
  for (const n of WOVEN_WEAVE_PRESETS) select.add(new Option(n, n));
  select.add(new Option(customLabel, CUSTOM_WEAVE));
}

/**
 * A weave a spec names that the select does not list ("satin 7", "twill 3/1"): listed before
 * "custom", so the name is kept.
 */
export function addWeaveOption(select: HTMLSelectElement, name: string): void {
  if ([...select.options].some((o) => o.value === name) || typeof namedWeave(name) === 'string') return;
  const custom = [...select.options].find((o) => o.value === CUSTOM_WEAVE) ?? null;
  select.add(new Option(name, name), custom);
}

/** The names a weave select lists (built-ins and names added from specs). */
function namesOf(select: HTMLSelectElement): string[] {
  return [...select.options].map((o) => o.value).filter((v) => v !== CUSTOM_WEAVE);
}

const PREVIEW_PX = 72;

export class WeavePicker {
  /** all of the picker's rows (hidden while a region pattern gives each region its weave). */
  readonly element = document.createElement('div');
  private readonly select = document.createElement('select');
  private readonly textarea = document.createElement('textarea');
  private readonly preview = document.createElement('canvas');
  private readonly draft: TextDraft;

  constructor(private readonly onChange: () => void) {
    const row = document.createElement('div');
    row.className = 'row';
    row.innerHTML = '<label for="weave">Weave</label>';
    Object.assign(this.select, { id: 'weave', name: 'weave' });
    fillWeaveOptions(this.select);
    row.append(this.select);

    const label = document.createElement('label');
    label.htmlFor = 'weave-rows';
    label.className = 'block-label';
    label.textContent = 'Matrix (top row = last pick)';
    const editor = document.createElement('div');
    editor.className = 'chart-editor weave-editor';
    Object.assign(this.textarea, { id: 'weave-rows', name: 'weave-rows', rows: 4, spellcheck: false, wrap: 'off' });
    this.textarea.setAttribute('autocapitalize', 'off');
    this.textarea.setAttribute('aria-describedby', 'weave-hint');
    const figure = document.createElement('figure');
    figure.className = 'weave-preview';
    Object.assign(this.preview, { id: 'weave-preview', width: PREVIEW_PX, height: PREVIEW_PX });
    this.preview.setAttribute('role', 'img');
    const caption = document.createElement('figcaption');
    caption.textContent = 'drawdown';
    figure.append(this.preview, caption);
    editor.append(this.textarea, figure);
    const hint = document.createElement('p');
    hint.id = 'weave-hint';
    hint.className = 'hint';
    hint.textContent = '+ weft over, - weft under (warp up: dark). A row per pick, a column per end, repeated over the cloth.';
    this.element.append(row, label, editor, hint);

    this.draft = new TextDraft(this.textarea, (text) => chartRows(text).join('\n'));
    this.select.addEventListener('input', () => {
      if (this.select.value !== CUSTOM_WEAVE) this.showRows(presetRows(this.select.value), true);
      this.onChange();
    });
    this.textarea.addEventListener('input', () => {
      this.select.value = presetOfRows(chartRows(this.textarea.value), namesOf(this.select)) ?? CUSTOM_WEAVE;
      this.drawPreview();
      this.onChange();
    });
  }

  /** Shows a spec's weave (a pending draft of rows stays when the spec only brings the old rows back). */
  reflect(weave: WeaveDocument | WeaveSpec): void {
    const name = typeof weave === 'string' ? weave : 'preset' in weave ? weave.preset : null;
    if (name !== null) addWeaveOption(this.select, name);
    const rows = typeof weave === 'string' ? presetRows(weave) : weave.rows;
    this.showRows(rows, false);
    if (chartRows(this.textarea.value).join('\n') === rows.join('\n')) {
      this.select.value = name !== null && presetRows(name).join('\n') === rows.join('\n') ? name : presetOfRows(rows, namesOf(this.select)) ?? CUSTOM_WEAVE;
    }
  }

  /** A panel edit was applied: its rows are the accepted ones now. */
  accept(weave: WeaveSpec): void {
    this.draft.accept(weave.rows.join('\n'));
  }

  /** The weave of the controls: the built-in's name, or the typed rows. */
  value(): WeaveDocument {
    const rows = chartRows(this.textarea.value);
    const preset = this.select.value;
    if (preset !== CUSTOM_WEAVE && presetRows(preset).join('\n') === rows.join('\n')) return preset;
    return { rows };
  }

  private showRows(rows: readonly string[], replace: boolean): void {
    const text = rows.join('\n');
    if (replace) this.draft.set(text);
    else this.draft.show(text);
    this.textarea.rows = Math.min(10, Math.max(3, chartRows(this.textarea.value).length));
    this.drawPreview();
  }

  /** The matrix tiled over the preview, pick 1 at the bottom; a matrix that is not +/- rows of one width shows greyed. */
  private drawPreview(): void {
    const rows = chartRows(this.textarea.value);
    const ctx = this.preview.getContext('2d');
    if (!ctx) return;
    const ends = rows[0]?.length ?? 0;
    const valid = ends > 0 && rows.every((r) => r.length === ends && /^[+-]+$/.test(r));
    ctx.fillStyle = '#0e1012';
    ctx.fillRect(0, 0, PREVIEW_PX, PREVIEW_PX);
    this.preview.classList.toggle('invalid', !valid);
    this.preview.setAttribute('aria-label', valid ? `Drawdown of a ${ends} × ${rows.length} weave` : 'No drawdown: the matrix is not valid');
    if (!valid) return;
    const picks = rows.length;
    const cell = Math.max(2, Math.min(9, Math.floor(PREVIEW_PX / Math.max(ends, picks, 8))));
    const n = Math.ceil(PREVIEW_PX / cell);
    for (let y = 0; y < n; y++) {
      const pick = y % picks; // y = 0 is the bottom row of the canvas: pick 1
      const row = rows[picks - 1 - pick];
      for (let x = 0; x < n; x++) {
        ctx.fillStyle = row[x % ends] === '-' ? '#2b3137' : '#e8e2d6';
        ctx.fillRect(x * cell, PREVIEW_PX - (y + 1) * cell, cell - (cell > 3 ? 1 : 0), cell - (cell > 3 ? 1 : 0));
      }
    }
  }
}
