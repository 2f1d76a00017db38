/**
 * index.html: the designer page — side panel + canvas (+ the photo panel when the yarn comes
 * from a photo). Control changes rebuild live while dragging, coalesced to at most one rebuild
 * per animation frame. A yarn photo dropped on the canvas (or opened with #photo-input, or a
 * sample picked in the yarn list) is analysed in a worker and put on the first yarn. Large
 * fabrics are built in the build worker; #build-progress shows while one runs.
 *
 * Files dropped on the page go by type and place: a .wif draft opens as a woven cloth wherever
 * it lands; an image on the woven panel's drop zone, or on the right half of the canvas in the
 * woven mode (stage-drop.ts), is a pattern image; any other file on the canvas is a yarn photo
 * (the photo pipeline names what it cannot read), and elsewhere it is ignored.
 */
import { BUILTIN_YARNS } from '../image/procedural-yarn';
import { SpecError } from '../fabric/spec-error';
import type { FabricStats } from '../fabric/spec-types';
import { WifError } from '../fabric/woven/wif/wif-sections';
import { PatternError } from '../image/pattern-image';
import { PhotoError } from '../image/photo-error';
import { boot, showFirst } from './boot';
import { ProjectControls, photoAppearancesOf } from './project-controls';
import { BuildProgress } from './build-progress';
import { installDropTarget, installPageDrop } from './file-drop';
import { designerWords } from './designer-words';
import { Panel } from './panel';
import type { AppearanceGroup, PanelSpec } from './panel';
import { PhotoPanel } from './photo-panel';
import type { PhotoProgress } from './photo-controller';
import type { SampleInfo } from './photo-controller';
import { installStageDrop } from './stage-drop';
import { specFromUrl, urlForSpec } from './url-spec';
import { userMessage } from './page-state';
import { EXPORT_FORMATS, type ExportFormat } from './export-formats';
import { download } from './download';
import { isWifFile } from './woven-files';

const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const panelRoot = document.getElementById('controls') as HTMLElement;
const statsEl = document.getElementById('stats');
const stage = document.getElementById('stage') as HTMLElement;
const progressEl = document.getElementById('photo-progress');
const progressBar = progressEl?.querySelector('progress') ?? null;
const progressText = document.getElementById('photo-progress-text');
const buildProgress = new BuildProgress(document.getElementById('build-progress'));

let fromPanel = false;
let urlTimer = 0;
let samples: SampleInfo[] = [];

function showStats(stats: FabricStats | null): void {
  if (!statsEl || !stats) return;
  const what = stats.kind === 'woven' ? 'crossings' : 'loops';
  statsEl.textContent = `${stats.loops.toLocaleString('en-US')} ${what} · ${stats.vertices.toLocaleString('en-US')} vertices · ${stats.triangles.toLocaleString('en-US')} triangles · built in ${stats.buildMs} ms`;
}

function showProgress(p: PhotoProgress | null): void {
  photoPanel?.setBusy(p !== null);
  if (!progressEl) return;
  progressEl.hidden = p === null;
  if (!p) return;
  if (progressBar) progressBar.value = p.fraction;
  if (progressText) progressText.textContent = `${p.name}: ${p.stage}…`;
}

let panelReady: Panel | null = null;
let projectControls: ProjectControls | null = null;
const booted = boot(
  canvas,
  {
    onSpec(spec, live) {
      projectControls?.shown(spec, live);
      // a live edit whose build finished later in the worker also came from the panel
      if (!fromPanel && !live) panel.reflect(spec);
      else panel.reflectResolved(spec);
      photoPanel.show(photos.viewFor(spec.yarns[0].appearance));
      showStats(controller.stats());
      // keep the address bar shareable, but not on every frame of a drag.
      clearTimeout(urlTimer);
      urlTimer = window.setTimeout(() => {
        try {
          history.replaceState(null, '', urlForSpec(spec));
        } catch {
          // an address longer than the browser takes (a huge pattern): the bar keeps the last one
        }
      }, 400);
    },
    onBuildProgress: (fraction) => buildProgress.set(fraction),
    onMessage: (message, cause) => showPanelMessage(message, cause),
  },
  {
    onProgress: showProgress,
    onAppearances: () => updatePicker(),
    onView: (view) => photoPanel.show(view),
  },
  { onDraft: (info) => panel.showDraft(info) },
  { firstLoad: false },
);
const { controller, viewer, photos, drafts } = booted;
// the page opens on the address's design, else the autosaved one (with its photo yarns), else the sample
void ProjectControls.firstDesign(specFromUrl()).then((first) => showFirst(controller, first).catch(() => undefined));

// the file readers show their errors in #message (the fabric stays): nothing to catch here
const openWif = (file: File) => void drafts.loadWif(file, file.name).catch(() => undefined);
const openPattern = (file: File) => void drafts.loadPattern(file, file.name).catch(() => undefined);

let pending: PanelSpec | null = null;
let scheduled = 0;
const builtins = Object.entries(BUILTIN_YARNS).map(([id, y]) => ({ id, label: y.label }));
const panel = new Panel(
  panelRoot,
  builtins,
  (spec) => {
    pending = spec;
    if (scheduled) return;
    scheduled = requestAnimationFrame(() => {
      scheduled = 0;
      const next = pending;
      pending = null;
      if (!next) return;
      fromPanel = true;
      try {
        controller.applyLive(next);
      } finally {
        fromPanel = false;
      }
    });
  },
  { onWifFile: openWif, onPatternFile: openPattern, onInvalid: (message) => controller.reportError(message, { place: 'Warp and weft' }) },
);
panelReady = panel;

/**
 * A message in the panel (issue 12, item 5): in its own line under the control it is about (a
 * spec error by its JSON path; a photo's under the photo row; a draft's or pattern's under the
 * weave), never over other controls, and a spec error in the designer's words (designer-words.ts;
 * the page API's rejection keeps the path). With no control to name, it goes under the buttons.
 */
function showPanelMessage(message: string | null, cause?: unknown): void {
  // (also called while boot() loads the first spec, before the panel exists)
  const messageEl = document.getElementById('message') as HTMLElement;
  const messageHome = document.querySelector('#panel > .buttons') as HTMLElement;
  if (message === null) {
    messageEl.hidden = true;
    messageEl.textContent = '';
    return;
  }
  const error = cause instanceof Error && !(cause instanceof SpecError) && cause.cause !== undefined ? cause.cause : cause;
  const path =
    error instanceof SpecError ? error.path
    : error instanceof PhotoError ? 'photo'
    : error instanceof WifError || error instanceof PatternError ? 'Weave'
    : typeof error === 'object' && error !== null && 'place' in error ? String((error as { place: unknown }).place)
    : '';
  messageEl.textContent = error instanceof SpecError ? designerWords(message) : message;
  (panelReady?.messageAnchor(path) ?? messageHome).after(messageEl);
  messageEl.hidden = false;
  messageEl.scrollIntoView({ block: 'nearest' });
}

function updatePicker(): void {
  const groups: AppearanceGroup[] = [
    { label: 'Built-in yarns', options: builtins },
    { label: 'Sample photos (synthetic)', options: samples.map((s) => ({ id: `sample:${s.id}`, label: s.label })) },
    { label: 'Your photos', options: photos.photoAppearances() },
  ];
  panel.setAppearances(groups);
}

// the photo row in the Yarn section: open a file, or bring the photo panel back
const photoRow = document.createElement('div');
photoRow.className = 'row photo-open';
photoRow.innerHTML =
  '<span class="label">Photo</span>' +
  // (the two buttons wrap rather than push the section past the panel)
  '<span class="photo-buttons"><label class="button" for="photo-input">Open photo…</label>' +
  '<button type="button" id="photo-panel-show" hidden title="Show the photo panel">Details</button></span>' +
  '<input type="file" id="photo-input" class="visually-hidden" accept="image/jpeg,image/png,image/webp" />';
const photoHint = document.createElement('p');
photoHint.className = 'hint';
photoHint.textContent = '…or drop a JPEG, PNG or WebP photo of one yarn on the fabric.';
panel.section('Yarn')?.append(photoRow, photoHint);
const showButton = photoRow.querySelector('#photo-panel-show') as HTMLButtonElement;

const photoPanelRoot = document.getElementById('photo-panel') as HTMLElement;
const photoPanel = new PhotoPanel(photoPanelRoot, photos, (visible) => {
  document.body.classList.toggle('with-photo', visible);
  showButton.hidden = visible || photos.viewFor(controller.current?.yarns[0].appearance ?? '') === null;
  // the canvas changed width: frame the fabric again for its new aspect (unless the user moved the camera)
  viewer.fitToSize();
});
showButton.addEventListener('click', () => photoPanel.setVisible(true));

const openPhoto = (file: File) => void photos.loadPhoto(file, file.name).catch(() => undefined); // errors are shown in #message
const photoInput = photoRow.querySelector('#photo-input') as HTMLInputElement;
photoInput.addEventListener('change', () => {
  const file = photoInput.files?.[0];
  if (file) openPhoto(file);
  photoInput.value = ''; // choosing the same file again is a new request
});
installStageDrop(stage, document.getElementById('drop-hint'), {
  patternZone: () => panel.structureMode === 'woven',
  onFile(file, zone) {
    if (isWifFile(file)) openWif(file);
    else if (zone === 'pattern') openPattern(file);
    else openPhoto(file);
  },
});
installDropTarget(panel.draftDropZone, { onDrop: (file) => (isWifFile(file) ? openWif(file) : openPattern(file)) });
installPageDrop((file) => {
  if (!isWifFile(file)) return false;
  openWif(file);
  return true;
});

void photos.samples().then((list) => {
  samples = list;
  updatePicker();
});

document.getElementById('reset-view')?.addEventListener('click', () => viewer.resetView());
// (the form is never sent anywhere: Enter in a field must not reload the page)
document.getElementById('controls')?.addEventListener('submit', (e) => e.preventDefault());
installExportRow();

/** The export row under the buttons: a format, the image width (PNG only), Export. */
function installExportRow(): void {
  const row = document.getElementById('export-row') as HTMLElement;
  const format = document.getElementById('export-format') as HTMLSelectElement;
  const width = document.getElementById('export-width') as HTMLInputElement;
  const button = document.getElementById('export') as HTMLButtonElement;
  for (const f of EXPORT_FORMATS) format.append(new Option(f.label, f.format));
  const sync = () => (width.hidden = format.value !== 'png');
  format.addEventListener('change', sync);
  sync();
  button.addEventListener('click', async () => {
    const fabric = viewer.fabric;
    if (!fabric) return;
    button.disabled = true;
    button.textContent = 'Exporting…';
    const messageEl = document.getElementById('message') as HTMLElement;
    try {
      const { exportFabric } = await import('./export-fabric');
      download(await exportFabric(format.value as ExportFormat, fabric, viewer, Number(width.value)));
      if (messageEl.previousElementSibling === row) showPanelMessage(null); // an export's own message goes
    } catch (error) {
      showPanelMessage(userMessage(error));
      row.after(messageEl); // under the row it is about
    } finally {
      button.disabled = false;
      button.textContent = 'Export';
    }
  });
}
document.getElementById('copy-link')?.addEventListener('click', () => {
  const spec = controller.current;
  if (!spec) return;
  // a link carries the spec, not the maps of a photo of the user's: say so rather than send a link that fails
  const own = photoAppearancesOf(spec);
  if (own.length > 0) {
    const names = own.map((a) => `“${a.label.replace(/^Photo:\s*/, '')}”`).join(', ');
    showPanelMessage(`A link cannot carry your photo yarn ${names}; use Save… to keep the design in a project file, and send that instead.`);
    return;
  }
  void navigator.clipboard?.writeText(urlForSpec(spec));
});
const projectRow = document.getElementById('project-row') as HTMLElement;
projectControls = new ProjectControls(controller, projectRow, panelRoot, (message) => {
  showPanelMessage(message);
  if (message !== null) projectRow.after(document.getElementById('message') as HTMLElement);
});
if (controller.current) projectControls.shown(controller.current);
