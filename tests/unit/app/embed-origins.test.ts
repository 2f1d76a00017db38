import { describe, expect, it } from 'vitest';
import { originPolicy } from '../../../src/app/embed-origins';

describe('originPolicy: which pages may post to the embedded viewer', () => {
  it('by default only the viewer’s own origin', () => {
    const p = originPolicy('https://yarnlab.example', null);
    expect(p.allows('https://yarnlab.example')).toBe(true);
    expect(p.allows('https://evil.example')).toBe(false);
    expect(p.allows('null')).toBe(false);
  });

  it('and the listed origins, written as origins or as URLs on them; junk entries are set aside', () => {
    const p = originPolicy('https://yarnlab.example', ' https://shop.example , http://localhost:8080/catalogue/page.html,not an origin,');
    expect(p.allows('https://shop.example')).toBe(true);
    expect(p.allows('http://localhost:8080')).toBe(true);
    expect(p.allows('https://shop.example:8443')).toBe(false);
    expect(p.allows('http://shop.example')).toBe(false);
    expect(p.ignored).toEqual(['not an origin']);
  });

  it('"*" allows any page; an opaque own origin is never matched by another opaque one', () => {
    expect(originPolicy('https://yarnlab.example', '*').allows('https://anything.example')).toBe(true);
    expect(originPolicy('https://yarnlab.example', '*').allows('null')).toBe(true);
    expect(originPolicy('null', null).allows('null')).toBe(false);
  });
});

describe('originPolicy.targets: where the viewer sends the events nobody asked for', () => {
  it('to its own origin and the listed ones, or to any page with "*"', () => {
    expect(originPolicy('https://yarnlab.example', 'https://shop.example,https://shop.example/x').targets).toEqual(['https://yarnlab.example', 'https://shop.example']);
    expect(originPolicy('https://yarnlab.example', '*').targets).toEqual(['*']);
    expect(originPolicy('null', null).targets).toEqual([]);
  });
});
