import { APPEARANCE_ID, type AppearanceCatalogue } from '../yarn/appearance';
import { FAMILY_SECTIONS } from './family-sections';
import { SpecError, describeValue } from './spec-error';
import { SPEC_LIMITS } from './spec-limits';
import { checkSpecDepth } from './spec-override';
import { isObject, join, readEnum, readInteger, readNumber, readObject, readString, type JsonObject } from './spec-reader';
import type { CommonSpec, FabricSpec, FuzzRendering, LightingPreset, ReplicateMode, ViewName, YarnModel, YarnSpec } from './spec-types';

export { SpecError } from './spec-error';
export { applyOverride, applyOverrides, MAX_SPEC_DEPTH } from './spec-override';

export { SPEC_LIMITS } from './spec-limits';

/** Keys every family's spec has; each family adds its own (FAMILY_SECTIONS). */
const COMMON_KEYS = ['version', 'kind', 'wales', 'courses', 'yarns', 'mesh', 'replicate', 'seed', 'render'] as const;
const YARN_KEYS = ['id', 'model', 'coreDiameter', 'flatness', 'fuzzWidth', 'appearance', 'color', 'plies'] as const;
/** Plies of a "plied" yarn: two to eight circles fit round an axis and still read as plies. */
const PLIES = { min: 2, max: 8, fallback: 3 } as const;
const MESH_KEYS = ['samplesPerLoop', 'radialSegments', 'sweep'] as const;
const SWEEPS = ['gpu', 'cpu'] as const;
const RENDER_KEYS = ['view', 'lighting', 'background', 'fuzz'] as const;
const MODELS: readonly YarnModel[] = ['tube', 'ribbon', 'grooved-ribbon', 'plied'];
export const VIEWS: readonly ViewName[] = ['front', 'back', 'side', 'iso'];
export const LIGHTINGS: readonly LightingPreset[] = ['none', 'ambient', 'directional', 'vsm'];
const FUZZ_RENDERINGS: readonly FuzzRendering[] = ['soft', 'cutout'];
const REPLICATE: readonly ReplicateMode[] = ['auto', 'never', 'always'];
export const HEX_COLOR = /^#[0-9a-fA-F]{6}$/;

/** Fuzz width relative to the core diameter when the appearance does not say (it always does). */
export const DEFAULT_FUZZ_RATIO = 0.6;

/** The built-in sample: a jersey of the fuzzy built-in yarn in the grooved-ribbon model. */
export const DEFAULT_SPEC_INPUT = {
  version: 1,
  kind: 'weft-knit',
  wales: 16,
  courses: 12,
  yarns: [{ id: 'mohair', model: 'grooved-ribbon', coreDiameter: 1.0, fuzzWidth: 1.0, appearance: 'builtin:fuzzy' }],
  mesh: { samplesPerLoop: 24, radialSegments: 8, sweep: 'gpu' },
  replicate: 'auto',
  seed: 1,
  render: { view: 'front', lighting: 'vsm' },
} as const;

/**
 * Parse and validate a FabricSpec document, filling every default. Throws SpecError. Pure: the
 * appearances a spec may name come in as `appearances` (image/appearance-registry.ts's
 * REGISTERED_APPEARANCES in the app and the CLI).
 */
export function parseSpec(input: unknown, appearances: AppearanceCatalogue): FabricSpec {
  checkSpecDepth(input);
  // the kind decides which keys a spec may have: read it before the key check
  if (!isObject(input)) throw new SpecError('', `the spec must be a JSON object, got ${describeValue(input)}.`);
  const kind = readEnum(input, 'kind', '', ['weft-knit', 'warp-knit', 'woven'] as const, 'weft-knit');
  const family = FAMILY_SECTIONS[kind];
  const top = readObject(input, '', [...COMMON_KEYS, ...family.keys]);
  if (top.version !== 1) throw new SpecError('version', `version must be 1, got ${describeValue(top.version)}.`);
  const common: CommonSpec = {
    version: 1,
    kind,
    wales: readSize(top, kind === 'woven' ? 'ends' : 'wales'),
    courses: readSize(top, kind === 'woven' ? 'picks' : 'courses'),
    yarns: readYarns(top, appearances),
    mesh: readMesh(top),
    replicate: readEnum(top, 'replicate', '', REPLICATE, 'auto'),
    seed: readInteger(top, 'seed', '', 0, 0xffffffff, 1),
    render: readRender(top),
  };
  return family.readSection(top, common);
}

/**
 * The fabric's size: wales and courses, or for a woven fabric ends and picks (DESIGN.md). A woven
 * spec may still say wales and courses (the normalized spec carries both); they must agree.
 */
function readSize(top: JsonObject, key: 'wales' | 'courses' | 'ends' | 'picks'): number {
  const { min, max } = SPEC_LIMITS.size;
  const alias = key === 'ends' ? 'wales' : key === 'picks' ? 'courses' : null;
  if (alias === null) return readInteger(top, key, '', min, max, 20);
  const own = top[key] === undefined ? undefined : readInteger(top, key, '', min, max);
  const other = top[alias] === undefined ? undefined : readInteger(top, alias, '', min, max);
  if (own !== undefined && other !== undefined && own !== other) throw new SpecError(key, `${key} is ${own} but ${alias} is ${other}; a woven fabric's ${alias} are its ${key}: give one of them.`);
  return own ?? other ?? 20;
}

function readYarns(top: JsonObject, appearances: AppearanceCatalogue): YarnSpec[] {
  const raw = top.yarns;
  if (raw === undefined) return [defaultYarn(appearances)];
  if (!Array.isArray(raw) || raw.length === 0 || raw.length > SPEC_LIMITS.yarns.max) {
    throw new SpecError('yarns', `yarns must be an array of 1–${SPEC_LIMITS.yarns.max} yarns, got ${describeValue(raw)}${Array.isArray(raw) ? ` of ${raw.length}` : ''}.`);
  }
  const seen = new Set<string>();
  return raw.map((item, i) => {
    const path = join('yarns', i);
    const o = readObject(item, path, YARN_KEYS);
    const id = readString(o, 'id', path, /^[A-Za-z0-9_-]{1,32}$/, 'a name of 1–32 letters, digits, "-" or "_"');
    if (seen.has(id)) throw new SpecError(join(path, 'id'), `${join(path, 'id')} "${id}" is used by an earlier yarn; yarn ids must be unique.`);
    seen.add(id);
    const model = readEnum(o, 'model', path, MODELS, 'grooved-ribbon');
    const coreDiameter = readNumber(o, 'coreDiameter', path, SPEC_LIMITS.coreDiameter.min, SPEC_LIMITS.coreDiameter.max, 1.0);
    const appearance = readString(o, 'appearance', path, APPEARANCE_ID, 'an appearance id such as "builtin:fuzzy", "sample:mohair" or "photo:…"', 'builtin:fuzzy');
    const ratio = appearances.coreRatioOf(appearance);
    if (ratio === undefined) {
      throw new SpecError(join(path, 'appearance'), `${join(path, 'appearance')} "${appearance}" is not loaded; use a built-in yarn (builtin:fuzzy, builtin:smooth, builtin:cotton, builtin:red), a sample or a photo added in this session.`);
    }
    const fuzzWidth =
      o.fuzzWidth === undefined || o.fuzzWidth === 'auto'
        ? autoFuzzWidth(coreDiameter, ratio)
        : readNumber(o, 'fuzzWidth', path, SPEC_LIMITS.fuzzWidth.min, SPEC_LIMITS.fuzzWidth.max);
    const color = readString(o, 'color', path, HEX_COLOR, 'a hex colour like "#ffffff"', '#ffffff');
    const flat = readFlatness(o, path, model);
    if (model !== 'plied') {
      if (o.plies !== undefined) throw new SpecError(join(path, 'plies'), `${join(path, 'plies')} is for "model": "plied" only; this yarn's model is "${model}".`);
      return { id, model, coreDiameter, fuzzWidth, appearance, color, ...flat };
    }
    const plies = readNumber(o, 'plies', path, PLIES.min, PLIES.max, PLIES.fallback);
    if (!Number.isInteger(plies)) throw new SpecError(join(path, 'plies'), `${join(path, 'plies')} must be a whole number of plies ${PLIES.min}–${PLIES.max}, got ${plies}.`);
    return { id, model, coreDiameter, fuzzWidth, appearance, color, plies, ...flat };
  });
}

/** `flatness` (thickness over width of a round model's section; 1, round, when absent): a yarn pressed flat, as in a dense cloth. */
function readFlatness(o: JsonObject, path: string, model: YarnModel): { flatness?: number } {
  if (o.flatness === undefined) return {};
  if (model !== 'tube' && model !== 'plied') {
    throw new SpecError(join(path, 'flatness'), `${join(path, 'flatness')} is for "model": "tube" or "plied" only; this yarn's model is "${model}" (a ribbon is flat already).`);
  }
  const flatness = readNumber(o, 'flatness', path, SPEC_LIMITS.flatness.min, SPEC_LIMITS.flatness.max);
  return flatness === 1 ? {} : { flatness };
}

function defaultYarn(appearances: AppearanceCatalogue): YarnSpec {
  const fuzzWidth = autoFuzzWidth(1.0, appearances.coreRatioOf('builtin:fuzzy') ?? 1 / (1 + 2 * DEFAULT_FUZZ_RATIO));
  return { id: 'a', model: 'grooved-ribbon', coreDiameter: 1.0, fuzzWidth, appearance: 'builtin:fuzzy', color: '#ffffff' };
}

/**
 * `fuzzWidth: "auto"` (the default): the fuzz the yarn image shows. The image's core band is the
 * share k = X/N of its width H (Eq. 3–4), so for a core of D mm, H = D/k and each fuzz band is
 * (H − D)/2 — two yarns with the same core but longer fuzz get wider sections but the same core
 * spacing (Fig. 3, Fig. 6d–f). Rounded to 0.01 mm, capped at the spec's limit.
 */
export function autoFuzzWidth(coreDiameter: number, coreRatio: number): number {
  const k = Math.min(1, Math.max(0.02, coreRatio));
  const f = (coreDiameter * (1 / k - 1)) / 2;
  return Math.min(SPEC_LIMITS.fuzzWidth.max, Math.round(f * 100) / 100);
}

function readMesh(top: JsonObject): FabricSpec['mesh'] {
  const o = top.mesh === undefined ? {} : readObject(top.mesh, 'mesh', MESH_KEYS);
  return {
    samplesPerLoop: readInteger(o, 'samplesPerLoop', 'mesh', SPEC_LIMITS.samplesPerLoop.min, SPEC_LIMITS.samplesPerLoop.max, 24),
    radialSegments: readInteger(o, 'radialSegments', 'mesh', SPEC_LIMITS.radialSegments.min, SPEC_LIMITS.radialSegments.max, 8),
    sweep: readEnum(o, 'sweep', 'mesh', SWEEPS, 'gpu'),
  };
}

function readRender(top: JsonObject): FabricSpec['render'] {
  const o = top.render === undefined ? {} : readObject(top.render, 'render', RENDER_KEYS);
  return {
    view: readEnum(o, 'view', 'render', VIEWS, 'front'),
    lighting: readEnum(o, 'lighting', 'render', LIGHTINGS, 'vsm'),
    background: readString(o, 'background', 'render', HEX_COLOR, 'a hex colour like "#1e2226"', '#1e2226'),
    fuzz: readEnum(o, 'fuzz', 'render', FUZZ_RENDERINGS, 'soft'),
  };
}

/** The built-in sample, normalized against `appearances`. */
export function defaultSpec(appearances: AppearanceCatalogue): FabricSpec {
  return parseSpec(DEFAULT_SPEC_INPUT, appearances);
}
