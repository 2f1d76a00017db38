/**
 * The designer's woven mode (issue 10): the "Weave" section — open a WIF draft or a pattern
 * image (buttons, or a drop on the zone here or on the fabric), a note of what was loaded with a
 * WIF's warnings, then either one weave for the cloth (WeavePicker) or, for a pattern, a weave
 * and weft yarn per colour region (RegionList) — and the "Warp and weft" section: each system's
 * yarn order and sett, the weft's selvedge (ThreadsEditor). The panel fills a spec document with
 * the common keys (size = ends × picks, yarns, rendering); `write` adds the structure, `reflect`
 * shows a spec's structure.
 */
import type { WovenSpec } from '../fabric/spec-types';
import { RegionList } from './region-list';
import { ThreadsEditor } from './threads-editor';
import { WeavePicker } from './weave-picker';
import type { DraftInfo } from './woven-files';
import type { WovenDocument } from './woven-document';

export interface WovenDesignerHooks {
  yarnCount(): number;
  onChange(): void;
  /** a file chosen with "Open WIF…" or dropped on the zone: a WIF draft. */
  onWifFile(file: File): void;
  /** a pattern image chosen with "Open pattern…" or dropped on the zone. */
  onPatternFile(file: File): void;
  /** input no spec can have, said before it is built (a sett out of range): its one sentence. */
  onInvalid(message: string): void;
}

export class WovenDesigner {
  /** the drop zone for drafts and pattern images (the page routes drops on it here). */
  readonly dropZone = document.createElement('div');
  private readonly picker: WeavePicker;
  private readonly regions: RegionList;
  private readonly regionHead = document.createElement('div');
  private readonly note = document.createElement('div');
  private readonly warp: ThreadsEditor;
  private readonly weft: ThreadsEditor;
  /** what the note beside the weave tells of (null: no note). */
  private noteKind: DraftInfo['kind'] | null = null;

  constructor(weaveSection: HTMLElement, threadsSection: HTMLElement, private readonly hooks: WovenDesignerHooks) {
    this.dropZone.id = 'draft-drop';
    this.dropZone.className = 'draft-drop';
    this.dropZone.innerHTML =
      '<div class="draft-buttons">' +
      '<label class="button" for="wif-input">Open WIF…</label>' +
      '<input type="file" id="wif-input" class="visually-hidden" accept=".wif,.WIF" />' +
      '<label class="button" for="pattern-input">Open pattern…</label>' +
      '<input type="file" id="pattern-input" class="visually-hidden" accept="image/png,image/jpeg,image/webp" />' +
      '</div>' +
      '<p class="hint">…or drop a .wif draft or a pattern image here.</p>';
    this.fileInput('wif-input', (f) => this.hooks.onWifFile(f));
    this.fileInput('pattern-input', (f) => this.hooks.onPatternFile(f));
    this.note.id = 'draft-note';
    this.note.className = 'draft-note';
    this.note.hidden = true;
    this.note.setAttribute('aria-live', 'polite');

    this.picker = new WeavePicker(() => this.hooks.onChange());
    this.regionHead.className = 'region-head';
    const regionTitle = document.createElement('span');
    regionTitle.id = 'region-count';
    regionTitle.className = 'region-title';
    const single = document.createElement('button');
    Object.assign(single, { type: 'button', id: 'regions-clear', textContent: 'One weave', title: 'Drop the pattern: weave the whole cloth in the weave below' });
    single.addEventListener('click', () => {
      this.regions.clear();
      if (this.noteKind === 'pattern') this.hideDraft();
      this.showRegions();
      this.hooks.onChange();
    });
    this.regionHead.append(regionTitle, single);
    this.regions = new RegionList({ yarnCount: () => this.hooks.yarnCount(), onChange: () => this.hooks.onChange() });
    weaveSection.append(this.dropZone, this.note, this.regionHead, this.regions.element, this.picker.element);

    const invalid = (message: string) => this.hooks.onInvalid(message);
    this.warp = new ThreadsEditor(threadsSection, 'warp', () => this.hooks.onChange(), invalid);
    this.weft = new ThreadsEditor(threadsSection, 'weft', () => this.hooks.onChange(), invalid);
    const hint = document.createElement('p');
    hint.className = 'hint';
    hint.textContent = 'A yarn letter per thread, repeated across the cloth: "a a b" or "4a 2b". Sett: threads per cm.';
    threadsSection.append(hint);
    this.showRegions();
  }

  /** Shows a document's structure (`resolved`: the spec it parses to, for the automatic values). */
  reflect(doc: WovenDocument, resolved: WovenSpec | null): void {
    this.picker.reflect(doc.weave);
    this.regions.reflect(doc);
    this.warp.reflect(doc, resolved);
    this.weft.reflect(doc, resolved);
    this.showRegions();
    if (resolved) this.regions.showYarns(resolved.yarns);
  }

  /** A panel edit was applied: the typed texts are accepted, the automatic values shown. */
  accept(spec: WovenSpec): void {
    this.picker.accept(spec.weave);
    this.warp.accept(spec);
    this.weft.accept(spec);
    this.regions.showYarns(spec.yarns);
  }

  /** Puts the structure into `doc`, whose common keys and yarns are final (ends × picks = wales × courses). */
  write(doc: WovenDocument): void {
    doc.ends = doc.wales;
    doc.picks = doc.courses;
    doc.weave = this.picker.value();
    this.regions.write(doc);
    this.warp.write(doc, this.regions.active);
    this.weft.write(doc, this.regions.active);
  }

  /** What the last draft or pattern was (its WIF warnings listed); stays until the next one. */
  showDraft(info: DraftInfo): void {
    const head = document.createElement('p');
    head.className = 'draft-source';
    const what = info.kind === 'wif' ? 'Draft' : 'Pattern';
    const size = info.kind === 'wif' ? `${info.ends} ends × ${info.picks} picks` : `${info.ends} × ${info.picks} px`;
    head.append(`${what}: `);
    const name = document.createElement('b');
    name.textContent = info.name;
    head.append(name, ` · ${size}`);
    const close = document.createElement('button');
    Object.assign(close, { type: 'button', id: 'draft-note-close', className: 'icon', textContent: '×', title: 'Hide this note' });
    close.setAttribute('aria-label', 'Hide the note on the loaded file');
    close.addEventListener('click', () => this.hideDraft());
    const top = document.createElement('div');
    top.className = 'draft-head';
    top.append(head, close);
    this.note.replaceChildren(top);
    this.noteKind = info.kind;
    if (info.warnings.length > 0) {
      const list = document.createElement('ul');
      list.id = 'draft-warnings';
      list.className = 'draft-warnings';
      list.setAttribute('aria-label', `${info.warnings.length} warning${info.warnings.length === 1 ? '' : 's'} reading ${info.name}`);
      for (const w of info.warnings) {
        const li = document.createElement('li');
        li.textContent = w;
        list.append(li);
      }
      const title = document.createElement('p');
      title.className = 'draft-warnings-title';
      title.textContent = `${info.warnings.length} warning${info.warnings.length === 1 ? '' : 's'} (read anyway):`;
      this.note.append(title, list);
    }
    this.note.hidden = false;
  }

  private hideDraft(): void {
    this.note.hidden = true;
    this.note.replaceChildren();
    this.noteKind = null;
  }

  /** The yarn list changed: the region yarn selects list its yarns. */
  syncYarns(): void {
    this.regions.syncYarns();
  }

  /** Yarn `index` was removed from the list: its threads and regions take yarn a. */
  yarnRemoved(index: number): void {
    this.warp.yarnRemoved(index);
    this.weft.yarnRemoved(index);
    this.regions.yarnRemoved(index);
  }

  private showRegions(): void {
    const on = this.regions.active;
    this.regionHead.hidden = !on;
    this.picker.element.hidden = on;
    this.weft.orderRow.hidden = on;
    this.weft.selvedgeRow.hidden = on;
    const { ends, picks } = this.regions.size();
    const count = this.regions.count();
    const title = this.regionHead.querySelector('#region-count') as HTMLElement;
    title.textContent = on ? `${count} region${count === 1 ? '' : 's'}, ${ends}×${picks}` : '';
    title.title = on ? `The pattern: ${ends} ends × ${picks} picks, repeated over the cloth; each region woven by its own weft` : '';
  }

  private fileInput(id: string, onFile: (file: File) => void): void {
    const input = this.dropZone.querySelector(`#${id}`) as HTMLInputElement;
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      if (file) onFile(file);
      input.value = ''; // choosing the same file again is a new request
    });
  }
}
