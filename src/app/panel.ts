/**
 * The designer's side panel: plain DOM controls with labels and stable ids. Every `input`
 * event reads the whole panel into a spec and hands it to `onChange`; the caller coalesces to
 * one rebuild per animation frame. `reflect(spec)` writes a spec (e.g. from `?spec=`) back into
 * the controls. Picking another yarn sets its fuzz width to "auto" (the width its image shows,
 * Fig. 3) and, for a photo or sample yarn, the tint to white (the photo's own colour).
 */
import { CHART_PRESETS, CHART_PRESET_NAMES } from '../fabric/chart/chart-presets';
import type { ChartPreset } from '../fabric/chart/chart-presets';
import type { FabricSpec, LightingPreset, ViewName, YarnModel } from '../fabric/spec-types';

/** the stitch select's value for a chart that is not one of the presets (left as it is). */
const CUSTOM_CHART = 'custom';

interface RangeDef {
  id: string;
  label: string;
  unit: string;
  min: number;
  max: number;
  step: number;
  get(spec: FabricSpec): number;
  set(spec: FabricSpec, value: number): void;
}

interface ChoiceDef {
  id: string;
  label: string;
  options: readonly { value: string; label: string }[];
  get(spec: FabricSpec): string;
  set(spec: FabricSpec, value: string): void;
}

export interface AppearanceGroup {
  label: string;
  options: readonly { id: string; label: string }[];
}

interface ColorDef {
  id: string;
  label: string;
  get(spec: FabricSpec): string;
  set(spec: FabricSpec, value: string): void;
}

const RANGES: RangeDef[] = [
  { id: 'wales', label: 'Wales', unit: '', min: 1, max: 50, step: 1, get: (s) => s.wales, set: (s, v) => { s.wales = Math.round(v); } },
  { id: 'courses', label: 'Courses', unit: '', min: 1, max: 50, step: 1, get: (s) => s.courses, set: (s, v) => { s.courses = Math.round(v); } },
  { id: 'loop-width', label: 'Loop width', unit: 'mm', min: 0.5, max: 12, step: 0.05, get: (s) => s.loop.width, set: (s, v) => { s.loop.width = v; } },
  { id: 'loop-height', label: 'Loop height', unit: 'mm', min: 0.5, max: 12, step: 0.05, get: (s) => s.loop.height, set: (s, v) => { s.loop.height = v; } },
  { id: 'loop-depth', label: 'Loop depth', unit: 'mm', min: 0, max: 6, step: 0.05, get: (s) => s.loop.depth, set: (s, v) => { s.loop.depth = v; } },
  { id: 'core-diameter', label: 'Core diameter', unit: 'mm', min: 0.1, max: 4, step: 0.05, get: (s) => s.yarns[0].coreDiameter, set: (s, v) => { s.yarns[0].coreDiameter = v; } },
  { id: 'fuzz-width', label: 'Fuzz width', unit: 'mm', min: 0, max: 4, step: 0.01, get: (s) => s.yarns[0].fuzzWidth, set: (s, v) => { s.yarns[0].fuzzWidth = v; } },
];

const MODEL_OPTIONS: { value: YarnModel; label: string }[] = [
  { value: 'grooved-ribbon', label: 'Grooved ribbon' },
  { value: 'ribbon', label: 'Smooth ribbon' },
  { value: 'tube', label: 'Tube (core only)' },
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
    {
      id: 'stitch',
      label: 'Stitch',
      options: [...CHART_PRESET_NAMES.map((n) => ({ value: n as string, label: n })), { value: CUSTOM_CHART, label: 'custom chart' }],
      get: (s) => s.chart?.preset ?? CUSTOM_CHART,
      set: (s, v) => {
        if (v !== CUSTOM_CHART) s.chart = { preset: v, rows: [...CHART_PRESETS[v as ChartPreset]] };
      },
    },
    { id: 'yarn-model', label: 'Yarn model', options: MODEL_OPTIONS, get: (s) => s.yarns[0].model, set: (s, v) => { s.yarns[0].model = v as YarnModel; } },
    { id: 'appearance', label: 'Yarn', options: appearances.map((a) => ({ value: a.id, label: a.label })), get: (s) => s.yarns[0].appearance, set: (s, v) => { s.yarns[0].appearance = v; } },
    { id: 'lighting', label: 'Lighting', options: LIGHTING_OPTIONS, get: (s) => s.render.lighting, set: (s, v) => { s.render.lighting = v as LightingPreset; } },
    { id: 'view', label: 'View', options: VIEW_OPTIONS, get: (s) => s.render.view, set: (s, v) => { s.render.view = v as ViewName; } },
  ];
}

const COLORS: ColorDef[] = [
  { id: 'yarn-color', label: 'Yarn tint', get: (s) => s.yarns[0].color, set: (s, v) => { s.yarns[0].color = v; } },
  { id: 'background', label: 'Background', get: (s) => s.render.background, set: (s, v) => { s.render.background = v; } },
];

function formatNumber(v: number, step: number): string {
  return step >= 1 ? String(Math.round(v)) : String(Math.round(v * 100) / 100);
}

export class Panel {
  private base: FabricSpec | null = null;
  private readonly choiceDefs: ChoiceDef[];
  private readonly sections = new Map<string, HTMLFieldSetElement>();
  /** the yarn picker changed since the last applied spec: its fuzz width follows the new yarn. */
  private appearancePicked = false;

  constructor(
    private readonly root: HTMLElement,
    appearances: readonly { id: string; label: string }[],
    private readonly onChange: (spec: FabricSpec) => void,
  ) {
    this.choiceDefs = choices(appearances);
    this.render();
  }

  private render(): void {
    const frag = document.createDocumentFragment();
    const section = (title: string) => {
      const fs = document.createElement('fieldset');
      const legend = document.createElement('legend');
      legend.textContent = title;
      fs.append(legend);
      frag.append(fs);
      this.sections.set(title, fs);
      return fs;
    };
    const fabric = section('Fabric');
    const yarn = section('Yarn');
    const look = section('Rendering');
    for (const d of RANGES) {
      const parent = ['core-diameter', 'fuzz-width'].includes(d.id) ? yarn : fabric;
      const row = document.createElement('div');
      row.className = 'row';
      row.innerHTML = `<label for="${d.id}">${d.label}</label>`;
      const input = document.createElement('input');
      Object.assign(input, { type: 'range', id: d.id, name: d.id, min: String(d.min), max: String(d.max), step: String(d.step) });
      const out = document.createElement('output');
      out.id = `${d.id}-value`;
      out.htmlFor.add(d.id);
      input.addEventListener('input', () => {
        out.textContent = `${formatNumber(Number(input.value), d.step)}${d.unit ? ' ' + d.unit : ''}`;
        this.emit();
      });
      row.append(input, out);
      parent.append(row);
    }
    for (const d of this.choiceDefs) {
      const parent = d.id === 'stitch' ? fabric : d.id === 'yarn-model' || d.id === 'appearance' ? yarn : look;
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
      parent.append(row);
    }
    for (const d of COLORS) {
      const parent = d.id === 'yarn-color' ? yarn : look;
      const row = document.createElement('div');
      row.className = 'row';
      row.innerHTML = `<label for="${d.id}">${d.label}</label>`;
      const input = document.createElement('input');
      Object.assign(input, { type: 'color', id: d.id, name: d.id });
      input.addEventListener('input', () => this.emit());
      row.append(input);
      parent.append(row);
    }
    this.root.append(frag);
  }

  /** A fieldset of the panel by its legend ("Fabric", "Yarn", "Rendering"), to add rows to. */
  section(title: string): HTMLFieldSetElement | undefined {
    return this.sections.get(title);
  }

  /** Rebuilds the yarn picker with these groups (built-in, samples, photos), keeping its value. */
  setAppearances(groups: readonly AppearanceGroup[]): void {
    const select = this.el<HTMLSelectElement>('appearance');
    const value = select.value;
    select.replaceChildren();
    for (const g of groups) {
      if (g.options.length === 0) continue;
      const og = document.createElement('optgroup');
      og.label = g.label;
      for (const o of g.options) og.append(new Option(o.label, o.id));
      select.append(og);
    }
    if (value && ![...select.options].some((o) => o.value === value)) select.add(new Option(value, value));
    select.value = value;
  }

  /**
   * After a panel edit was applied: shows the values the spec resolved that the panel did not
   * set itself (the "auto" fuzz width and the tint of a newly picked yarn).
   */
  reflectResolved(spec: FabricSpec): void {
    if (!this.appearancePicked) return;
    this.appearancePicked = false;
    const fuzz = RANGES.find((d) => d.id === 'fuzz-width') as RangeDef;
    this.reflectRange(fuzz, fuzz.get(spec));
    const tint = COLORS.find((d) => d.id === 'yarn-color') as ColorDef;
    this.el<HTMLInputElement>(tint.id).value = tint.get(spec);
    if (this.base) {
      this.base.yarns[0].fuzzWidth = spec.yarns[0].fuzzWidth;
      this.base.yarns[0].color = spec.yarns[0].color;
    }
  }

  private reflectRange(d: RangeDef, v: number): void {
    const input = this.el<HTMLInputElement>(d.id);
    // a spec from a URL may lie outside the slider's usual range: widen it rather than clamp.
    if (v > Number(input.max)) input.max = String(v);
    if (v < Number(input.min)) input.min = String(v);
    input.value = String(v);
    this.el<HTMLOutputElement>(`${d.id}-value`).textContent = `${formatNumber(v, d.step)}${d.unit ? ' ' + d.unit : ''}`;
  }

  private el<T extends HTMLElement>(id: string): T {
    return this.root.querySelector(`#${id}`) as T;
  }

  /** Writes `spec` into the controls; later edits start from it. */
  reflect(spec: FabricSpec): void {
    this.base = structuredClone(spec);
    this.appearancePicked = false;
    for (const d of RANGES) this.reflectRange(d, d.get(spec));
    for (const d of this.choiceDefs) {
      const select = this.el<HTMLSelectElement>(d.id);
      const v = d.get(spec);
      if (![...select.options].some((o) => o.value === v)) select.add(new Option(v, v));
      select.value = v;
    }
    for (const d of COLORS) this.el<HTMLInputElement>(d.id).value = d.get(spec);
  }

  /** The panel's current state as a spec document. */
  read(): FabricSpec | null {
    if (!this.base) return null;
    const spec = structuredClone(this.base);
    for (const d of RANGES) d.set(spec, Number(this.el<HTMLInputElement>(d.id).value));
    for (const d of this.choiceDefs) d.set(spec, this.el<HTMLSelectElement>(d.id).value);
    for (const d of COLORS) d.set(spec, this.el<HTMLInputElement>(d.id).value);
    if (this.appearancePicked) {
      const yarn = spec.yarns[0] as unknown as { fuzzWidth: number | 'auto'; appearance: string; color: string };
      yarn.fuzzWidth = 'auto';
      if (!yarn.appearance.startsWith('builtin:')) yarn.color = '#ffffff';
    }
    return spec;
  }

  private emit(): void {
    const spec = this.read();
    if (spec) this.onChange(spec);
  }
}
