/**
 * Getting a yarn photo into the page: drag and drop anywhere on the canvas area, or the file
 * input (`#photo-input`). Drops elsewhere on the page are swallowed so the browser does not
 * navigate away to the image.
 */
export function installPhotoDrop(stage: HTMLElement, hint: HTMLElement | null, input: HTMLInputElement | null, onFile: (file: File) => void): void {
  let depth = 0;
  const hasFiles = (e: DragEvent) => [...(e.dataTransfer?.types ?? [])].includes('Files');
  const setHint = (on: boolean) => {
    if (hint) hint.hidden = !on;
    stage.classList.toggle('dropping', on);
  };
  stage.addEventListener('dragenter', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    depth++;
    setHint(true);
  });
  stage.addEventListener('dragover', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy';
  });
  stage.addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (depth === 0) setHint(false);
  });
  stage.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    setHint(false);
    const file = e.dataTransfer?.files[0];
    if (file) onFile(file);
  });
  // a photo dropped beside the stage must not replace the page
  window.addEventListener('dragover', (e) => e.preventDefault());
  window.addEventListener('drop', (e) => e.preventDefault());
  input?.addEventListener('change', () => {
    const file = input.files?.[0];
    if (file) onFile(file);
    input.value = ''; // choosing the same file again is a new request
  });
}
