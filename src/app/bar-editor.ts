/**
 * The warp designer's guide bars: one row per bar (1–8, the front bar GB1 first) with its name,
 * chain notation, threading, yarn, twist and elastane draw, an "Add bar" button and a "Remove"
 * per bar. Controls are named by the bar's place: #bar-1-chain, #bar-2-yarn, …
 *
 * The texts are not checked here: the spec parser does, and the controller shows its sentence
 * (`bars[0].chain (GB1), character 7: …`) in #message while the last good fabric stays — and the
 * typed text stays in its field (TextDraft). A bar's yarn is picked by its letter in the yarn
 * list (a, b, …, YarnListEditor); the warp designer turns letters into the yarns' ids.
 */
import { barRef } from '../fabric/warp-knit/bar-ref';
import { formatChain, parseChain } from '../fabric/warp-knit/chain-notation';
import { formatThreading, parseThreading } from '../fabric/warp-knit/threading';
import { MAX_DRAW } from '../fabric/warp-knit/warp-knit-spec';
import { TextDraft } from './text-draft-editor';
import { YARN_LETTERS } from './yarn-letters';

/** "Add bar" stops here: the parser's MAX_BARS (fabric/warp-knit/warp-knit-spec.ts). */
export const PANEL_MAX_BARS = 8;
/** The twist field's range, rad/mm (the parser's MAX_TWIST). */
export const TWIST_LIMIT = 20;
/** The elastane draw field's range: the parser's (0 relaxed to MAX_DRAW). */
export const DRAW_MAX = MAX_DRAW;

/** One bar as the panel edits it; `yarn` is the yarn's place in the yarn list (0 = yarn a). */
export interface BarValues {
  name: string;
  chain: string;
  threading: string;
  yarn: number;
  twist: number;
  draw: number;
}

// Bars are normalized with the parser's own readers, so "1-0, 1-2" typed and "1-0/1-2//"
// reflected count as one value; text the parser rejects is compared as typed (trimmed).
const ANY_BAR = barRef(0, 'GB1');

/** Chain text → the parser's canonical form ("1-0/1-2//", or "1-0-0-1//" for two needle beds). */
export function canonicalChain(text: string): string {
  for (const cycles of [1, 2] as const) {
    try {
      return formatChain(parseChain(text, ANY_BAR, { cycles }), cycles);
    } catch {
      // not a chain for this many beds: try the other, else keep the text as typed
    }
  }
  return text.trim();
}

/** Threading text → the form the panel shows: "full", "N in M out", else a "|." pattern. */
export function canonicalThreading(text: string): string {
  let pattern: string;
  try {
    pattern = formatThreading(parseThreading(text, ANY_BAR));
  } catch {
    return text.trim();
  }
  if (pattern === '|') return 'full';
  const runs = /^(\|+)(\.+)$/.exec(pattern);
  return runs ? `${runs[1].length} in ${runs[2].length} out` : pattern;
}

/** A number field that keeps its last number while a half-typed value ("-", "") is not one. */
class NumberField {
  readonly input = document.createElement('input');
  private last: number;

  constructor(min: number, max: number, step: number, value: number, onChange: () => void) {
    Object.assign(this.input, { type: 'number', min: String(min), max: String(max), step: String(step), value: String(value) });
    this.last = value;
    this.input.addEventListener('input', () => {
      const v = this.input.valueAsNumber;
      if (!Number.isFinite(v)) return;
      this.last = v;
      onChange();
    });
  }

  get value(): number {
    return this.last;
  }

  set value(v: number) {
    this.last = v;
    if (this.input.valueAsNumber !== v) this.input.value = String(v);
  }
}

/** One bar's controls. Its ids follow its place (setIndex), so removing a bar renames those after it. */
class BarRow {
  readonly box = document.createElement('div');
  private readonly title = document.createElement('span');
  private readonly removeButton = document.createElement('button');
  private readonly name: TextDraft;
  private readonly chain: TextDraft;
  private readonly threading: TextDraft;
  private readonly yarn = document.createElement('select');
  private readonly twist: NumberField;
  private readonly draw: NumberField;
  /** [label, control, what] of each row, for renaming the ids. */
  private readonly named: [HTMLLabelElement, HTMLElement, string][] = [];

  constructor(values: BarValues, yarnCount: number, onChange: () => void, onRemove: (row: BarRow) => void) {
    this.box.className = 'bar-item';
    const head = document.createElement('div');
    head.className = 'bar-head';
    this.title.className = 'bar-title';
    Object.assign(this.removeButton, { type: 'button', textContent: 'Remove' });
    this.removeButton.addEventListener('click', () => onRemove(this));
    head.append(this.title, this.removeButton);

    const text = (placeholder: string) => {
      const input = document.createElement('input');
      Object.assign(input, { type: 'text', placeholder, spellcheck: false });
      input.setAttribute('autocapitalize', 'off');
      input.addEventListener('input', onChange);
      return input;
    };
    const nameInput = text('GB1');
    nameInput.maxLength = 16;
    const chainInput = text('1-0/1-2//');
    const threadingInput = text('full');
    this.name = new TextDraft(nameInput, (t) => t.trim());
    this.chain = new TextDraft(chainInput, canonicalChain);
    this.threading = new TextDraft(threadingInput, canonicalThreading);
    this.yarn.addEventListener('input', onChange);
    this.twist = new NumberField(-TWIST_LIMIT, TWIST_LIMIT, 0.1, values.twist, onChange);
    this.draw = new NumberField(0, DRAW_MAX, 0.05, values.draw, onChange);
    this.twist.input.title = 'Twist of the bar\u2019s yarn, radians per mm of yarn (Fig. 13); 0 untwisted.';
    this.draw.input.title = `Elastane draw: the bar\u2019s underlaps pull like springs whose rest length is (1 \u2212 draw) \u00d7 their laid length (0 none, up to ${MAX_DRAW}).`;

    const row = (label: string, what: string, control: HTMLElement, unit = '') => {
      const r = document.createElement('div');
      r.className = unit ? 'row number-row' : 'row text-row';
      const l = document.createElement('label');
      l.textContent = label;
      r.append(l, control);
      if (unit) {
        const u = document.createElement('span');
        u.className = 'unit';
        u.textContent = unit;
        r.append(u);
      }
      this.named.push([l, control, what]);
      return r;
    };
    this.box.append(
      head,
      row('Name', 'name', nameInput),
      row('Chain', 'chain', chainInput),
      row('Threading', 'threading', threadingInput),
      row('Yarn', 'yarn', this.yarn),
      row('Twist', 'twist', this.twist.input, 'rad/mm'),
      row('Draw', 'draw', this.draw.input),
    );
    this.setYarnCount(yarnCount);
    this.show(values, true);
  }

  /** Names the controls after the bar's place `index` (0-based). */
  setIndex(index: number, canRemove: boolean): void {
    const n = index + 1;
    for (const [label, control, what] of this.named) {
      control.id = `bar-${n}-${what}`;
      control.setAttribute('name', control.id);
      label.htmlFor = control.id;
    }
    this.box.dataset.bar = String(n);
    this.title.textContent = `Bar ${n}${n === 1 ? ' (front)' : ''}`;
    (this.name.field as HTMLInputElement).placeholder = `GB${n}`;
    this.removeButton.id = `bar-${n}-remove`;
    this.removeButton.title = `Remove bar ${n}`;
    this.removeButton.disabled = !canRemove;
  }

  /** The yarn select lists the yarns a… of the list (a bar on a yarn past them keeps its letter). */
  setYarnCount(count: number): void {
    const letters = YARN_LETTERS.slice(0, Math.max(1, count)).split('');
    const value = this.yarn.value || letters[0];
    if (this.yarn.options.length === letters.length && !letters.some((l, i) => this.yarn.options[i].value !== l)) return;
    this.yarn.replaceChildren(...letters.map((l) => new Option(l, l)));
    if (!letters.includes(value)) this.yarn.add(new Option(value, value));
    this.yarn.value = value;
  }

  values(): BarValues {
    return {
      name: this.name.value.trim(),
      chain: this.chain.value,
      threading: this.threading.value,
      yarn: Math.max(0, YARN_LETTERS.indexOf(this.yarn.value)),
      twist: this.twist.value,
      draw: this.draw.value,
    };
  }

  /** Shows `v`; `replace`: a preset or a new bar (drafts go), else a spec (a pending draft stays). */
  show(v: BarValues, replace: boolean): void {
    const put = (draft: TextDraft, value: string) => (replace ? draft.set(value) : draft.show(value));
    put(this.name, v.name);
    put(this.chain, canonicalChain(v.chain));
    put(this.threading, canonicalThreading(v.threading));
    const letter = YARN_LETTERS[v.yarn] ?? YARN_LETTERS[0];
    if (![...this.yarn.options].some((o) => o.value === letter)) this.yarn.add(new Option(letter, letter));
    this.yarn.value = letter;
    this.twist.value = v.twist;
    this.draw.value = v.draw;
  }

  /** A panel edit was applied with these values: they are the accepted ones now. */
  accept(v: BarValues): void {
    this.name.accept(v.name);
    this.chain.accept(canonicalChain(v.chain));
    this.threading.accept(canonicalThreading(v.threading));
  }

  setYarn(index: number): void {
    this.yarn.value = YARN_LETTERS[index];
  }

  focus(): void {
    this.chain.field.focus();
  }
}

export interface BarEditorHooks {
  /** yarns in the panel's yarn list. */
  yarnCount(): number;
  onChange(): void;
}

export class BarEditor {
  private rows: BarRow[] = [];
  private readonly list = document.createElement('div');
  private readonly addButton = document.createElement('button');
  private readonly countOut = document.createElement('output');

  constructor(parent: HTMLElement, private readonly hooks: BarEditorHooks) {
    this.list.id = 'bar-list';
    this.list.className = 'bar-list';
    const buttons = document.createElement('div');
    buttons.className = 'row bar-add';
    Object.assign(this.addButton, { type: 'button', id: 'add-bar', textContent: 'Add bar' });
    this.countOut.id = 'bar-count';
    buttons.append(this.countOut, this.addButton);
    parent.append(this.list, buttons);
    this.addButton.addEventListener('click', () => this.add());
  }

  values(): BarValues[] {
    return this.rows.map((r) => r.values());
  }

  /** Shows these bars: in place when the count is the same (drafts kept unless `replace`), else anew. */
  show(bars: readonly BarValues[], replace: boolean): void {
    if (bars.length === this.rows.length) {
      bars.forEach((b, i) => this.rows[i].show(b, replace));
      return;
    }
    const count = this.hooks.yarnCount();
    this.rows = bars.map((b) => new BarRow(b, count, () => this.hooks.onChange(), (row) => this.remove(row)));
    this.renderList();
  }

  accept(bars: readonly BarValues[]): void {
    if (bars.length === this.rows.length) bars.forEach((b, i) => this.rows[i].accept(b));
  }

  /** The yarn list changed: each select lists its yarns. */
  syncYarns(): void {
    const count = this.hooks.yarnCount();
    for (const r of this.rows) r.setYarnCount(count);
  }

  /** Yarn `index` was removed from the list: its bars take yarn a, the letters after it move up one. */
  yarnRemoved(index: number): void {
    for (const r of this.rows) {
      const y = r.values().yarn;
      if (y === index) r.setYarn(0);
      else if (y > index) r.setYarn(y - 1);
    }
    this.syncYarns();
  }

  private add(): void {
    if (this.rows.length >= PANEL_MAX_BARS) return;
    // a new back bar laps like the bar in front of it, on the next yarn, under the first free GBn
    const last = this.rows[this.rows.length - 1]?.values();
    const names = new Set(this.values().map((v) => v.name));
    let n = this.rows.length + 1;
    while (names.has(`GB${n}`)) n++;
    const count = this.hooks.yarnCount();
    const values: BarValues = {
      name: `GB${n}`,
      chain: last?.chain ?? '1-0/1-2//',
      threading: last?.threading ?? 'full',
      yarn: this.rows.length % Math.max(1, count),
      twist: 0,
      draw: 0,
    };
    const row = new BarRow(values, count, () => this.hooks.onChange(), (r) => this.remove(r));
    this.rows.push(row);
    this.renderList();
    this.hooks.onChange();
    row.focus();
  }

  private remove(row: BarRow): void {
    const i = this.rows.indexOf(row);
    if (i < 0 || this.rows.length <= 1) return;
    this.rows.splice(i, 1);
    this.renderList();
    this.hooks.onChange();
    this.rows[Math.min(i, this.rows.length - 1)].focus();
  }

  private renderList(): void {
    const n = this.rows.length;
    this.rows.forEach((r, i) => r.setIndex(i, n > 1));
    this.list.replaceChildren(...this.rows.map((r) => r.box));
    this.addButton.disabled = n >= PANEL_MAX_BARS;
    this.addButton.title = n >= PANEL_MAX_BARS ? `A warp knit has up to ${PANEL_MAX_BARS} guide bars.` : `Add bar ${n + 1} (behind the others)`;
    this.countOut.textContent = n === 1 ? '1 guide bar' : `${n} guide bars`;
  }
}
