/**
 * The designer's warp-knit mode (issue 9 item 11): the "Guide bars" section — a preset select
 * (WARP_KNIT_PRESETS, with its note and source), the bar rows (BarEditor) and the beds: one, or
 * two with the spacer between them. The panel fills a spec document with the common keys
 * (size, yarns, rendering); `write` adds the structure, `reflect` shows a spec's structure.
 * Editing the bars makes the select follow (the preset the bars spell, else "custom bars").
 *
 * A bar's `draw` and the top-level `beds` and `spacer` are written only when they differ from
 * their defaults (draw 0, one bed), so a fabric from default inputs is the shortest spec; a value
 * the parser refuses (a draw past 0.3, a chain without its back-bed lapping) is one sentence in
 * #message like any other error.
 */
import { parseSpec } from '../fabric/spec';
import type { CommonSpec, WarpKnitSpec } from '../fabric/spec-types';
import { WARP_KNIT_PRESETS, WARP_KNIT_PRESET_NAMES, type WarpKnitPreset, type WarpPreset, type WarpPresetBar } from '../fabric/warp-knit/presets';
import { REGISTERED_APPEARANCES } from '../image/appearance-registry';
import { BarEditor, canonicalChain, canonicalThreading, type BarValues } from './bar-editor';
import { YARN_LETTERS } from './yarn-letters';

/** the preset select's value for bars that are not one of the presets. */
export const CUSTOM_BARS = 'custom';
/** the bars a first switch to warp knit starts with. */
export const DEFAULT_WARP_PRESET: WarpKnitPreset = 'tricot';
/** distance between the two beds' faces of a spacer fabric, mm, until one is typed. */
const DEFAULT_SPACER = 4;

/** A guide bar as the panel writes it (the parser fills name, threading; `draw` only when set). */
export interface WarpBarDocument {
  name?: string;
  chain: string;
  threading?: string;
  yarn: string;
  twist: number;
  draw?: number;
}

/** A warp-knit spec document as the panel writes it: `loop` only when it is not the default. */
export interface WarpKnitDocument extends Omit<WarpKnitSpec, 'bars' | 'loop' | 'beds' | 'spline'> {
  bars: WarpBarDocument[];
  loop?: WarpKnitSpec['loop'];
  beds?: number;
  spacer?: number;
  spline?: WarpKnitSpec['spline'];
}

/** Presets may come to name a bar's twist or draw (powernet's elastane); read them when they do. */
type PresetBar = WarpPresetBar & { twist?: number; draw?: number };

/** The common keys of `spec` as the start of a warp knit (no bars yet). */
export function firstWarp(spec: CommonSpec): WarpKnitDocument {
  const { version, wales, courses, yarns, mesh, replicate, seed, render } = structuredClone(spec);
  return { version, kind: 'warp-knit', wales, courses, yarns, mesh, replicate, seed, render, bars: [] };
}

/**
 * A normalized warp knit as the panel's base. Its loop is dropped when it is the default for its
 * bars and yarns (the needle pitch the yarns need), so it follows the yarns once they are
 * edited; a loop the spec chose itself is kept.
 */
export function warpDocument(spec: WarpKnitSpec): WarpKnitDocument {
  const doc: WarpKnitDocument = structuredClone(spec);
  const loop = doc.loop;
  delete doc.loop;
  try {
    const again = parseSpec(doc, REGISTERED_APPEARANCES) as WarpKnitSpec;
    if (loop && (again.loop.width !== loop.width || again.loop.height !== loop.height)) doc.loop = loop;
  } catch {
    doc.loop = loop;
  }
  return doc;
}

function presetValues(name: WarpKnitPreset, yarnCount: number): BarValues[] {
  return (WARP_KNIT_PRESETS[name].bars as readonly PresetBar[]).map((b, i) => ({
    name: b.name,
    chain: b.chain,
    threading: b.threading,
    yarn: i % Math.max(1, yarnCount),
    twist: b.twist ?? 0,
    draw: b.draw ?? 0,
  }));
}

/** The preset whose bars lap and thread as these do (names, yarns, twist aside), or null. */
function presetOf(bars: readonly BarValues[]): WarpKnitPreset | null {
  const key = (list: readonly { chain: string; threading: string }[]) => list.map((b) => `${canonicalChain(b.chain)} ${canonicalThreading(b.threading)}`).join('\n');
  const text = key(bars);
  return WARP_KNIT_PRESET_NAMES.find((n) => key(WARP_KNIT_PRESETS[n].bars) === text) ?? null;
}

export interface WarpDesignerHooks {
  yarnCount(): number;
  onChange(): void;
}

export class WarpDesigner {
  private readonly preset = document.createElement('select');
  private readonly note = document.createElement('p');
  private readonly bars: BarEditor;
  private readonly beds = document.createElement('select');
  private readonly spacerRow = document.createElement('div');
  private readonly spacer = document.createElement('input');
  private spacerValue = DEFAULT_SPACER;

  constructor(parent: HTMLElement, private readonly hooks: WarpDesignerHooks) {
    const presetRow = document.createElement('div');
    presetRow.className = 'row';
    presetRow.innerHTML = '<label for="warp-preset">Preset</label>';
    Object.assign(this.preset, { id: 'warp-preset', name: 'warp-preset' });
    for (const n of WARP_KNIT_PRESET_NAMES) this.preset.add(new Option(n, n));
    this.preset.add(new Option('custom bars', CUSTOM_BARS));
    presetRow.append(this.preset);
    this.note.id = 'warp-preset-note';
    this.note.className = 'hint';
    this.preset.setAttribute('aria-describedby', this.note.id);
    parent.append(presetRow, this.note);

    this.bars = new BarEditor(parent, {
      yarnCount: () => this.hooks.yarnCount(),
      onChange: () => {
        this.follow();
        this.hooks.onChange();
      },
    });
    const hint = document.createElement('p');
    hint.className = 'hint';
    hint.textContent = 'Chain: "a-b" per course, the overlap from needle space a to b, "/" between courses, "//" ends the repeat; on two beds "a-b-c-d", the front bed\u2019s overlap a-b then the back bed\u2019s c-d. Threading: full, 1 in 1 out, or a pattern such as |.|. (| threaded, . empty).';

    const bedsRow = document.createElement('div');
    bedsRow.className = 'row';
    bedsRow.innerHTML = '<label for="beds">Beds</label>';
    Object.assign(this.beds, { id: 'beds', name: 'beds' });
    this.beds.add(new Option('1', '1'));
    this.beds.add(new Option('2 (spacer fabric)', '2'));
    bedsRow.append(this.beds);
    this.spacerRow.className = 'row number-row';
    this.spacerRow.innerHTML = '<label for="spacer">Spacer</label>';
    Object.assign(this.spacer, { type: 'number', id: 'spacer', name: 'spacer', min: '0.5', max: '50', step: '0.1', value: String(DEFAULT_SPACER) });
    this.spacer.title = 'Distance between the faces the two beds knit, mm (the spacer yarns run between them).';
    const unit = document.createElement('span');
    unit.className = 'unit';
    unit.textContent = 'mm';
    this.spacerRow.append(this.spacer, unit);
    parent.append(hint, bedsRow, this.spacerRow);

    this.preset.addEventListener('input', () => {
      const v = this.preset.value;
      if (v !== CUSTOM_BARS) this.fillPreset(v as WarpKnitPreset);
      else this.showNote();
      this.hooks.onChange();
    });
    this.beds.addEventListener('input', () => {
      this.showBeds();
      this.hooks.onChange();
    });
    this.spacer.addEventListener('input', () => {
      const v = this.spacer.valueAsNumber;
      if (!Number.isFinite(v)) return; // half-typed: wait for a number
      this.spacerValue = v;
      this.hooks.onChange();
    });
    this.showBeds();
  }

  /** Fills the bars with a preset's (yarns a, b, … in turn); typed bars are replaced. */
  fillPreset(name: WarpKnitPreset): void {
    this.bars.show(presetValues(name, this.hooks.yarnCount()), true);
    this.preset.value = name;
    const p: WarpPreset = WARP_KNIT_PRESETS[name];
    this.beds.value = String(p.beds ?? 1); // a double-bed preset's chains need two beds
    this.showBeds();
    this.showNote();
  }

  /** Shows a spec's (or the panel's own earlier) structure; drafts pending against it stay. */
  reflect(doc: WarpKnitDocument): void {
    this.bars.show(valuesOf(doc), false);
    this.follow();
    this.beds.value = doc.beds === 2 ? '2' : '1';
    if (typeof doc.spacer === 'number') {
      this.spacerValue = doc.spacer;
      this.spacer.value = String(doc.spacer);
    }
    this.showBeds();
  }

  /** A panel edit was applied: its bars are the accepted ones now. */
  accept(spec: WarpKnitSpec): void {
    this.bars.accept(valuesOf(spec));
  }

  /** Puts the bars, beds and spacer into `doc`, whose yarns are final (letters → their ids). */
  write(doc: WarpKnitDocument): void {
    doc.bars = this.bars.values().map((v) => {
      const threading = v.threading.trim();
      const bar: WarpBarDocument = {
        // blank name or threading: the parser's default (GBn, full)
        ...(v.name ? { name: v.name } : {}),
        chain: v.chain,
        ...(threading ? { threading } : {}),
        yarn: doc.yarns[v.yarn]?.id ?? YARN_LETTERS[v.yarn],
        twist: v.twist,
      };
      if (v.draw !== 0) bar.draw = v.draw;
      return bar;
    });
    delete doc.beds;
    delete doc.spacer;
    if (this.beds.value === '2') {
      doc.beds = 2;
      doc.spacer = this.spacerValue;
    }
  }

  /** The yarn list changed: the bars' yarn selects list its yarns. */
  syncYarns(): void {
    this.bars.syncYarns();
  }

  /** Yarn `index` was removed from the list: its bars take yarn a. */
  yarnRemoved(index: number): void {
    this.bars.yarnRemoved(index);
  }

  /** The select names the preset the bars spell. */
  private follow(): void {
    this.preset.value = presetOf(this.bars.values()) ?? CUSTOM_BARS;
    this.showNote();
  }

  private showNote(): void {
    const v = this.preset.value;
    if (v === CUSTOM_BARS) {
      this.note.textContent = 'Your own bars, front bar (GB1) first.';
      return;
    }
    const p = WARP_KNIT_PRESETS[v as WarpKnitPreset];
    // "reconstructed": the structure is the textbook's, the exact links are ours (presets.ts)
    const source = p.source === 'textbook' ? 'textbook (Spencer, Knitting Technology)' : 'reconstructed (links worked out here; check against a reference)';
    this.note.textContent = `${p.note}. Source: ${source}.`;
  }

  private showBeds(): void {
    this.spacerRow.hidden = this.beds.value !== '2';
  }
}

/** A spec's bars as the panel edits them; yarn ids become places in the yarn list. */
function valuesOf(doc: WarpKnitDocument | WarpKnitSpec): BarValues[] {
  return (doc.bars as readonly WarpBarDocument[]).map((b) => ({
    name: b.name ?? '',
    chain: b.chain,
    threading: b.threading ?? 'full',
    yarn: Math.max(0, doc.yarns.findIndex((y) => y.id === b.yarn)),
    twist: b.twist ?? 0,
    draw: b.draw ?? 0,
  }));
}
