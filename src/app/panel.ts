/**
 * The designer's side panel: plain DOM controls with labels and stable ids. Every `input`
 * event reads the whole panel into a spec and hands it to `onChange`; the caller coalesces to
 * one rebuild per animation frame. `reflect(spec)` writes a spec (e.g. from `?spec=`) back into
 * the controls. Picking another yarn sets its fuzz width to "auto" (the width its image shows,
 * Fig. 3) and, for a photo or sample yarn, the tint to white (the photo's own colour).
 *
 * Sections: Fabric (structure, size, loop, replication; panel-controls.ts), Stitches (preset +
 * chart text, ChartEditor), Guide bars (WarpDesigner), Weave and Warp and weft (WovenDesigner),
 * Yarn (the first yarn, "a"), More yarns (yarns b–d, YarnListEditor, and the weft knit's yarn
 * layout: in turn, stripes or blocks, YarnLayoutEditor), Rendering. Text the user types (chart,
 * stripes, blocks, chains, weave rows, yarn orders) stays when the spec it makes is rejected
 * (TextDraft).
 *
 * Three modes (#structure, panel-modes.ts): weft knit, warp knit and woven. Size, yarns and
 * rendering are shared controls, but each mode keeps its own values: switching away keeps the
 * mode's controls as its base, switching back shows them again (the mode-only editors stay in
 * the page, hidden, with their text as typed). A spec loaded by URL, the API or a file (a WIF
 * draft, a pattern image) switches to its mode.
 */
import { parseSpec } from '../fabric/spec';
import { isWeftKnit, type CommonSpec, type FabricSpec, type WeftKnitSpec, type WovenSpec, type YarnModel } from '../fabric/spec-types';
import { defaultWeftLoop } from '../fabric/weft-knit/weft-loop';
import { REGISTERED_APPEARANCES } from '../image/appearance-registry';
import { ChartEditor } from './chart-editor';
import { COLORS, RANGES, choiceRow, choices, colorRow, labelRange, rangeRow, rangeText, type ChoiceDef, type ColorDef, type RangeDef, type SectionName } from './panel-controls';
import { MODE_SECTIONS, STRUCTURE_OPTIONS, firstWeft, type PanelSpec, type Structure } from './panel-modes';
import { DEFAULT_WARP_PRESET, WarpDesigner, firstWarp, warpDocument, type WarpKnitDocument } from './warp-designer';
import { WovenDesigner, type WovenDesignerHooks } from './woven-designer';
import { firstWoven, wovenDocument, type WovenDocument } from './woven-document';
import { YarnLayoutEditor } from './yarn-layout-editor';
import { YarnListEditor, fillAppearanceOptions } from './yarn-list-editor';
import type { AppearanceGroup } from './yarn-list-editor';

export type { AppearanceGroup } from './yarn-list-editor';
export type { WarpKnitDocument } from './warp-designer';
export type { WovenDocument } from './woven-document';
export type { PanelSpec, Structure } from './panel-modes';

/** What the page does with the woven mode's files (a WIF draft, a pattern image) and with input the panel refuses itself. */
export type PanelHooks = Pick<WovenDesignerHooks, 'onWifFile' | 'onPatternFile' | 'onInvalid'>;

export class Panel {
  private mode: Structure = 'weft-knit';
  /** each mode's spec the controls start from: as last shown, or as left when switching away. */
  private readonly bases: Record<Structure, PanelSpec | null> = { 'weft-knit': null, 'warp-knit': null, woven: null };
  private readonly choiceDefs: ChoiceDef[];
  private readonly sections = new Map<string, HTMLFieldSetElement>();
  /** the yarn picker changed since the last applied spec: its fuzz width follows the new yarn. */
  private appearancePicked = false;
  /**
   * the weft knit's loop follows the thickest core (weft-loop.ts defaultWeftLoop, as a spec with
   * no `loop` gets) until the user moves a loop slider, or a spec brings a loop of its own.
   */
  private loopFollowsCore = true;
  private structure!: HTMLSelectElement;
  private chart!: ChartEditor;
  private warp!: WarpDesigner;
  private woven!: WovenDesigner;
  private yarnList!: YarnListEditor;
  private layout!: YarnLayoutEditor;

  constructor(
    private readonly root: HTMLElement,
    appearances: readonly { id: string; label: string }[],
    private readonly onChange: (spec: PanelSpec) => void,
    private readonly hooks: PanelHooks = { onWifFile: () => undefined, onPatternFile: () => undefined, onInvalid: () => undefined },
  ) {
    this.choiceDefs = choices(appearances);
    this.render([{ label: '', options: appearances }]);
  }

  private render(groups: readonly AppearanceGroup[]): void {
    const frag = document.createDocumentFragment();
    const section = (name: SectionName, legendText: string = name) => {
      const fs = document.createElement('fieldset');
      const legend = document.createElement('legend');
      legend.textContent = legendText;
      fs.append(legend);
      frag.append(fs);
      this.sections.set(name, fs);
      return fs;
    };
    const fabric = section('Fabric');
    const stitches = section('Stitches');
    const bars = section('Guide bars');
    const weave = section('Weave');
    const threads = section('Warp and weft');
    section('Yarn', 'Yarn a');
    const more = section('More yarns');
    section('Rendering');
    const parentOf = (name: SectionName) => this.sections.get(name) as HTMLFieldSetElement;
    fabric.append(this.structureRow());
    for (const d of RANGES) parentOf(d.section).append(rangeRow(d, () => this.rangeEdited(d)));
    for (const d of this.choiceDefs) {
      parentOf(d.section).append(
        choiceRow(d, () => {
          if (d.id === 'appearance') this.appearancePicked = true;
          this.emit();
        }),
      );
    }
    for (const d of COLORS) parentOf(d.section).append(colorRow(d, () => this.emit()));
    this.chart = new ChartEditor(stitches, () => this.emit());
    this.warp = new WarpDesigner(bars, { yarnCount: () => this.yarnList.count(), onChange: () => this.emit() });
    this.woven = new WovenDesigner(weave, threads, {
      yarnCount: () => this.yarnList.count(),
      onChange: () => this.emit(),
      onWifFile: (f) => this.hooks.onWifFile(f),
      onPatternFile: (f) => this.hooks.onPatternFile(f),
      onInvalid: (m) => this.hooks.onInvalid(m),
    });
    this.yarnList = new YarnListEditor(more, groups, {
      first: () => ({
        model: this.el<HTMLSelectElement>('yarn-model').value as YarnModel,
        appearance: this.el<HTMLSelectElement>('appearance').value,
        coreDiameter: Number(this.el<HTMLInputElement>('core-diameter').value),
      }),
      onChange: () => {
        this.syncYarns();
        this.followCore();
        this.emit();
      },
      // only the mode on screen edits these yarns (the other modes keep their own lists)
      onRemoved: (index) => {
        if (this.mode === 'weft-knit') this.layout.yarnRemoved(index);
        else if (this.mode === 'warp-knit') this.warp.yarnRemoved(index);
        else this.woven.yarnRemoved(index);
      },
    });
    this.layout = new YarnLayoutEditor(more, () => this.yarnList.count(), () => this.emit());
    this.root.append(frag);
    this.showMode();
  }

  private structureRow(): HTMLElement {
    const row = document.createElement('div');
    row.className = 'row';
    row.innerHTML = '<label for="structure">Structure</label>';
    this.structure = document.createElement('select');
    Object.assign(this.structure, { id: 'structure', name: 'structure' });
    for (const o of STRUCTURE_OPTIONS) this.structure.add(new Option(o.label, o.value));
    this.structure.addEventListener('input', () => this.switchTo(this.structure.value as Structure));
    row.append(this.structure);
    return row;
  }

  /** The drop zone of the woven mode's files (the page routes drops on it). */
  get draftDropZone(): HTMLElement {
    return this.woven.dropZone;
  }

  /** The mode on screen. */
  get structureMode(): Structure {
    return this.mode;
  }

  /** A fieldset of the panel by its name ("Fabric", "Stitches", "Guide bars", "Weave", "Warp and weft", "Yarn", "More yarns", "Rendering"), to add rows to. */
  section(title: string): HTMLFieldSetElement | undefined {
    return this.sections.get(title);
  }

  /** Rebuilds the yarn pickers with these groups (built-in, samples, photos), keeping their values. */
  setAppearances(groups: readonly AppearanceGroup[]): void {
    fillAppearanceOptions(this.el<HTMLSelectElement>('appearance'), groups);
    this.yarnList.setAppearances(groups);
  }

  /** What the last WIF draft or pattern image was, beside the weave (its warnings listed). */
  showDraft(info: Parameters<WovenDesigner['showDraft']>[0]): void {
    this.woven.showDraft(info);
  }

  /**
   * After a panel edit was applied: shows the values the spec resolved that the panel did not
   * set itself (the "auto" fuzz width and the tint of a newly picked yarn, a woven cloth's
   * automatic sett), and takes the typed texts as accepted.
   */
  reflectResolved(spec: FabricSpec): void {
    if (spec.kind !== this.mode) return; // a build of another mode that finished after a switch
    if (isWeftKnit(spec)) {
      this.chart.accept(spec.chart);
      this.chart.showNotice(spec);
      this.layout.accept(spec);
    } else if (spec.kind === 'warp-knit') {
      this.warp.accept(spec);
    } else {
      this.woven.accept(spec);
    }
    if (!this.appearancePicked) return;
    this.appearancePicked = false;
    const fuzz = RANGES.find((d) => d.id === 'fuzz-width') as RangeDef;
    this.reflectRange(fuzz, fuzz.get(spec));
    const tint = COLORS.find((d) => d.id === 'yarn-color') as ColorDef;
    this.el<HTMLInputElement>(tint.id).value = tint.get(spec);
    const base = this.bases[this.mode];
    if (base) {
      base.yarns[0].fuzzWidth = spec.yarns[0].fuzzWidth;
      base.yarns[0].color = spec.yarns[0].color;
    }
  }

  private reflectRange(d: RangeDef, v: number): void {
    const input = this.el<HTMLInputElement>(d.id);
    if (d.typedMax) {
      // the number field shows any size; the slider stops at its end.
      this.el<HTMLInputElement>(`${d.id}-number`).value = String(v);
    } else {
      // a spec from a URL may lie outside the slider's usual range: widen it rather than clamp.
      if (v > Number(input.max)) input.max = String(v);
      if (v < Number(input.min)) input.min = String(v);
    }
    input.value = String(v);
    this.el<HTMLOutputElement>(`${d.id}-value`).textContent = rangeText(d, v);
  }

  private rangeValue(d: RangeDef): number {
    if (d.typedMax) {
      const v = this.el<HTMLInputElement>(`${d.id}-number`).valueAsNumber;
      if (Number.isFinite(v)) return v;
    }
    return Number(this.el<HTMLInputElement>(d.id).value);
  }

  private el<T extends HTMLElement>(id: string): T {
    return this.root.querySelector(`#${id}`) as T;
  }

  /**
   * Writes `spec` into the controls and switches to its mode; later edits start from it. A
   * chart, stripes, blocks, chain, weave or yarn-order text the user is still fixing (its spec
   * was rejected) is kept when `spec` only brings back the last accepted value. The modes left
   * keep their edits.
   */
  reflect(spec: FabricSpec): void {
    if (spec.kind !== this.mode) {
      this.keepCurrent();
      this.setMode(spec.kind);
    }
    if (isWeftKnit(spec)) {
      this.bases['weft-knit'] = structuredClone(spec);
      this.loopFollowsCore = isDefaultLoop(spec);
      this.reflectCommon(spec);
      this.chart.reflect(spec.chart);
      this.chart.showNotice(spec);
      this.layout.reflect(spec);
    } else if (spec.kind === 'warp-knit') {
      const doc = warpDocument(spec);
      this.bases['warp-knit'] = doc;
      this.reflectCommon(spec);
      this.warp.reflect(doc);
    } else {
      const doc = wovenDocument(spec);
      this.bases.woven = doc;
      this.reflectCommon(spec);
      this.woven.reflect(doc, spec);
    }
  }

  /** Shows the controls every mode has (and, for a weft knit, the loop sliders). */
  private reflectCommon(spec: CommonSpec): void {
    this.appearancePicked = false;
    for (const d of RANGES) {
      if (d.weftOnly && this.mode !== 'weft-knit') continue;
      const v = d.get(spec);
      // a base kept while a picked yarn's fuzz width was still "auto": it stays "auto"
      if (typeof v !== 'number') this.appearancePicked = true;
      else this.reflectRange(d, v);
    }
    for (const d of this.choiceDefs) {
      if (d.weftOnly && this.mode !== 'weft-knit') continue;
      const select = this.el<HTMLSelectElement>(d.id);
      const v = d.get(spec);
      if (![...select.options].some((o) => o.value === v)) select.add(new Option(v, v));
      select.value = v;
    }
    for (const d of COLORS) this.el<HTMLInputElement>(d.id).value = d.get(spec);
    this.yarnList.reflect(spec);
    this.syncYarns();
  }

  /** The panel's current state as a spec document of its mode. */
  read(): PanelSpec | null {
    const base = this.bases[this.mode];
    if (!base) return null;
    const doc = structuredClone(base);
    this.writeCommon(doc);
    if (this.mode === 'weft-knit') {
      this.chart.write(doc as WeftKnitSpec);
      this.layout.write(doc as WeftKnitSpec);
    } else if (this.mode === 'warp-knit') {
      this.warp.write(doc as WarpKnitDocument);
    } else {
      this.woven.write(doc as WovenDocument);
    }
    return doc;
  }

  private writeCommon(spec: CommonSpec): void {
    const weftKnit = this.mode === 'weft-knit';
    for (const d of RANGES) if (!d.weftOnly || weftKnit) d.set(spec, this.rangeValue(d));
    for (const d of this.choiceDefs) if (!d.weftOnly || weftKnit) d.set(spec, this.el<HTMLSelectElement>(d.id).value);
    for (const d of COLORS) d.set(spec, this.el<HTMLInputElement>(d.id).value);
    if (this.appearancePicked) {
      const yarn = spec.yarns[0] as unknown as { fuzzWidth: number | 'auto'; appearance: string; color: string };
      yarn.fuzzWidth = 'auto';
      if (!yarn.appearance.startsWith('builtin:')) yarn.color = '#ffffff';
    }
    this.yarnList.write(spec);
  }

  /**
   * The structure select: the mode left keeps its controls as its base; the other mode shows
   * its own (a first warp knit starts from the current size, yarns and rendering with the
   * default preset's bars; a first weft knit in jersey; a first woven cloth in plain weave).
   */
  private switchTo(kind: Structure): void {
    const now = this.read();
    if (!now || kind === this.mode) {
      this.structure.value = this.mode;
      return;
    }
    this.keepCurrent(now);
    this.setMode(kind);
    const base = this.bases[kind];
    if (base) {
      this.reflectCommon(base);
    } else if (kind === 'warp-knit') {
      const doc = firstWarp(now);
      this.bases['warp-knit'] = doc;
      this.reflectCommon(doc);
      this.warp.fillPreset(DEFAULT_WARP_PRESET);
    } else if (kind === 'weft-knit') {
      const spec = firstWeft(now);
      this.bases['weft-knit'] = spec;
      this.reflectCommon(spec);
      this.chart.reflect(spec.chart);
      this.layout.reflect(spec);
    } else {
      const doc = firstWoven(now);
      this.bases.woven = doc;
      this.reflectCommon(doc);
      this.woven.reflect(doc, resolvedWoven(doc));
    }
    this.emit();
  }

  /** The mode on screen keeps what its controls say now (to show again when switched back). */
  private keepCurrent(now: PanelSpec | null = this.read()): void {
    if (now) this.bases[now.kind] = now;
  }

  private setMode(kind: Structure): void {
    this.mode = kind;
    this.showMode();
  }

  /** The yarn list changed: the structure editors of the mode on screen list its yarns. */
  private syncYarns(): void {
    if (this.mode === 'warp-knit') this.warp.syncYarns();
    else if (this.mode === 'woven') this.woven.syncYarns();
  }

  /** Each mode shows its own sections and rows. */
  private showMode(): void {
    this.structure.value = this.mode;
    const own = new Set(MODE_SECTIONS[this.mode]);
    for (const names of Object.values(MODE_SECTIONS)) for (const name of names) (this.sections.get(name) as HTMLElement).hidden = !own.has(name);
    const woven = this.mode === 'woven';
    for (const d of RANGES) {
      const row = this.el<HTMLElement>(d.id).closest('.row') as HTMLElement;
      if (d.weftOnly) row.hidden = this.mode !== 'weft-knit';
      if (d.wovenLabel) labelRange(row, d, woven);
    }
    for (const d of this.choiceDefs) if (d.weftOnly) (this.el<HTMLElement>(d.id).closest('.row') as HTMLElement).hidden = this.mode !== 'weft-knit';
    this.layout.element.hidden = this.mode !== 'weft-knit';
    this.root.dataset.structure = this.mode;
  }

  /**
   * The element a message about `path` (a spec's JSON path, a section, or "photo") goes after: the
   * row of the control it is about, else its section; null when that is not on screen.
   */
  messageAnchor(path: string): HTMLElement | null {
    const rowOf = (id: string): HTMLElement | null => (document.getElementById(id)?.closest('.row') as HTMLElement | null) ?? null;
    const YARN_KEYS: Record<string, string> = { coreDiameter: 'core-diameter', fuzzWidth: 'fuzz-width', model: 'yarn-model', appearance: 'appearance', color: 'yarn-color' };
    const first = /^yarns\[0\]\.(\w+)/.exec(path);
    const loop = /^loop\.(width|height|depth)/.exec(path);
    const render = /^render\.(view|lighting|fuzz)/.exec(path);
    const bar = /^bars\[(\d+)\]\.(\w+)/.exec(path);
    const barRow = bar ? rowOf(`bar-${Number(bar[1]) + 1}-${bar[2]}`) : null;
    const anchor =
      path === 'photo' ? rowOf('photo-input')
      : /^chart/.test(path) ? (document.getElementById('chart-rows')?.parentElement ?? null)
      : /^(stripes|blocks)/.test(path) ? this.layout.element
      : first ? (YARN_KEYS[first[1]] ? rowOf(YARN_KEYS[first[1]]) : this.sections.get('Yarn'))
      : /^yarns/.test(path) ? this.sections.get('More yarns')
      : /^(wales|ends)$/.test(path) ? rowOf('wales')
      : /^(courses|picks)$/.test(path) ? rowOf('courses')
      : loop ? rowOf(`loop-${loop[1]}`)
      : path === 'replicate' || path === 'edges' ? rowOf(path)
      : render ? rowOf(render[1])
      : barRow ? barRow
      : /^(bars|beds|spacer|spline)/.test(path) ? this.sections.get('Guide bars')
      : /^weave/.test(path) && document.getElementById('weave-rows') ? (document.getElementById('weave-rows')?.parentElement ?? null)
      : /^(weave|regions)/.test(path) ? this.sections.get('Weave')
      : /^(warp|weft)/.test(path) ? this.sections.get('Warp and weft')
      : (this.sections.get(path as SectionName) ?? null);
    return anchor && anchor.offsetParent !== null ? anchor : null;
  }

  private rangeEdited(d: RangeDef): void {
    if (d.weftOnly) this.loopFollowsCore = false;
    if (d.id === 'core-diameter') this.followCore();
    this.emit();
  }

  /** A weft knit's loop sliders take the default loop of the thickest core, unless the user set them. */
  private followCore(): void {
    if (this.mode !== 'weft-knit' || !this.loopFollowsCore) return;
    const spec = this.read() as WeftKnitSpec | null;
    if (!spec) return;
    const loop = defaultWeftLoop(Math.max(...spec.yarns.map((y) => y.coreDiameter)));
    for (const d of RANGES) {
      if (!d.weftOnly) continue;
      const key = d.id.slice('loop-'.length) as keyof typeof loop;
      this.reflectRange(d, Number((Math.round(loop[key] / d.step) * d.step).toFixed(4)));
    }
  }

  private emit(): void {
    const spec = this.read();
    if (spec) this.onChange(spec);
  }
}

/** A weft knit whose loop is the one its thickest core gets by default (a spec with no `loop`), to the loop sliders' step. */
function isDefaultLoop(spec: WeftKnitSpec): boolean {
  const loop = defaultWeftLoop(Math.max(...spec.yarns.map((y) => y.coreDiameter)));
  const near = (a: number, b: number): boolean => Math.abs(a - b) <= 0.026;
  return near(spec.loop.width, loop.width) && near(spec.loop.height, loop.height) && near(spec.loop.depth, loop.depth);
}

/** The spec a woven document parses to (for the automatic sett it shows), or null. */
function resolvedWoven(doc: WovenDocument): WovenSpec | null {
  try {
    return parseSpec(doc, REGISTERED_APPEARANCES) as WovenSpec;
  } catch {
    return null;
  }
}
