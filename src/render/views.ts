/**
 * Camera views fitted to the fabric bounds. Model axes (DESIGN.md): +x along a course, +y along
 * a wale, +z the fabric normal toward the viewer (technical face).
 *   front — from +z;  back — from −z (technical back, mirrored in x);
 *   side  — looking along −x at the fabric's edge, so the z-profile of the loops shows
 *           (the "left views" of Fig. 7d–f and Fig. 8b/8d);
 *   iso   — from front, right and above.
 */
import { PerspectiveCamera, Vector3 } from 'three';
import type { ViewName } from '../fabric/spec-types';
import type { Bounds, BuiltFabric } from '../fabric/built-fabric';

/** Orthonormal camera frame: back points from the target toward the camera. */
export interface ViewFrame {
  right: Vector3;
  up: Vector3;
  back: Vector3;
}

export interface ViewOptions {
  /** vertical field of view, degrees: narrow, like a macro lens, to keep the loops undistorted. */
  fov: number;
  /** share of the frame the fabric fills along its tighter axis. */
  fill: number;
}

export const VIEW_DEFAULTS: ViewOptions = { fov: 24, fill: 0.9 };

export function viewFrame(view: ViewName): ViewFrame {
  let back: Vector3;
  let up = new Vector3(0, 1, 0);
  switch (view) {
    case 'front': back = new Vector3(0, 0, 1); break;
    case 'back': back = new Vector3(0, 0, -1); break;
    case 'side': back = new Vector3(1, 0, 0); break;
    case 'iso': back = new Vector3(0.75, 0.55, 1).normalize(); break;
  }
  const right = new Vector3().crossVectors(up, back).normalize();
  up = new Vector3().crossVectors(back, right).normalize();
  return { right, up, back };
}

export interface FittedView {
  frame: ViewFrame;
  position: Vector3;
  target: Vector3;
  near: number;
  far: number;
}

/**
 * The closest camera distance along `frame.back` at which all eight bound corners fit in the
 * frustum (per corner: distance ≥ depth + lateral / tan(half-angle)).
 */
export function fitView(bounds: Bounds, view: ViewName, aspect: number, options: ViewOptions = VIEW_DEFAULTS): FittedView {
  const frame = viewFrame(view);
  const min = new Vector3(...bounds.min);
  const max = new Vector3(...bounds.max);
  const target = min.clone().add(max).multiplyScalar(0.5);
  const tanV = Math.tan((options.fov * Math.PI) / 360) * options.fill;
  const tanH = tanV * aspect;
  let dist = 0;
  let maxDepth = 0;
  const c = new Vector3();
  for (let i = 0; i < 8; i++) {
    c.set(i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z).sub(target);
    const depth = c.dot(frame.back);
    const x = Math.abs(c.dot(frame.right));
    const y = Math.abs(c.dot(frame.up));
    dist = Math.max(dist, depth + x / tanH, depth + y / tanV);
    maxDepth = Math.max(maxDepth, Math.abs(depth));
  }
  dist = Math.max(dist, 1e-2);
  const position = target.clone().addScaledVector(frame.back, dist);
  const radius = max.distanceTo(min) / 2 + 1e-3;
  return {
    frame,
    position,
    target,
    ...depthRange(dist, radius, maxDepth),
  };
}

/**
 * Near and far planes for a camera `dist` from the middle of a fabric of bounding radius
 * `radius` whose depth toward the camera is at most `maxDepth`: the fitted view's, and the
 * viewer's again whenever the camera moves (zoomed in, the fitted near plane would cut the fabric away).
 */
export function depthRange(dist: number, radius: number, maxDepth: number): { near: number; far: number } {
  return { near: Math.max(dist - radius * 1.5, dist * 0.02), far: dist + radius * 3 + maxDepth };
}

export function applyView(camera: PerspectiveCamera, fitted: FittedView, options: ViewOptions = VIEW_DEFAULTS): void {
  camera.fov = options.fov;
  camera.position.copy(fitted.position);
  camera.up.copy(fitted.frame.up);
  camera.near = fitted.near;
  camera.far = fitted.far;
  camera.lookAt(fitted.target);
  camera.updateProjectionMatrix();
  camera.updateMatrixWorld();
}

/** The frame of the camera as it is now (after the user orbited), for placing the key light. */
export function frameOfCamera(camera: PerspectiveCamera): ViewFrame {
  const e = camera.matrixWorld.elements;
  return {
    right: new Vector3(e[0], e[1], e[2]).normalize(),
    up: new Vector3(e[4], e[5], e[6]).normalize(),
    back: new Vector3(e[8], e[9], e[10]).normalize(),
  };
}

/**
 * The box a view is framed on: the yarn centerlines grown by half the texture width
 * H/2 = r + fuzz width of the widest yarn. It depends on the path and the yarn's nominal width
 * only, not on the section model, so tube, ribbon and grooved ribbon of one spec are framed
 * identically and their widths compare directly (Fig. 7: fuzz "increases the loop width").
 *
 * A replicated yarn stores the centerlines of its tile only: its box is the tile's box swept
 * over the instance offsets (translations only, so the union of the copies' boxes is the tile
 * box grown by the offsets' own min and max). Every view (front, back, side, iso) fits the
 * same whole-fabric box.
 */
export function framingBounds(fabric: BuiltFabric): Bounds {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  let grow = 0;
  for (const y of fabric.yarns) {
    grow = Math.max(grow, y.yarn.coreDiameter / 2 + y.yarn.fuzzWidth);
    const tile = centerlineBox(y.centerlines);
    if (!tile) continue;
    const inst = y.instances;
    if (inst && inst.count <= 0) continue;
    const lo = [0, 0, 0];
    const hi = [0, 0, 0];
    if (inst) {
      lo.fill(Infinity);
      hi.fill(-Infinity);
      for (let i = 0; i < inst.count; i++) {
        for (let k = 0; k < 3; k++) {
          const v = inst.offsets[3 * i + k];
          if (v < lo[k]) lo[k] = v;
          if (v > hi[k]) hi[k] = v;
        }
      }
    }
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k], tile.min[k] + lo[k]);
      max[k] = Math.max(max[k], tile.max[k] + hi[k]);
    }
  }
  if (min[0] === Infinity) return fabric.bounds;
  return {
    min: [min[0] - grow, min[1] - grow, min[2] - grow],
    max: [max[0] + grow, max[1] + grow, max[2] + grow],
  };
}

function centerlineBox(lines: Float64Array[]): Bounds | null {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const line of lines) {
    for (let i = 0; i < line.length; i += 3) {
      for (let k = 0; k < 3; k++) {
        const v = line[i + k];
        if (v < min[k]) min[k] = v;
        if (v > max[k]) max[k] = v;
      }
    }
  }
  return min[0] === Infinity ? null : { min, max };
}
