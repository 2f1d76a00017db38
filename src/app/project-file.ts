/**
 * A Yarnlab project (issue 13 item 6): one JSON file holding the design as it was — the FabricSpec
 * and the yarn appearances it uses that cannot be made again from their id (a photo of the
 * user's, `photo:<hash>`: its maps, exact, as gzipped RGBA; built-in and sample yarns are made
 * again from their id). The designer saves and opens it, and autosaves the same document.
 *
 *   { "format": "yarnlab-project", "version": 1, "savedAt": "…", "spec": { … },
 *     "appearances": [{ "id", "label", "coreRatio", "aspect", "meanColor", "maps": { "albedo": { "width", "height", "rgba": "<base64 gzip>" }, … } }] }
 *
 * Reading checks everything before anything is registered: a file from a newer version, a file
 * that is not a project, or a corrupt one (bad JSON, a missing key, maps of the wrong size) is one
 * sentence, and what is on screen stays.
 */
import type { FabricSpec } from '../fabric/spec-types';
import type { RgbaImage, YarnAppearance, YarnMaps } from '../yarn/appearance';

export const PROJECT_FORMAT = 'yarnlab-project';
export const PROJECT_VERSION = 1;
/** The largest project file opened (a few photos' maps at full size fit well under it). */
export const MAX_PROJECT_BYTES = 256 * 1024 * 1024;

const MAP_NAMES: readonly (keyof YarnMaps)[] = ['albedo', 'opacity', 'roughness', 'metalness', 'height', 'normal', 'ao'];

export class ProjectError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ProjectError';
  }
}

export interface Project {
  spec: FabricSpec;
  /** the appearances the spec needs that its ids cannot make again. */
  appearances: YarnAppearance[];
}

/** Whether an appearance id can be made again without its maps (built-in yarns, shipped samples). */
export function isReproducible(id: string): boolean {
  return id.startsWith('builtin:') || id.startsWith('sample:');
}

async function gzipBase64(bytes: Uint8Array): Promise<string> {
  const stream = new Blob([bytes as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new CompressionStream('gzip'));
  const packed = new Uint8Array(await new Response(stream).arrayBuffer());
  let binary = '';
  for (let i = 0; i < packed.length; i += 0x8000) binary += String.fromCharCode(...packed.subarray(i, i + 0x8000));
  return btoa(binary);
}

async function gunzipBase64(text: string, expected: number, where: string): Promise<Uint8ClampedArray> {
  let packed: Uint8Array;
  try {
    packed = Uint8Array.from(atob(text), (c) => c.charCodeAt(0));
  } catch {
    throw new ProjectError(`The project file is damaged: ${where} is not base64.`);
  }
  let bytes: Uint8Array;
  try {
    bytes = new Uint8Array(await new Response(new Blob([packed as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new DecompressionStream('gzip'))).arrayBuffer());
  } catch {
    throw new ProjectError(`The project file is damaged: ${where} does not unpack.`);
  }
  if (bytes.length !== expected) throw new ProjectError(`The project file is damaged: ${where} holds ${bytes.length} bytes, not the ${expected} its size needs.`);
  return new Uint8ClampedArray(bytes.buffer, bytes.byteOffset, bytes.byteLength);
}

/** The project document (JSON-ready) of a spec and the appearances it names (`appearanceOf`). */
export async function projectDocument(spec: FabricSpec, appearanceOf: (id: string) => YarnAppearance): Promise<Record<string, unknown>> {
  const ids = [...new Set(spec.yarns.map((y) => y.appearance))].filter((id) => !isReproducible(id));
  const appearances = [];
  for (const id of ids) {
    const a = appearanceOf(id);
    const maps: Record<string, unknown> = {};
    for (const name of MAP_NAMES) {
      const m = a.maps[name];
      maps[name] = { width: m.width, height: m.height, rgba: await gzipBase64(new Uint8Array(m.data.buffer, m.data.byteOffset, m.data.byteLength)) };
    }
    appearances.push({ id: a.id, label: a.label, coreRatio: a.coreRatio, aspect: a.aspect, meanColor: a.meanColor, maps });
  }
  return { format: PROJECT_FORMAT, version: PROJECT_VERSION, savedAt: new Date().toISOString(), spec, appearances };
}

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);

/**
 * Reads a project document (its JSON text or the parsed value). The spec is returned as written
 * (the controller parses it, naming any bad key); everything else is checked here.
 */
export async function readProject(input: string | unknown): Promise<{ spec: unknown; appearances: YarnAppearance[] }> {
  let doc: unknown = input;
  if (typeof input === 'string') {
    if (input.length > MAX_PROJECT_BYTES) throw new ProjectError(`The project file is ${input.length.toLocaleString('en-US')} bytes, over the ${MAX_PROJECT_BYTES.toLocaleString('en-US')} Yarnlab opens.`);
    try {
      doc = JSON.parse(input.charCodeAt(0) === 0xfeff ? input.slice(1) : input);
    } catch {
      throw new ProjectError('The project file is damaged: it is not JSON.');
    }
  }
  if (!isObject(doc) || doc.format !== PROJECT_FORMAT) throw new ProjectError('This is not a Yarnlab project file (it has no "format": "yarnlab-project").');
  if (!Number.isInteger(doc.version) || (doc.version as number) < 1) throw new ProjectError('The project file is damaged: its version is not a whole number.');
  if ((doc.version as number) > PROJECT_VERSION) throw new ProjectError(`This project was saved by a newer Yarnlab (project version ${doc.version as number}); this one opens version ${PROJECT_VERSION}. Update Yarnlab to open it.`);
  if (!isObject(doc.spec)) throw new ProjectError('The project file is damaged: it holds no spec.');
  const list = doc.appearances ?? [];
  if (!Array.isArray(list)) throw new ProjectError('The project file is damaged: "appearances" is not a list.');
  const appearances: YarnAppearance[] = [];
  for (const [i, a] of list.entries()) {
    const where = `appearances[${i}]`;
    if (!isObject(a) || typeof a.id !== 'string' || !/^photo:[A-Za-z0-9_.-]{1,64}$/.test(a.id)) throw new ProjectError(`The project file is damaged: ${where} has no photo id.`);
    if (!finite(a.coreRatio) || !finite(a.aspect) || !Array.isArray(a.meanColor) || a.meanColor.length !== 3 || !a.meanColor.every(finite) || !isObject(a.maps)) {
      throw new ProjectError(`The project file is damaged: ${where} (${a.id}) misses its core ratio, aspect, mean colour or maps.`);
    }
    const maps: Partial<YarnMaps> = {};
    for (const name of MAP_NAMES) {
      const m = a.maps[name];
      const at = `${where}.maps.${name}`;
      if (!isObject(m) || !Number.isInteger(m.width) || !Number.isInteger(m.height) || (m.width as number) < 1 || (m.height as number) < 1 || typeof m.rgba !== 'string') {
        throw new ProjectError(`The project file is damaged: ${at} is missing or has no size.`);
      }
      const w = m.width as number, h = m.height as number;
      if (w * h > 64 * 1024 * 1024) throw new ProjectError(`The project file is damaged: ${at} is ${w} × ${h} pixels, larger than any yarn map.`);
      maps[name] = { width: w, height: h, data: await gunzipBase64(m.rgba, 4 * w * h, at) } satisfies RgbaImage;
    }
    appearances.push({ id: a.id, label: typeof a.label === 'string' ? a.label : a.id, coreRatio: a.coreRatio, aspect: a.aspect, meanColor: a.meanColor as [number, number, number], maps: maps as YarnMaps });
  }
  return { spec: doc.spec, appearances };
}
