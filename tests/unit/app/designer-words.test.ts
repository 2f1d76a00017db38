/** Spec errors in the designer's words (src/app/designer-words.ts; issue 12, item 5). */
import { describe, expect, it } from 'vitest';
import { designerWords } from '../../../src/app/designer-words';

describe('designer words', () => {
  it.each([
    [
      'chart.rows[1] (chart row 1 from the bottom), column 2: unknown stitch symbol "x" (use k . | knit, p - purl, t tuck, s miss, R/L cable cells).',
      'Row 1 of the chart (line 2 as typed), stitch 2: unknown stitch symbol "x" (use k . | knit, p - purl, t tuck, s miss, R/L cable cells).',
    ],
    [
      'chart.rows[4] (chart row 4 from the bottom), columns 3–8: the cable runs off the fabric\'s edge at wale 7; make wales a multiple of the chart width 10 or move the cable.',
      'Row 4 of the chart (line 5 as typed), stitches 3–8: the cable runs off the fabric\'s edge at wale 7; make wales a multiple of the chart width 10 or move the cable.',
    ],
    ['yarns[0].coreDiameter must be a number 0.05–20, got 50.', "Yarn a's core diameter must be a number 0.05–20, got 50."],
    ['yarns[1].fuzzWidth must be a number 0–40, got -1.', "Yarn b's fuzz width must be a number 0–40, got -1."],
    ['stripes[1] "c" is not a yarn id; the spec\'s yarns are "a", "b".', 'Stripe 2 "c" is not a yarn id; the spec\'s yarns are "a", "b".'],
    ['loop.width must be a number 0.05–200, got 500.', 'The loop width must be a number 0.05–200, got 500.'],
    ['render.view must be one of "front", "back", "side", "iso", got "top".', 'The view must be one of "front", "back", "side", "iso", got "top".'],
    ['bars[0].chain (GB1), character 1: expected a needle number, got "x".', "Guide bar 1's chain (GB1), character 1: expected a needle number, got \"x\"."],
    ['weave.rows: row 1, column 1 is "x"; cells are "+" (weft over, 1), "-" (weft under, −1) or "." (absent, 0).', 'The weave rows: row 1, column 1 is "x"; cells are "+" (weft over, 1), "-" (weft under, −1) or "." (absent, 0).'],
    ['regions.rows[2] has 5 symbols, row 1 has 6; every row needs the same width.', 'Line 3 of the regions has 5 symbols, row 1 has 6; every row needs the same width.'],
    ['warp.yarns[3] "q" is not a yarn id; the spec\'s yarns are "a", "b".', 'Thread 4 of the warp order "q" is not a yarn id; the spec\'s yarns are "a", "b".'],
    ['mesh.samplesPerLoop must be an integer 4–128, got 2.', 'The samples per loop must be an integer 4–128, got 2.'],
    ['regions.key must map each region symbol to { "yarn": id, "weave": … }, e.g. { "a": { "yarn": "red", "weave": "plain" } }.', 'The weaves of the regions must map each region symbol to { "yarn": id, "weave": … }, e.g. { "a": { "yarn": "red", "weave": "plain" } }.'],
  ])('%s', (message, words) => {
    expect(designerWords(message)).toBe(words);
  });

  it('a sentence with no path, or a decimal number, stays as it is', () => {
    expect(designerWords('wales must be an integer 1–2000, got 2001.')).toBe('Wales must be an integer 1–2000, got 2001.');
    expect(designerWords('replicate "always" cannot tile a 64 × 6 fabric.')).toBe('Replicate "always" cannot tile a 64 × 6 fabric.');
    expect(designerWords('The photo leaves only 0.5 mm.')).toBe('The photo leaves only 0.5 mm.');
    expect(designerWords('yarns[1].id "a.b" is used by another yarn.')).toBe('Yarn b\'s id "a.b" is used by another yarn.');
  });
});
