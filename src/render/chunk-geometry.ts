import { Box3, BufferAttribute, BufferGeometry, Sphere, Vector3 } from 'three';
import type { MeshData } from '../yarn/mesh-data';

/** Loop-by-loop geometries past this many triangles (a fabric a close view should not draw whole) are drawn in pieces. */
export const CHUNKED_PAST = 1_000_000;
/** Triangles of one piece (chunkGeometries): some forty loops of yarn. */
export const CHUNK_TRIANGLES = 16_384;

/**
 * A big geometry as pieces along its index buffer (the sweep writes the yarn in order, so a run of
 * triangles is a stretch of yarn, compact in space), each with its own bounds and sharing the
 * vertex buffers, so a close view draws only the pieces it sees (cullInstances). One piece: [geometry].
 */
export function chunkGeometries(geometry: BufferGeometry, mesh: MeshData): BufferGeometry[] {
  const indices = mesh.indices;
  if (indices.length <= 3 * CHUNKED_PAST) return [geometry];
  const out: BufferGeometry[] = [];
  const p = mesh.positions;
  for (let start = 0; start < indices.length; start += 3 * CHUNK_TRIANGLES) {
    const part = indices.subarray(start, Math.min(indices.length, start + 3 * CHUNK_TRIANGLES));
    const g = new BufferGeometry();
    for (const name of ['position', 'normal', 'uv']) g.setAttribute(name, geometry.getAttribute(name));
    g.setIndex(new BufferAttribute(part, 1));
    const box = new Box3();
    const v = new Vector3();
    for (let i = 0; i < part.length; i++) box.expandByPoint(v.set(p[3 * part[i]], p[3 * part[i] + 1], p[3 * part[i] + 2]));
    g.boundingBox = box;
    g.boundingSphere = box.getBoundingSphere(new Sphere());
    out.push(g);
  }
  return out;
}
