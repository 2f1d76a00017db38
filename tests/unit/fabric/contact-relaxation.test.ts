import { describe, expect, it } from 'vitest';
import { relaxContacts, type ContactStrand } from '../../../src/fabric/contact-relaxation';
import { sampleCardinal, cardinalSampleCount } from '../../../src/loops/cardinal';
import { minClearance } from './yarn-clearance';

/** A straight yarn of `n` control points from a to b. */
function line(a: [number, number, number], b: [number, number, number], n: number, radius: number): ContactStrand {
  const points = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) for (let x = 0; x < 3; x++) points[3 * i + x] = a[x] + ((b[x] - a[x]) * i) / (n - 1);
  return { points, tensions: new Float64Array(n - 1), radius };
}

function sampled(s: ContactStrand): Float64Array {
  const count = cardinalSampleCount(s.points.length / 3, 32);
  const pos = new Float64Array(3 * count);
  sampleCardinal(s.points, s.tensions, 32, pos, new Float64Array(3 * count));
  return pos;
}

describe('relaxContacts', () => {
  it('pushes two crossing yarns apart until they clear, and only near the crossing', () => {
    const a = line([-5, 0, 0.2], [5, 0, 0.2], 11, 0.5);
    const b = line([0, -5, -0.2], [0, 5, -0.2], 11, 0.5);
    const far = [a.points[0], a.points[1], a.points[2]];
    expect(minClearance([{ points: sampled(a), radius: 0.5, name: 'a' }, { points: sampled(b), radius: 0.5, name: 'b' }], 1e9).ratio).toBeLessThan(0.5);
    relaxContacts([a, b]);
    expect(minClearance([{ points: sampled(a), radius: 0.5, name: 'a' }, { points: sampled(b), radius: 0.5, name: 'b' }], 1e9).ratio).toBeGreaterThanOrEqual(0.98);
    expect([a.points[0], a.points[1], a.points[2]]).toEqual(far); // the far ends do not move
    expect(a.points[3 * 5 + 2]).toBeGreaterThan(0.2); // a went up, over b: the crossing's order is kept
    expect(b.points[3 * 5 + 2]).toBeLessThan(-0.2);
  });

  it('leaves yarns that clear each other, and a yarn alone, as they are', () => {
    const a = line([-5, 0, 0.6], [5, 0, 0.6], 11, 0.5);
    const b = line([0, -5, -0.6], [0, 5, -0.6], 11, 0.5);
    const before = [a.points.slice(), b.points.slice()];
    expect(relaxContacts([a, b])).toBe(Infinity);
    expect([a.points, b.points]).toEqual(before);
  });

  it('moves tied points alike (copies of one point in a periodic structure)', () => {
    // two crossings, 20 mm apart; the points of the two halves are tied pairwise
    const a = line([-5, 0, 0.2], [35, 0, 0.2], 41, 0.5);
    const b1 = line([0, -5, -0.2], [0, 5, -0.2], 11, 0.5);
    const b2 = line([20, -5, -0.4], [20, 5, -0.4], 11, 0.5); // the second crossing is closer…
    const tied = new Int32Array(41 + 22);
    for (let i = 0; i < 41; i++) tied[i] = i % 20;
    for (let i = 0; i < 11; i++) tied[41 + i] = tied[52 + i] = 20 + i;
    relaxContacts([a, b1, b2], undefined, tied);
    for (let i = 0; i + 20 < 41; i++) expect(a.points[3 * (i + 20) + 2] - 0.2).toBeCloseTo(a.points[3 * i + 2] - 0.2, 12); // …yet both move alike
    for (let i = 0; i < 11; i++) expect(b2.points[3 * i + 2] + 0.4).toBeCloseTo(b1.points[3 * i + 2] + 0.2, 12);
  });
});
