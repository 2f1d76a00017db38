/**
 * Drops on the fabric (the canvas area): a yarn photo goes on the first yarn, as it always has.
 * In the woven mode the stage offers two zones while files are over it — the left half for a
 * yarn photo, the right half for a pattern image (woven by segment filling) — and highlights the
 * one under the pointer. Where a file goes is the page's to decide (designer.ts: a .wif draft
 * opens wherever it is dropped); this reports which zone it was dropped on.
 */
import { installDropTarget } from './file-drop';

export type StageZone = 'photo' | 'pattern';

export interface StageDropHooks {
  /** whether the stage offers the pattern zone now (the woven mode). */
  patternZone(): boolean;
  onFile(file: File, zone: StageZone): void;
}

export function installStageDrop(stage: HTMLElement, hint: HTMLElement | null, hooks: StageDropHooks): void {
  const zones = document.createElement('div');
  zones.id = 'drop-zones';
  zones.className = 'drop-zones';
  zones.hidden = true;
  zones.innerHTML =
    '<div class="drop-zone" data-zone="photo"><b>Yarn photo</b><span>a JPEG, PNG or WebP of one yarn, for yarn a</span></div>' +
    '<div class="drop-zone" data-zone="pattern"><b>Pattern image</b><span>a PNG or JPEG: a weft and weave per colour region</span></div>' +
    '<p class="drop-zones-note">A .wif draft opens wherever it is dropped.</p>';
  stage.append(zones);
  let split = false;
  const zoneAt = (e: DragEvent): StageZone => {
    if (!hooks.patternZone()) return 'photo';
    const box = stage.getBoundingClientRect();
    return e.clientX >= box.left + box.width / 2 ? 'pattern' : 'photo';
  };
  const mark = (zone: StageZone | null) => {
    for (const el of zones.querySelectorAll<HTMLElement>('.drop-zone')) el.classList.toggle('active', el.dataset.zone === zone);
  };
  installDropTarget(stage, {
    onDragState(on) {
      split = on && hooks.patternZone();
      if (hint) hint.hidden = !on || split;
      zones.hidden = !split;
      stage.classList.toggle('split', split);
      if (!on) mark(null);
    },
    onOver: (e) => mark(split ? zoneAt(e) : null),
    onDrop: (file, e) => hooks.onFile(file, zoneAt(e)),
  });
}
