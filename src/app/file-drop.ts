/**
 * Files dragged onto the page: a drop target on one element (highlighted while files are over
 * it; the first file dropped is handed on), and the rest of the page, where a drop must not make
 * the browser navigate away to the file — except that a WIF draft opens wherever it lands.
 */

export interface DropTargetHooks {
  /** files came over the element (on) or left it (off). */
  onDragState?(on: boolean): void;
  /** each dragover while files are over the element (e.g. to show which zone is under the pointer). */
  onOver?(e: DragEvent): void;
  onDrop(file: File, e: DragEvent): void;
}

const hasFiles = (e: DragEvent) => [...(e.dataTransfer?.types ?? [])].includes('Files');

export function installDropTarget(el: HTMLElement, hooks: DropTargetHooks): void {
  let depth = 0;
  const set = (on: boolean) => {
    el.classList.toggle('dropping', on);
    hooks.onDragState?.(on);
  };
  el.addEventListener('dragenter', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    if (depth++ === 0) set(true);
  });
  el.addEventListener('dragover', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy';
    hooks.onOver?.(e);
  });
  el.addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (depth === 0) set(false);
  });
  el.addEventListener('drop', (e) => {
    e.preventDefault(); // (the page's own handler sees defaultPrevented and leaves it)
    depth = 0;
    const file = e.dataTransfer?.files[0];
    try {
      if (file) hooks.onDrop(file, e);
    } finally {
      set(false);
    }
  });
}

/** Drops beside the targets: swallowed, or handed to `onFile` (which says whether it took the file). */
export function installPageDrop(onFile: (file: File) => boolean = () => false): void {
  window.addEventListener('dragover', (e) => e.preventDefault());
  window.addEventListener('drop', (e) => {
    if (e.defaultPrevented) return; // a drop target had it
    e.preventDefault();
    const file = e.dataTransfer?.files[0];
    if (file) onFile(file);
  });
}
