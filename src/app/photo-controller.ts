/**
 * Yarn photos in the page (issue 3 items 7, 8, 10): a dropped photo or a shipped sample is
 * analysed in the worker, its YarnAppearance registered, and the yarn on screen switched to it
 * with `fuzzWidth: "auto"` — the same core diameter, the photo's fuzz width, colour and twist
 * repeat (Fig. 3, Fig. 6d–f). With a scale (px per mm) the photo also sets the core diameter.
 * Bad input shows the pipeline's one sentence and leaves the fabric and its yarn as they were.
 *
 * Ids: `sample:<name>` for a shipped sample analysed with automatic settings, `photo:<hash>`
 * for anything else (the pipeline hashes what it found, so a re-analysis with other settings
 * is a new appearance and never shows another's cached textures).
 */
import type { YarnPhotoReport } from '../image/analyze-yarn-photo';
import { isKnownAppearance, registerAppearance, unregisterAppearance } from '../image/appearance-registry';
import { PhotoCancelledError, PhotoError } from '../image/photo-error';
import { SPEC_LIMITS, defaultSpec } from '../fabric/spec';
import { REGISTERED_APPEARANCES } from '../image/appearance-registry';
import type { FabricStats } from '../fabric/spec-types';
import type { FabricViewer } from '../render/fabric-viewer';
import type { RgbaImage, YarnAppearance } from '../yarn/appearance';
import type { FabricController } from './fabric-controller';
import { setPageState } from './page-state';
import { PhotoClient } from './photo-client';
import type { PhotoOptions } from './photo-protocol';

/** One entry of public/samples/samples.json (synthetic photos, labelled so). */
export interface SampleInfo {
  id: string;
  label: string;
  file: string;
  synthetic: boolean;
}

/** A photo file the designer is working on (a drop, a file input, a sample). */
export interface PhotoSource {
  key: string;
  blob: Blob;
  name: string;
  label: string;
  /** the sample's id when the photo is a shipped sample. */
  sampleId: string | null;
  /** the oriented photo's size and a small copy, once decoded. */
  width: number;
  height: number;
  preview: RgbaImage | null;
}

/** Times of one analysis, performance.now() ms, and the viewer's frame counter around it. */
export interface PhotoTimings {
  postedAt: number;
  resultAt: number;
  appliedAt: number | null;
  decodeMs: number | null;
  analyzeMs: number;
  framesAtPost: number;
  framesAtResult: number;
}

/** One analysis of a photo: what the photo panel shows. */
export interface PhotoView {
  id: string;
  label: string;
  source: PhotoSource;
  options: PhotoOptions;
  report: YarnPhotoReport;
  appearance: YarnAppearance;
  binarized: RgbaImage;
  tile: RgbaImage;
  timings: PhotoTimings;
}

export interface PhotoProgress {
  name: string;
  fraction: number;
  stage: string;
}

export interface PhotoHooks {
  /** analysis progress; null when no analysis is running. */
  onProgress?(progress: PhotoProgress | null): void;
  /** a photo or sample appearance was added or retired (pickers list them). */
  onAppearances?(): void;
  /**
   * the analysis about to go on the yarn (the panel can open before the first frame, so the
   * fabric is framed for the narrower canvas); after a failed rebuild, the one on screen.
   */
  onView?(view: PhotoView | null): void;
}

/** Analyses kept for the panel beyond the one on screen (their binarized images are the bulk). */
const VIEW_LIMIT = 12;

function isDefault(o: PhotoOptions): boolean {
  return o.threshold === undefined && o.angleDeg === undefined && o.crop === undefined;
}

function toBlob(input: unknown): Blob {
  if (input instanceof Blob) return input;
  if (input instanceof ArrayBuffer) return new Blob([input]);
  if (ArrayBuffer.isView(input)) return new Blob([new Uint8Array(input.buffer as ArrayBuffer, input.byteOffset, input.byteLength)]);
  throw new PhotoError('loadPhoto expects the photo as a Blob, an ArrayBuffer or a Uint8Array.');
}

export class PhotoController {
  private readonly client = new PhotoClient();
  private readonly views = new Map<string, PhotoView>();
  private samplesPromise: Promise<SampleInfo[]> | null = null;
  private readonly sampleLoads = new Map<string, Promise<PhotoView>>();
  private readonly sampleSources = new Map<string, PhotoSource>();
  private nextKey = 1;

  constructor(
    private readonly fabric: FabricController,
    private readonly viewer: FabricViewer,
    private readonly hooks: PhotoHooks = {},
  ) {}

  /** The shipped samples (public/samples/samples.json); empty when the list cannot be fetched. */
  samples(): Promise<SampleInfo[]> {
    this.samplesPromise ??= fetch(new URL('samples/samples.json', document.baseURI))
      .then((r) => (r.ok ? (r.json() as Promise<SampleInfo[]>) : []))
      .then((list) => (Array.isArray(list) ? list.filter((s) => typeof s?.id === 'string' && typeof s.file === 'string') : []))
      .catch(() => []);
    return this.samplesPromise;
  }

  /** The analysis behind an appearance id, when it came from a photo or sample this session. */
  viewFor(id: string): PhotoView | null {
    return this.views.get(id) ?? null;
  }

  /** Photo appearances of this session (not the unedited samples), newest last, for pickers. */
  photoAppearances(): Array<{ id: string; label: string }> {
    return [...this.views.values()].filter((v) => v.id.startsWith('photo:')).map((v) => ({ id: v.id, label: v.label }));
  }

  get busy(): boolean {
    return this.client.busy;
  }

  /** A dropped or chosen photo: analyse it and put it on the yarn; resolves after the first frame. */
  async loadPhoto(input: unknown, name = 'the photo', options: PhotoOptions = {}): Promise<YarnPhotoReport> {
    let blob: Blob;
    try {
      blob = toBlob(input);
    } catch (error) {
      throw this.report(error);
    }
    const source: PhotoSource = { key: `photo-${this.nextKey++}`, blob, name, label: name, sampleId: null, width: 0, height: 0, preview: null };
    return this.analyzeAndUse(source, options);
  }

  /** A shipped sample on the yarn. */
  async loadSample(id: string): Promise<YarnPhotoReport> {
    const view = await this.sampleView(id).catch((error: unknown) => {
      throw this.report(error);
    });
    await this.use(view);
    return view.report;
  }

  /** The same photo again with other settings (the photo panel's live preview). */
  reanalyze(view: PhotoView, options: PhotoOptions): Promise<YarnPhotoReport> {
    return this.analyzeAndUse(view.source, options);
  }

  /**
   * Registers the samples a spec names before it is parsed (a `?spec=` or load() naming
   * `sample:mohair`). Unknown sample names are left to the parser, which rejects them.
   */
  async ensureAppearances(ids: readonly string[]): Promise<void> {
    for (const id of ids) {
      if (isKnownAppearance(id) || !id.startsWith('sample:')) continue;
      const name = id.slice('sample:'.length);
      const info = (await this.samples()).find((s) => s.id === name);
      if (info) await this.sampleView(name);
    }
  }

  private sampleView(name: string): Promise<PhotoView> {
    const id = `sample:${name}`;
    const have = this.views.get(id);
    if (have && isKnownAppearance(id)) return Promise.resolve(have);
    let p = this.sampleLoads.get(name);
    if (!p) {
      p = this.fetchSample(name).then((source) => this.analyze(source, {}));
      this.sampleLoads.set(name, p);
      p.catch(() => undefined).finally(() => this.sampleLoads.delete(name));
    }
    return p;
  }

  private async fetchSample(name: string): Promise<PhotoSource> {
    const known = this.sampleSources.get(name);
    if (known) return known;
    const info = (await this.samples()).find((s) => s.id === name);
    if (!info) throw new PhotoError(`There is no sample yarn photo "${name}".`);
    let response: Response;
    try {
      response = await fetch(new URL(`samples/${info.file}`, document.baseURI));
    } catch {
      throw new PhotoError(`The sample photo ${info.file} could not be loaded (network error).`);
    }
    if (!response.ok) throw new PhotoError(`The sample photo ${info.file} could not be loaded (HTTP ${response.status}).`);
    const source: PhotoSource = {
      key: `sample-${name}`,
      blob: await response.blob(),
      name: info.file,
      label: info.label,
      sampleId: name,
      width: 0,
      height: 0,
      preview: null,
    };
    this.sampleSources.set(name, source);
    return source;
  }

  private async analyzeAndUse(source: PhotoSource, options: PhotoOptions): Promise<YarnPhotoReport> {
    let view: PhotoView;
    try {
      view = await this.analyze(source, options);
    } catch (error) {
      throw this.report(error);
    }
    await this.use(view);
    return view.report;
  }

  /** Runs the worker on `source`, registers the appearance and keeps the view. */
  private async analyze(source: PhotoSource, options: PhotoOptions): Promise<PhotoView> {
    setPageState('loading');
    const progress = (fraction: number, stage: string) => this.hooks.onProgress?.({ name: source.name, fraction, stage });
    progress(0, 'reading the photo');
    const framesAtPost = this.viewer.frames;
    let done;
    try {
      done = await this.client.analyze({
        key: source.key,
        blob: source.blob,
        name: source.name,
        options,
        onProgress: progress,
        onDecoded: (d) => {
          source.width = d.width;
          source.height = d.height;
          source.preview = d.preview;
        },
      });
    } catch (error) {
      // a newer run replaced this one: it reports its own progress
      if (!(error instanceof PhotoCancelledError)) this.hooks.onProgress?.(null);
      throw error;
    }
    const framesAtResult = this.viewer.frames;
    this.hooks.onProgress?.(null);
    const { result } = done;
    const sample = source.sampleId !== null && isDefault(options);
    const id = sample ? `sample:${source.sampleId}` : result.appearance.id;
    const edited = !isDefault(options);
    const label = sample ? source.label : `${source.sampleId ? source.label.replace(/ \(synthetic photo\)$/, '') : `Photo: ${source.name}`}${edited ? ' (adjusted)' : ''}`;
    const appearance: YarnAppearance = { ...result.appearance, id, label };
    registerAppearance(appearance);
    const view: PhotoView = {
      id,
      label,
      source,
      options: structuredClone(options),
      report: result.report,
      appearance,
      binarized: result.binarized,
      tile: result.tile,
      timings: {
        postedAt: done.postedAt,
        resultAt: done.receivedAt,
        appliedAt: null,
        decodeMs: done.decodeMs,
        analyzeMs: done.analyzeMs,
        framesAtPost,
        framesAtResult,
      },
    };
    this.views.delete(id);
    this.views.set(id, view);
    this.retire(source, id);
    this.hooks.onAppearances?.();
    return view;
  }

  /** Puts `view`'s appearance on the first yarn and rebuilds; resolves after the first frame. */
  private async use(view: PhotoView): Promise<FabricStats> {
    const current = this.fabric.current ?? defaultSpec(REGISTERED_APPEARANCES);
    const doc = structuredClone(current) as unknown as { yarns: Array<Record<string, unknown>> };
    const yarn = doc.yarns[0];
    yarn.appearance = view.id;
    yarn.fuzzWidth = 'auto';
    yarn.color = '#ffffff';
    const mm = view.report.coreDiameterMm;
    if (mm !== null && Number.isFinite(mm)) {
      const { min, max } = SPEC_LIMITS.coreDiameter;
      yarn.coreDiameter = Math.round(Math.min(max, Math.max(min, mm)) * 1000) / 1000;
    }
    this.hooks.onView?.(view);
    try {
      const stats = await this.fabric.load(doc);
      view.timings.appliedAt = performance.now();
      if (this.retire(view.source, view.id)) this.hooks.onAppearances?.();
      return stats;
    } catch (error) {
      this.hooks.onView?.(this.viewFor(this.fabric.current?.yarns[0]?.appearance ?? ''));
      throw error;
    }
  }

  /**
   * Drops analyses nobody can reach any more: earlier photo: appearances of the same photo (the
   * live preview makes one per threshold) and the oldest beyond VIEW_LIMIT, unless on screen.
   */
  private retire(source: PhotoSource, keep: string): boolean {
    const inUse = new Set((this.fabric.current?.yarns ?? []).map((y) => y.appearance));
    const before = this.views.size;
    const drop = (v: PhotoView) => {
      this.views.delete(v.id);
      if (v.id.startsWith('photo:')) unregisterAppearance(v.id);
    };
    for (const v of [...this.views.values()]) {
      if (v.id !== keep && v.source === source && v.id.startsWith('photo:') && !inUse.has(v.id)) drop(v);
    }
    const extra = [...this.views.values()].filter((v) => v.id !== keep && !inUse.has(v.id) && v.id.startsWith('photo:'));
    while (this.views.size > VIEW_LIMIT && extra.length > 0) drop(extra.shift() as PhotoView);
    return this.views.size !== before;
  }

  /** Shows a photo error's sentence (the fabric and its yarn stay) and returns it as an Error. */
  private report(error: unknown): Error {
    if (error instanceof PhotoCancelledError) return error;
    const message = error instanceof Error ? error.message.split('\n')[0] : String(error);
    this.fabric.reportError(message, error instanceof PhotoError ? error : new PhotoError(message));
    return new PhotoError(message);
  }
}
