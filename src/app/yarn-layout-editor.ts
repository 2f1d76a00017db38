/**
 * Which yarn knits what (the spec's `stripes` / `blocks`, Fig. 11–12 of the fuzzy-yarn paper):
 * a select #yarn-layout with
 *   - "in-turn": neither key; course i is knitted with yarn i mod n;
 *   - "stripes": #stripes, yarn letters per course in knitting order (first course first),
 *     separated by spaces or commas ("a a a b"), repeated upward;
 *   - "blocks":  #blocks, rows of one yarn letter per stitch drawn like the chart (top row
 *     first), repeated like it; the spec's key maps each letter to its yarn (identity once the
 *     yarns are named a, b, c, …).
 * Letters are yarn positions (YarnListEditor): `write` turns them into the yarns' ids and
 * `reflect` turns a spec's ids back into letters. Anything else typed is passed on as written,
 * so the parser names it (an unknown yarn id, a block symbol missing from the key).
 */
import type { WeftKnitSpec, YarnBlocks } from '../fabric/spec-types';
import { chartRows } from './chart-editor';
import { TextDraft } from './text-draft-editor';
import { YARN_LETTERS } from './yarn-letters';

export type YarnLayout = 'in-turn' | 'stripes' | 'blocks';

const LAYOUTS: readonly { value: YarnLayout; label: string; hint: string }[] = [
  { value: 'in-turn', label: 'Yarns in turn', hint: 'Courses take the yarns in turn: a, b, … (one yarn: every course).' },
  { value: 'stripes', label: 'Stripes', hint: 'A yarn letter per course, first course first, repeated upward.' },
  { value: 'blocks', label: 'Blocks', hint: 'A yarn letter per stitch, top row first, repeated like the chart.' },
];

/** Stripes text → tokens: split on spaces and commas. */
export function stripeTokens(text: string): string[] {
  return text.split(/[\s,]+/).filter((t) => t.length > 0);
}

export class YarnLayoutEditor {
  /** all of the editor's rows (the panel hides them for a warp knit). */
  readonly element = document.createElement('div');
  private readonly select: HTMLSelectElement;
  private readonly hint: HTMLElement;
  private readonly stripesRow: HTMLElement;
  private readonly blocksBox: HTMLElement;
  private readonly stripes: TextDraft;
  private readonly blocks: TextDraft;

  constructor(parent: HTMLElement, private readonly yarnCount: () => number, private readonly onChange: () => void) {
    const row = document.createElement('div');
    row.className = 'row';
    row.innerHTML = '<label for="yarn-layout">Yarn layout</label>';
    this.select = document.createElement('select');
    Object.assign(this.select, { id: 'yarn-layout', name: 'yarn-layout' });
    for (const l of LAYOUTS) this.select.add(new Option(l.label, l.value));
    row.append(this.select);

    this.stripesRow = document.createElement('div');
    this.stripesRow.className = 'row text-row';
    this.stripesRow.innerHTML = '<label for="stripes">Stripes</label>';
    const stripesInput = document.createElement('input');
    Object.assign(stripesInput, { type: 'text', id: 'stripes', name: 'stripes', placeholder: 'a a a b', spellcheck: false });
    stripesInput.setAttribute('autocapitalize', 'off');
    this.stripesRow.append(stripesInput);

    this.blocksBox = document.createElement('div');
    this.blocksBox.className = 'blocks-editor';
    const blocksLabel = document.createElement('label');
    blocksLabel.htmlFor = 'blocks';
    blocksLabel.className = 'block-label';
    blocksLabel.textContent = 'Blocks (top row first)';
    const blocksArea = document.createElement('textarea');
    Object.assign(blocksArea, { id: 'blocks', name: 'blocks', rows: 3, spellcheck: false, wrap: 'off', placeholder: 'aabb\naabb' });
    blocksArea.setAttribute('autocapitalize', 'off');
    this.blocksBox.append(blocksLabel, blocksArea);

    this.hint = document.createElement('p');
    this.hint.className = 'hint';
    this.hint.id = 'yarn-layout-hint';
    this.element.className = 'yarn-layout';
    this.element.append(row, this.stripesRow, this.blocksBox, this.hint);
    parent.append(this.element);

    this.stripes = new TextDraft(stripesInput, (t) => stripeTokens(t).join(' '));
    this.blocks = new TextDraft(blocksArea, (t) => chartRows(t).join('\n'));
    this.select.addEventListener('input', () => {
      this.prefill();
      this.showLayout();
      this.onChange();
    });
    stripesInput.addEventListener('input', () => this.onChange());
    blocksArea.addEventListener('input', () => this.onChange());
    this.showLayout();
  }

  get layout(): YarnLayout {
    return this.select.value as YarnLayout;
  }

  reflect(spec: WeftKnitSpec): void {
    const letterOf = letters(spec);
    if (spec.stripes) this.stripes.show(stripesText(spec.stripes, letterOf));
    if (spec.blocks) this.blocks.show(blocksText(spec.blocks, letterOf));
    this.select.value = spec.stripes ? 'stripes' : spec.blocks ? 'blocks' : 'in-turn';
    this.showLayout();
  }

  /** A panel edit was applied: its stripes / blocks are the accepted ones now. */
  accept(spec: WeftKnitSpec): void {
    const letterOf = letters(spec);
    if (spec.stripes) this.stripes.accept(stripesText(spec.stripes, letterOf));
    if (spec.blocks) this.blocks.accept(blocksText(spec.blocks, letterOf));
  }

  /** Puts the layout into `spec`, whose yarns are final (letters → their ids). */
  write(spec: WeftKnitSpec): void {
    delete spec.stripes;
    delete spec.blocks;
    const n = spec.yarns.length;
    const known = (ch: string) => {
      const i = YARN_LETTERS.indexOf(ch);
      return ch.length === 1 && i >= 0 && i < n ? spec.yarns[i].id : null;
    };
    if (this.layout === 'stripes') {
      spec.stripes = stripeTokens(this.stripes.value).map((t) => known(t) ?? t);
    } else if (this.layout === 'blocks') {
      const rows = chartRows(this.blocks.value);
      const key: Record<string, string> = {};
      for (const ch of new Set(rows.join(''))) {
        const id = known(ch);
        if (id !== null) key[ch] = id;
      }
      spec.blocks = { rows, key };
    }
  }

  /**
   * Yarn `index` was removed from the list: letters after it move up one, and what it knitted
   * goes to yarn a.
   */
  yarnRemoved(index: number): void {
    const remap = (ch: string) => {
      const i = YARN_LETTERS.indexOf(ch);
      if (ch.length !== 1 || i < 0) return ch;
      if (i === index) return YARN_LETTERS[0];
      return i > index ? YARN_LETTERS[i - 1] : ch;
    };
    const stripes = this.stripes.value;
    if (stripes) this.stripes.set(stripes.replace(/[^\s,]+/g, (t) => remap(t)));
    const blocks = this.blocks.value;
    if (blocks) this.blocks.set(blocks.replace(/\S/g, (ch) => remap(ch)));
  }

  /** A layout picked with an empty field gets a small example over the current yarns. */
  private prefill(): void {
    const used = YARN_LETTERS.slice(0, Math.max(1, this.yarnCount())).split('');
    if (this.layout === 'stripes' && stripeTokens(this.stripes.value).length === 0) {
      this.stripes.set(used.flatMap((l) => [l, l]).join(' '));
    } else if (this.layout === 'blocks' && chartRows(this.blocks.value).length === 0) {
      const row = used.map((l) => l + l).join('');
      this.blocks.set(`${row}\n${row}`);
    }
  }

  private showLayout(): void {
    const layout = this.layout;
    this.stripesRow.hidden = layout !== 'stripes';
    this.blocksBox.hidden = layout !== 'blocks';
    this.hint.textContent = LAYOUTS.find((l) => l.value === layout)?.hint ?? '';
  }
}

/** yarn id → its letter (ids the spec does not have stay as they are). */
function letters(spec: WeftKnitSpec): (id: string) => string {
  const index = new Map(spec.yarns.map((y, i) => [y.id, i]));
  return (id) => {
    const i = index.get(id);
    return i === undefined || i >= YARN_LETTERS.length ? id : YARN_LETTERS[i];
  };
}

function stripesText(stripes: readonly string[], letterOf: (id: string) => string): string {
  return stripes.map(letterOf).join(' ');
}

function blocksText(blocks: YarnBlocks, letterOf: (id: string) => string): string {
  return blocks.rows.map((r) => [...r].map((ch) => (blocks.key[ch] === undefined ? ch : letterOf(blocks.key[ch]))).join('')).join('\n');
}
