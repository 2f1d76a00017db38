import type { CrossSection } from './cross-section';
import type { MeshData } from './mesh-data';

/**
 * Sweep a yarn cross-section (§4.1, Fig. 6–7 of the fuzzy-yarn paper) along a sampled centerline.
 * Vertex = c + s·B + t·N, normal = ns·B + nt·N, u = arc length / repeatLength + uStart, v from the
 * section. Written as one tight loop straight into preallocated Float32Arrays: a full fabric is
 * ~2 M vertices and must sweep in a few tens of ms.
 */

export interface SweepOptions {
  /** mm of arc length per one texture repeat along u */
  repeatLength: number;
  /** u at the first sample (so consecutive pieces of one yarn continue their texture) */
  uStart?: number;
}

export const SWEEP_DEFAULTS: SweepOptions = { repeatLength: 1, uStart: 0 };

export function sweepVertexCount(sampleCount: number, section: CrossSection): number {
  return sampleCount > 0 ? sampleCount * section.pointCount : 0;
}

export function sweepIndexCount(sampleCount: number, section: CrossSection): number {
  return sampleCount > 1 ? (sampleCount - 1) * (section.pointCount - 1) * 6 : 0;
}

/**
 * Sweep the section along a sampled centerline (positions xyz per sample, frames 9 per sample, from
 * sampleOffset) into a preallocated MeshData at vertexOffset/indexOffset (in vertices / indices).
 * Indices written are absolute (they include vertexOffset). Returns the u reached at the last
 * sample (arc length / repeatLength + uStart). With `bounds` (min xyz, max xyz), the vertices'
 * extent is merged into it as they are written — in double precision: Math.fround is monotonic,
 * so fround of these is exactly the extent of the Float32 positions (meshBounds), without a
 * second pass over megabytes of vertices.
 */
export function sweepInto(
  target: MeshData,
  vertexOffset: number,
  indexOffset: number,
  positions: Float64Array,
  frames: Float64Array,
  sampleCount: number,
  section: CrossSection,
  options: SweepOptions,
  sampleOffset = 0,
  bounds?: Float64Array,
): number {
  if (sampleCount > 0 && section.pointCount >= 2) {
    const iEnd = indexOffset + sweepIndexCount(sampleCount, section);
    if (iEnd > target.indices.length) throw new RangeError(`Sweep target holds ${target.indices.length} indices but ${iEnd} are needed.`);
  }
  const u = sweepRingsInto(target, vertexOffset, positions, frames, sampleCount, section, options, sampleOffset, bounds);
  if (sampleCount > 0) sweepIndicesInto(target.indices, vertexOffset, indexOffset, sampleCount, section.pointCount);
  return u;
}

/**
 * sweepInto's vertices alone (position, normal, uv of every ring point), for a mesh whose
 * indices are already written: they depend only on the strands' sample counts and the section's
 * point count (fabric/topology-indices.ts keeps them across rebuilds).
 */
export function sweepRingsInto(
  target: MeshData,
  vertexOffset: number,
  positions: Float64Array,
  frames: Float64Array,
  sampleCount: number,
  section: CrossSection,
  options: SweepOptions,
  sampleOffset = 0,
  bounds?: Float64Array,
): number {
  const repeatLength = options.repeatLength;
  if (!(Number.isFinite(repeatLength) && repeatLength > 0)) {
    throw new RangeError(`Sweep repeatLength must be a positive number of millimetres, got ${String(repeatLength)}.`);
  }
  const uStart = options.uStart ?? 0;
  if (sampleCount <= 0) return uStart;
  const P = section.pointCount;
  if (P < 2) throw new RangeError(`A cross-section needs at least 2 points, got ${P}.`);

  // One bounds check up front instead of per vertex.
  const vEnd = vertexOffset + sampleCount * P;
  if (vEnd * 3 > target.positions.length || vEnd * 3 > target.normals.length || vEnd * 2 > target.uvs.length) {
    throw new RangeError(`Sweep target holds ${target.positions.length / 3} vertices but ${vEnd} are needed.`);
  }
  if ((sampleOffset + sampleCount) * 3 > positions.length || (sampleOffset + sampleCount) * 9 > frames.length) {
    throw new RangeError(`Sweep centerline has fewer than ${sampleOffset + sampleCount} samples (positions or frames).`);
  }

  const sp = section.points;
  const sn = section.normals;
  const sv = section.v;
  const pos = target.positions;
  const nor = target.normals;
  const uv = target.uvs;
  const invRepeat = 1 / repeatLength;

  let o3 = vertexOffset * 3;
  let o2 = vertexOffset * 2;
  let c = sampleOffset * 3;
  let f = sampleOffset * 9;
  let px = positions[c];
  let py = positions[c + 1];
  let pz = positions[c + 2];
  let arc = 0;
  let u = uStart;
  let minX = Infinity, minY = Infinity, minZ = Infinity;
  let maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  for (let j = 0; j < sampleCount; j++, c += 3, f += 9) {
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
    for (let k = 0, k2 = 0; k < P; k++, k2 += 2, o3 += 3, o2 += 2) {
      const s = sp[k2];
      const t = sp[k2 + 1];
      const x = cx + s * bx + t * nx;
      const y = cy + s * by + t * ny;
      const z = cz + s * bz + t * nz;
      pos[o3] = x;
      pos[o3 + 1] = y;
      pos[o3 + 2] = z;
      if (x < minX) minX = x;
      if (x > maxX) maxX = x;
      if (y < minY) minY = y;
      if (y > maxY) maxY = y;
      if (z < minZ) minZ = z;
      if (z > maxZ) maxZ = z;
      const ns = sn[k2];
      const nt = sn[k2 + 1];
      nor[o3] = ns * bx + nt * nx;
      nor[o3 + 1] = ns * by + nt * ny;
      nor[o3 + 2] = ns * bz + nt * nz;
      uv[o2] = u;
      uv[o2 + 1] = sv[k];
    }
  }

  if (bounds) {
    if (minX < bounds[0]) bounds[0] = minX;
    if (minY < bounds[1]) bounds[1] = minY;
    if (minZ < bounds[2]) bounds[2] = minZ;
    if (maxX > bounds[3]) bounds[3] = maxX;
    if (maxY > bounds[4]) bounds[4] = maxY;
    if (maxZ > bounds[5]) bounds[5] = maxZ;
  }

  return u;
}

/**
 * The triangles of one strand of `sampleCount` rings of P points from vertex `vertexOffset`,
 * written at `indexOffset` (absolute vertex numbers). Quads (j,k) (j,k+1) (j+1,k) (j+1,k+1) →
 * triangles (a,b,c), (b,d,c): counter-clockwise in (section direction, T); since section
 * normals lie left of travel (cross-section.ts rule), the face normal (section tangent × T)
 * points along the vertex normals.
 */
export function sweepIndicesInto(idx: Uint32Array, vertexOffset: number, indexOffset: number, sampleCount: number, P: number): void {
  let w = indexOffset;
  const rowEnd = P - 1;
  for (let j = 0, a0 = vertexOffset; j < sampleCount - 1; j++, a0 += P) {
    for (let k = 0, a = a0; k < rowEnd; k++, a++, w += 6) {
      const b = a + 1;
      const cc = a + P;
      idx[w] = a;
      idx[w + 1] = b;
      idx[w + 2] = cc;
      idx[w + 3] = b;
      idx[w + 4] = cc + 1;
      idx[w + 5] = cc;
    }
  }
}

/** Convenience: allocate and sweep one piece. */
export function sweep(
  positions: Float64Array,
  frames: Float64Array,
  sampleCount: number,
  section: CrossSection,
  options?: Partial<SweepOptions>,
): MeshData {
  // `??` so an explicit `undefined` in the partial keeps the default.
  const opts: SweepOptions = {
    repeatLength: options?.repeatLength ?? SWEEP_DEFAULTS.repeatLength,
    uStart: options?.uStart ?? SWEEP_DEFAULTS.uStart,
  };
  const nv = sweepVertexCount(sampleCount, section);
  const mesh: MeshData = {
    positions: new Float32Array(nv * 3),
    normals: new Float32Array(nv * 3),
    uvs: new Float32Array(nv * 2),
    indices: new Uint32Array(sweepIndexCount(sampleCount, section)),
  };
  sweepInto(mesh, 0, 0, positions, frames, sampleCount, section, opts, 0);
  return mesh;
}
