/**
 * The panel's shared controls (every mode has them): size, the weft knit's loop sliders,
 * replication, the first yarn, rendering. Each is a definition — id, section, label, range or
 * options, and how it reads and writes a spec — and a row builder; the Panel puts the rows in
 * its sections and reads them all into a spec on every edit. Wales and courses (a woven cloth's
 * ends and picks) have a slider for the usual sizes and a number field for typing any size the
 * spec takes (SPEC_LIMITS.size: the limit shown is the limit enforced).
 */
import { SPEC_LIMITS } from '../fabric/spec-limits';
import type { CommonSpec, FuzzRendering, KnitEdges, LightingPreset, ReplicateMode, ViewName, WeftKnitSpec, YarnModel } from '../fabric/spec-types';
import { MODEL_OPTIONS } from './yarn-list-editor';

export type SectionName = 'Fabric' | 'Stitches' | 'Guide bars' | 'Weave' | 'Warp and weft' | 'Yarn' | 'More yarns' | 'Rendering';

export interface RangeDef {
  id: string;
  section: SectionName;
  label: string;
  /** the label of a woven cloth (ends, picks), where it differs. */
  wovenLabel?: string;
  unit: string;
  min: number;
  max: number;
  step: number;
  /** a number field beside the slider takes values up to this (the slider keeps min–max). */
  typedMax?: number;
  /** a weft-knit control (the loop sliders), hidden in the other modes. */
  weftOnly?: boolean;
  get(spec: CommonSpec): number;
  set(spec: CommonSpec, value: number): void;
}

export interface ChoiceDef {
  id: string;
  section: SectionName;
  label: string;
  /** weft knits only (hidden, neither read nor written, in the other modes). */
  weftOnly?: boolean;
  options: readonly { value: string; label: string }[];
  get(spec: CommonSpec): string;
  set(spec: CommonSpec, value: string): void;
}

export interface ColorDef {
  id: string;
  section: SectionName;
  label: string;
  get(spec: CommonSpec): string;
  set(spec: CommonSpec, value: string): void;
}

/** The loop sliders are weft-knit controls (a warp knit's loop follows its yarns). */
const weft = (s: CommonSpec) => s as WeftKnitSpec;

export const RANGES: RangeDef[] = [
  { id: 'wales', section: 'Fabric', label: 'Wales', wovenLabel: 'Ends', unit: '', min: 1, max: 50, step: 1, typedMax: SPEC_LIMITS.size.max, get: (s) => s.wales, set: (s, v) => { s.wales = Math.round(v); } },
  { id: 'courses', section: 'Fabric', label: 'Courses', wovenLabel: 'Picks', unit: '', min: 1, max: 50, step: 1, typedMax: SPEC_LIMITS.size.max, get: (s) => s.courses, set: (s, v) => { s.courses = Math.round(v); } },
  { id: 'loop-width', section: 'Fabric', label: 'Loop width', unit: 'mm', min: 0.5, max: 12, step: 0.05, weftOnly: true, get: (s) => weft(s).loop.width, set: (s, v) => { weft(s).loop.width = v; } },
  { id: 'loop-height', section: 'Fabric', label: 'Loop height', unit: 'mm', min: 0.5, max: 12, step: 0.05, weftOnly: true, get: (s) => weft(s).loop.height, set: (s, v) => { weft(s).loop.height = v; } },
  { id: 'loop-depth', section: 'Fabric', label: 'Loop depth', unit: 'mm', min: 0, max: 6, step: 0.05, weftOnly: true, get: (s) => weft(s).loop.depth, set: (s, v) => { weft(s).loop.depth = v; } },
  { id: 'core-diameter', section: 'Yarn', label: 'Core diameter', unit: 'mm', min: 0.1, max: 4, step: 0.05, get: (s) => s.yarns[0].coreDiameter, set: (s, v) => { s.yarns[0].coreDiameter = v; } },
  { id: 'fuzz-width', section: 'Yarn', label: 'Fuzz width', unit: 'mm', min: 0, max: 4, step: 0.01, get: (s) => s.yarns[0].fuzzWidth, set: (s, v) => { s.yarns[0].fuzzWidth = v; } },
];

const REPLICATE_OPTIONS: { value: ReplicateMode; label: string }[] = [
  { value: 'auto', label: 'Auto (> 500 loops)' },
  { value: 'never', label: 'Never' },
  { value: 'always', label: 'Always' },
];
const LIGHTING_OPTIONS: { value: LightingPreset; label: string }[] = [
  { value: 'vsm', label: 'Soft shadows (VSM)' },
  { value: 'directional', label: 'Ambient + directional' },
  { value: 'ambient', label: 'Ambient only' },
  { value: 'none', label: 'None (albedo)' },
];
const EDGE_OPTIONS: { value: KnitEdges; label: string }[] = [
  { value: 'selvedge', label: 'Selvedges, cast on' },
  { value: 'cut', label: 'Cut' },
];
const FUZZ_OPTIONS: { value: FuzzRendering; label: string }[] = [
  { value: 'soft', label: 'Soft halo' },
  { value: 'cutout', label: 'Cut-out (faster)' },
];
const VIEW_OPTIONS: { value: ViewName; label: string }[] = [
  { value: 'front', label: 'Front' },
  { value: 'back', label: 'Back' },
  { value: 'side', label: 'Side' },
  { value: 'iso', label: 'Isometric' },
];

export function choices(appearances: readonly { id: string; label: string }[]): ChoiceDef[] {
  return [
    { id: 'replicate', section: 'Fabric', label: 'Replication', options: REPLICATE_OPTIONS, get: (s) => s.replicate, set: (s, v) => { s.replicate = v as ReplicateMode; } },
    { id: 'edges', section: 'Fabric', label: 'Edges', options: EDGE_OPTIONS, weftOnly: true, get: (s) => weft(s).edges ?? 'selvedge', set: (s, v) => { weft(s).edges = v as KnitEdges; } },
    { id: 'yarn-model', section: 'Yarn', label: 'Yarn model', options: MODEL_OPTIONS, get: (s) => s.yarns[0].model, set: (s, v) => { s.yarns[0].model = v as YarnModel; } },
    { id: 'appearance', section: 'Yarn', label: 'Yarn', options: appearances.map((a) => ({ value: a.id, label: a.label })), get: (s) => s.yarns[0].appearance, set: (s, v) => { s.yarns[0].appearance = v; } },
    { id: 'lighting', section: 'Rendering', label: 'Lighting', options: LIGHTING_OPTIONS, get: (s) => s.render.lighting, set: (s, v) => { s.render.lighting = v as LightingPreset; } },
    { id: 'view', section: 'Rendering', label: 'View', options: VIEW_OPTIONS, get: (s) => s.render.view, set: (s, v) => { s.render.view = v as ViewName; } },
    { id: 'fuzz', section: 'Rendering', label: 'Fuzz', options: FUZZ_OPTIONS, get: (s) => s.render.fuzz, set: (s, v) => { s.render.fuzz = v as FuzzRendering; } },
  ];
}

export const COLORS: ColorDef[] = [
  { id: 'yarn-color', section: 'Yarn', label: 'Yarn tint', get: (s) => s.yarns[0].color, set: (s, v) => { s.yarns[0].color = v; } },
  { id: 'background', section: 'Rendering', label: 'Background', get: (s) => s.render.background, set: (s, v) => { s.render.background = v; } },
];

export function formatNumber(v: number, step: number): string {
  return step >= 1 ? String(Math.round(v)) : String(Math.round(v * 100) / 100);
}

/** The text of a range's output: the value and its unit. */
export function rangeText(d: RangeDef, v: number): string {
  return `${formatNumber(v, d.step)}${d.unit ? ' ' + d.unit : ''}`;
}

/** A slider row (with a number field when the range has `typedMax`); `onInput` after each change. */
export function rangeRow(d: RangeDef, onInput: () => void): HTMLElement {
  const row = document.createElement('div');
  row.className = d.typedMax ? 'row typed' : 'row';
  row.innerHTML = `<label for="${d.id}">${d.label}</label>`;
  const input = document.createElement('input');
  Object.assign(input, { type: 'range', id: d.id, name: d.id, min: String(d.min), max: String(d.max), step: String(d.step) });
  const out = document.createElement('output');
  out.id = `${d.id}-value`;
  out.htmlFor.add(d.id);
  const show = (v: number) => {
    out.textContent = rangeText(d, v);
  };
  row.append(input, out);
  if (!d.typedMax) {
    input.addEventListener('input', () => {
      show(Number(input.value));
      onInput();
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
    onInput();
  });
  typed.addEventListener('input', () => {
    const v = typed.valueAsNumber;
    if (!Number.isFinite(v)) return; // half-typed: wait for a number
    input.value = String(v);
    show(v);
    onInput();
  });
  row.append(typed);
  return row;
}

/** Names a range's row as the mode calls it (wales or ends, courses or picks). */
export function labelRange(row: HTMLElement, d: RangeDef, woven: boolean): void {
  const label = woven && d.wovenLabel ? d.wovenLabel : d.label;
  const el = row.querySelector('label');
  if (el) el.textContent = label;
  row.querySelector(`#${d.id}-number`)?.setAttribute('aria-label', `${label} (up to ${d.typedMax})`);
}

/** A select row. */
export function choiceRow(d: ChoiceDef, onInput: () => void): HTMLElement {
  const row = document.createElement('div');
  row.className = 'row';
  row.innerHTML = `<label for="${d.id}">${d.label}</label>`;
  const select = document.createElement('select');
  select.id = d.id;
  select.name = d.id;
  for (const o of d.options) select.add(new Option(o.label, o.value));
  select.addEventListener('input', onInput);
  row.append(select);
  return row;
}

/** A colour row. */
export function colorRow(d: ColorDef, onInput: () => void): HTMLElement {
  const row = document.createElement('div');
  row.className = 'row';
  row.innerHTML = `<label for="${d.id}">${d.label}</label>`;
  const input = document.createElement('input');
  Object.assign(input, { type: 'color', id: d.id, name: d.id });
  input.addEventListener('input', onInput);
  row.append(input);
  return row;
}
