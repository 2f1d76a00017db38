/**
 * The embed's postMessage API (README "Driving the embed from the page around it"): what a
 * message asks for, read and checked before anything on screen is touched.
 *
 * Requests (to the iframe's window; `id`, a string or number, is echoed in the reply):
 *   { type: 'yarnlab:load', spec }            a FabricSpec (object or JSON text)
 *   { type: 'yarnlab:set', path, value }      one value of the spec on screen: 'yarns[0].color', '#aa3322'
 *   { type: 'yarnlab:view', view?, lighting?, background?, controls?, autorotate?, reset? }
 *   { type: 'yarnlab:screenshot', width?, height? }   a PNG of the view (up to 4096 px a side)
 * Replies and events (to the asking page's origin only):
 *   { type: 'yarnlab:ready', stats }          the fabric asked for is on the canvas (also sent once
 *                                             after the first fabric, to the allowed origins)
 *   { type: 'yarnlab:loaded', stats }         the same, for yarnlab:load only (the name of the first release)
 *   { type: 'yarnlab:error', message }        one sentence; what was shown stays
 *   { type: 'yarnlab:screenshot', dataUrl, width, height }
 * Messages whose type does not start with "yarnlab:" are not ours and are ignored, as are the
 * viewer's own replies (a page that posts to itself hears them too).
 */
import { LIGHTINGS, VIEWS } from '../fabric/spec';
import { checkSpecDepth } from '../fabric/spec-override';
import { quoteUserText } from '../math/user-text';
import { userMessage } from './page-state';

/** The most JSON a message may carry (a spec, or a yarnlab:set value): 4 MB, well above a woven pattern's spec. */
export const MAX_MESSAGE_CHARS = 4_000_000;
/** The widest (and tallest) screenshot the message gives. */
export const MAX_SCREENSHOT_SIDE = 4096;

export type RequestId = string | number | undefined;

export interface ViewRequest {
  view?: string;
  lighting?: string;
  background?: string;
  controls?: boolean;
  autorotate?: boolean;
  /** true: frame the whole fabric again (undo the user's orbit). */
  reset?: boolean;
}

export type EmbedRequest =
  | { type: 'yarnlab:load'; id: RequestId; spec: unknown }
  | { type: 'yarnlab:set'; id: RequestId; path: string; value: unknown }
  | ({ type: 'yarnlab:view'; id: RequestId } & ViewRequest)
  | { type: 'yarnlab:screenshot'; id: RequestId; width?: number; height?: number };

export type ReadRequest = { request: EmbedRequest } | { error: string; id: RequestId } | null;

const REPLIES = new Set(['yarnlab:ready', 'yarnlab:loaded', 'yarnlab:error']);
const REQUESTS = ['yarnlab:load', 'yarnlab:set', 'yarnlab:view', 'yarnlab:screenshot'];
const VIEW_KEYS = ['view', 'lighting', 'background', 'controls', 'autorotate', 'reset'];

/** The request a message holds; an error sentence for a yarnlab: message that cannot be obeyed; null for one that is not ours. */
export function readRequest(data: unknown): ReadRequest {
  if (typeof data !== 'object' || data === null || Array.isArray(data)) return null;
  const m = data as Record<string, unknown>;
  const type = m.type;
  if (typeof type !== 'string' || !type.startsWith('yarnlab:') || REPLIES.has(type)) return null;
  if (type === 'yarnlab:screenshot' && 'dataUrl' in m) return null;
  const id = typeof m.id === 'string' || typeof m.id === 'number' ? m.id : undefined;
  try {
    return { request: readKnown(type, m, id) };
  } catch (error) {
    return { error: userMessage(error), id };
  }
}

function readKnown(type: string, m: Record<string, unknown>, id: RequestId): EmbedRequest {
  switch (type) {
    case 'yarnlab:load':
      if (m.spec === undefined) throw new Error('A yarnlab:load message needs a spec.');
      checkSize(m.spec, 'The spec');
      return { type, id, spec: m.spec };
    case 'yarnlab:set':
      if (typeof m.path !== 'string' || m.path.trim() === '') throw new Error('A yarnlab:set message needs a path like "yarns[0].color".');
      if (m.value === undefined) throw new Error(`The yarnlab:set message for ${quoteUserText(m.path)} has no value.`);
      checkSize(m.value, `The value for ${quoteUserText(m.path)}`);
      return { type, id, path: m.path, value: m.value };
    case 'yarnlab:view':
      return { type, id, ...readView(m) };
    case 'yarnlab:screenshot': {
      const side = (key: 'width' | 'height'): number | undefined => {
        const v = m[key];
        if (v === undefined) return undefined;
        if (typeof v !== 'number' || !Number.isInteger(v) || v < 1 || v > MAX_SCREENSHOT_SIDE) throw new Error(`The screenshot's ${key} must be a whole number of pixels, 1–${MAX_SCREENSHOT_SIDE}, got ${quoteUserText(String(v))}.`);
        return v;
      };
      return { type, id, width: side('width'), height: side('height') };
    }
    default:
      throw new Error(`The viewer does not know the message type ${quoteUserText(type)}; it takes ${REQUESTS.join(', ')}.`);
  }
}

function readView(m: Record<string, unknown>): ViewRequest {
  const unknown = Object.keys(m).filter((k) => k !== 'type' && k !== 'id' && !VIEW_KEYS.includes(k));
  if (unknown.length > 0) throw new Error(`A yarnlab:view message takes ${VIEW_KEYS.join(', ')}; ${quoteUserText(unknown[0])} is not one of them.`);
  const out: ViewRequest = {};
  const pick = (key: 'view' | 'lighting', allowed: readonly string[]): void => {
    const v = m[key];
    if (v === undefined) return;
    if (typeof v !== 'string' || !allowed.includes(v)) throw new Error(`The ${key} must be ${allowed.slice(0, -1).join(', ')} or ${allowed[allowed.length - 1]}, got ${quoteUserText(String(v))}.`);
    out[key] = v;
  };
  pick('view', VIEWS);
  pick('lighting', LIGHTINGS);
  if (m.background !== undefined) {
    if (typeof m.background !== 'string') throw new Error('The background must be a hex colour like "#ffffff".');
    out.background = m.background; // checked with the spec (render.background)
  }
  for (const key of ['controls', 'autorotate', 'reset'] as const) {
    const v = m[key];
    if (v === undefined) continue;
    if (typeof v !== 'boolean') throw new Error(`${key} in a yarnlab:view message must be true or false.`);
    out[key] = v;
  }
  return out;
}

/** Refuses a payload nested past a spec's depth or longer than MAX_MESSAGE_CHARS of JSON (before anything walks it further). */
function checkSize(value: unknown, what: string): void {
  if (typeof value === 'string') {
    if (value.length > MAX_MESSAGE_CHARS) throw new Error(`${what} is ${value.length.toLocaleString('en-US')} characters, over the ${MAX_MESSAGE_CHARS.toLocaleString('en-US')} a message may carry.`);
    return;
  }
  checkSpecDepth(value);
  let text: string | undefined;
  try {
    text = JSON.stringify(value);
  } catch {
    throw new Error(`${what} is not JSON (it holds a value JSON cannot write).`);
  }
  if (text === undefined) throw new Error(`${what} is not JSON.`);
  if (text.length > MAX_MESSAGE_CHARS) throw new Error(`${what} is ${text.length.toLocaleString('en-US')} characters of JSON, over the ${MAX_MESSAGE_CHARS.toLocaleString('en-US')} a message may carry.`);
}
