/**
 * `window.yarnlab` (DESIGN.md "Page test API"): load(spec) resolves with the stats after the
 * first frame of that spec is rendered; stats() returns the stats of the fabric on screen.
 * The photo path (issue 3): loadPhoto(bytes | Blob, name) analyses a yarn photo in the worker,
 * puts it on the first yarn and resolves with the pipeline's report after the first frame;
 * bad input rejects with the one sentence also shown in #message (the fabric stays).
 * The woven files: loadWif(text | bytes | Blob, name) and loadPattern(bytes | Blob, name) put a
 * WIF draft or a pattern image on screen as a woven spec (woven-files.ts) and resolve with the
 * stats and what was read (a WIF's warnings, a pattern's regions); bad input rejects with the
 * sentence shown in #message (a WIF's names its section and line) and nothing is lost.
 */
import type { YarnPhotoReport } from '../image/analyze-yarn-photo';
import type { FabricSpec, FabricStats } from '../fabric/spec-types';
import type { FabricViewer } from '../render/fabric-viewer';
import type { FabricController } from './fabric-controller';
import type { PhotoController, PhotoTimings, SampleInfo } from './photo-controller';
import type { PhotoOptions } from './photo-protocol';
import type { DraftController, DraftResult } from './woven-files';

export interface YarnlabPageApi {
  load(spec: unknown): Promise<FabricStats>;
  stats(): FabricStats | null;
  /** the normalized spec on screen. */
  spec(): FabricSpec | null;
  /** GPU resources held by the renderer (tests check that rebuilds dispose what they replace). */
  renderInfo(): RenderInfo;
  /**
   * Analyses a yarn photo (JPEG, PNG or WebP bytes) and puts it on the first yarn; resolves
   * with the report after the first frame. A newer loadPhoto/loadSample cancels this one (it
   * rejects with "The photo analysis was cancelled.").
   */
  loadPhoto(photo: Blob | ArrayBuffer | ArrayBufferView, name?: string, options?: PhotoOptions): Promise<YarnPhotoReport>;
  /** Puts a shipped sample (public/samples/samples.json id: cotton, mohair, boucle) on the first yarn. */
  loadSample(id: string): Promise<YarnPhotoReport>;
  /** The shipped samples. */
  samples(): Promise<SampleInfo[]>;
  /** The photo behind the first yarn's appearance, when it came from a photo or sample this session. */
  photo(): PhotoInfo | null;
  /** A WIF draft (its text, bytes or a Blob) as the woven cloth on screen; resolves after the first frame. */
  loadWif(draft: Blob | ArrayBuffer | ArrayBufferView | string, name?: string): Promise<DraftResult>;
  /** A pattern image (PNG, JPEG or WebP) woven by segment filling, plain in every region; resolves after the first frame. */
  loadPattern(image: Blob | ArrayBuffer | ArrayBufferView, name?: string): Promise<DraftResult>;
  /**
   * A PNG data URL of the view at `width` × `height` pixels (default the canvas; one side given,
   * the other keeps its aspect), drawn in tiles of at most `tile` pixels a side when given (the
   * GPU's limit otherwise).
   */
  screenshot(options?: { width?: number; height?: number; tile?: number }): Promise<string>;
}

export interface PhotoInfo {
  appearance: string;
  label: string;
  name: string;
  options: PhotoOptions;
  report: YarnPhotoReport;
  timings: PhotoTimings;
}

export interface RenderInfo {
  geometries: number;
  textures: number;
  programs: number;
  frames: number;
  /** draw calls of the last frame (shadow pass, VSM blur and scene together). */
  drawCalls: number;
  /** triangles the last frame's main pass drew, every instance and the fuzz pass counted (the shadow pass not). */
  triangles: number;
  /** instanced meshes of the fabric (one instanced draw per tile patch and pass). */
  instancedMeshes: number;
  /** copies the instanced meshes draw, all together. */
  instances: number;
  /** bytes of the fabric's vertex attributes, index buffers and instance matrices. */
  geometryBytes: number;
  /** material types of the compiled programs that read per-instance matrices (MeshDepthMaterial: the shadow pass). */
  instancedPrograms: string[];
  /** texels a side of the VSM shadow map the last frame drew (0 without VSM): it follows the fabric's scale on screen. */
  shadowMapSize: number;
}

declare global {
  interface Window {
    yarnlab?: YarnlabPageApi;
  }
}

export function installPageApi(controller: FabricController, viewer: FabricViewer, photos: PhotoController, drafts: DraftController): YarnlabPageApi {
  const api: YarnlabPageApi = {
    load: (spec) => controller.load(spec),
    stats: () => controller.stats(),
    spec: () => (controller.current ? structuredClone(controller.current) : null),
    renderInfo: () => {
      const info = viewer.renderer.info;
      const geometry = viewer.geometryInfo();
      return {
        geometries: info.memory.geometries,
        textures: info.memory.textures,
        programs: info.programs?.length ?? 0,
        frames: viewer.frames,
        drawCalls: viewer.drawCalls,
        triangles: viewer.triangles,
        instancedMeshes: geometry.instancedMeshes,
        instances: geometry.instances,
        geometryBytes: geometry.bytes,
        instancedPrograms: viewer.instancedPrograms(),
        shadowMapSize: viewer.shadowMapSize,
      };
    },
    loadPhoto: (photo, name, options) => photos.loadPhoto(photo, name, options),
    loadSample: (id) => photos.loadSample(id),
    samples: () => photos.samples(),
    photo: () => {
      const id = controller.current?.yarns[0]?.appearance;
      const v = id ? photos.viewFor(id) : null;
      if (!v) return null;
      return structuredClone({ appearance: v.id, label: v.label, name: v.source.name, options: v.options, report: v.report, timings: v.timings });
    },
    loadWif: (draft, name) => drafts.loadWif(draft, name),
    loadPattern: (image, name) => drafts.loadPattern(image, name),
    screenshot: async (options = {}) => viewer.snapshot(options.width, options.height, options.tile ?? Infinity).dataUrl,
  };
  window.yarnlab = api;
  return api;
}
