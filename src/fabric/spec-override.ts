import { quoteUserText } from '../math/user-text';
import { SpecError, describeValue } from './spec-error';
import { isObject, type JsonObject } from './spec-reader';

/**
 * How deeply a spec document may nest (objects and arrays). The deepest real spec is 3 levels
 * (`yarns[0].appearance`, `blocks.key.A`); a deeper document is refused by path before it is
 * cloned or walked, so a 10,000-deep array cannot overflow the stack.
 */
export const MAX_SPEC_DEPTH = 16;

/** `--set` keys: at most this many path segments and characters. */
const MAX_KEY_SEGMENTS = MAX_SPEC_DEPTH;
const MAX_KEY_LENGTH = 256;

/** Segments that would reach the prototype chain instead of the document. */
const FORBIDDEN = new Set(['__proto__', 'constructor', 'prototype']);

/** Throws a SpecError naming the first path that nests deeper than MAX_SPEC_DEPTH. */
export function checkSpecDepth(value: unknown, path = '', depth = 0): void {
  if (typeof value !== 'object' || value === null) return;
  if (depth >= MAX_SPEC_DEPTH) {
    throw new SpecError(path, `${path || 'the spec'} nests deeper than the ${MAX_SPEC_DEPTH} levels a spec may have.`);
  }
  if (Array.isArray(value)) value.forEach((item, i) => checkSpecDepth(item, `${path}[${i}]`, depth + 1));
  else for (const [key, item] of Object.entries(value)) checkSpecDepth(item, path ? `${path}.${key}` : key, depth + 1);
}

/** A deep copy of a JSON value whose depth was checked; own data properties only (`__proto__` stays a key). */
function cloneJson(value: unknown): unknown {
  if (Array.isArray(value)) return value.map(cloneJson);
  if (!isObject(value)) return value;
  const out: JsonObject = {};
  for (const [key, item] of Object.entries(value)) Object.defineProperty(out, key, { value: cloneJson(item), enumerable: true, writable: true, configurable: true });
  return out;
}

type Segment = string | number;

/** `yarns[0].model` → ['yarns', 0, 'model']; a bracket is always an array index. */
function parseKey(key: string, assignment: string, label: string): Segment[] {
  if (key.length > MAX_KEY_LENGTH) throw new SpecError('', `${label} key ${quoteUserText(key)} is longer than ${MAX_KEY_LENGTH} characters.`);
  const segments: Segment[] = [];
  const re = /([^.[\]]+)|\[(\d+)\]|(\.)/y;
  let expectName = true;
  if (/^\.|\.$|\.\.|\.\[/.test(key)) throw new SpecError('', `${label} ${quoteUserText(assignment)}: a name is missing between the dots of the key.`);
  for (let i = 0; i < key.length; ) {
    re.lastIndex = i;
    const m = re.exec(key);
    if (!m) throw new SpecError('', `${label} ${quoteUserText(assignment)}: the key must be a path like yarns[0].model (names joined by ".", indices in [ ]).`);
    if (m[1] !== undefined) {
      if (!expectName) throw new SpecError('', `${label} ${quoteUserText(assignment)}: put a "." between a name and what follows "]".`);
      segments.push(m[1].trim());
      expectName = false;
    } else if (m[2] !== undefined) {
      if (m[2].length > 9) throw new SpecError('', `${label} ${quoteUserText(key)}: index ${quoteUserText(m[2], 12)} is far past the end of any array in a spec.`);
      segments.push(Number(m[2]));
      expectName = false;
    } else expectName = true;
    i = re.lastIndex;
  }
  if (segments.length === 0 || segments.some((s) => s === '')) {
    throw new SpecError('', label === '--set' ? `--set needs key=value, got ${quoteUserText(assignment)}.` : `${label} needs a path like yarns[0].color, got ${quoteUserText(assignment)}.`);
  }
  if (segments.length > MAX_KEY_SEGMENTS) throw new SpecError('', `${label} ${quoteUserText(key)}: a spec nests at most ${MAX_SPEC_DEPTH} levels.`);
  for (const s of segments) {
    if (typeof s === 'string' && FORBIDDEN.has(s)) throw new SpecError('', `${label} ${quoteUserText(key)}: "${s}" is not a spec key.`);
  }
  return segments;
}

function pathOf(segments: readonly Segment[]): string {
  return segments.map((s, i) => (typeof s === 'number' ? `[${s}]` : i === 0 ? s : `.${s}`)).join('');
}

/**
 * Apply a `--set key=value` override to a spec document (not normalized) and return a copy.
 * Keys are JSON paths with dots and indices: `wales=100`, `yarns[0].model=ribbon`,
 * `render.view=side` (names cannot hold ".", "[", "]" or "="). The value is read as JSON when it
 * parses (numbers, true, objects) and as a plain string otherwise. An index must name an
 * existing entry or the next one (no gaps); all of that is checked before anything is
 * allocated. A path through `__proto__`, `constructor` or `prototype` is refused, and the
 * document is copied key by key, never through the prototype.
 */
export function applyOverride(input: unknown, assignment: string): JsonObject {
  return applyOverrides(input, [assignment]);
}

/** Every override in order, on one checked copy of the document (the input is never changed). */
export function applyOverrides(input: unknown, assignments: readonly string[]): JsonObject {
  if (!isObject(input)) throw new SpecError('', `the spec must be a JSON object, got ${describeValue(input)}.`);
  checkSpecDepth(input);
  const root = cloneJson(input) as JsonObject;
  for (const assignment of assignments) applyInPlace(root, assignment);
  return root;
}

function applyInPlace(root: JsonObject, assignment: string): void {
  const eq = assignment.indexOf('=');
  if (eq <= 0) throw new SpecError('', `--set needs key=value, got ${quoteUserText(assignment)}.`);
  const text = assignment.slice(eq + 1);
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    value = text;
  }
  setInPlace(root, assignment.slice(0, eq).trim(), value, assignment, '--set');
}

/**
 * `value` at the JSON path `key` of a copy of the spec document `input` (the embed's
 * `yarnlab:set` message): the paths, checks and refusals of applyOverride, with its messages
 * naming `label` (e.g. "yarnlab:set") instead of --set. The input is never changed.
 */
export function setSpecValue(input: unknown, key: string, value: unknown, label: string): JsonObject {
  if (!isObject(input)) throw new SpecError('', `the spec must be a JSON object, got ${describeValue(input)}.`);
  checkSpecDepth(input);
  const root = cloneJson(input) as JsonObject;
  setInPlace(root, key.trim(), value, key, label);
  return root;
}

function setInPlace(root: JsonObject, key: string, value: unknown, assignment: string, label: string): void {
  const segments = parseKey(key, assignment, label);
  checkSpecDepth(value, pathOf(segments), segments.length);
  value = cloneJson(value);
  let node: unknown = root;
  for (let i = 0; i < segments.length; i++) {
    let segment = segments[i];
    if (Array.isArray(node) && typeof segment === 'string' && /^\d{1,9}$/.test(segment)) segment = Number(segment); // yarns.0.model
    const here = pathOf(segments.slice(0, i + 1));
    const last = i === segments.length - 1;
    let next: unknown;
    if (Array.isArray(node)) {
      if (typeof segment !== 'number') throw new SpecError(here, `${label} ${quoteUserText(key)}: ${pathOf(segments.slice(0, i))} is an array; index it like [0].`);
      if (segment > node.length) {
        throw new SpecError(here, `${label} ${quoteUserText(key)}: ${here} is past the end of ${pathOf(segments.slice(0, i))} (${node.length} ${node.length === 1 ? 'entry' : 'entries'}); use an index up to ${node.length}.`);
      }
      next = node[segment];
    } else {
      const container = node as JsonObject;
      if (typeof segment === 'number') throw new SpecError(here, `${label} ${quoteUserText(key)}: ${pathOf(segments.slice(0, i)) || 'the spec'} is an object, not an array.`);
      next = Object.hasOwn(container, segment) ? container[segment] : undefined;
    }
    if (last) {
      (node as Record<string | number, unknown>)[segment] = value;
      break;
    }
    if (next === undefined) {
      // a missing container is made, an array when the next segment is an index
      next = typeof segments[i + 1] === 'number' ? [] : {};
      (node as Record<string | number, unknown>)[segment] = next;
    }
    if (typeof next !== 'object' || next === null) {
      throw new SpecError(here, `${label} ${quoteUserText(key)}: ${here} is ${describeValue(next)}, not an object or array.`);
    }
    node = next;
  }
}
