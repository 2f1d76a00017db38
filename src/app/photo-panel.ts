/**
 * The designer's photo panel (`#photo-panel`, issue 3): what the pipeline made of the yarn photo
 * on the first yarn — the binarized band (Fig. 2b), the repeat unit (Fig. 2c), the seven maps,
 * the core diameter (Eq. 1–4) — and the settings a designer can override: threshold T (with an
 * automatic reset), crop (drag a rectangle on the photo), yarn angle and scale (px per mm).
 * Every change re-analyses the same photo in the worker after a short pause (live preview);
 * a newer change cancels the run in flight.
 */
import type { YarnMaps, RgbaImage } from '../yarn/appearance';
import type { PhotoController, PhotoView } from './photo-controller';
import type { PhotoCrop, PhotoOptions } from './photo-protocol';

const MAP_NAMES: ReadonlyArray<keyof YarnMaps> = ['albedo', 'opacity', 'roughness', 'metalness', 'height', 'normal', 'ao'];
const MAP_LABELS: Record<keyof YarnMaps, string> = {
  albedo: 'Albedo',
  opacity: 'Opacity',
  roughness: 'Roughness',
  metalness: 'Metalness',
  height: 'Height',
  normal: 'Normal',
  ao: 'AO',
};
/** pause after the last slider move before re-analysing (ms). */
const PREVIEW_DEBOUNCE_MS = 160;
/** smallest crop the pipeline accepts, photo px. */
const MIN_CROP = 16;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

/** Paints an RgbaImage into a canvas of its own size; `opaque` ignores its alpha. */
export function paintImage(canvas: HTMLCanvasElement, img: RgbaImage, opaque = false): void {
  canvas.width = img.width;
  canvas.height = img.height;
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  let data = img.data;
  if (opaque) {
    data = new Uint8ClampedArray(img.data);
    for (let i = 3; i < data.length; i += 4) data[i] = 255;
  }
  ctx.putImageData(new ImageData(data as Uint8ClampedArray<ArrayBuffer>, img.width, img.height), 0, 0);
}

function fmt(x: number, digits: number): string {
  return x.toLocaleString('en-US', { minimumFractionDigits: digits, maximumFractionDigits: digits });
}

export class PhotoPanel {
  private view: PhotoView | null = null;
  /** the settings being previewed (may be ahead of `view` while the worker runs). */
  private options: PhotoOptions = {};
  private timer = 0;
  /** a re-analysis this panel asked for is still running. */
  private inflight = false;
  private runToken = 0;
  private drag: { x0: number; y0: number; x1: number; y1: number } | null = null;
  private readonly source = el('canvas', { id: 'photo-source', 'aria-label': 'The photo; drag a rectangle to crop' });
  private readonly threshold = el('input', { type: 'range', id: 'photo-threshold', name: 'photo-threshold', min: '0', max: '255', step: '1' });
  private readonly thresholdOut = el('output', { id: 'photo-threshold-value', for: 'photo-threshold' });
  private readonly thresholdAuto = el('button', { type: 'button', id: 'photo-threshold-auto', title: 'Use the automatic threshold (Otsu)' }, 'Auto');
  private readonly angle = el('input', { type: 'number', id: 'photo-angle', name: 'photo-angle', min: '-90', max: '90', step: '0.5' });
  private readonly angleAuto = el('button', { type: 'button', id: 'photo-angle-auto', title: 'Find the yarn axis automatically' }, 'Auto');
  private readonly pxPerMm = el('input', { type: 'number', id: 'photo-px-per-mm', name: 'photo-px-per-mm', min: '0', step: 'any', placeholder: 'px/mm' });
  private readonly cropReset = el('button', { type: 'button', id: 'photo-crop-reset', title: 'Let the pipeline crop to the yarn band' }, 'Auto crop');
  private readonly title = el('p', { id: 'photo-name', class: 'photo-name' });
  private readonly facts = el('dl', { id: 'photo-facts', class: 'facts' });
  private readonly binarized = el('canvas', { id: 'photo-binarized' });
  private readonly tile = el('canvas', { id: 'photo-tile' });
  private readonly maps = new Map<keyof YarnMaps, HTMLCanvasElement>();

  constructor(
    private readonly root: HTMLElement,
    private readonly photos: PhotoController,
    private readonly onVisibility: (visible: boolean) => void,
  ) {
    this.build();
  }

  private build(): void {
    const head = el('header', { class: 'photo-head' });
    const h2 = el('h2', {}, 'Yarn photo');
    const hide = el('button', { type: 'button', id: 'photo-panel-hide', class: 'icon', title: 'Hide the photo panel', 'aria-label': 'Hide the photo panel' }, '×');
    hide.addEventListener('click', () => this.setVisible(false));
    head.append(h2, hide);

    const photoFig = el('figure', { class: 'photo-figure' });
    const cap = el('figcaption');
    cap.append(el('span', {}, 'Drag on the photo to crop.'), this.cropReset);
    photoFig.append(this.source, cap);

    const settings = el('fieldset', { class: 'photo-settings' });
    settings.append(el('legend', {}, 'Settings'));
    const row = (id: string, label: string, ...rest: HTMLElement[]) => {
      const r = el('div', { class: 'row' });
      r.append(el('label', { for: id }, label), ...rest);
      settings.append(r);
    };
    row('photo-threshold', 'Threshold', this.threshold, this.thresholdOut, this.thresholdAuto);
    const angleBox = el('span', { class: 'with-unit' });
    angleBox.append(this.angle, el('span', { class: 'unit' }, '°'));
    row('photo-angle', 'Yarn angle', angleBox, this.angleAuto);
    const scaleBox = el('span', { class: 'with-unit' });
    scaleBox.append(this.pxPerMm, el('span', { class: 'unit' }, 'px/mm'));
    row('photo-px-per-mm', 'Scale', scaleBox);

    const results = el('section', { class: 'photo-results', 'aria-label': 'Analysis' });
    const fig = (canvas: HTMLCanvasElement, caption: string, cls = '') => {
      const f = el('figure', { class: cls });
      f.append(canvas, el('figcaption', {}, caption));
      return f;
    };
    const pair = el('div', { class: 'photo-pair' });
    pair.append(fig(this.tile, 'Repeat unit (tile)', 'checker'));
    pair.append(this.facts);
    const mapsBox = el('div', { id: 'photo-maps', class: 'maps' });
    for (const name of MAP_NAMES) {
      const c = el('canvas', { 'data-map': name, 'aria-label': `${MAP_LABELS[name]} map` });
      this.maps.set(name, c);
      mapsBox.append(fig(c, MAP_LABELS[name]));
    }
    results.append(fig(this.binarized, 'Binarized band (yarn white)', 'wide'), pair, mapsBox);
    this.root.append(head, this.title, photoFig, settings, results);

    this.threshold.addEventListener('input', () => {
      this.thresholdOut.textContent = this.threshold.value;
      this.change({ threshold: Number(this.threshold.value) });
    });
    this.thresholdAuto.addEventListener('click', () => this.change({ threshold: undefined }, 0));
    this.angle.addEventListener('change', () => {
      const v = Number(this.angle.value);
      if (this.angle.value.trim() !== '' && Number.isFinite(v)) this.change({ angleDeg: v }, 0);
    });
    this.angleAuto.addEventListener('click', () => this.change({ angleDeg: undefined }, 0));
    this.pxPerMm.addEventListener('change', () => {
      const v = Number(this.pxPerMm.value);
      this.change({ pxPerMm: this.pxPerMm.value.trim() !== '' && v > 0 ? v : undefined }, 0);
    });
    this.cropReset.addEventListener('click', () => this.change({ crop: undefined }, 0));
    this.source.addEventListener('pointerdown', (e) => this.cropStart(e));
    this.source.addEventListener('pointermove', (e) => this.cropMove(e));
    this.source.addEventListener('pointerup', (e) => this.cropEnd(e));
    this.source.addEventListener('pointercancel', () => {
      this.drag = null;
      this.drawSource();
    });
  }

  get visible(): boolean {
    return !this.root.hidden;
  }

  setVisible(visible: boolean): void {
    if (this.root.hidden === !visible) return;
    this.root.hidden = !visible;
    this.onVisibility(visible);
  }

  /** The photo behind the yarn on screen (null: the yarn is not from a photo; the panel hides). */
  show(view: PhotoView | null): void {
    const fresh = view !== null && view !== this.view;
    const otherPhoto = view !== null && view.source !== this.view?.source;
    this.view = view;
    if (!view) {
      this.setVisible(false);
      return;
    }
    // keep the designer's newer settings while their re-analysis is pending
    if (otherPhoto || (!this.timer && !this.inflight)) this.options = structuredClone(view.options);
    const o = this.options;
    const r = view.report;
    this.title.textContent = view.label;
    this.title.title = view.source.name;
    const t = o.threshold ?? r.threshold;
    this.threshold.value = String(t);
    this.thresholdOut.textContent = String(t);
    this.thresholdAuto.disabled = o.threshold === undefined;
    this.thresholdAuto.textContent = `Auto (${r.autoThreshold})`;
    if (document.activeElement !== this.angle) this.angle.value = String(Math.round((o.angleDeg ?? r.angleDeg) * 10) / 10);
    this.angleAuto.disabled = o.angleDeg === undefined;
    if (document.activeElement !== this.pxPerMm) this.pxPerMm.value = o.pxPerMm === undefined ? '' : String(o.pxPerMm);
    this.cropReset.disabled = o.crop === undefined;
    this.renderFacts(view);
    paintImage(this.binarized, view.binarized);
    paintImage(this.tile, view.tile);
    for (const name of MAP_NAMES) paintImage(this.maps.get(name) as HTMLCanvasElement, view.appearance.maps[name], true);
    this.drawSource();
    if (fresh) this.setVisible(true);
  }

  /** Marks the panel as waiting for a new analysis. */
  setBusy(busy: boolean): void {
    this.root.classList.toggle('updating', busy && this.view !== null);
  }

  private renderFacts(view: PhotoView): void {
    const r = view.report;
    const core = `${fmt(r.coreDiameterPx, 1)} px${r.coreDiameterMm !== null ? ` · ${fmt(r.coreDiameterMm, 2)} mm` : ''}`;
    const rows: Array<[string, string, string]> = [
      ['photo-core', 'Core diameter', core],
      ['photo-core-ratio', 'Core ratio X/N', fmt(r.coreRatio, 3)],
      ['photo-ac', 'A · C (Eq. 1–2)', `${fmt(r.opacityRatioA, 3)} · ${fmt(r.fuzzRatioC, 3)}`],
      ['photo-period', 'Repeat', `${fmt(r.periodPx, 1)} px${r.tilePeriods > 1 ? ` ×${r.tilePeriods}` : ''} (${fmt(r.periodStrength, 2)})`],
      ['photo-angle-value', 'Angle', `${fmt(r.angleDeg, 1)}°${r.angleAuto ? ' auto' : ''}`],
      ['photo-size', 'Photo', `${r.photoWidth}×${r.photoHeight}`],
      ['photo-map-size', 'Maps', `${r.width}×${r.height}`],
    ];
    this.facts.replaceChildren();
    for (const [id, k, v] of rows) this.facts.append(el('dt', {}, k), el('dd', { id }, v));
    // how far to trust it, and why (photo-quality.ts)
    this.facts.append(el('dt', {}, 'Quality'), el('dd', { id: 'photo-quality', class: `quality-${r.quality.verdict}` }, r.quality.verdict));
    if (r.quality.reasons.length > 0) {
      const list = el('ul', { id: 'photo-quality-reasons' });
      list.append(...r.quality.reasons.map((reason) => el('li', {}, reason)));
      this.facts.append(list);
    }
  }

  /** Records a settings change and re-analyses after `delay` ms (the latest change wins). */
  private change(patch: Partial<PhotoOptions>, delay = PREVIEW_DEBOUNCE_MS): void {
    const view = this.view;
    if (!view) return;
    const next: PhotoOptions = { ...this.options, ...patch };
    for (const k of Object.keys(next) as Array<keyof PhotoOptions>) if (next[k] === undefined) delete next[k];
    this.options = next;
    this.thresholdAuto.disabled = next.threshold === undefined;
    this.angleAuto.disabled = next.angleDeg === undefined;
    this.cropReset.disabled = next.crop === undefined;
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => {
      this.timer = 0;
      this.inflight = true;
      const token = ++this.runToken;
      this.setBusy(true);
      this.photos
        .reanalyze(view, structuredClone(this.options))
        .catch(() => undefined) // the sentence is in #message; the yarn on screen stays
        .finally(() => {
          if (token !== this.runToken) return; // a newer change took over
          this.inflight = false;
          if (!this.photos.busy) this.setBusy(false);
        });
    }, delay);
  }

  // --- crop rectangle on the photo -------------------------------------------------------

  /** photo px per preview px. */
  private scale(): number {
    const s = this.view?.source;
    return s?.preview && s.width > 0 ? s.width / s.preview.width : 1;
  }

  private toPreview(e: PointerEvent): { x: number; y: number } {
    const rect = this.source.getBoundingClientRect();
    const x = ((e.clientX - rect.left) / Math.max(1, rect.width)) * this.source.width;
    const y = ((e.clientY - rect.top) / Math.max(1, rect.height)) * this.source.height;
    return { x: Math.min(this.source.width, Math.max(0, x)), y: Math.min(this.source.height, Math.max(0, y)) };
  }

  private cropStart(e: PointerEvent): void {
    if (!this.view?.source.preview || e.button !== 0) return;
    const p = this.toPreview(e);
    this.drag = { x0: p.x, y0: p.y, x1: p.x, y1: p.y };
    this.source.setPointerCapture(e.pointerId);
    e.preventDefault();
  }

  private cropMove(e: PointerEvent): void {
    if (!this.drag) return;
    const p = this.toPreview(e);
    this.drag.x1 = p.x;
    this.drag.y1 = p.y;
    this.drawSource();
  }

  private cropEnd(e: PointerEvent): void {
    const d = this.drag;
    this.drag = null;
    if (!d || !this.view) return;
    this.source.releasePointerCapture(e.pointerId);
    const k = this.scale();
    const src = this.view.source;
    const x = Math.max(0, Math.round(Math.min(d.x0, d.x1) * k));
    const y = Math.max(0, Math.round(Math.min(d.y0, d.y1) * k));
    const crop: PhotoCrop = {
      x,
      y,
      width: Math.min(src.width - x, Math.round(Math.abs(d.x1 - d.x0) * k)),
      height: Math.min(src.height - y, Math.round(Math.abs(d.y1 - d.y0) * k)),
    };
    if (crop.width < MIN_CROP || crop.height < MIN_CROP) {
      this.drawSource(); // a click, not a drag
      return;
    }
    this.change({ crop }, 0);
    this.drawSource();
  }

  /** The photo, the analysed band (the tile's rectangle) and the crop. */
  private drawSource(): void {
    const view = this.view;
    const preview = view?.source.preview;
    if (!view || !preview) return;
    paintImage(this.source, preview);
    const ctx = this.source.getContext('2d');
    if (!ctx) return;
    const k = 1 / this.scale();
    const line = Math.max(1, preview.width / 260);
    const crop = this.drag
      ? { x: Math.min(this.drag.x0, this.drag.x1) / k, y: Math.min(this.drag.y0, this.drag.y1) / k, width: Math.abs(this.drag.x1 - this.drag.x0) / k, height: Math.abs(this.drag.y1 - this.drag.y0) / k }
      : (this.options.crop ?? null);
    if (crop) {
      // dim what the crop leaves out
      ctx.fillStyle = 'rgba(0, 0, 0, 0.45)';
      ctx.beginPath();
      ctx.rect(0, 0, preview.width, preview.height);
      ctx.rect(crop.x * k, crop.y * k, crop.width * k, crop.height * k);
      ctx.fill('evenodd');
      ctx.strokeStyle = '#ffffff';
      ctx.lineWidth = line;
      ctx.setLineDash([]);
      ctx.strokeRect(crop.x * k, crop.y * k, crop.width * k, crop.height * k);
    }
    if (this.drag) return;
    const r = view.report;
    // the analysed band's bounding box (dashed) and the tile's rotated rectangle (solid)
    ctx.strokeStyle = '#d9a45b';
    ctx.lineWidth = line;
    ctx.setLineDash([4 * line, 3 * line]);
    ctx.strokeRect(r.crop.x * k, r.crop.y * k, r.crop.width * k, r.crop.height * k);
    ctx.setLineDash([]);
    const b = r.band;
    const t = (b.angleDeg * Math.PI) / 180;
    const ux = Math.cos(t);
    const uy = -Math.sin(t);
    const corners = [
      [-1, -1],
      [1, -1],
      [1, 1],
      [-1, 1],
    ].map(([su, sv]) => {
      const u = (su * b.lengthPx) / 2;
      const v = (sv * b.heightPx) / 2;
      return [(b.centerX + u * ux - v * uy) * k, (b.centerY + u * uy + v * ux) * k];
    });
    ctx.lineWidth = 1.5 * line;
    ctx.beginPath();
    corners.forEach(([x, y], i) => (i === 0 ? ctx.moveTo(x, y) : ctx.lineTo(x, y)));
    ctx.closePath();
    ctx.stroke();
  }
}
