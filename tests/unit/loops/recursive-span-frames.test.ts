/**
 * recursiveSpanFrames (loop-frames.ts): the recursive rotation frame with twist, span by span,
 * each span closed onto its end's canonical frame. On a straight yarn the twist inside a span is
 * ω × arc length plus the closing correction, spread evenly: at most half a turn over the span.
 * So a long span keeps the twist (a tile of courses: warp-strands.ts closes only there), and the
 * frames of a span depend on that span's samples alone (what replication needs).
 */
import { describe, expect, it } from 'vitest';
import { FRAME_STRIDE } from '../../../src/loops/frames';
import { recursiveSpanFrames } from '../../../src/loops/loop-frames';

/** A straight yarn along x, `count` samples `step` mm apart. */
function line(count: number, step: number): { positions: Float64Array; tangents: Float64Array } {
  const positions = new Float64Array(3 * count);
  const tangents = new Float64Array(3 * count);
  for (let i = 0; i < count; i++) {
    positions[3 * i] = i * step;
    tangents[3 * i] = 1;
  }
  return { positions, tangents };
}

/** The angle of N about T = +x at sample i, from +z toward −y (B = T × N). */
const angleAt = (frames: Float64Array, i: number): number => Math.atan2(-frames[FRAME_STRIDE * i + 4], frames[FRAME_STRIDE * i + 5]);

describe('recursiveSpanFrames', () => {
  it('keeps ω × length within half a turn over a span, and closes on the canonical frame', () => {
    const count = 401;
    const { positions, tangents } = line(count, 0.5); // 200 mm
    const out = new Float64Array(FRAME_STRIDE * count);
    const omega = 0.3;
    recursiveSpanFrames(positions, tangents, count, out, [], omega);
    let turned = 0;
    let prev = angleAt(out, 0);
    for (let i = 1; i < count; i++) {
      let d = angleAt(out, i) - prev;
      d -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
      turned += Math.abs(d) < 1e-12 ? 0 : d;
      prev = angleAt(out, i);
    }
    expect(Math.abs(Math.abs(turned) - omega * 200)).toBeLessThanOrEqual(Math.PI + 1e-9);
    expect(angleAt(out, count - 1)).toBeCloseTo(0, 9); // canonical: N = +z projected
  });

  it('frames a span from its own samples: a span is the same alone or after another', () => {
    const { positions, tangents } = line(201, 0.5);
    const both = new Float64Array(FRAME_STRIDE * 201);
    recursiveSpanFrames(positions, tangents, 201, both, [100], 0.7);
    const alone = new Float64Array(FRAME_STRIDE * 201);
    recursiveSpanFrames(positions, tangents, 101, alone, [], 0.7, 100);
    for (let i = 100; i < 201; i++) for (let x = 0; x < FRAME_STRIDE; x++) expect(both[FRAME_STRIDE * i + x]).toBeCloseTo(alone[FRAME_STRIDE * i + x], 12);
  });
});
