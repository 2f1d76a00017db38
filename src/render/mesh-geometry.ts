/**
 * A built yarn's CPU mesh as a three.js BufferGeometry (its typed arrays wrapped, not copied),
 * and a built yarn's own box.
 */
import { Box3, BufferAttribute, BufferGeometry, Sphere, Vector3 } from 'three';
import type { BuiltYarn } from '../fabric/built-fabric';
import type { MeshData } from '../yarn/mesh-data';

/** A built yarn's own box (its mesh's extent, from the build, or read from its positions). */
export function meshBox(y: BuiltYarn): Box3 {
  if (y.meshBounds) return new Box3(new Vector3(...y.meshBounds.min), new Vector3(...y.meshBounds.max));
  return new Box3().setFromArray(y.mesh.positions);
}

export function geometryFromMesh(mesh: MeshData, bounds?: Box3): BufferGeometry {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(mesh.positions, 3));
  g.setAttribute('normal', new BufferAttribute(mesh.normals, 3));
  g.setAttribute('uv', new BufferAttribute(mesh.uvs, 2));
  g.setIndex(new BufferAttribute(mesh.indices, 1));
  if (bounds) {
    // the builder already knows the bounds; skip a pass over every vertex.
    g.boundingBox = bounds.clone();
    g.boundingSphere = bounds.getBoundingSphere(new Sphere());
  } else {
    g.computeBoundingBox();
    g.computeBoundingSphere();
  }
  return g;
}

