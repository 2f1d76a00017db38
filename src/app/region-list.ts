/**
 * The regions of a segment filling pattern (the segment-filling paper: each colour region of the
 * pattern image woven by its own continuous weft, in its own weave): one line per region with
 * its colour, its symbol and share of the cloth, the yarn that wefts it and its weave. A region's
 * weave is a built-in; a matrix the spec gave a region stays as "custom" until another is picked.
 * The pattern's rows come from the spec (a pattern image or a spec by URL) and are kept as they
 * are; the list edits the key.
 */
import { tintedHex } from '../fabric/centerline-dump';
import type { YarnSpec } from '../fabric/spec-types';
import { appearanceById } from '../image/appearance-registry';
import { CUSTOM_WEAVE, addWeaveOption, fillWeaveOptions, presetOfRows } from './weave-picker';
import type { WeaveDocument, WovenDocument } from './woven-document';
import { YARN_LETTERS } from './yarn-letters';

interface Region {
  symbol: string;
  /** place of the region's weft yarn in the yarn list. */
  yarn: number;
  /** a built-in's name or the matrix the spec gave. */
  weave: WeaveDocument;
  /** the spec's own matrix for this region, kept while another weave is picked. */
  custom: { rows: string[] } | null;
  cells: number;
}

/** A region's weft as it looks on the cloth: the appearance's mean colour under the yarn's tint. */
export function yarnSwatch(yarn: Pick<YarnSpec, 'appearance' | 'color'> | undefined): string {
  if (!yarn) return '#808080';
  try {
    return tintedHex(appearanceById(yarn.appearance).meanColor, yarn.color);
  } catch {
    return yarn.color; // an appearance not loaded yet: its tint
  }
}

export interface RegionListHooks {
  yarnCount(): number;
  onChange(): void;
}

export class RegionList {
  readonly element = document.createElement('div');
  private readonly list = document.createElement('ul');
  private regions: Region[] = [];
  private rows: string[] = [];
  private yarns: YarnSpec[] = [];

  constructor(private readonly hooks: RegionListHooks) {
    this.list.id = 'region-list';
    this.list.className = 'region-list';
    this.list.setAttribute('aria-label', 'Pattern regions');
    this.element.append(this.list);
  }

  get active(): boolean {
    return this.regions.length > 0;
  }

  /** The pattern size, cells across × rows (ends × picks of one repeat). */
  size(): { ends: number; picks: number } {
    return { ends: [...(this.rows[0] ?? '')].length, picks: this.rows.length };
  }

  count(): number {
    return this.regions.length;
  }

  /** Shows a document's regions (none: the list empties). */
  reflect(doc: WovenDocument): void {
    const r = doc.regions;
    this.yarns = doc.yarns;
    if (!r) {
      this.regions = [];
      this.rows = [];
      this.render();
      return;
    }
    const ids = doc.yarns.map((y) => y.id);
    const cells = new Map<string, number>();
    for (const row of r.rows) for (const c of row) cells.set(c, (cells.get(c) ?? 0) + 1);
    this.rows = [...r.rows];
    this.regions = Object.entries(r.key).map(([symbol, k]) => {
      const weave = typeof k.weave === 'string' ? k.weave : presetOfRows(k.weave.rows) ?? k.weave;
      return { symbol, yarn: Math.max(0, ids.indexOf(k.yarn)), weave, custom: typeof weave === 'string' ? null : weave, cells: cells.get(symbol) ?? 0 };
    });
    this.render();
  }

  /** The yarns of the cloth last built (their colours for the swatches). */
  showYarns(yarns: YarnSpec[]): void {
    this.yarns = yarns;
    this.regions.forEach((r, i) => {
      const swatch = this.list.children[i]?.querySelector<HTMLElement>('.swatch');
      if (swatch) swatch.style.background = yarnSwatch(yarns[r.yarn]);
    });
  }

  /** Puts the regions into `doc` (whose yarns are final); none: no `regions` key. */
  write(doc: WovenDocument): void {
    delete doc.regions;
    if (!this.active) return;
    const key: NonNullable<WovenDocument['regions']>['key'] = {};
    for (const r of this.regions) key[r.symbol] = { yarn: doc.yarns[r.yarn]?.id ?? YARN_LETTERS[r.yarn], weave: r.weave };
    doc.regions = { rows: [...this.rows], key };
  }

  /** Drops the pattern (the cloth goes back to one weave). */
  clear(): void {
    this.regions = [];
    this.rows = [];
    this.render();
  }

  /** The yarn list changed: the yarn selects list its yarns. */
  syncYarns(): void {
    this.render();
  }

  /** Yarn `index` was removed: its regions take yarn a, later yarns move up one letter. */
  yarnRemoved(index: number): void {
    for (const r of this.regions) r.yarn = r.yarn === index ? 0 : r.yarn > index ? r.yarn - 1 : r.yarn;
    this.render();
  }

  private render(): void {
    this.element.hidden = !this.active;
    const total = this.regions.reduce((s, r) => s + r.cells, 0) || 1;
    this.list.replaceChildren(...this.regions.map((r, i) => this.item(r, i, total)));
  }

  private item(r: Region, i: number, total: number): HTMLElement {
    const id = (what: string) => `region-${i + 1}-${what}`;
    const li = document.createElement('li');
    li.className = 'region-item';
    li.dataset.symbol = r.symbol;
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = yarnSwatch(this.yarns[r.yarn]);
    const name = document.createElement('span');
    name.className = 'region-name';
    name.textContent = r.symbol;
    name.title = `Region "${r.symbol}": ${r.cells.toLocaleString('en-US')} cells, ${Math.round((100 * r.cells) / total)} % of the pattern`;
    const share = document.createElement('span');
    share.className = 'region-share';
    share.textContent = `${Math.max(r.cells > 0 ? 1 : 0, Math.round((100 * r.cells) / total))}%`;

    const yarn = document.createElement('select');
    Object.assign(yarn, { id: id('yarn'), name: id('yarn') });
    yarn.setAttribute('aria-label', `Region ${r.symbol} weft yarn`);
    const n = Math.max(this.hooks.yarnCount(), r.yarn + 1);
    for (let y = 0; y < n; y++) yarn.add(new Option(`yarn ${YARN_LETTERS[y]}`, String(y)));
    yarn.value = String(r.yarn);
    yarn.addEventListener('input', () => {
      r.yarn = Number(yarn.value);
      swatch.style.background = yarnSwatch(this.yarns[r.yarn]);
      this.hooks.onChange();
    });

    const weave = document.createElement('select');
    Object.assign(weave, { id: id('weave'), name: id('weave') });
    weave.setAttribute('aria-label', `Region ${r.symbol} weave`);
    fillWeaveOptions(weave, r.custom ? `custom ${r.custom.rows[0]?.length ?? 0}×${r.custom.rows.length}` : 'custom matrix');
    // a matrix per region comes from a spec; the panel offers the built-ins (and a name a spec gave)
    if (r.custom === null) weave.querySelector(`option[value="${CUSTOM_WEAVE}"]`)?.remove();
    if (typeof r.weave === 'string') addWeaveOption(weave, r.weave);
    weave.value = typeof r.weave === 'string' ? r.weave : CUSTOM_WEAVE;
    weave.addEventListener('input', () => {
      r.weave = weave.value === CUSTOM_WEAVE && r.custom ? r.custom : weave.value;
      this.hooks.onChange();
    });
    li.append(swatch, name, share, yarn, weave);
    return li;
  }
}
