/**
 * A shadow catcher behind the fabric: an invisible plane that only shows the fabric's VSM
 * shadow, like the surface a swatch is photographed on. Placed a small gap behind the fabric
 * relative to the view (front/iso: below −z, back: above +z); hidden in the side view, where
 * it would be seen edge-on.
 */
import { Mesh, PlaneGeometry, ShadowMaterial, Vector3 } from 'three';
import type { ViewName } from '../fabric/spec-types';
import type { Bounds } from '../fabric/built-fabric';

export interface BackdropOptions {
  /** darkness of the cast shadow on the backdrop. */
  opacity: number;
  /** gap between the fabric's back and the backdrop, as a share of the fabric's z extent. */
  gap: number;
}

export const BACKDROP_DEFAULTS: BackdropOptions = { opacity: 0.45, gap: 0.15 };

export interface BackdropPlane {
  /** a point on the plane and its normal (toward the fabric). */
  point: Vector3;
  normal: Vector3;
}

export class Backdrop {
  readonly mesh: Mesh<PlaneGeometry, ShadowMaterial>;

  constructor(private readonly options: BackdropOptions = BACKDROP_DEFAULTS) {
    this.mesh = new Mesh(new PlaneGeometry(1, 1), new ShadowMaterial({ opacity: options.opacity, depthWrite: false }));
    this.mesh.name = 'backdrop';
    this.mesh.receiveShadow = true;
    this.mesh.castShadow = false;
    this.mesh.renderOrder = -1;
  }

  /** Positions the plane for `view` (or hides it) and returns it for the shadow-camera fit. */
  place(bounds: Bounds, view: ViewName, enabled: boolean): BackdropPlane | null {
    const show = enabled && view !== 'side';
    this.mesh.visible = show;
    if (!show) return null;
    const [x0, y0, z0] = bounds.min;
    const [x1, y1, z1] = bounds.max;
    const gap = Math.max((z1 - z0) * this.options.gap, 0.05);
    const fromBack = view === 'back';
    const z = fromBack ? z1 + gap : z0 - gap;
    const size = Math.max(x1 - x0, y1 - y0) * 4 + 10;
    this.mesh.position.set((x0 + x1) / 2, (y0 + y1) / 2, z);
    this.mesh.rotation.set(fromBack ? Math.PI : 0, 0, 0);
    this.mesh.scale.set(size, size, 1);
    this.mesh.updateMatrixWorld();
    return { point: this.mesh.position.clone(), normal: new Vector3(0, 0, fromBack ? -1 : 1) };
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
  }
}
