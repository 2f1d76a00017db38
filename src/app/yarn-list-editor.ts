/**
 * The panel's further yarns (b, c, d): each with its appearance, model and tint, an "Add yarn"
 * button and a "Remove" per yarn. The first yarn keeps the panel's own controls (#appearance,
 * #yarn-model, #core-diameter, …); this list holds yarns 2 and up.
 *
 * Yarns are named by their place in the list: a, b, c, d. With more than one yarn the panel
 * writes those letters as the yarns' ids, so the stripes and blocks a designer types are the
 * ids themselves (a single yarn keeps the id its spec gave it). A yarn added here copies the
 * first yarn's appearance, model and core diameter, takes the next tint of a small palette (so
 * stripes show at once) and the "auto" fuzz width of its appearance. Its core diameter follows
 * the first yarn's slider while the two are equal.
 */
import type { CommonSpec, YarnModel, YarnSpec } from '../fabric/spec-types';
import { YARN_LETTERS } from './yarn-letters';

/** What the list reads and writes of a spec (any family). */
type WithYarns = Pick<CommonSpec, 'yarns'>;

/** "Add yarn" stops here (a spec may bring more; they are shown and kept). */
export const PANEL_MAX_YARNS = 4;

export const MODEL_OPTIONS: readonly { value: YarnModel; label: string }[] = [
  { value: 'grooved-ribbon', label: 'Grooved ribbon' },
  { value: 'ribbon', label: 'Smooth ribbon' },
  { value: 'tube', label: 'Tube (core only)' },
  { value: 'plied', label: 'Plied (3 plies)' },
];

/** tints of added yarns b, c, d, … */
const PALETTE = ['#c8553d', '#4f7cac', '#d9b44a', '#6a994e', '#9b5de5', '#e07a5f', '#3d9970', '#8d6e63'];

export interface AppearanceGroup {
  /** an empty label lists the options without an optgroup. */
  label: string;
  options: readonly { id: string; label: string }[];
}

/** Fills an appearance select with these groups, keeping its value (listed even when unknown). */
export function fillAppearanceOptions(select: HTMLSelectElement, groups: readonly AppearanceGroup[], value = select.value): void {
  select.replaceChildren();
  for (const g of groups) {
    if (g.options.length === 0) continue;
    const parent = g.label ? document.createElement('optgroup') : select;
    if (parent instanceof HTMLOptGroupElement) parent.label = g.label;
    for (const o of g.options) parent.append(new Option(o.label, o.id));
    if (parent !== select) select.append(parent);
  }
  if (value && ![...select.options].some((o) => o.value === value)) select.add(new Option(value, value));
  select.value = value;
}

/** What the list needs to know of the first yarn (its controls live in the panel). */
export interface FirstYarn {
  model: YarnModel;
  appearance: string;
  coreDiameter: number;
}

interface ExtraYarn {
  model: YarnModel;
  appearance: string;
  color: string;
  /** the core diameter this yarn had when its fuzz width was known. */
  coreDiameter: number;
  /** the core diameter follows the first yarn's. */
  linked: boolean;
  /** "auto": from the appearance (a new yarn, or another appearance picked). */
  fuzzWidth: number | 'auto';
}

export interface YarnListHooks {
  first(): FirstYarn;
  onChange(): void;
  /** yarn `index` (≥ 1) was removed: the yarns after it moved up one letter. */
  onRemoved(index: number): void;
}

export class YarnListEditor {
  private extras: ExtraYarn[] = [];
  private readonly list: HTMLElement;
  private readonly addButton: HTMLButtonElement;

  constructor(parent: HTMLElement, private groups: readonly AppearanceGroup[], private readonly hooks: YarnListHooks) {
    this.list = document.createElement('div');
    this.list.id = 'yarn-list';
    this.list.className = 'yarn-list';
    const buttons = document.createElement('div');
    buttons.className = 'row yarn-add';
    this.addButton = document.createElement('button');
    Object.assign(this.addButton, { type: 'button', id: 'add-yarn', textContent: 'Add yarn' });
    const count = document.createElement('output');
    count.id = 'yarn-count';
    buttons.append(count, this.addButton);
    parent.append(this.list, buttons);
    this.addButton.addEventListener('click', () => this.add());
    this.renderList();
  }

  /** Yarns in the panel, the first one included. */
  count(): number {
    return 1 + this.extras.length;
  }

  setAppearances(groups: readonly AppearanceGroup[]): void {
    this.groups = groups;
    this.extras.forEach((_, i) => fillAppearanceOptions(this.control<HTMLSelectElement>(i, 'appearance'), groups));
  }

  reflect(spec: WithYarns): void {
    const first = spec.yarns[0];
    this.extras = spec.yarns.slice(1).map((y) => ({
      model: y.model,
      appearance: y.appearance,
      color: y.color,
      coreDiameter: y.coreDiameter,
      linked: y.coreDiameter === first.coreDiameter,
      fuzzWidth: y.fuzzWidth,
    }));
    if (this.list.children.length === this.extras.length) {
      // same yarns listed: update the controls in place (keeps the focus, e.g. on a sample
      // just picked whose analysis brought this spec back)
      this.extras.forEach((e, i) => this.showValues(e, i));
    } else {
      this.renderList();
    }
  }

  private showValues(e: ExtraYarn, i: number): void {
    const appearance = this.control<HTMLSelectElement>(i, 'appearance');
    if (![...appearance.options].some((o) => o.value === e.appearance)) appearance.add(new Option(e.appearance, e.appearance));
    appearance.value = e.appearance;
    this.control<HTMLSelectElement>(i, 'model').value = e.model;
    this.control<HTMLInputElement>(i, 'color').value = e.color;
  }

  /** Puts yarns 2… into `spec` (after its first yarn is read) and names the yarns a, b, c, … */
  write(spec: WithYarns): void {
    const first = spec.yarns[0];
    const extras: YarnSpec[] = this.extras.map((e, i) => {
      const coreDiameter = e.linked ? first.coreDiameter : e.coreDiameter;
      const fuzzWidth = e.fuzzWidth === 'auto' || coreDiameter !== e.coreDiameter ? 'auto' : e.fuzzWidth;
      return { id: YARN_LETTERS[i + 1], model: e.model, coreDiameter, fuzzWidth: fuzzWidth as number, appearance: e.appearance, color: e.color };
    });
    spec.yarns = [first, ...extras];
    if (extras.length > 0) first.id = YARN_LETTERS[0];
  }

  private add(): void {
    if (this.count() >= PANEL_MAX_YARNS) return;
    const first = this.hooks.first();
    this.extras.push({
      model: first.model,
      appearance: first.appearance,
      color: PALETTE[this.extras.length % PALETTE.length],
      coreDiameter: first.coreDiameter,
      linked: true,
      fuzzWidth: 'auto',
    });
    this.renderList();
    this.hooks.onChange();
    this.control<HTMLSelectElement>(this.extras.length - 1, 'appearance').focus();
  }

  private remove(i: number): void {
    this.extras.splice(i, 1);
    this.renderList();
    this.hooks.onRemoved(i + 1);
    this.hooks.onChange();
    (this.extras.length > 0 ? this.control<HTMLButtonElement>(Math.min(i, this.extras.length - 1), 'remove') : this.addButton).focus();
  }

  private control<T extends HTMLElement>(i: number, what: string): T {
    return this.list.querySelector(`#yarn-${YARN_LETTERS[i + 1]}-${what}`) as T;
  }

  private renderList(): void {
    this.list.replaceChildren(...this.extras.map((e, i) => this.item(e, i)));
    const n = this.count();
    this.addButton.disabled = n >= PANEL_MAX_YARNS;
    this.addButton.title = n >= PANEL_MAX_YARNS ? `The panel holds up to ${PANEL_MAX_YARNS} yarns.` : `Add yarn ${YARN_LETTERS[n]}`;
    const count = this.addButton.parentElement?.querySelector('output');
    if (count) count.textContent = n === 1 ? '1 yarn (a)' : `${n} yarns (${YARN_LETTERS.slice(0, n).split('').join(', ')})`;
  }

  private item(e: ExtraYarn, i: number): HTMLElement {
    const letter = YARN_LETTERS[i + 1];
    const id = (what: string) => `yarn-${letter}-${what}`;
    const box = document.createElement('div');
    box.className = 'yarn-item';
    box.dataset.yarn = letter;

    const head = document.createElement('div');
    head.className = 'yarn-head';
    const title = document.createElement('span');
    title.className = 'yarn-name';
    title.textContent = `Yarn ${letter}`;
    const remove = document.createElement('button');
    Object.assign(remove, { type: 'button', id: id('remove'), textContent: 'Remove', title: `Remove yarn ${letter}` });
    remove.addEventListener('click', () => this.remove(i));
    head.append(title, remove);

    const row = (label: string, what: string, control: HTMLElement) => {
      const r = document.createElement('div');
      r.className = 'row';
      const l = document.createElement('label');
      l.htmlFor = id(what);
      l.textContent = label;
      control.id = id(what);
      control.setAttribute('name', id(what));
      r.append(l, control);
      return r;
    };

    const appearance = document.createElement('select');
    fillAppearanceOptions(appearance, this.groups, e.appearance);
    // handlers look the yarn up by its place: reflect() replaces the objects, not the controls
    appearance.addEventListener('input', () => {
      // another yarn: its own fuzz width, and a photo's own colour (as for the first yarn)
      const y = this.extras[i];
      y.appearance = appearance.value;
      y.fuzzWidth = 'auto';
      if (!y.appearance.startsWith('builtin:')) {
        y.color = '#ffffff';
        color.value = y.color;
      }
      this.hooks.onChange();
    });
    const model = document.createElement('select');
    for (const o of MODEL_OPTIONS) model.add(new Option(o.label, o.value));
    model.value = e.model;
    model.addEventListener('input', () => {
      this.extras[i].model = model.value as YarnModel;
      this.hooks.onChange();
    });
    const color = document.createElement('input');
    color.type = 'color';
    color.value = e.color;
    color.addEventListener('input', () => {
      this.extras[i].color = color.value;
      this.hooks.onChange();
    });
    box.append(head, row('Yarn', 'appearance', appearance), row('Model', 'model', model), row('Tint', 'color', color));
    return box;
  }
}
