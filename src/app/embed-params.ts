/**
 * embed.html's URL parameters (README "Embedding"): what the page around the iframe chooses.
 *
 *   spec        the fabric: JSON (URL-encoded), or base64url of the JSON (shorter in a URL, no escaping);
 *               a long one in the fragment (#spec=), which never reaches the server
 *   src         the URL of a spec file on the viewer's own origin (fetched; a 404 is one sentence)
 *   view        front | back | side | iso          ┐ defaults for every spec the viewer shows;
 *   lighting    none | ambient | directional | vsm  │ a spec's own `render` keys win
 *   background  a hex colour like #ffffff          ┘ (the `#` URL-encoded as %23, or without it)
 *   controls    0 / false / off: the camera cannot be turned (default on)
 *   autorotate  present (or 1 / true / on): the camera turns slowly round the fabric
 *   poster      an image shown until the first frame is drawn
 *   loading     lazy: nothing is built until the frame is scrolled into view; eager (default)
 *   origins     which pages may drive the viewer by postMessage (embed-origins.ts)
 *
 * A value that cannot be read is left out with one sentence (the first is shown in #message);
 * the rest of the parameters still apply.
 */
import { HEX_COLOR, LIGHTINGS, VIEWS } from '../fabric/spec';
import type { LightingPreset, RenderSpec, ViewName } from '../fabric/spec-types';
import { quoteUserText } from '../math/user-text';

export type RenderDefaults = Partial<Pick<RenderSpec, 'view' | 'lighting' | 'background'>>;

export interface EmbedParams {
  /** the spec's JSON text (decoded when it came as base64url), or null. */
  spec: string | null;
  /** absolute URL of a spec file on the viewer's origin, or null. */
  src: string | null;
  render: RenderDefaults;
  controls: boolean;
  autorotate: boolean;
  /** absolute URL of the poster image, or null. */
  poster: string | null;
  loading: 'lazy' | 'eager';
  origins: string | null;
}

export interface ReadParams {
  params: EmbedParams;
  /** one sentence per parameter that was left out. */
  problems: string[];
}

const TRUE = ['', '1', 'true', 'on', 'yes'];
const FALSE = ['0', 'false', 'off', 'no'];

/** `hash`: a long spec may come as `#spec=` (url-spec.ts); the query's wins. */
export function readEmbedParams(search: string, pageUrl: string, hash = ''): ReadParams {
  const q = new URLSearchParams(search);
  const fromHash = new URLSearchParams(hash.replace(/^#/, '')).get('spec');
  if (!q.get('spec')?.trim() && fromHash !== null) q.set('spec', fromHash);
  const problems: string[] = [];
  const page = new URL(pageUrl);
  const flag = (name: string, absent: boolean): boolean => {
    const value = q.get(name);
    if (value === null) return absent;
    const v = value.trim().toLowerCase();
    if (TRUE.includes(v)) return true;
    if (FALSE.includes(v)) return false;
    problems.push(`The ${name} parameter must be on or off (1 or 0), got ${quoteUserText(value)}.`);
    return absent;
  };
  const choice = <T extends string>(name: string, allowed: readonly T[]): T | undefined => {
    const value = q.get(name);
    if (value === null) return undefined;
    if ((allowed as readonly string[]).includes(value)) return value as T;
    problems.push(`The ${name} parameter must be ${allowed.slice(0, -1).join(', ')} or ${allowed[allowed.length - 1]}, got ${quoteUserText(value)}.`);
    return undefined;
  };
  const render: RenderDefaults = {};
  const view = choice<ViewName>('view', VIEWS);
  if (view) render.view = view;
  const lighting = choice<LightingPreset>('lighting', LIGHTINGS);
  if (lighting) render.lighting = lighting;
  const background = q.get('background');
  if (background !== null) {
    const hex = background.startsWith('#') ? background : `#${background}`;
    if (HEX_COLOR.test(hex)) render.background = hex.toLowerCase();
    else problems.push(`The background parameter must be a hex colour like #ffffff, got ${quoteUserText(background)}.`);
  }
  let spec: string | null = null;
  const specText = q.get('spec');
  if (specText !== null && specText.trim() !== '') {
    spec = decodeSpecParam(specText);
    if (spec === null) problems.push('The spec parameter is neither JSON nor base64url-encoded JSON.');
  }
  let src: string | null = null;
  const srcText = q.get('src');
  if (srcText !== null && srcText.trim() !== '') {
    const url = urlOrNull(srcText, page.href);
    if (url === null || url.origin !== page.origin) {
      problems.push(`The src parameter must be the address of a spec file on the viewer's own site (${page.origin}), got ${quoteUserText(srcText)}.`);
    } else if (spec !== null) {
      problems.push('Give the spec parameter or the src parameter, not both; the spec parameter is shown.');
    } else src = url.href;
  }
  let poster: string | null = null;
  const posterText = q.get('poster');
  if (posterText !== null && posterText.trim() !== '') {
    const url = urlOrNull(posterText, page.href);
    if (url === null || !/^(https?|data|blob):$/.test(url.protocol)) problems.push(`The poster parameter must be the address of an image, got ${quoteUserText(posterText)}.`);
    else poster = url.href;
  }
  const loading = choice<'lazy' | 'eager'>('loading', ['lazy', 'eager']) ?? 'eager';
  const params: EmbedParams = { spec, src, render, controls: flag('controls', true), autorotate: flag('autorotate', false), poster, loading, origins: q.get('origins') };
  return { params, problems };
}

function urlOrNull(text: string, base: string): URL | null {
  try {
    return new URL(text, base);
  } catch {
    return null;
  }
}

/** The spec parameter's JSON text: as given when it is JSON, else decoded from base64url (RFC 4648 §5); null when it is neither. */
export function decodeSpecParam(text: string): string | null {
  const t = text.trim();
  if (t.startsWith('{')) return t;
  if (!/^[A-Za-z0-9_-]+={0,2}$/.test(t)) return null;
  const b64 = t.replace(/=+$/, '').replace(/-/g, '+').replace(/_/g, '/');
  try {
    const binary = atob(b64 + '='.repeat((4 - (b64.length % 4)) % 4));
    const json = new TextDecoder('utf-8', { fatal: true }).decode(Uint8Array.from(binary, (ch) => ch.charCodeAt(0)));
    return json.trim().startsWith('{') ? json : null;
  } catch {
    return null;
  }
}

/** base64url of a spec's JSON (UTF-8, no padding): the shortest spec parameter that needs no escaping. */
export function encodeSpecParam(spec: unknown): string {
  const bytes = new TextEncoder().encode(JSON.stringify(spec));
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/**
 * The spec document with the URL's render defaults under its own `render` keys. A document that
 * is not an object (or whose `render` is not one) is passed on as it is, for parseSpec to name
 * what is wrong with it.
 */
export function withRenderDefaults(input: unknown, defaults: RenderDefaults): unknown {
  if (Object.keys(defaults).length === 0 || typeof input !== 'object' || input === null || Array.isArray(input)) return input;
  const doc = input as Record<string, unknown>;
  const render = doc.render;
  if (render !== undefined && (typeof render !== 'object' || render === null || Array.isArray(render))) return input;
  return { ...doc, render: { ...defaults, ...(render as Record<string, unknown> | undefined) } };
}
