import { quoteUserText } from '../../math/user-text';
import { SpecError, describeValue } from '../spec-error';
import { SPEC_LIMITS, sectionPoints, vertexLimit, vertexLimitWords } from '../spec-limits';
import { isObject, join, readEnum, readNumber, readObject, type JsonObject } from '../spec-reader';
import type { CommonSpec, RegionKeySpec, RegionsSpec, WeaveSpec, WovenSpec } from '../spec-types';
import { proxySize } from '../period/tile-plan';
import { namedWeave, weaveFromRows, weaveRows } from './weaves';
import { defaultSpacing, threadFlatness } from './woven-geometry';
import { wovenPlan } from './woven-plan';
import { samplesPerCrossing } from './woven-strands';

/** The woven keys of a spec, beside the common ones (`ends` and `picks` stand for wales and courses). */
export const WOVEN_KEYS = ['ends', 'picks', 'weave', 'warp', 'weft', 'regions'] as const;
const WARP_KEYS = ['yarns', 'spacing'] as const;
const WEFT_KEYS = ['yarns', 'spacing', 'selvedge'] as const;
const REGIONS_KEYS = ['rows', 'key'] as const;
const REGION_KEY_KEYS = ['yarn', 'weave'] as const;
/** The longest warp or weft yarn order (a WIF's colour sequence is one thread each). */
const MAX_ORDER = 10_000;

/** The woven section on top of the common keys (wales = ends, courses = picks); throws SpecError. */
export function readWovenSection(top: JsonObject, common: CommonSpec): WovenSpec {
  const ids = common.yarns.map((y) => y.id);
  const weave = readWeave(top.weave, 'weave', 'plain');
  const regions = top.regions === undefined ? undefined : readRegions(top.regions, ids, weave);
  const warpIn = top.warp === undefined ? {} : readObject(top.warp, 'warp', WARP_KEYS);
  const weftIn = top.weft === undefined ? {} : readObject(top.weft, 'weft', WEFT_KEYS);
  const warpYarns = readOrder(warpIn, 'warp', ids, [ids[0]]);
  const regionWefts = regions ? [...new Set(Object.values(regions.key).map((k) => k.yarn))] : null;
  // (a normalized spec read again says what the regions give: that is not a conflict)
  if (regionWefts && weftIn.yarns !== undefined && JSON.stringify(weftIn.yarns) !== JSON.stringify(regionWefts)) {
    throw new SpecError('weft.yarns', 'weft.yarns cannot be given with regions: each region\'s weft yarn is in regions.key.');
  }
  const weftYarns = regionWefts ?? readOrder(weftIn, 'weft', ids, [ids[1 % ids.length]]);
  const d = (list: string[]): number => Math.max(...list.map((id) => common.yarns.find((y) => y.id === id)!.coreDiameter));
  const spacing = defaultSpacing(d(warpYarns), d(weftYarns), regions !== undefined, threadFlatness(common.yarns, [...warpYarns, ...weftYarns]));
  const warp = { yarns: warpYarns, spacing: readSpacing(warpIn, 'warp', spacing.warp) };
  const distinctWefts = new Set(weftYarns).size;
  const selvedge = readEnum(weftIn, 'selvedge', 'weft', ['turn', 'cut'] as const, distinctWefts > 1 && !regions ? 'cut' : 'turn');
  if (regions && weftIn.selvedge !== undefined && weftIn.selvedge !== 'turn') throw new SpecError('weft.selvedge', 'weft.selvedge is for an ordinary cloth; a region pattern\'s wefts always turn back at their regions\' edges.');
  const weft = { yarns: weftYarns, spacing: readSpacing(weftIn, 'weft', spacing.weft), selvedge };
  const spec: WovenSpec = { ...common, kind: 'woven', ends: common.wales, picks: common.courses, weave, warp, weft };
  if (regions) spec.regions = regions;
  checkSize(spec);
  return spec;
}

/**
 * A spacing, never closer than yarns of these widths and flatness lie woven (the default: the crimp
 * wave clears the threads it passes there, woven-geometry.ts) — closer, they would run through
 * each other.
 */
function readSpacing(o: JsonObject, side: 'warp' | 'weft', least: number): number {
  const { max } = SPEC_LIMITS.loopSize;
  const v = readNumber(o, 'spacing', side, SPEC_LIMITS.loopSize.min, max, least);
  if (v < least) throw new SpecError(`${side}.spacing`, `${side}.spacing ${v} mm is closer than these yarns lie woven; it must be at least ${least} mm (or thinner or flatter yarns: yarns[].flatness).`);
  return v;
}

/** A weave: a built-in name, or { "rows": [...] } (or { "preset": name }), normalized to both. */
export function readWeave(raw: unknown, path: string, fallback?: string): WeaveSpec {
  if (raw === undefined && fallback !== undefined) raw = fallback;
  if (typeof raw === 'string') {
    const w = namedWeave(raw);
    if (typeof w === 'string') throw new SpecError(path, `${path} ${quoteUserText(raw)} is not a weave: ${w}.`);
    return { preset: raw.trim().toLowerCase().replace(/\s+/g, ' '), rows: weaveRows(w) };
  }
  if (!isObject(raw)) throw new SpecError(path, `${path} must be a weave name like "plain" or "twill 2/1", or { "rows": [...] }, got ${describeValue(raw)}.`);
  const o = readObject(raw, path, ['preset', 'rows']);
  if (o.rows === undefined) return readWeave(o.preset, path);
  const rows = o.rows;
  if (!Array.isArray(rows) || rows.length === 0 || rows.length > SPEC_LIMITS.size.max) {
    throw new SpecError(join(path, 'rows'), `${join(path, 'rows')} must be 1–${SPEC_LIMITS.size.max} rows of the weave (top row = last pick), each a string of "+" (weft over) and "-" (weft under) or an array of 1 and −1, got ${describeValue(rows)}.`);
  }
  for (let i = 0; i < rows.length; i++) {
    const r = rows[i];
    if (typeof r !== 'string' && !Array.isArray(r)) throw new SpecError(join(join(path, 'rows'), i), `${join(join(path, 'rows'), i)} must be a string of "+" and "-" or an array of 1 and −1, got ${describeValue(r)}.`);
    if (r.length > SPEC_LIMITS.size.max) throw new SpecError(join(join(path, 'rows'), i), `${join(join(path, 'rows'), i)} has ${r.length} cells; a weave (a whole draft, at most) spans ${SPEC_LIMITS.size.max} ends.`);
  }
  const w = weaveFromRows(rows as Array<string | number[]>);
  if (typeof w === 'string') throw new SpecError(join(path, 'rows'), `${join(path, 'rows')}: ${w}.`);
  if (w.cells.every((c) => c === w.cells[0])) throw new SpecError(join(path, 'rows'), `${join(path, 'rows')}: every cell is "${w.cells[0] > 0 ? '+' : '-'}", so nothing interlaces and the threads would lie loose on two faces; a weave needs both "+" and "-".`);
  if (w.cells.includes(0)) throw new SpecError(join(path, 'rows'), `${join(path, 'rows')}: a weave crosses every end on every pick, so "." (absent) has no place in it; a region pattern leaves a weft out where its region ends.`);
  const preset = typeof o.preset === 'string' ? o.preset : null;
  return { preset, rows: weaveRows(w) };
}


function readOrder(o: JsonObject, path: string, ids: string[], fallback: string[]): string[] {
  const p = join(path, 'yarns');
  const raw = o.yarns;
  if (raw === undefined) return fallback;
  if (!Array.isArray(raw) || raw.length === 0 || raw.length > MAX_ORDER) throw new SpecError(p, `${p} must be an array of 1–${MAX_ORDER} yarn ids (one per thread, repeated across the cloth), got ${describeValue(raw)}.`);
  raw.forEach((id, i) => {
    if (typeof id !== 'string' || !ids.includes(id)) throw new SpecError(join(p, i), `${join(p, i)} ${describeValue(id)} is not a yarn id; the spec's yarns are ${ids.map((x) => `"${x}"`).join(', ')}.`);
  });
  return raw as string[];
}

function readRegions(raw: unknown, ids: string[], fallbackWeave: WeaveSpec): RegionsSpec {
  const o = readObject(raw, 'regions', REGIONS_KEYS);
  const rows = o.rows;
  if (!Array.isArray(rows) || rows.length === 0 || rows.length > SPEC_LIMITS.size.max) {
    throw new SpecError('regions.rows', `regions.rows must be 1–${SPEC_LIMITS.size.max} strings of region symbols, one per end (top row = last pick), got ${describeValue(rows)}.`);
  }
  if (!isObject(o.key) || Object.keys(o.key).length === 0) throw new SpecError('regions.key', 'regions.key must map each region symbol to { "yarn": id, "weave": … }, e.g. { "a": { "yarn": "red", "weave": "plain" } }.');
  const key: Record<string, RegionKeySpec> = {};
  for (const [symbol, value] of Object.entries(o.key)) {
    const path = `regions.key.${symbol}`;
    if ([...symbol].length !== 1) throw new SpecError('regions.key', `regions.key ${quoteUserText(symbol)} must be one character (a region symbol of regions.rows).`);
    const k = readObject(value, path, REGION_KEY_KEYS);
    if (typeof k.yarn !== 'string' || !ids.includes(k.yarn)) throw new SpecError(join(path, 'yarn'), `${join(path, 'yarn')} ${describeValue(k.yarn)} is not a yarn id; the spec's yarns are ${ids.map((x) => `"${x}"`).join(', ')}.`);
    key[symbol] = { yarn: k.yarn, weave: k.weave === undefined ? fallbackWeave : readWeave(k.weave, join(path, 'weave')) };
  }
  if (Object.keys(key).length > SPEC_LIMITS.yarns.max) throw new SpecError('regions.key', `regions.key has ${Object.keys(key).length} regions; at most ${SPEC_LIMITS.yarns.max} wefts (one per region colour) are woven.`);
  const width = typeof rows[0] === 'string' ? [...rows[0]].length : 0;
  rows.forEach((r, i) => {
    const path = join('regions.rows', i);
    if (typeof r !== 'string') throw new SpecError(path, `${path} must be a string of region symbols, got ${describeValue(r)}.`);
    const cells = [...r];
    if (cells.length === 0 || cells.length > SPEC_LIMITS.size.max) throw new SpecError(path, `${path} must hold 1–${SPEC_LIMITS.size.max} symbols, got ${cells.length}.`);
    if (cells.length !== width) throw new SpecError(path, `${path} has ${cells.length} symbols, row 1 has ${width}; every row of the pattern must be as wide.`);
    const bad = cells.findIndex((c) => key[c] === undefined);
    if (bad >= 0) throw new SpecError(path, `${path}, column ${bad + 1}: symbol ${quoteUserText(cells[bad])} is not in regions.key (${Object.keys(key).map((k) => `"${k}"`).join(', ')}).`);
  });
  return { rows: rows as string[], key };
}

/** Whole builds (a pattern never replicates) must fit a browser tab. */
function checkSize(spec: WovenSpec): void {
  const plan = wovenPlan(spec, false);
  if (spec.replicate === 'always' && !plan.replicated) {
    const why = spec.regions ? ': a region pattern\'s wefts wander over the whole cloth, so nothing repeats' : `: its weave and yarn orders repeat every ${plan.period!.wales} ends × ${plan.period!.courses} picks, and a tile needs a border thread on each side`;
    throw new SpecError('replicate', `replicate "always" cannot tile this ${spec.ends} × ${spec.picks} cloth${why}; use "auto".`);
  }
  const ring = Math.max(...spec.yarns.map((y) => sectionPoints(y.model, spec.mesh.radialSegments, y.plies)));
  const built = plan.replicated && plan.tiles ? proxySize(plan.tiles) : { wales: spec.ends, courses: spec.picks };
  const S = samplesPerCrossing(spec);
  // warps and wefts: a segment per crossing each, and a float's few points where a pattern has them
  const segments = 2 * built.wales * built.courses + (plan.trajectories ? plan.controlPoints - 2 * spec.ends * spec.picks : built.courses);
  const vertices = (segments * S + built.wales + built.courses) * ring;
  if (vertices > vertexLimit(spec.mesh.sweep)) {
    throw new SpecError('ends', `${built.wales} ends × ${built.courses} picks${plan.replicated ? ' (the replicated proxy)' : ''} would need up to ${vertices.toLocaleString('en-US')} vertices, over the limit of ${vertexLimitWords(spec.mesh.sweep)}; lower ends, picks or mesh.samplesPerLoop.`);
  }
}
