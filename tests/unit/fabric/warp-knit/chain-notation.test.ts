/**
 * Chain notation (issue 9 items 1 and 13): every way knitters write a chain gives the same
 * movements; malformed chains fail with one sentence naming the bar and the character.
 */
import { describe, expect, it } from 'vitest';
import { SpecError } from '../../../../src/fabric/spec-error';
import { barRef, characterNumber } from '../../../../src/fabric/warp-knit/bar-ref';
import { MAX_CHAIN_COURSES, formatChain, parseChain } from '../../../../src/fabric/warp-knit/chain-notation';

const GB1 = barRef(0, 'GB1');
const GB2 = barRef(1, 'GB2');

function errorOf(text: string, bar = GB2, maxNeedle?: number): SpecError {
  try {
    parseChain(text, bar, maxNeedle === undefined ? {} : { maxNeedle });
  } catch (err) {
    if (err instanceof SpecError) return err;
    throw err;
  }
  throw new Error(`no error for ${JSON.stringify(text)}`);
}

describe('parseChain: accepted forms', () => {
  const tricot = [[1, 0], [1, 2]];
  it.each([
    '1-0/1-2//',
    '1-0/1-2',
    '1 - 0 / 1 - 2 //',
    '  1-0/1-2//  ',
    '1-0,1-2',
    '1-0, 1-2',
    '1-0 ,1-2',
    '1-0 1-2',
    '1 - 0   1 - 2',
    '1-0\t1-2//',
    '1-0/\n1-2//',
    '1–0/1–2//', // en dash pasted from a document
    '01-00/01-02//',
  ])('%j is 1-0/1-2', (text) => {
    expect(parseChain(text, GB1)).toEqual(tricot);
  });

  it('reads multi-course repeats and two-digit needles', () => {
    expect(parseChain('2-0/2-4/4-6/4-2//', GB1)).toEqual([[2, 0], [2, 4], [4, 6], [4, 2]]);
    expect(parseChain('2-0 2-4 4-6 4-2', GB1)).toEqual([[2, 0], [2, 4], [4, 6], [4, 2]]);
    expect(parseChain('10-12/99-0//', GB1)).toEqual([[10, 12], [99, 0]]);
  });

  it('reads one-course chains and inlays (a = b)', () => {
    expect(parseChain('1-0//', GB1)).toEqual([[1, 0]]);
    expect(parseChain('0-0/1-1//', GB1)).toEqual([[0, 0], [1, 1]]);
  });

  it('prints the canonical form, which reads back the same', () => {
    const m = parseChain('2-0, 2-4, 4-6, 4-2', GB1);
    expect(formatChain(m)).toBe('2-0/2-4/4-6/4-2//');
    expect(parseChain(formatChain(m), GB1)).toEqual(m);
  });

  it('accepts exactly MAX_CHAIN_COURSES courses', () => {
    expect(parseChain(Array(MAX_CHAIN_COURSES).fill('1-0').join('/'), GB1)).toHaveLength(MAX_CHAIN_COURSES);
  });
});

describe('parseChain: errors name the bar and the character', () => {
  it.each([
    ['1-0/1-/', 'bars[1].chain (GB2), character 7: expected a needle number after "-", got "/".'],
    ['', 'bars[1].chain (GB2), character 1: the chain is empty; write one movement per course, e.g. "1-0/1-2//".'],
    ['   ', 'bars[1].chain (GB2), character 4: the chain is empty; write one movement per course, e.g. "1-0/1-2//".'],
    ['1-0/1-2/', 'bars[1].chain (GB2), character 9: expected a needle number after "/", got the end of the chain.'],
    ['1-0,', 'bars[1].chain (GB2), character 5: expected a needle number after ",", got the end of the chain.'],
    ['1-0/ /', 'bars[1].chain (GB2), character 6: expected a needle number after "/", got "/".'],
    ['1/0', 'bars[1].chain (GB2), character 2: expected "-" after needle 1, got "/".'],
    ['1 0-1 2', 'bars[1].chain (GB2), character 3: expected "-" after needle 1, got "0".'],
    ['1-', 'bars[1].chain (GB2), character 3: expected a needle number after "-", got the end of the chain.'],
    ['x-0', 'bars[1].chain (GB2), character 1: expected a needle number, got "x".'],
    ['1-0/1-2//1-0', 'bars[1].chain (GB2), character 10: nothing may follow the repeat end "//", got "1".'],
    ['1-0/1-2///', 'bars[1].chain (GB2), character 10: nothing may follow the repeat end "//", got "/".'],
    ['1 - 0 ;1-2', 'bars[1].chain (GB2), character 7: expected "/", "," or the end after "1 - 0", got ";".'],
    ['1-0;1-2', 'bars[1].chain (GB2), character 4: expected "/", "," or the end after "1-0", got ";".'],
    ['1-01-2', 'bars[1].chain (GB2), character 5: expected "/", "," or the end after "1-01", got "-" (a course written a-b-c-d laps a back needle bed, and this fabric has one: set "beds": 2 for a double-bed fabric).'],
    ['1-0/1-2,2-3', 'bars[1].chain (GB2), character 8: "," separates courses here but "/" did before; use one separator.'],
    ['1-0 1-2/2-3', 'bars[1].chain (GB2), character 8: "/" separates courses here but spaces did before; use one separator.'],
    ['1-0/1-2 2-3', 'bars[1].chain (GB2), character 8: a space separates courses here but "/" did before; use one separator.'],
    ['100-0', 'bars[1].chain (GB2), character 1: needle 100 is outside the range 0–99 (two digits).'],
    ['1-0/1-1234567890', 'bars[1].chain (GB2), character 7: needle 12345… is outside the range 0–99 (two digits).'],
    ['1-0/1-\u0007', 'bars[1].chain (GB2), character 7: expected a needle number after "-", got "\\u0007".'],
    ['😀1-0', 'bars[1].chain (GB2), character 1: expected a needle number, got "😀".'],
    ['1-0/😀', 'bars[1].chain (GB2), character 5: expected a needle number after "/", got "😀".'],
    ['😀', 'bars[1].chain (GB2), character 1: expected a needle number, got "😀".'],
  ])('%j', (text, message) => {
    const err = errorOf(text);
    expect(err.message).toBe(message);
    expect(err.path).toBe('bars[1].chain');
  });

  it('counts characters, not UTF-16 units', () => {
    expect(characterNumber('😀x', 2)).toBe(2);
    expect(characterNumber('a😀b', 3)).toBe(3);
    expect(characterNumber('abc', 1)).toBe(2);
  });

  it('applies a bar range tighter than 0–99', () => {
    expect(parseChain('8-0/8-7//', GB2, { maxNeedle: 8 })).toEqual([[8, 0], [8, 7]]);
    expect(errorOf('1-0/9-8', GB2, 8).message).toBe('bars[1].chain (GB2), character 5: needle 9 is outside the range 0–8 of this bar.');
  });

  it('rejects more than MAX_CHAIN_COURSES courses at the first course too many', () => {
    const text = Array(MAX_CHAIN_COURSES + 1).fill('1-0').join('/');
    expect(errorOf(text).message).toBe(`bars[1].chain (GB2), character ${4 * MAX_CHAIN_COURSES + 1}: a chain may list at most ${MAX_CHAIN_COURSES} courses.`);
  });

  it('quotes an odd bar name and cuts it', () => {
    const bar = barRef(3, 'front bar with a very long name\n');
    expect(errorOf('?', bar).message).toBe('bars[3].chain ("front bar with a ve…"), character 1: expected a needle number, got "?".');
  });
});

describe('parseChain on two needle beds (a-b-c-d: front bed, then back bed)', () => {
  it.each([
    ['1-0-0-1//', [[1, 0], [0, 1]]],
    ['1-0-0-0/1-2-2-2//', [[1, 0], [0, 0], [1, 2], [2, 2]]],
    ['1 - 0 - 0 - 1 , 1-2-2-1', [[1, 0], [0, 1], [1, 2], [2, 1]]],
  ])('%j is one movement per knitting cycle', (text, movements) => {
    const parsed = parseChain(text, GB1, { cycles: 2 });
    expect(parsed).toEqual(movements);
    expect(parseChain(formatChain(parsed, 2), GB1, { cycles: 2 })).toEqual(parsed);
  });

  it('names the bar and the character when a course lacks its back-bed lapping, or one bed has a-b-c-d', () => {
    expect(() => parseChain('1-0/1-2', GB1, { cycles: 2 })).toThrow('bars[0].chain (GB1), character 4: expected "-" and the back bed\'s lapping after "1-0" (on two needle beds a course is written a-b-c-d: front bed a-b, back bed c-d), got "/".');
    expect(() => parseChain('1-0-0-1/1-2//', GB1)).toThrow('bars[0].chain (GB1), character 4: expected "/", "," or the end after "1-0", got "-" (a course written a-b-c-d laps a back needle bed, and this fabric has one: set "beds": 2 for a double-bed fabric).');
  });
});
