import { FRAME_STRIDE, fabricAlignedFrames, rotationMinimizingFrames, turnAboutTangent } from './frames';
import { recursiveRotationFrames } from './recursive-rotation-frame';

/**
 * Frames loop by loop, so that a loop's frames depend on that loop's samples alone — the
 * condition for minimal-period replication (§5.3 of the fuzzy-yarn paper): a tile's yarn then
 * gets the same frames as the same loops in a loop-by-loop build, and its ends meet the
 * neighbouring tiles' exactly.
 *
 * Every span of `span` samples (one loop) starts and ends on the canonical frame of its end
 * samples: N = the fabric normal +z projected ⟂ T (what rotationMinimizingFrames starts from).
 * Tubes ('rmf'): a rotation-minimizing frame from the start, whose twist mismatch φ at the end
 * is taken out linearly in arc length (N turned about T by −φ·s/L), the least twist that meets
 * both ends. Ribbons ('fabric'): fabric-aligned frames, already a function of the tangent.
 */
export type LoopFrameKind = 'rmf' | 'fabric';

export function loopFrames(positions: Float64Array, tangents: Float64Array, count: number, out: Float64Array, span: number, kind: LoopFrameKind, offset = 0): void {
  if (!Number.isInteger(span) || span < 1) throw new RangeError(`loopFrames: span must be an integer ≥ 1, got ${span}.`);
  for (let s0 = 0; s0 < count - 1 || (count === 1 && s0 === 0); s0 += span) {
    const n = Math.min(span, count - 1 - s0) + 1;
    const off = offset + s0;
    at.offset = off;
    if (kind === 'fabric') {
      fabricAlignedFrames(positions, tangents, n, out, at);
      continue;
    }
    rotationMinimizingFrames(positions, tangents, n, out, at);
    closeSpan(positions, tangents, out, off, n);
  }
}

/**
 * The recursive rotation frame with twist (warp-knit paper Eq. 8–14, Fig. 13) span by span, for
 * the same reason as loopFrames: `starts` lists the sample (from `offset`) where each span after
 * the first begins, ascending. Each span starts on the canonical frame of its first sample, is
 * carried along with its twist ω and ends turned onto the canonical frame of its last one, the
 * mismatch (at most half a turn) taken out linearly in arc length: the twist of a span is ω × its
 * length to within π.
 */
export function recursiveSpanFrames(positions: Float64Array, tangents: Float64Array, count: number, out: Float64Array, starts: ArrayLike<number>, twistPerMm: number, offset = 0): void {
  let s0 = 0;
  for (let k = 0; k <= starts.length; k++) {
    const s1 = k < starts.length ? Math.min(starts[k], count - 1) : count - 1;
    if (s1 <= s0 && k < starts.length) continue;
    const n = s1 - s0 + 1;
    recursiveRotationFrames(positions, tangents, n, out, { offset: offset + s0, twistPerMm });
    closeSpan(positions, tangents, out, offset + s0, n);
    s0 = s1;
  }
}

/** The options object of the frame calls, reused (these run once per loop of every yarn). */
const at: { offset: number } = { offset: 0 };
/** Scratch: the sample steps of the span closeSpan turns (grown when a span is longer). */
let steps = new Float64Array(64);

/** Turn the frames of a span (n samples from off) so that it ends on the canonical frame of its last sample. */
function closeSpan(positions: Float64Array, tangents: Float64Array, out: Float64Array, off: number, n: number): void {
  if (n < 2) return;
  const e = FRAME_STRIDE * (off + n - 1);
  const nx = out[e + 3], ny = out[e + 4], nz = out[e + 5];
  const bx = out[e + 6], by = out[e + 7], bz = out[e + 8];
  // The canonical frame at the end sample (the next span starts on it).
  at.offset = off + n - 1;
  rotationMinimizingFrames(positions, tangents, 1, out, at);
  const cx = out[e + 3], cy = out[e + 4], cz = out[e + 5];
  const phi = Math.atan2(cx * bx + cy * by + cz * bz, cx * nx + cy * ny + cz * nz);
  if (phi === 0) return;
  if (steps.length < n) steps = new Float64Array(2 * n);
  let total = 0;
  for (let i = 1; i < n; i++) total += steps[i] = distance(positions, off + i - 1, off + i);
  if (!(total > 0)) return;
  let arc = 0;
  for (let i = 1; i < n - 1; i++) {
    arc += steps[i];
    const theta = (phi * arc) / total;
    turnAboutTangent(out, FRAME_STRIDE * (off + i), Math.cos(theta), Math.sin(theta));
  }
}

function distance(p: Float64Array, i: number, j: number): number {
  const dx = p[3 * j] - p[3 * i];
  const dy = p[3 * j + 1] - p[3 * i + 1];
  const dz = p[3 * j + 2] - p[3 * i + 2];
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
}
