/**
 * Geometry crosses module boundaries as typed arrays (DESIGN.md "Conventions").
 * render/ wraps these in BufferAttributes without copying.
 */
export interface MeshData {
  /** xyz per vertex, mm. */
  positions: Float32Array;
  /** unit normal per vertex. */
  normals: Float32Array;
  /** uv per vertex: u along the yarn (one texture repeat per repeat length), v across the texture width. */
  uvs: Float32Array;
  /** triangle list, counter-clockwise seen from the side the normals point to. */
  indices: Uint32Array;
}

export function vertexCount(mesh: MeshData): number {
  return mesh.positions.length / 3;
}

export function triangleCount(mesh: MeshData): number {
  return mesh.indices.length / 3;
}
