import { describe, expect, it } from 'vitest';
import { setSpecValue } from '../../../src/fabric/spec-override';

describe('setSpecValue: the embed’s yarnlab:set', () => {
  const spec = { version: 1, kind: 'weft-knit', yarns: [{ id: 'a', color: '#ffffff' }] };
  it('sets a value (any JSON, not text to parse) on a copy, by the same paths as --set', () => {
    const out = setSpecValue(spec, 'yarns[0].color', '#aa3322', 'yarnlab:set');
    expect(out.yarns).toEqual([{ id: 'a', color: '#aa3322' }]);
    expect(spec.yarns[0].color).toBe('#ffffff');
    expect(setSpecValue(spec, 'chart', { preset: 'rib-1x1' }, 'yarnlab:set').chart).toEqual({ preset: 'rib-1x1' });
    expect(setSpecValue(spec, 'wales', '12', 'yarnlab:set').wales).toBe('12'); // a string stays a string (parseSpec names it)
  });

  it('its refusals name the message, not --set', () => {
    expect(() => setSpecValue(spec, 'yarns[3].color', '#000000', 'yarnlab:set')).toThrow('yarnlab:set "yarns[3].color": yarns[3] is past the end of yarns (1 entry); use an index up to 1.');
    expect(() => setSpecValue(spec, '__proto__.x', 1, 'yarnlab:set')).toThrow('yarnlab:set "__proto__.x": "__proto__" is not a spec key.');
    expect(() => setSpecValue(spec, '[0]', 1, 'yarnlab:set')).toThrow(/^yarnlab:set/);
    let deep: unknown = 1;
    for (let i = 0; i < 50_000; i++) deep = { a: deep };
    expect(() => setSpecValue(spec, 'chart', deep, 'yarnlab:set')).toThrow(/nests deeper than the 16 levels/);
  });
});
