import type { CrossSection } from './cross-section';
import type { SweepOptions } from './sweep';

/**
 * The sweep moved to the GPU for display (issue 14 item 2). Instead of 2 M vertices of position,
 * normal and uv plus indices (≈ 115 MB for a 100 × 100 jersey), the viewer uploads what the
 * sweep is made of: per centerline sample its point c, frame N, B and texture u, and the yarn's
 * section once; the vertex shader (render/sweep-shader.ts) places ring point k of sample j at
 * c + s_k·B + t_k·N with normal ns_k·B + nt_k·N and uv (u_j, v_k) — sweep.ts's formula — from
 * gl_VertexID, six vertices a quad, no index buffer. The CPU mesh stays for exports and as the
 * fallback (`mesh.sweep: "cpu"`).
 *
 * Layout (one RGBA float texture): sample i is texels 3i … 3i + 2 of a row of `rowSamples`
 * samples (at most SAMPLES_PER_ROW, fewer for a short yarn): (c.xyz, u), (N.xyz, last),
 * (B.xyz, 0), where last = 1 on a strand's last sample (no quad joins it to the next strand's
 * first). The array is padded to whole rows.
 */
export const GPU_SAMPLE_FLOATS = 12;
export const SAMPLES_PER_ROW = 1024;

export interface GpuSweep {
  /** 12 floats per sample (see above), padded to whole rows of SAMPLES_PER_ROW samples. */
  samples: Float32Array;
  sampleCount: number;
  /** samples a texture row holds (gpuRowSamples). */
  rowSamples: number;
  /** the section as a texture of pointCount × 2 texels: (s, t, ns, nt) per point, then (v, 0, 0, 0). */
  section: Float32Array;
  pointCount: number;
}

/** Samples a texture row holds: SAMPLES_PER_ROW (3072 texels, within every WebGL2 GPU's limit), or all of a shorter yarn's. */
export function gpuRowSamples(sampleCount: number): number {
  return Math.max(1, Math.min(SAMPLES_PER_ROW, sampleCount));
}

/** Floats of the samples' texture: whole rows. */
export function gpuSampleFloats(sampleCount: number): number {
  const row = gpuRowSamples(sampleCount);
  return Math.ceil(sampleCount / row) * row * GPU_SAMPLE_FLOATS;
}

/** Quads drawn for `sampleCount` samples of a section of `pointCount` points (the strand ends' non-quads included, drawn empty). */
export function gpuQuadCount(sampleCount: number, pointCount: number): number {
  return sampleCount > 1 ? (sampleCount - 1) * (pointCount - 1) : 0;
}

/** The section as the shader reads it. */
export function gpuSection(section: CrossSection): Float32Array {
  const P = section.pointCount;
  const out = new Float32Array(8 * P);
  for (let k = 0; k < P; k++) {
    out[4 * k] = section.points[2 * k];
    out[4 * k + 1] = section.points[2 * k + 1];
    out[4 * k + 2] = section.normals[2 * k];
    out[4 * k + 3] = section.normals[2 * k + 1];
    out[4 * P + 4 * k] = section.v[k];
  }
  return out;
}

/**
 * Pack one strand (positions xyz, frames 9 per sample, from `sampleOffset`) at sample `at` of
 * `target.samples`: sweep.ts's u, step for step (so the texture runs on as it does there), and
 * the strand's end marked. `bounds` (min xyz, max xyz) gains the extent of every ring point, in
 * double precision like sweepInto's, so both paths frame the fabric alike. Returns the u reached.
 */
export function packSweepInto(
  target: GpuSweep,
  at: number,
  positions: Float64Array,
  frames: Float64Array,
  sampleCount: number,
  section: CrossSection,
  options: SweepOptions,
  sampleOffset: number,
  bounds: Float64Array,
): number {
  const invRepeat = 1 / options.repeatLength;
  const uStart = options.uStart ?? 0;
  if (sampleCount <= 0) return uStart;
  if ((at + sampleCount) * GPU_SAMPLE_FLOATS > target.samples.length) throw new RangeError(`GPU sweep target holds ${target.samples.length / GPU_SAMPLE_FLOATS} samples but ${at + sampleCount} are needed.`);
  const P = section.pointCount;
  const sp = section.points;
  const reach = sectionReach(section);
  const out = target.samples;
  let minX = bounds[0], minY = bounds[1], minZ = bounds[2];
  let maxX = bounds[3], maxY = bounds[4], maxZ = bounds[5];
  let c = sampleOffset * 3;
  let f = sampleOffset * 9;
  let o = at * GPU_SAMPLE_FLOATS;
  let px = positions[c];
  let py = positions[c + 1];
  let pz = positions[c + 2];
  let arc = 0;
  let u = uStart;
  for (let j = 0; j < sampleCount; j++, c += 3, f += 9, o += GPU_SAMPLE_FLOATS) {
    const cx = positions[c];
    const cy = positions[c + 1];
    const cz = positions[c + 2];
    const dx = cx - px;
    const dy = cy - py;
    const dz = cz - pz;
    arc += Math.sqrt(dx * dx + dy * dy + dz * dz);
    u = uStart + arc * invRepeat;
    px = cx;
    py = cy;
    pz = cz;
    const nx = frames[f + 3];
    const ny = frames[f + 4];
    const nz = frames[f + 5];
    const bx = frames[f + 6];
    const by = frames[f + 7];
    const bz = frames[f + 8];
    out[o] = cx;
    out[o + 1] = cy;
    out[o + 2] = cz;
    out[o + 3] = u;
    out[o + 4] = nx;
    out[o + 5] = ny;
    out[o + 6] = nz;
    out[o + 7] = j === sampleCount - 1 ? 1 : 0;
    out[o + 8] = bx;
    out[o + 9] = by;
    out[o + 10] = bz;
    out[o + 11] = 0;
    // An axis of the extent is looked at only where a ring point could reach past it: no point
    // lies farther than `reach` from the center (|s·B + t·N| ≤ |(s, t)|, B and N orthonormal), so
    // the bounds are those of every ring point, as sweepInto's, but most samples of a fabric
    // inside them cost three comparisons instead of a ring.
    if (cx - reach <= minX || cx + reach >= maxX) {
      for (let k2 = 0; k2 < 2 * P; k2 += 2) {
        const x = cx + sp[k2] * bx + sp[k2 + 1] * nx;
        if (x < minX) minX = x;
        if (x > maxX) maxX = x;
      }
    }
    if (cy - reach <= minY || cy + reach >= maxY) {
      for (let k2 = 0; k2 < 2 * P; k2 += 2) {
        const y = cy + sp[k2] * by + sp[k2 + 1] * ny;
        if (y < minY) minY = y;
        if (y > maxY) maxY = y;
      }
    }
    if (cz - reach <= minZ || cz + reach >= maxZ) {
      for (let k2 = 0; k2 < 2 * P; k2 += 2) {
        const z = cz + sp[k2] * bz + sp[k2 + 1] * nz;
        if (z < minZ) minZ = z;
        if (z > maxZ) maxZ = z;
      }
    }
  }
  bounds[0] = minX; bounds[1] = minY; bounds[2] = minZ;
  bounds[3] = maxX; bounds[4] = maxY; bounds[5] = maxZ;
  return u;
}

/**
 * How far from the center a ring point of `section` can lie, with a margin for rounding: a
 * relative 1e-9 (frames are unit to about 1e-15) and 1e-9 mm (far above the rounding of any
 * coordinate under 10⁵ mm).
 */
function sectionReach(section: CrossSection): number {
  let r2 = 0;
  for (let k2 = 0; k2 < 2 * section.pointCount; k2 += 2) r2 = Math.max(r2, section.points[k2] ** 2 + section.points[k2 + 1] ** 2);
  return Math.sqrt(r2) * (1 + 1e-9) + 1e-9;
}

/**
 * Vertex `id` of the GPU stream, as the vertex shader computes it (in double precision): for
 * tests, which compare the stream with the CPU mesh's triangles. Writes position, normal, uv
 * into `out` (8 numbers) and returns false for a vertex of an empty quad (a strand's end).
 */
export function gpuSweepVertex(gpu: GpuSweep, id: number, out: Float64Array): boolean {
  const P = gpu.pointCount;
  const quad = Math.floor(id / 6);
  const corner = id - 6 * quad;
  const j = Math.floor(quad / (P - 1));
  const k = quad - j * (P - 1);
  // the corners of triangles (a, b, c), (b, d, c): a = (j, k), b = (j, k+1), c = (j+1, k), d = (j+1, k+1)
  const dj = corner === 2 || corner === 4 || corner === 5 ? 1 : 0;
  const dk = corner === 1 || corner === 3 || corner === 4 ? 1 : 0;
  const S = gpu.samples;
  if (S[j * GPU_SAMPLE_FLOATS + 7] !== 0) return false;
  const o = (j + dj) * GPU_SAMPLE_FLOATS;
  const q = 4 * (k + dk);
  const s = gpu.section[q], t = gpu.section[q + 1], ns = gpu.section[q + 2], nt = gpu.section[q + 3];
  for (let a = 0; a < 3; a++) {
    out[a] = S[o + a] + s * S[o + 8 + a] + t * S[o + 4 + a];
    out[3 + a] = ns * S[o + 8 + a] + nt * S[o + 4 + a];
  }
  out[6] = S[o + 3];
  out[7] = gpu.section[4 * P + 4 * (k + dk)];
  return true;
}
