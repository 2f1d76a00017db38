import { describe, expect, it } from 'vitest';
import { decodeSpecParam, encodeSpecParam, readEmbedParams, withRenderDefaults } from '../../../src/app/embed-params';

const PAGE = 'https://yarnlab.example/embed.html';
const read = (search: string, hash = '') => readEmbedParams(search, PAGE, hash);

describe('embed.html URL parameters', () => {
  it('defaults: eager, controls on, no autorotate, nothing else', () => {
    expect(read('')).toEqual({ params: { spec: null, src: null, render: {}, controls: true, autorotate: false, poster: null, loading: 'eager', origins: null }, problems: [] });
  });

  it('reads every parameter', () => {
    const { params, problems } = read('?view=iso&lighting=ambient&background=F0ECE4&controls=off&autorotate&poster=poster.jpg&loading=lazy&src=specs/a.json&origins=https://shop.example');
    expect(problems).toEqual([]);
    expect(params).toEqual({
      spec: null,
      src: 'https://yarnlab.example/specs/a.json',
      render: { view: 'iso', lighting: 'ambient', background: '#f0ece4' },
      controls: false,
      autorotate: true,
      poster: 'https://yarnlab.example/poster.jpg',
      loading: 'lazy',
      origins: 'https://shop.example',
    });
  });

  it('a value it cannot read is left out with one sentence; the others still apply', () => {
    const { params, problems } = read('?view=top&background=red&controls=maybe&loading=later&autorotate=1&src=https://evil.example/a.json&poster=javascript:alert(1)');
    expect(params.render).toEqual({});
    expect([params.controls, params.autorotate, params.loading, params.src, params.poster]).toEqual([true, true, 'eager', null, null]);
    expect(problems).toEqual([
      'The view parameter must be front, back, side or iso, got "top".',
      'The background parameter must be a hex colour like #ffffff, got "red".',
      'The src parameter must be the address of a spec file on the viewer\'s own site (https://yarnlab.example), got "https://evil.example/a.json".',
      'The poster parameter must be the address of an image, got "javascript:alert(1)".',
      'The loading parameter must be lazy or eager, got "later".',
      'The controls parameter must be on or off (1 or 0), got "maybe".',
    ]);
  });

  it('spec: JSON or base64url of it (UTF-8 kept), from the query or a long one from the fragment', () => {
    const spec = { version: 1, kind: 'weft-knit', wales: 7, courses: 5, yarns: [{ id: 'laine-été' }] };
    const b64 = encodeSpecParam(spec);
    expect(b64).toMatch(/^[A-Za-z0-9_-]+$/);
    expect(JSON.parse(decodeSpecParam(b64)!)).toEqual(spec);
    expect(read(`?spec=${b64}`).params.spec).toBe(JSON.stringify(spec));
    expect(read(`?spec=${encodeURIComponent(JSON.stringify(spec))}`).params.spec).toBe(JSON.stringify(spec));
    expect(read('', `#spec=${b64}`).params.spec).toBe(JSON.stringify(spec));
    expect(read('?spec=not*json').problems).toEqual(['The spec parameter is neither JSON nor base64url-encoded JSON.']);
    expect(decodeSpecParam(Buffer.from('[1, 2]').toString('base64url'))).toBeNull();
    expect(read(`?spec=${b64}&src=a.json`).problems).toEqual(['Give the spec parameter or the src parameter, not both; the spec parameter is shown.']);
  });
});

describe('withRenderDefaults: the URL picks the look, a spec’s own render keys win', () => {
  it('fills in only what the spec leaves out', () => {
    const defaults = { view: 'iso', background: '#ffffff' } as const;
    expect(withRenderDefaults({ wales: 5 }, defaults)).toEqual({ wales: 5, render: { view: 'iso', background: '#ffffff' } });
    expect(withRenderDefaults({ wales: 5, render: { view: 'side' } }, defaults)).toEqual({ wales: 5, render: { view: 'side', background: '#ffffff' } });
  });

  it('passes on what is not a spec object, for the parser to name', () => {
    expect(withRenderDefaults('{', { view: 'iso' })).toBe('{');
    const odd = { render: 3 };
    expect(withRenderDefaults(odd, { view: 'iso' })).toBe(odd);
    expect(withRenderDefaults([1], { view: 'iso' })).toEqual([1]);
  });
});
