import { describe, expect, it } from 'vitest';
import { MAX_MESSAGE_CHARS, readRequest } from '../../../src/app/embed-messages';

describe('readRequest: the embed’s postMessage API', () => {
  it('reads the four requests, with their ids', () => {
    expect(readRequest({ type: 'yarnlab:load', spec: { wales: 5 }, id: 7 })).toEqual({ request: { type: 'yarnlab:load', id: 7, spec: { wales: 5 } } });
    expect(readRequest({ type: 'yarnlab:set', path: 'yarns[0].color', value: '#aa3322', id: 'c' })).toEqual({ request: { type: 'yarnlab:set', id: 'c', path: 'yarns[0].color', value: '#aa3322' } });
    expect(readRequest({ type: 'yarnlab:view', view: 'iso', autorotate: true })).toEqual({ request: { type: 'yarnlab:view', id: undefined, view: 'iso', autorotate: true } });
    expect(readRequest({ type: 'yarnlab:screenshot', width: 1024 })).toEqual({ request: { type: 'yarnlab:screenshot', id: undefined, width: 1024, height: undefined } });
  });

  it('ignores what is not ours, and the viewer’s own replies (a page posting to itself hears them)', () => {
    for (const data of [null, 'yarnlab:load', [1], { type: 'resize' }, { hello: 1 }, { type: 'yarnlab:ready', stats: {} }, { type: 'yarnlab:loaded' }, { type: 'yarnlab:error', message: 'x' }, { type: 'yarnlab:screenshot', dataUrl: 'data:' }]) {
      expect(readRequest(data)).toBeNull();
    }
  });

  it('answers a yarnlab: message it cannot obey with one sentence (and its id)', () => {
    const error = (data: unknown) => {
      const read = readRequest(data);
      return read !== null && 'error' in read ? [read.error, read.id] : read;
    };
    expect(error({ type: 'yarnlab:zoom', id: 3 })).toEqual(['The viewer does not know the message type "yarnlab:zoom"; it takes yarnlab:load, yarnlab:set, yarnlab:view, yarnlab:screenshot.', 3]);
    expect(error({ type: 'yarnlab:load' })).toEqual(['A yarnlab:load message needs a spec.', undefined]);
    expect(error({ type: 'yarnlab:set', value: 1 })).toEqual(['A yarnlab:set message needs a path like "yarns[0].color".', undefined]);
    expect(error({ type: 'yarnlab:set', path: 'wales' })).toEqual(['The yarnlab:set message for "wales" has no value.', undefined]);
    expect(error({ type: 'yarnlab:view', zoom: 2 })).toEqual(['A yarnlab:view message takes view, lighting, background, controls, autorotate, reset; "zoom" is not one of them.', undefined]);
    expect(error({ type: 'yarnlab:view', lighting: 'sun' })).toEqual(['The lighting must be none, ambient, directional or vsm, got "sun".', undefined]);
    expect(error({ type: 'yarnlab:view', controls: 'no' })).toEqual(['controls in a yarnlab:view message must be true or false.', undefined]);
    expect(error({ type: 'yarnlab:screenshot', width: 5000 })).toEqual(['The screenshot\'s width must be a whole number of pixels, 1–4096, got "5000".', undefined]);
    expect(error({ type: 'yarnlab:load', spec: 'x'.repeat(MAX_MESSAGE_CHARS + 1) })).toEqual(['The spec is 4,000,001 characters, over the 4,000,000 a message may carry.', undefined]);
    expect(error({ type: 'yarnlab:load', spec: { pad: 'x'.repeat(MAX_MESSAGE_CHARS) } })).toEqual(['The spec is 4,000,010 characters of JSON, over the 4,000,000 a message may carry.', undefined]);
  });

  it('refuses a payload nested past a spec’s depth, or one that refers to itself, before walking it', () => {
    let deep: unknown = 1;
    for (let i = 0; i < 100_000; i++) deep = [deep];
    const cyclic: Record<string, unknown> = { wales: 5 };
    cyclic.self = cyclic;
    for (const spec of [deep, cyclic]) {
      const read = readRequest({ type: 'yarnlab:load', spec });
      expect(read !== null && 'error' in read && read.error).toMatch(/nests deeper than the 16 levels a spec may have\.$/);
    }
    const read = readRequest({ type: 'yarnlab:load', spec: { n: 10n } });
    expect(read !== null && 'error' in read && read.error).toBe('The spec is not JSON (it holds a value JSON cannot write).');
  });
});
