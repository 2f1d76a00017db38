/**
 * The designer's side panel: plain DOM controls with labels and stable ids. Every `input`
 * event reads the whole panel into a spec and hands it to `onChange`; the caller coalesces to
 * one rebuild per animation frame. `reflect(spec)` writes a spec (e.g. from `?spec=`) back into
 * the controls. Picking another yarn sets its fuzz width to "auto" (the width its image shows,
 * Fig. 3) and, for a photo or sample yarn, the tint to white (the photo's own colour).
 *
 * Sections: Fabric (structure, size, loop, replication), Stitches (preset + chart text,
 * ChartEditor), Guide bars (WarpDesigner), Yarn (the first yarn, "a"), More yarns (yarns b–d,
 * YarnListEditor, and the yarn layout: in turn, stripes or blocks, YarnLayoutEditor),
 * Rendering. Wales and courses have a slider for the usual sizes and a number field for typing
 * up to 1000. Text the user types (chart, stripes, blocks, chains) stays when the spec it makes
 * is rejected (TextDraft).
 *
 * Two modes (#structure): weft knit (Stitches, the loop sliders and the yarn layout) and warp
 * knit (Guide bars). Size, yarns and rendering are shared controls, but each mode keeps its
 * own values: switching away keeps the mode's controls as its base, switching back shows them
 * again (the mode-only editors stay in the page, hidden, with their text as typed). A spec
 * loaded by URL or the API switches to its mode.
 */
import { defaultSpec, parseSpec } from '../fabric/spec';
import { isWeftKnit, type CommonSpec, type FabricSpec, type LightingPreset, type ReplicateMode, type ViewName, type WeftKnitSpec, type YarnModel } from '../fabric/spec-types';
import { REGISTERED_APPEARANCES } from '../image/appearance-registry';
import { ChartEditor } from './chart-editor';
import { DEFAULT_WARP_PRESET, WarpDesigner, firstWarp, warpDocument, type WarpKnitDocument } from './warp-designer';
import { YarnLayoutEditor } from './yarn-layout-editor';
import { MODEL_OPTIONS, YarnListEditor, fillAppearanceOptions } from './yarn-list-editor';
import type { AppearanceGroup } from './yarn-list-editor';

export type { AppearanceGroup } from './yarn-list-editor';
export type { WarpKnitDocument } from './warp-designer';

/** The families the panel edits. */
export type Structure = 'weft-knit' | 'warp-knit';
/** What the panel hands to `onChange`: a weft-knit spec or a warp-knit spec document. */
export type PanelSpec = WeftKnitSpec | WarpKnitDocument;

type SectionName = 'Fabric' | 'Stitches' | 'Guide bars' | 'Yarn' | 'More yarns' | 'Rendering';

const STRUCTURE_OPTIONS: readonly { value: Structure; label: string }[] = [
  { value: 'weft-knit', label: 'Weft knit' },
  { value: 'warp-knit', label: 'Warp knit' },
];

interface RangeDef {
  id: string;
  section: SectionName;
  label: string;
  unit: string;
  min: number;
  max: number;
  step: number;
  /** a number field beside the slider takes values up to this (the slider keeps min–max). */
  typedMax?: number;
  /** a weft-knit control (the loop sliders), hidden in warp-knit mode. */
  weftOnly?: boolean;
  get(spec: CommonSpec): number;
  set(spec: CommonSpec, value: number): void;
}

interface ChoiceDef {
  id: string;
  section: SectionName;
  label: string;
  options: readonly { value: string; label: string }[];
  get(spec: CommonSpec): string;
  set(spec: CommonSpec, value: string): void;
}

interface ColorDef {
  id: string;
  section: SectionName;
  label: string;
  get(spec: CommonSpec): string;
  set(spec: CommonSpec, value: string): void;
}

/** The loop sliders are weft-knit controls (a warp knit's loop follows its yarns). */
const weft = (s: CommonSpec) => s as WeftKnitSpec;

const RANGES: RangeDef[] = [
  { id: 'wales', section: 'Fabric', label: 'Wales', unit: '', min: 1, max: 50, step: 1, typedMax: 1000, get: (s) => s.wales, set: (s, v) => { s.wales = Math.round(v); } },
  { id: 'courses', section: 'Fabric', label: 'Courses', unit: '', min: 1, max: 50, step: 1, typedMax: 1000, get: (s) => s.courses, set: (s, v) => { s.courses = Math.round(v); } },
  { id: 'loop-width', section: 'Fabric', label: 'Loop width', unit: 'mm', min: 0.5, max: 12, step: 0.05, weftOnly: true, get: (s) => weft(s).loop.width, set: (s, v) => { weft(s).loop.width = v; } },
  { id: 'loop-height', section: 'Fabric', label: 'Loop height', unit: 'mm', min: 0.5, max: 12, step: 0.05, weftOnly: true, get: (s) => weft(s).loop.height, set: (s, v) => { weft(s).loop.height = v; } },
  { id: 'loop-depth', section: 'Fabric', label: 'Loop depth', unit: 'mm', min: 0, max: 6, step: 0.05, weftOnly: true, get: (s) => weft(s).loop.depth, set: (s, v) => { weft(s).loop.depth = v; } },
  { id: 'core-diameter', section: 'Yarn', label: 'Core diameter', unit: 'mm', min: 0.1, max: 4, step: 0.05, get: (s) => s.yarns[0].coreDiameter, set: (s, v) => { s.yarns[0].coreDiameter = v; } },
  { id: 'fuzz-width', section: 'Yarn', label: 'Fuzz width', unit: 'mm', min: 0, max: 4, step: 0.01, get: (s) => s.yarns[0].fuzzWidth, set: (s, v) => { s.yarns[0].fuzzWidth = v; } },
];

const REPLICATE_OPTIONS: { value: ReplicateMode; label: string }[] = [
  { value: 'auto', label: 'Auto (over 500 loops)' },
  { value: 'never', label: 'Never' },
  { value: 'always', label: 'Always' },
];
const LIGHTING_OPTIONS: { value: LightingPreset; label: string }[] = [
  { value: 'vsm', label: 'Soft shadows (VSM)' },
  { value: 'directional', label: 'Ambient + directional' },
  { value: 'ambient', label: 'Ambient only' },
  { value: 'none', label: 'None (albedo)' },
];
const VIEW_OPTIONS: { value: ViewName; label: string }[] = [
  { value: 'front', label: 'Front' },
  { value: 'back', label: 'Back' },
  { value: 'side', label: 'Side' },
  { value: 'iso', label: 'Isometric' },
];

function choices(appearances: readonly { id: string; label: string }[]): ChoiceDef[] {
  return [
    { id: 'replicate', section: 'Fabric', label: 'Replication', options: REPLICATE_OPTIONS, get: (s) => s.replicate, set: (s, v) => { s.replicate = v as ReplicateMode; } },
    { id: 'yarn-model', section: 'Yarn', label: 'Yarn model', options: MODEL_OPTIONS, get: (s) => s.yarns[0].model, set: (s, v) => { s.yarns[0].model = v as YarnModel; } },
    { id: 'appearance', section: 'Yarn', label: 'Yarn', options: appearances.map((a) => ({ value: a.id, label: a.label })), get: (s) => s.yarns[0].appearance, set: (s, v) => { s.yarns[0].appearance = v; } },
    { id: 'lighting', section: 'Rendering', label: 'Lighting', options: LIGHTING_OPTIONS, get: (s) => s.render.lighting, set: (s, v) => { s.render.lighting = v as LightingPreset; } },
    { id: 'view', section: 'Rendering', label: 'View', options: VIEW_OPTIONS, get: (s) => s.render.view, set: (s, v) => { s.render.view = v as ViewName; } },
  ];
}

const COLORS: ColorDef[] = [
  { id: 'yarn-color', section: 'Yarn', label: 'Yarn tint', get: (s) => s.yarns[0].color, set: (s, v) => { s.yarns[0].color = v; } },
  { id: 'background', section: 'Rendering', label: 'Background', get: (s) => s.render.background, set: (s, v) => { s.render.background = v; } },
];

function formatNumber(v: number, step: number): string {
  return step >= 1 ? String(Math.round(v)) : String(Math.round(v * 100) / 100);
}

export class Panel {
  private mode: Structure = 'weft-knit';
  /** each mode's spec the controls start from: as last shown, or as left when switching away. */
  private weftBase: WeftKnitSpec | null = null;
  private warpBase: WarpKnitDocument | null = null;
  private readonly choiceDefs: ChoiceDef[];
  private readonly sections = new Map<string, HTMLFieldSetElement>();
  /** the yarn picker changed since the last applied spec: its fuzz width follows the new yarn. */
  private appearancePicked = false;
  private structure!: HTMLSelectElement;
  private chart!: ChartEditor;
  private warp!: WarpDesigner;
  private yarnList!: YarnListEditor;
  private layout!: YarnLayoutEditor;

  constructor(
    private readonly root: HTMLElement,
    appearances: readonly { id: string; label: string }[],
    private readonly onChange: (spec: PanelSpec) => void,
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
    section('Yarn', 'Yarn a');
    const more = section('More yarns');
    section('Rendering');
    const parentOf = (name: SectionName) => this.sections.get(name) as HTMLFieldSetElement;
    fabric.append(this.structureRow());
    for (const d of RANGES) parentOf(d.section).append(this.rangeRow(d));
    for (const d of this.choiceDefs) {
      const row = document.createElement('div');
      row.className = 'row';
      row.innerHTML = `<label for="${d.id}">${d.label}</label>`;
      const select = document.createElement('select');
      select.id = d.id;
      select.name = d.id;
      for (const o of d.options) select.add(new Option(o.label, o.value));
      select.addEventListener('input', () => {
        if (d.id === 'appearance') this.appearancePicked = true;
        this.emit();
      });
      row.append(select);
      parentOf(d.section).append(row);
    }
    for (const d of COLORS) {
      const row = document.createElement('div');
      row.className = 'row';
      row.innerHTML = `<label for="${d.id}">${d.label}</label>`;
      const input = document.createElement('input');
      Object.assign(input, { type: 'color', id: d.id, name: d.id });
      input.addEventListener('input', () => this.emit());
      row.append(input);
      parentOf(d.section).append(row);
    }
    this.chart = new ChartEditor(stitches, () => this.emit());
    this.warp = new WarpDesigner(bars, { yarnCount: () => this.yarnList.count(), onChange: () => this.emit() });
    this.yarnList = new YarnListEditor(more, groups, {
      first: () => ({
        model: this.el<HTMLSelectElement>('yarn-model').value as YarnModel,
        appearance: this.el<HTMLSelectElement>('appearance').value,
        coreDiameter: Number(this.el<HTMLInputElement>('core-diameter').value),
      }),
      onChange: () => {
        if (this.mode === 'warp-knit') this.warp.syncYarns();
        this.emit();
      },
      // only the mode on screen edits these yarns (the other mode keeps its own list)
      onRemoved: (index) => (this.mode === 'weft-knit' ? this.layout.yarnRemoved(index) : this.warp.yarnRemoved(index)),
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

  private rangeRow(d: RangeDef): HTMLElement {
    const row = document.createElement('div');
    row.className = d.typedMax ? 'row typed' : 'row';
    row.innerHTML = `<label for="${d.id}">${d.label}</label>`;
    const input = document.createElement('input');
    Object.assign(input, { type: 'range', id: d.id, name: d.id, min: String(d.min), max: String(d.max), step: String(d.step) });
    const out = document.createElement('output');
    out.id = `${d.id}-value`;
    out.htmlFor.add(d.id);
    const show = (v: number) => {
      out.textContent = `${formatNumber(v, d.step)}${d.unit ? ' ' + d.unit : ''}`;
    };
    row.append(input, out);
    if (!d.typedMax) {
      input.addEventListener('input', () => {
        show(Number(input.value));
        this.emit();
      });
      return row;
    }
    // the number field holds the value (the slider covers the usual sizes and stops at its end);
    // the output stays for assistive technology and scripts, hidden behind the field.
    const typed = document.createElement('input');
    Object.assign(typed, { type: 'number', id: `${d.id}-number`, name: `${d.id}-number`, min: String(d.min), max: String(d.typedMax), step: String(d.step), inputMode: 'numeric' });
    typed.setAttribute('aria-label', `${d.label} (up to ${d.typedMax})`);
    out.classList.add('visually-hidden');
    input.addEventListener('input', () => {
      typed.value = input.value;
      show(Number(input.value));
      this.emit();
    });
    typed.addEventListener('input', () => {
      const v = typed.valueAsNumber;
      if (!Number.isFinite(v)) return; // half-typed: wait for a number
      input.value = String(v);
      show(v);
      this.emit();
    });
    row.append(typed);
    return row;
  }

  /** A fieldset of the panel by its name ("Fabric", "Stitches", "Guide bars", "Yarn", "More yarns", "Rendering"), to add rows to. */
  section(title: string): HTMLFieldSetElement | undefined {
    return this.sections.get(title);
  }

  /** Rebuilds the yarn pickers with these groups (built-in, samples, photos), keeping their values. */
  setAppearances(groups: readonly AppearanceGroup[]): void {
    fillAppearanceOptions(this.el<HTMLSelectElement>('appearance'), groups);
    this.yarnList.setAppearances(groups);
  }

  /**
   * After a panel edit was applied: shows the values the spec resolved that the panel did not
   * set itself (the "auto" fuzz width and the tint of a newly picked yarn), and takes the typed
   * chart, stripes, blocks and bars as accepted.
   */
  reflectResolved(spec: FabricSpec): void {
    if (spec.kind !== this.mode) return; // a build of the other mode that finished after a switch
    if (isWeftKnit(spec)) {
      this.chart.accept(spec.chart);
      this.layout.accept(spec);
    } else {
      this.warp.accept(spec);
    }
    if (!this.appearancePicked) return;
    this.appearancePicked = false;
    const fuzz = RANGES.find((d) => d.id === 'fuzz-width') as RangeDef;
    this.reflectRange(fuzz, fuzz.get(spec));
    const tint = COLORS.find((d) => d.id === 'yarn-color') as ColorDef;
    this.el<HTMLInputElement>(tint.id).value = tint.get(spec);
    const base = this.mode === 'weft-knit' ? this.weftBase : this.warpBase;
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
    this.el<HTMLOutputElement>(`${d.id}-value`).textContent = `${formatNumber(v, d.step)}${d.unit ? ' ' + d.unit : ''}`;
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
   * chart, stripes, blocks or chain text the user is still fixing (its spec was rejected) is
   * kept when `spec` only brings back the last accepted value. The mode left keeps its edits.
   */
  reflect(spec: FabricSpec): void {
    if (spec.kind !== this.mode) {
      this.keepCurrent();
      this.setMode(spec.kind as Structure);
    }
    if (isWeftKnit(spec)) {
      this.weftBase = structuredClone(spec);
      this.reflectCommon(spec, true);
      this.chart.reflect(spec.chart);
      this.layout.reflect(spec);
    } else if (spec.kind === 'warp-knit') {
      this.warpBase = warpDocument(spec);
      this.reflectCommon(spec, false);
      this.warp.reflect(this.warpBase);
    }
  }

  /** Shows the controls every mode has (and, for a weft knit, the loop sliders). */
  private reflectCommon(spec: CommonSpec, weftKnit: boolean): void {
    this.appearancePicked = false;
    for (const d of RANGES) {
      if (d.weftOnly && !weftKnit) continue;
      const v = d.get(spec);
      // a base kept while a picked yarn's fuzz width was still "auto": it stays "auto"
      if (typeof v !== 'number') this.appearancePicked = true;
      else this.reflectRange(d, v);
    }
    for (const d of this.choiceDefs) {
      const select = this.el<HTMLSelectElement>(d.id);
      const v = d.get(spec);
      if (![...select.options].some((o) => o.value === v)) select.add(new Option(v, v));
      select.value = v;
    }
    for (const d of COLORS) this.el<HTMLInputElement>(d.id).value = d.get(spec);
    this.yarnList.reflect(spec);
    if (!weftKnit) this.warp.syncYarns();
  }

  /** The panel's current state as a spec document of its mode. */
  read(): PanelSpec | null {
    if (this.mode === 'weft-knit') {
      if (!this.weftBase) return null;
      const spec = structuredClone(this.weftBase);
      this.writeCommon(spec, true);
      this.chart.write(spec);
      this.layout.write(spec);
      return spec;
    }
    if (!this.warpBase) return null;
    const doc = structuredClone(this.warpBase);
    this.writeCommon(doc, false);
    this.warp.write(doc);
    return doc;
  }

  private writeCommon(spec: CommonSpec, weftKnit: boolean): void {
    for (const d of RANGES) if (!d.weftOnly || weftKnit) d.set(spec, this.rangeValue(d));
    for (const d of this.choiceDefs) d.set(spec, this.el<HTMLSelectElement>(d.id).value);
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
   * its own (a first warp knit starts from the weft knit's size, yarns and rendering with the
   * default preset's bars; a first weft knit from the warp knit's, in jersey).
   */
  private switchTo(kind: Structure): void {
    const now = this.read();
    if (!now || kind === this.mode) {
      this.structure.value = this.mode;
      return;
    }
    this.keepCurrent(now);
    this.setMode(kind);
    if (kind === 'warp-knit') {
      if (this.warpBase) {
        this.reflectCommon(this.warpBase, false);
      } else {
        this.warpBase = firstWarp(now);
        this.reflectCommon(this.warpBase, false);
        this.warp.fillPreset(DEFAULT_WARP_PRESET);
      }
    } else if (this.weftBase) {
      this.reflectCommon(this.weftBase, true);
    } else {
      const spec = firstWeft(now);
      this.weftBase = spec;
      this.reflectCommon(spec, true);
      this.chart.reflect(spec.chart);
      this.layout.reflect(spec);
    }
    this.emit();
  }

  /** The mode on screen keeps what its controls say now (to show again when switched back). */
  private keepCurrent(now: PanelSpec | null = this.read()): void {
    if (!now) return;
    if (now.kind === 'weft-knit') this.weftBase = now;
    else this.warpBase = now;
  }

  private setMode(kind: Structure): void {
    this.mode = kind;
    this.showMode();
  }

  /** Each mode shows its own sections and rows. */
  private showMode(): void {
    const warp = this.mode === 'warp-knit';
    this.structure.value = this.mode;
    (this.sections.get('Stitches') as HTMLElement).hidden = warp;
    (this.sections.get('Guide bars') as HTMLElement).hidden = !warp;
    for (const d of RANGES) if (d.weftOnly) (this.el<HTMLElement>(d.id).closest('.row') as HTMLElement).hidden = warp;
    this.layout.element.hidden = warp;
  }

  private emit(): void {
    const spec = this.read();
    if (spec) this.onChange(spec);
  }
}

/** A first weft knit from a warp knit's common keys: jersey, default loop (the parser's defaults). */
function firstWeft(from: CommonSpec): WeftKnitSpec {
  const { version, wales, courses, yarns, mesh, replicate, seed, render } = from;
  try {
    return parseSpec({ version, kind: 'weft-knit', wales, courses, yarns, mesh, replicate, seed, render }, REGISTERED_APPEARANCES) as WeftKnitSpec;
  } catch {
    return defaultSpec(REGISTERED_APPEARANCES) as WeftKnitSpec;
  }
}
