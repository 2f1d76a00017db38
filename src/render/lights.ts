/**
 * Lighting presets of Fig. 9 of the fuzzy-yarn paper (§5.2):
 *   none        — no lights; materials are unlit and show the albedo (Fig. 9a),
 *   ambient     — ambient light only (Fig. 9b),
 *   directional — ambient + one directional "parallel" light (Fig. 9c),
 *   vsm         — ambient + directional + variance shadow maps (Fig. 9d).
 * The key light is placed relative to the view (above, left and in front of the camera, like a
 * studio photo of a swatch), and its shadow camera is fitted tightly around the fabric so the
 * half-float VSM depth range is spent on the few millimetres the loops actually span.
 */
import { AmbientLight, DirectionalLight, Group, Matrix4, Vector3, VSMShadowMap, PCFShadowMap } from 'three';
import type { ShadowMapType } from 'three';
import type { LightingPreset } from '../fabric/spec-types';
import type { Bounds } from '../fabric/built-fabric';
import type { ViewFrame } from './views';
import type { BackdropPlane } from './backdrop';

export interface LightingOptions {
  ambientOnly: number;
  ambientWithKey: number;
  keyIntensity: number;
  /** key light direction in the camera frame: x right, y up, z toward the camera. */
  keyDirection: [number, number, number];
  /** shadow-map resolution is chosen for this many texels per mm of fabric… */
  shadowTexelsPerMm: number;
  /**
   * …but at most this many per pixel the fabric covers on screen at the current view (2: the
   * Nyquist rate): shadow detail finer than a pixel is never seen, and a software renderer (the
   * CLI, an embed on a machine without a GPU) pays for every texel of the map and of its blur…
   */
  shadowTexelsPerPixel: number;
  /** …within these bounds (a single loop needs few texels; software GL pays for every one). */
  shadowMapMin: number;
  shadowMapMax: number;
  /** width of the soft VSM penumbra in mm (converted to a blur radius in texels). */
  shadowPenumbraMm: number;
  shadowBlurSamples: number;
  /** depth bias in units of the shadow camera's [0, 1] depth range (negative: toward the light). */
  shadowBias: number;
  /** normal offset in mm: moves the lookup off the surface to keep self-shadowing clean. */
  shadowNormalBias: number;
}

export const LIGHTING_DEFAULTS: LightingOptions = {
  ambientOnly: 2.2,
  ambientWithKey: 0.7,
  keyIntensity: 2.6,
  keyDirection: [-0.55, 0.75, 1],
  shadowTexelsPerMm: 32,
  shadowTexelsPerPixel: 2,
  shadowMapMin: 512,
  shadowMapMax: 2048,
  shadowPenumbraMm: 0.12,
  shadowBlurSamples: 12,
  shadowBias: -0.0015,
  shadowNormalBias: 0.02,
};

export interface LightRig {
  group: Group;
  ambient: AmbientLight;
  key: DirectionalLight;
  /** the fabric's extent across the key light's shadow camera, mm (0 while it casts no shadow). */
  shadowExtentMm: number;
  /**
   * log2 of the map's size over the size it would have at full detail (shadowMapSizeFor without the
   * screen's cap): 0, or −1 for a map half as fine. A texture the shadow pass samples is read that
   * much finer than the map's own texels would ask, so what casts shadow does not change with the
   * map's resolution (yarn-material.ts hashed shadows).
   */
  shadowTextureLodBias: number;
}

export function createLightRig(): LightRig {
  const group = new Group();
  group.name = 'lights';
  const ambient = new AmbientLight(0xffffff, 1);
  const key = new DirectionalLight(0xffffff, 1);
  key.name = 'key';
  group.add(ambient, key, key.target);
  return { group, ambient, key, shadowExtentMm: 0, shadowTextureLodBias: 0 };
}

export function shadowMapTypeFor(preset: LightingPreset): ShadowMapType {
  return preset === 'vsm' ? VSMShadowMap : PCFShadowMap;
}

/**
 * Sets intensities, key position and the shadow camera for one preset, bounds and view;
 * `pixelsPerMm`: how many drawing-buffer pixels a mm of fabric covers at the current view
 * (the shadow map's resolution follows it, shadowMapSizeFor).
 */
export function applyLighting(
  rig: LightRig,
  preset: LightingPreset,
  bounds: Bounds,
  view: ViewFrame,
  receiver: BackdropPlane | null = null,
  pixelsPerMm = Infinity,
  options: LightingOptions = LIGHTING_DEFAULTS,
): void {
  const { ambient, key } = rig;
  ambient.visible = preset !== 'none';
  key.visible = preset === 'directional' || preset === 'vsm';
  ambient.intensity = preset === 'ambient' ? options.ambientOnly : options.ambientWithKey;
  key.intensity = options.keyIntensity;
  key.castShadow = preset === 'vsm';

  const min = new Vector3(...bounds.min);
  const max = new Vector3(...bounds.max);
  const center = min.clone().add(max).multiplyScalar(0.5);
  const radius = Math.max(max.distanceTo(min) / 2, 1e-3);
  const [dx, dy, dz] = options.keyDirection;
  const dir = new Vector3()
    .addScaledVector(view.right, dx)
    .addScaledVector(view.up, dy)
    .addScaledVector(view.back, dz)
    .normalize();
  key.position.copy(center).addScaledVector(dir, radius * 4);
  key.target.position.copy(center);
  key.updateMatrixWorld();
  key.target.updateMatrixWorld();
  rig.shadowExtentMm = key.castShadow ? fitShadowCamera(key, min, max, receiver, pixelsPerMm, options) : 0;
  rig.shadowTextureLodBias = key.castShadow ? Math.log2(key.shadow.mapSize.x / shadowMapSizeFor(rig.shadowExtentMm, Infinity, options)) : 0;
}

/** Orthographic shadow frustum around the eight corners of the bounds, in light space; returns the bounds' extent across it. */
function fitShadowCamera(key: DirectionalLight, min: Vector3, max: Vector3, receiver: BackdropPlane | null, pixelsPerMm: number, o: LightingOptions): number {
  const shadow = key.shadow;
  const cam = shadow.camera;
  cam.position.copy(key.position);
  cam.lookAt(key.target.position);
  cam.updateMatrixWorld();
  const toLight = new Matrix4().copy(cam.matrixWorld).invert();
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity, z0 = Infinity, z1 = -Infinity;
  const p = new Vector3();
  for (let i = 0; i < 8; i++) {
    p.set(i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z).applyMatrix4(toLight);
    x0 = Math.min(x0, p.x); x1 = Math.max(x1, p.x);
    y0 = Math.min(y0, p.y); y1 = Math.max(y1, p.y);
    z0 = Math.min(z0, p.z); z1 = Math.max(z1, p.z);
  }
  const extent = Math.max(x1 - x0, y1 - y0);
  const size = shadowMapSizeFor(extent, pixelsPerMm, o);
  const radius = Math.min(Math.max(o.shadowPenumbraMm * (size / extent), 1.5), o.shadowBlurSamples * 0.75);
  // a margin of a few blur radii so the softened edge of the map never reaches the fabric.
  const margin = extent * ((2 * radius) / size) + 0.02 * extent + 0.05;
  cam.left = x0 - margin; cam.right = x1 + margin;
  cam.bottom = y0 - margin; cam.top = y1 + margin;
  if (receiver) {
    // the backdrop must lie inside the depth range wherever the map covers it, or the part
    // beyond `far` would read as lit (three.js treats z > 1 as outside the shadow frustum).
    const n = receiver.normal.clone().transformDirection(toLight);
    const q = receiver.point.clone().applyMatrix4(toLight);
    if (Math.abs(n.z) > 1e-6) {
      for (const [x, y] of [[cam.left, cam.bottom], [cam.right, cam.bottom], [cam.left, cam.top], [cam.right, cam.top]]) {
        const z = q.z - (n.x * (x - q.x) + n.y * (y - q.y)) / n.z;
        z0 = Math.min(z0, z);
      }
    }
  }
  // the camera looks down −z in its own frame: near/far are −z1 … −z0.
  const depthMargin = 0.05 * (z1 - z0) + 0.05;
  cam.near = Math.max(-z1 - depthMargin, 1e-3);
  cam.far = -z0 + depthMargin;
  cam.updateProjectionMatrix();
  shadow.mapSize.set(size, size);
  shadow.radius = radius;
  shadow.blurSamples = o.shadowBlurSamples;
  shadow.bias = o.shadowBias;
  shadow.normalBias = o.shadowNormalBias;
  shadow.needsUpdate = true;
  return extent;
}

/**
 * Power-of-two map size giving about `shadowTexelsPerMm` over `extentMm`, or fewer where the
 * fabric covers fewer than `1 / shadowTexelsPerPixel` of that in pixels on screen, clamped.
 */
export function shadowMapSizeFor(extentMm: number, pixelsPerMm = Infinity, o: LightingOptions = LIGHTING_DEFAULTS): number {
  const want = Math.max(extentMm, 1e-3) * Math.min(o.shadowTexelsPerMm, o.shadowTexelsPerPixel * pixelsPerMm);
  const pow2 = 2 ** Math.ceil(Math.log2(want));
  return Math.min(Math.max(pow2, o.shadowMapMin), o.shadowMapMax);
}
