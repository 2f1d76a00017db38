/**
 * One thread system of a woven cloth — the warp or the weft — in the designer: its yarn order
 * (yarn-order.ts: "a a b", "4a 2b", repeated across the cloth), its sett (threads per cm; the
 * spec's spacing is 10 / sett mm) and, for the weft, the selvedge (one weft turning at the edges,
 * or each pick cut). Until the designer types a sett or picks a selvedge, the field shows what
 * the parser chose for these yarns ("auto") and the document leaves the key out, so it keeps
 * following the yarns; "Auto" gives a typed sett back to the yarns.
 */
import { SPEC_LIMITS } from '../fabric/spec-limits';
import type { WovenSpec } from '../fabric/spec-types';
import { TextDraft } from './text-draft-editor';
import type { WovenDocument } from './woven-document';
import { canonicalOrder, formatOrder, idsOfOrder, orderAfterRemoval, orderOfIds, parseOrder } from './yarn-order';

export type ThreadSide = 'warp' | 'weft';

const WORDS: Record<ThreadSide, { threads: string; per: string; title: string }> = {
  warp: { threads: 'ends', per: 'ends/cm', title: 'Warp' },
  weft: { threads: 'picks', per: 'picks/cm', title: 'Weft' },
};

const SELVEDGES: readonly { value: 'turn' | 'cut'; label: string }[] = [
  { value: 'turn', label: 'Turn (one weft)' },
  { value: 'cut', label: 'Cut (a weft per pick)' },
];

/** The setts a spec can have: its spacing limits (mm) as threads per cm. */
const SETT_RANGE = { min: 10 / SPEC_LIMITS.loopSize.max, max: 10 / SPEC_LIMITS.loopSize.min };

/** Threads per cm ↔ spacing in mm. */
export const settOf = (spacingMm: number): number => 10 / spacingMm;
export const spacingOf = (sett: number): number => Math.round((10 / sett) * 10_000) / 10_000;

function showNumber(v: number, digits = 1): string {
  const f = 10 ** digits;
  return String(Math.round(v * f) / f);
}

export class ThreadsEditor {
  /** the order row (hidden for the weft of a region pattern: the regions give the wefts). */
  readonly orderRow = document.createElement('div');
  private readonly order: TextDraft;
  private readonly sett = document.createElement('input');
  private readonly settNote = document.createElement('p');
  private readonly autoButton = document.createElement('button');
  private readonly autoTag = document.createElement('span');
  private readonly selvedge = document.createElement('select');
  /** the weft's selvedge row (hidden for a region pattern). */
  readonly selvedgeRow = document.createElement('div');
  /** the sett the designer typed (mm spacing), or null: the yarns decide. */
  private typedSpacing: number | null = null;
  private chosenSelvedge: 'turn' | 'cut' | null = null;
  /** the spacing of the cloth last built (shown while the sett is automatic). */
  private resolved: number | null = null;

  constructor(
    parent: HTMLElement,
    private readonly side: ThreadSide,
    private readonly onChange: () => void,
    /** a sett no spec can have: its one sentence (the cloth stays, the text too). */
    private readonly onInvalid: (message: string) => void = () => undefined,
  ) {
    const w = WORDS[side];
    const id = (what: string) => `${side}-${what}`;
    this.orderRow.className = 'row text-row';
    this.orderRow.innerHTML = `<label for="${id('yarns')}">${w.title} yarns</label>`;
    const input = document.createElement('input');
    Object.assign(input, { type: 'text', id: id('yarns'), name: id('yarns'), placeholder: side === 'warp' ? 'a a b' : 'b', spellcheck: false });
    input.title = `A yarn letter per ${side === 'warp' ? 'end, from the left' : 'pick, from the first'}, repeated across the cloth; "4a 2b" is four of a, two of b.`;
    input.setAttribute('autocapitalize', 'off');
    this.orderRow.append(input);
    this.order = new TextDraft(input, canonicalOrder);
    input.addEventListener('input', () => this.onChange());

    const settRow = document.createElement('div');
    settRow.className = 'row number-row sett-row';
    settRow.innerHTML = `<label for="${id('sett')}">${w.title} sett</label>`;
    Object.assign(this.sett, { type: 'number', id: id('sett'), name: id('sett'), min: String(SETT_RANGE.min), max: String(SETT_RANGE.max), step: 'any', inputMode: 'decimal' });
    this.sett.setAttribute('aria-describedby', id('sett-note'));
    const unit = document.createElement('span');
    unit.className = 'unit';
    unit.textContent = w.per;
    settRow.append(this.sett, unit);
    const note = document.createElement('div');
    note.className = 'sett-note';
    this.settNote.id = id('sett-note');
    this.settNote.className = 'hint';
    Object.assign(this.autoButton, { type: 'button', id: id('sett-auto'), textContent: 'Auto', title: `Let the yarns set the ${w.threads}' spacing again` });
    this.autoTag.className = 'auto-tag';
    this.autoTag.textContent = 'auto';
    this.autoTag.title = 'From the yarns\' diameters; type a sett to set it yourself.';
    note.append(this.settNote, this.autoTag, this.autoButton);
    parent.append(this.orderRow, settRow, note);
    this.sett.addEventListener('input', () => {
      const v = this.sett.valueAsNumber;
      if (!Number.isFinite(v)) return; // half-typed: wait for a number
      if (v < SETT_RANGE.min || v > SETT_RANGE.max) {
        // said in the designer's words (the parser would speak of warp.spacing in mm)
        this.onInvalid(`${w.title} sett must be ${SETT_RANGE.min}–${SETT_RANGE.max} ${w.threads} per cm (${SPEC_LIMITS.loopSize.max}–${SPEC_LIMITS.loopSize.min} mm apart), got ${v}.`);
        return;
      }
      this.typedSpacing = spacingOf(v);
      this.showSett();
      this.onChange();
    });
    this.autoButton.addEventListener('click', () => {
      this.typedSpacing = null;
      this.showSett();
      this.onChange();
    });

    if (side === 'weft') {
      this.selvedgeRow.className = 'row';
      this.selvedgeRow.innerHTML = `<label for="selvedge">Selvedge</label>`;
      Object.assign(this.selvedge, { id: 'selvedge', name: 'selvedge' });
      for (const s of SELVEDGES) this.selvedge.add(new Option(s.label, s.value));
      this.selvedge.title = 'Turn: one continuous weft turning back at the edges (a shuttle loom). Cut: each pick its own length of weft.';
      this.selvedgeRow.append(this.selvedge);
      parent.append(this.selvedgeRow);
      this.selvedge.addEventListener('input', () => {
        this.chosenSelvedge = this.selvedge.value as 'turn' | 'cut';
        this.onChange();
      });
    }
  }

  /** Shows a document's threads (`resolved`: the spec it parses to, for the automatic values). */
  reflect(doc: WovenDocument, resolved: WovenSpec | null): void {
    const ids = doc.yarns.map((y) => y.id);
    const t = doc[this.side] as { yarns?: string[]; spacing?: number; selvedge?: 'turn' | 'cut' };
    // a region pattern's wefts are not an order: the text keeps the order to weave without regions
    const yarns = t.yarns ?? (this.order.value.trim() === '' ? resolved?.[this.side].yarns.slice(0, 1) : undefined);
    if (yarns) this.order.show(formatOrder(orderOfIds(yarns, ids)));
    this.typedSpacing = t.spacing ?? null;
    this.chosenSelvedge = this.side === 'weft' ? t.selvedge ?? null : null;
    if (this.side === 'weft') this.selvedge.value = t.selvedge ?? resolved?.weft.selvedge ?? 'turn';
    if (resolved) this.accept(resolved);
    this.showSett(true); // another spec: its sett replaces what the field says, focused or not
  }

  /** A cloth was built from the panel: its automatic values show, its order is the accepted one. */
  accept(spec: WovenSpec): void {
    const threads = spec[this.side];
    this.resolved = threads.spacing;
    // (a region pattern's wefts are its regions' yarns: the weft order is not in use)
    if (this.side === 'warp' || !spec.regions) this.order.accept(formatOrder(orderOfIds(threads.yarns, spec.yarns.map((y) => y.id))));
    if (this.side === 'weft' && this.chosenSelvedge === null) this.selvedge.value = spec.weft.selvedge;
    this.showSett();
  }

  /** Puts the threads into `doc`, whose yarns are final (letters → their ids). */
  write(doc: WovenDocument, regions: boolean): void {
    const ids = doc.yarns.map((y) => y.id);
    const items = parseOrder(this.order.value);
    // an empty order: the parser's default (warp yarn a, weft yarn b)
    const yarns = items.length > 0 ? { yarns: idsOfOrder(items, ids) } : {};
    if (this.side === 'warp') {
      doc.warp = { ...yarns };
      if (this.typedSpacing !== null) doc.warp.spacing = this.typedSpacing;
      return;
    }
    // a region pattern's wefts are its regions' yarns, and they always turn
    doc.weft = regions ? {} : { ...yarns };
    if (this.typedSpacing !== null) doc.weft.spacing = this.typedSpacing;
    if (!regions && this.chosenSelvedge !== null) doc.weft.selvedge = this.chosenSelvedge;
  }

  /** Yarn `index` was removed from the list: its threads take yarn a, later letters move up. */
  yarnRemoved(index: number): void {
    const items = parseOrder(this.order.value);
    this.order.set(formatOrder(orderAfterRemoval(items, index)));
  }

  /** Shows the sett; a typed one stays as typed while the field has the focus, unless `replace`. */
  private showSett(replace = false): void {
    const spacing = this.typedSpacing ?? this.resolved;
    const auto = this.typedSpacing === null;
    if (spacing !== null && (auto || replace || document.activeElement !== this.sett)) this.sett.value = showNumber(settOf(spacing), 2);
    this.sett.classList.toggle('auto', auto);
    this.autoButton.hidden = auto;
    const w = WORDS[this.side];
    this.autoTag.hidden = !auto || spacing === null;
    if (spacing === null) {
      this.settNote.textContent = '';
      return;
    }
    const perInch = settOf(spacing) * 2.54;
    this.settNote.textContent = `${showNumber(spacing, 3)} mm · ${showNumber(perInch, perInch >= 10 ? 0 : 1)}/in`;
    this.settNote.title = `${w.title} ${w.threads} ${showNumber(spacing, 4)} mm apart, centre to centre (${showNumber(perInch, 1)} ${w.threads} per inch)${auto ? '; automatic: from the yarns\' diameters until a sett is typed' : ''}.`;
  }
}
