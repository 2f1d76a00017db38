/**
 * Geometry of a GPU-swept yarn (yarn/gpu-sweep.ts, sweep-shader.ts): its samples and section as
 * float textures, and BufferGeometries that only say how many vertices to draw (six a quad, no
 * index buffer; the shader computes each from gl_VertexID). A `position` attribute of one vertex
 * stands in for the count three.js reads the draw's length from; the shader never reads it.
 * Big loop-by-loop yarns are drawn in pieces along the yarn, as chunk-geometry.ts does for CPU
 * meshes: each a draw range of the one stream, with its own box.
 */
import { Box3, BufferAttribute, BufferGeometry, DataTexture, FloatType, NearestFilter, RGBAFormat, Sphere, Vector3 } from 'three';
import { GPU_SAMPLE_FLOATS, gpuQuadCount, type GpuSweep } from '../yarn/gpu-sweep';
import { CHUNKED_PAST, CHUNK_TRIANGLES } from './chunk-geometry';
import type { SweepUniforms } from './sweep-shader';

function floatTexture(data: Float32Array, width: number, height: number): DataTexture {
  const t = new DataTexture(data, width, height, RGBAFormat, FloatType);
  t.minFilter = NearestFilter;
  t.magFilter = NearestFilter;
  t.generateMipmaps = false;
  t.needsUpdate = true;
  return t;
}

/** Width and height (texels) of a swept yarn's samples texture. */
export function sweepTextureSize(gpu: GpuSweep): [number, number] {
  return [3 * gpu.rowSamples, gpu.samples.length / (GPU_SAMPLE_FLOATS * gpu.rowSamples)];
}

/** The two textures of a swept yarn, as its materials' uniforms read them. */
export function sweepUniforms(gpu: GpuSweep): SweepUniforms {
  const [width, rows] = sweepTextureSize(gpu);
  return {
    sweepSamples: { value: floatTexture(gpu.samples, width, rows) },
    sweepSection: { value: floatTexture(gpu.section, gpu.pointCount, 2) },
    sweepRing: { value: gpu.pointCount - 1 },
    sweepRow: { value: gpu.rowSamples },
  };
}

export function disposeSweepUniforms(u: SweepUniforms): void {
  u.sweepSamples.value?.dispose();
  u.sweepSection.value?.dispose();
}

/** How far a ring point lies from its sample at most (the section's reach): culling boxes of pieces. */
function sectionReach(gpu: GpuSweep): number {
  let r = 0;
  for (let k = 0; k < gpu.pointCount; k++) r = Math.max(r, Math.hypot(gpu.section[4 * k], gpu.section[4 * k + 1]));
  return r;
}

/** Strand ends among samples [j0, j1) (their quads to the next strand are drawn empty). */
function strandEnds(gpu: GpuSweep, j0: number, j1: number): number {
  let n = 0;
  for (let j = j0; j < j1; j++) if (gpu.samples[GPU_SAMPLE_FLOATS * j + 7] !== 0) n++;
  return n;
}

function streamGeometry(gpu: GpuSweep, start: number, count: number, box: Box3): BufferGeometry {
  const ring = gpu.pointCount - 1;
  const quads = gpuQuadCount(gpu.sampleCount, gpu.pointCount);
  const g = new BufferGeometry();
  const position = new BufferAttribute(new Float32Array(3), 3);
  (position as { count: number }).count = 6 * quads; // the stream's length (three.js bounds a non-indexed draw by it)
  g.setAttribute('position', position);
  g.setDrawRange(6 * start, 6 * count);
  // the triangles it really draws (renderInfo, the level of detail): not the empty quads between strands
  g.userData.triangles = 2 * (count - ring * strandEnds(gpu, start / ring, (start + count) / ring));
  g.boundingBox = box;
  g.boundingSphere = box.getBoundingSphere(new Sphere());
  return g;
}

/**
 * The swept yarn's geometry (`bounds`: its box), or, `chunked` and past CHUNKED_PAST triangles,
 * its pieces of about CHUNK_TRIANGLES each, sharing the textures.
 */
export function sweptGeometries(gpu: GpuSweep, bounds: Box3, chunked: boolean): BufferGeometry[] {
  const ring = gpu.pointCount - 1;
  const quads = gpuQuadCount(gpu.sampleCount, gpu.pointCount);
  if (!chunked || 2 * quads <= CHUNKED_PAST) return [streamGeometry(gpu, 0, quads, bounds.clone())];
  const reach = sectionReach(gpu);
  const step = Math.max(1, Math.floor(CHUNK_TRIANGLES / (2 * ring))); // samples a piece
  const out: BufferGeometry[] = [];
  const S = gpu.samples;
  const v = new Vector3();
  for (let j0 = 0; j0 + 1 < gpu.sampleCount; j0 += step) {
    const j1 = Math.min(gpu.sampleCount - 1, j0 + step); // quads of samples [j0, j1), reaching sample j1
    const box = new Box3();
    for (let j = j0; j <= j1; j++) box.expandByPoint(v.set(S[GPU_SAMPLE_FLOATS * j], S[GPU_SAMPLE_FLOATS * j + 1], S[GPU_SAMPLE_FLOATS * j + 2]));
    out.push(streamGeometry(gpu, j0 * ring, (j1 - j0) * ring, box.expandByScalar(reach)));
  }
  return out;
}

/** Triangles a geometry's draw makes (its index or its vertex stream, within the draw range; a swept stream's own count). */
export function drawnTriangles(geometry: BufferGeometry): number {
  if (typeof geometry.userData.triangles === 'number') return geometry.userData.triangles;
  const total = geometry.index ? geometry.index.count : (geometry.getAttribute('position')?.count ?? 0);
  const { start, count } = geometry.drawRange;
  return Math.floor(Math.max(0, Math.min(total, start + count) - start) / 3);
}
