/**
 * One viewer = renderer + scene + camera + lights + the current fabric. It renders on demand
 * (a change or a control move schedules one frame), never in a busy loop, so headless pages
 * stay idle between screenshots.
 */
import { Color, Frustum, Matrix4, PerspectiveCamera, Scene, Vector2 } from 'three';
import type { InstancedMesh, Mesh, Object3D, WebGLRenderer } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { BuiltFabric } from '../fabric/built-fabric';
import type { RenderSpec } from '../fabric/spec-types';
import { Backdrop } from './backdrop';
import { FabricStandIn } from './fabric-stand-in';
import { drawnTriangles } from './swept-geometry';
import { FabricScene } from './fabric-scene';
import type { AppearanceResolver, FabricGeometryInfo, YarnLook } from './fabric-scene';
import { applyLighting, createLightRig, shadowMapSizeFor, shadowMapTypeFor } from './lights';
import { SHADOW_TEXTURE_LOD_BIAS } from './yarn-material';
import type { BackdropPlane } from './backdrop';
import type { ViewFrame } from './views';
import type { LightRig } from './lights';
import { RENDERER_DEFAULTS, createControls, createRenderer } from './renderer';
import { applyView, depthRange, fitView, framingBounds } from './views';

/** Lighting "none" is the unlit Fig. 9a material; the fuzz key picks soft or cut-out fuzz. */
function lookOf(render: RenderSpec): YarnLook {
  return { unlit: render.lighting === 'none', fuzz: render.fuzz };
}

/** The most triangles a frame's main pass draws of a fabric before a stand-in takes over (issue 13 item 8). */
export const LOD_TRIANGLES = 2_000_000;

const bufferSize = new Vector2();
const cullFrustum = new Frustum();
const cullMatrix = new Matrix4();

/** An onAfterRender that adds the triangles its mesh drew (its draw range or group, times its instances) to `viewer.triangles`. */
function countTrianglesInto(viewer: { triangles: number }): Object3D['onAfterRender'] {
  return function (this: Object3D, _renderer, _scene, _camera, geometry, _material, group) {
    const range = group as unknown as { start: number; count: number } | null; // (a geometry group, typed as a Group)
    let triangles = drawnTriangles(geometry);
    if (range) {
      const total = geometry.index ? geometry.index.count : (geometry.getAttribute('position')?.count ?? 0);
      triangles = Math.floor(Math.max(0, Math.min(total, range.start + range.count) - range.start) / 3);
    }
    const mesh = this as InstancedMesh;
    viewer.triangles += triangles * (mesh.isInstancedMesh ? mesh.count : 1);
  };
}

export class FabricViewer {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(24, 1, 0.1, 1000);
  readonly controls: OrbitControls;
  private readonly rig: LightRig;
  private readonly fabricScene: FabricScene;
  private readonly backdrop = new Backdrop();
  private frameRequested = 0;
  private renderSpec: RenderSpec | null = null;
  /** the fitted view's frame and the backdrop the lights were last fitted with (applyLighting), kept to fit the shadow map again when the view's scale changes. */
  private lit: { frame: ViewFrame; receiver: BackdropPlane | null } | null = null;
  private readonly resizeObserver: ResizeObserver | null = null;
  /** the user turned, panned or zoomed the camera since the view was last fitted: a resize keeps their camera. */
  private moved = false;
  /** the auto-rotate frame loop's request, 0 when it is off. */
  private spin = 0;
  private disposed = false;
  /** the far view's stand-in (fabric-stand-in.ts). */
  private readonly standIn: FabricStandIn;
  /** true between webglcontextlost and webglcontextrestored (nothing can be drawn). */
  contextLost = false;
  /** told when the camera leaves its fitted view (true) or is fitted again (false). */
  onCameraMoved: ((moved: boolean) => void) | null = null;
  /** frames drawn so far (tests and the page API can tell a new frame happened). */
  frames = 0;
  /** draw calls of the last frame: shadow pass, VSM blur passes and the scene. */
  drawCalls = 0;
  /** texels a side of the VSM shadow map the last frame drew (0: none). */
  shadowMapSize = 0;
  /** triangles of the fabric the last frame's main pass drew (every instance; the shadow pass and the backdrop not counted). */
  triangles = 0;
  /** Each mesh's onAfterRender (called as a method of the mesh drawn, in the main pass only). */
  private readonly countTriangles = countTrianglesInto(this);

  constructor(readonly canvas: HTMLCanvasElement, resolveAppearance: AppearanceResolver) {
    this.renderer = createRenderer(canvas);
    this.fabricScene = new FabricScene(resolveAppearance);
    this.fabricScene.maxTextureSize = this.renderer.capabilities.maxTextureSize;
    this.rig = createLightRig();
    this.scene.add(this.fabricScene.group, this.rig.group, this.backdrop.mesh);
    this.controls = createControls(this.camera, canvas, () => this.requestRender());
    this.standIn = new FabricStandIn(this.renderer, this.scene, canvas, this.fabricScene, this.backdrop.mesh, this.countTriangles);
    // (a click with no drag starts and ends without a change: the camera did not move)
    let interacting = false;
    this.controls.addEventListener('start', () => (interacting = true));
    this.controls.addEventListener('end', () => (interacting = false));
    this.controls.addEventListener('change', () => {
      if (interacting) this.setMoved(true);
      this.fitDepthRange();
    });
    // a double click puts the fitted view back (the embed has no panel to pick a view with)
    canvas.addEventListener('dblclick', () => this.resetView());
    // A lost WebGL context (the GPU reset, the browser reclaimed it) comes back with every buffer
    // and texture uploaded again by three.js from the CPU copies the fabric keeps: draw the fabric
    // again (shadow map included), as it was.
    canvas.addEventListener('webglcontextlost', () => (this.contextLost = true));
    canvas.addEventListener('webglcontextrestored', () => {
      this.contextLost = false;
      this.renderer.shadowMap.needsUpdate = true;
      this.requestRender();
    });
    this.resize();
    this.followPixelRatio();
    if (typeof ResizeObserver !== 'undefined') {
      this.resizeObserver = new ResizeObserver(() => this.fitToSize());
      this.resizeObserver.observe(canvas);
    }
  }

  /**
   * After the canvas may have changed size (or the device pixel ratio: a page zoom, another
   * screen): the drawing buffer follows it and, unless the user
   * has moved the camera, the fabric is framed again for the new aspect (narrowing the window
   * used to crop it).
   */
  fitToSize(): void {
    if (!this.resize()) return;
    const fabric = this.fabricScene.current;
    if (!this.moved && fabric && this.renderSpec) this.applyRenderSpec(this.renderSpec, fabric);
    else this.requestRender();
  }

  /**
   * The drawing buffer follows the device pixel ratio when it changes (the window moved to another
   * screen, the page zoomed): a media query on the current ratio fires once when it stops matching.
   */
  private followPixelRatio(): void {
    if (typeof matchMedia !== 'function') return;
    const ratio = globalThis.devicePixelRatio || 1;
    matchMedia(`(resolution: ${ratio}dppx)`).addEventListener(
      'change',
      () => {
        if (this.disposed) return;
        this.fitToSize();
        this.followPixelRatio();
      },
      { once: true },
    );
  }

  /**
   * Near and far planes for the camera's distance now (views.ts depthRange, the fitted view's
   * rule): zoomed in on a large fabric, the fitted near plane (metres away) would cut away
   * everything in front of it.
   */
  private fitDepthRange(): void {
    const fabric = this.fabricScene.current;
    if (!fabric) return;
    const { min, max } = fabric.bounds;
    const radius = Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) / 2 + 1e-3;
    const dist = Math.max(this.camera.position.distanceTo(this.controls.target), 1e-2);
    // (any view: the depth toward the camera is at most the radius)
    const { near, far } = depthRange(dist, radius, radius);
    if (near === this.camera.near && far === this.camera.far) return;
    this.camera.near = near;
    this.camera.far = far;
    this.camera.updateProjectionMatrix();
  }

  /** The fitted view of the current render settings, whatever the user did with the camera. */
  resetView(): void {
    const fabric = this.fabricScene.current;
    if (fabric && this.renderSpec) this.applyRenderSpec(this.renderSpec, fabric);
  }

  private setMoved(moved: boolean): void {
    if (this.moved === moved) return;
    this.moved = moved;
    this.onCameraMoved?.(moved);
  }

  get fabric(): BuiltFabric | null {
    return this.fabricScene.current;
  }

  /** Matches the drawing buffer to the canvas's CSS size and the device pixel ratio; true when it changed. */
  resize(): boolean {
    const w = Math.max(1, Math.round(this.canvas.clientWidth || this.canvas.width));
    const h = Math.max(1, Math.round(this.canvas.clientHeight || this.canvas.height));
    const size = this.renderer.getSize(new Vector2());
    const ratio = Math.min(globalThis.devicePixelRatio || 1, RENDERER_DEFAULTS.maxPixelRatio);
    if (size.x === w && size.y === h && ratio === this.renderer.getPixelRatio()) return false;
    this.renderer.setPixelRatio(ratio);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    return true;
  }

  /** Shows `fabric` with `render` settings; refits the camera to the new bounds. */
  show(fabric: BuiltFabric, render: RenderSpec = fabric.spec.render): void {
    this.fabricScene.setFabric(fabric, lookOf(render));
    this.applyRenderSpec(render, fabric);
  }

  /** Changes view / lighting / background without rebuilding the geometry. */
  setRenderSpec(render: RenderSpec): void {
    const fabric = this.fabricScene.current;
    if (!fabric) return;
    this.fabricScene.setLook(lookOf(render));
    this.applyRenderSpec(render, fabric);
  }

  private applyRenderSpec(render: RenderSpec, fabric: BuiltFabric): void {
    this.renderSpec = render;
    this.resize();
    this.scene.background = new Color(render.background);
    const fitted = fitView(framingBounds(fabric), render.view, this.camera.aspect);
    applyView(this.camera, fitted);
    this.controls.target.copy(fitted.target);
    this.controls.update();
    this.setMoved(false);
    const vsm = render.lighting === 'vsm';
    const receiver = this.backdrop.place(fabric.bounds, render.view, vsm);
    this.lit = { frame: fitted.frame, receiver };
    this.applyLit();
    const type = shadowMapTypeFor(render.lighting);
    if (this.renderer.shadowMap.type !== type) {
      this.renderer.shadowMap.type = type;
      this.renderer.shadowMap.needsUpdate = true;
    }
    this.renderer.shadowMap.enabled = vsm;
    this.requestRender();
  }

  /** Schedules one frame on the next animation frame (coalesces repeated requests). */
  requestRender(): void {
    if (this.frameRequested) return;
    this.frameRequested = requestAnimationFrame(() => {
      this.frameRequested = 0;
      this.renderNow();
    });
  }

  renderNow(): void {
    if (this.frameRequested) {
      cancelAnimationFrame(this.frameRequested);
      this.frameRequested = 0;
    }
    // every mesh of the fabric counts what it draws in the main pass (onAfterRender: the shadow pass calls
    // onAfterShadow instead), so `triangles` is the main pass's, fuzz pass included
    this.triangles = 0;
    this.followShadowResolution();
    this.cull();
    this.fabricScene.group.traverse((o) => {
      if ((o as Mesh).isMesh && o.onAfterRender !== this.countTriangles) o.onAfterRender = this.countTriangles;
    });
    this.renderer.render(this.scene, this.camera);
    this.shadowMapSize = this.renderer.shadowMap.enabled && this.rig.key.castShadow ? this.rig.key.shadow.mapSize.x : 0;
    this.drawCalls = this.renderer.info.render.calls;
    this.frames++;
  }

  private applyLit(): void {
    const { lit, renderSpec } = this;
    const fabric = this.fabricScene.current;
    if (!lit || !renderSpec || !fabric) return;
    applyLighting(this.rig, renderSpec.lighting, fabric.bounds, lit.frame, lit.receiver, this.pixelsPerMm());
    SHADOW_TEXTURE_LOD_BIAS.value = this.rig.shadowTextureLodBias;
  }

  /**
   * The shadow map's resolution follows the fabric's scale on screen (lights.ts shadowMapSizeFor):
   * a zoom, a resize or a larger screenshot that needs another size fits the map again first.
   */
  private followShadowResolution(): void {
    if (!this.lit || !this.rig.key.castShadow) return;
    if (shadowMapSizeFor(this.rig.shadowExtentMm, this.pixelsPerMm()) !== this.rig.key.shadow.mapSize.x) this.applyLit();
  }

  /** Drawing-buffer pixels a mm at the camera's target covers (the whole shot's, while a larger screenshot is drawn in tiles). */
  private pixelsPerMm(): number {
    const view = this.camera.view;
    const height = view?.enabled ? view.fullHeight : this.renderer.getDrawingBufferSize(bufferSize).y;
    const dist = this.camera.position.distanceTo(this.controls.target);
    const visible = (2 * dist * Math.tan((this.camera.fov * Math.PI) / 360)) / this.camera.zoom;
    return height / Math.max(visible, 1e-6);
  }

  /**
   * Copies of a replicated fabric outside the view are not drawn (FabricScene.cullInstances); the
   * margin keeps the ones whose shadow can fall into view: a few fabric thicknesses.
   */
  private cull(): void {
    const fabric = this.fabricScene.current;
    if (!fabric) return;
    this.camera.updateMatrixWorld();
    cullFrustum.setFromProjectionMatrix(cullMatrix.multiplyMatrices(this.camera.projectionMatrix, this.camera.matrixWorldInverse));
    const thickness = fabric.bounds.max[2] - fabric.bounds.min[2];
    const triangles = this.fabricScene.cullInstances(cullFrustum, Math.max(4, 4 * thickness));
    if (this.renderSpec) this.standIn.use(triangles > LOD_TRIANGLES, this.renderSpec);
  }

  /**
   * Resolves once the GPU has finished every frame drawn so far and the next animation frame has
   * come (so the compositor shows it): a WebGL2 fence, polled each animation frame, never a
   * blocking read-back (a software renderer can take minutes over a huge fabric, and the tab
   * stays responsive meanwhile). `load()` and data-state=ready wait on it, so a screenshot taken
   * then shows the fabric, not the frame before it.
   */
  whenDrawn(): Promise<void> {
    const gl = this.renderer.getContext() as WebGL2RenderingContext;
    const fence = typeof gl.fenceSync === 'function' && !gl.isContextLost() ? gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0) : null;
    if (fence) gl.flush();
    return new Promise((resolve) => {
      const poll = (): void => {
        if (fence && !gl.isContextLost() && gl.getSyncParameter(fence, gl.SYNC_STATUS) !== gl.SIGNALED) {
          requestAnimationFrame(poll);
          return;
        }
        if (fence && !gl.isContextLost()) gl.deleteSync(fence);
        requestAnimationFrame(() => resolve());
      };
      requestAnimationFrame(poll);
    });
  }

  /** Meshes, instances and bytes of the fabric's geometry on the GPU. */
  geometryInfo(): FabricGeometryInfo {
    return this.fabricScene.geometryInfo();
  }

  /**
   * Material types of the compiled programs whose vertex stage reads the per-instance matrix
   * (MeshPhysicalMaterial or MeshBasicMaterial for drawing, MeshDepthMaterial for the shadow
   * pass): which passes drew instanced copies.
   */
  instancedPrograms(): string[] {
    const programs = this.renderer.info.programs ?? [];
    const types = new Set<string>();
    for (const p of programs) {
      const attributes = p.getAttributes() as Record<string, unknown>;
      // WebGLProgram keeps its material's type (not in @types/three).
      if ('instanceMatrix' in attributes) types.add((p as unknown as { type: string }).type);
    }
    return [...types].sort();
  }

  /** Whether the user can turn, pan and zoom the camera (the embed's `controls` parameter). */
  setControlsEnabled(enabled: boolean): void {
    this.controls.enabled = enabled;
  }

  /**
   * Turns the camera slowly round the fabric (OrbitControls' auto-rotate, 30 s a turn) in a frame
   * loop while on; off stops the loop, so an idle viewer draws nothing.
   */
  setAutoRotate(on: boolean): void {
    this.controls.autoRotate = on;
    if (on && this.spin === 0) {
      let last = 0;
      const step = (time: number): void => {
        this.controls.update(last === 0 ? 0 : (time - last) / 1000);
        last = time;
        this.spin = requestAnimationFrame(step);
      };
      this.spin = requestAnimationFrame(step);
    } else if (!on && this.spin !== 0) {
      cancelAnimationFrame(this.spin);
      this.spin = 0;
    }
  }

  /**
   * A PNG data URL of the view, `width` × `height` device pixels (default: the canvas's drawing
   * buffer; one side given, the other follows the canvas's aspect). A fitted view is fitted again
   * for the shot's aspect; a view the user moved keeps its camera. A shot larger than the GPU's
   * largest drawing buffer (or than `maxTile`) is drawn in tiles of one camera (setViewOffset)
   * and put together on a 2D canvas.
   */
  snapshot(width?: number, height?: number, maxTile = Infinity): { dataUrl: string; width: number; height: number } {
    const buffer = this.renderer.getDrawingBufferSize(new Vector2());
    const aspect = buffer.x / buffer.y;
    const w = width ?? (height !== undefined ? Math.round(height * aspect) : buffer.x);
    const h = height ?? (width !== undefined ? Math.round(width / aspect) : buffer.y);
    if (w === buffer.x && h === buffer.y && w <= maxTile && h <= maxTile) {
      this.renderNow();
      return { dataUrl: this.canvas.toDataURL('image/png'), width: w, height: h };
    }
    const gl = this.renderer.getContext();
    const most = Math.min(maxTile, gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number, ...(gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array));
    const css = this.renderer.getSize(new Vector2());
    const ratio = this.renderer.getPixelRatio();
    const camera = this.camera.clone();
    const target = this.controls.target.clone();
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    const fabric = this.fabricScene.current;
    if (!this.moved && fabric && this.renderSpec) applyView(this.camera, fitView(framingBounds(fabric), this.renderSpec.view, this.camera.aspect));
    this.renderer.setPixelRatio(1);
    try {
      if (w <= most && h <= most) {
        this.renderer.setSize(w, h, false);
        this.renderNow();
        return { dataUrl: this.canvas.toDataURL('image/png'), width: w, height: h };
      }
      const sheet = document.createElement('canvas');
      Object.assign(sheet, { width: w, height: h });
      const ctx = sheet.getContext('2d');
      if (!ctx) throw new Error('The browser gave no 2D canvas to put the screenshot together on.');
      const tile = Math.min(most, 2048);
      for (let y = 0; y < h; y += tile) {
        for (let x = 0; x < w; x += tile) {
          const tw = Math.min(tile, w - x), th = Math.min(tile, h - y);
          this.renderer.setSize(tw, th, false);
          this.camera.setViewOffset(w, h, x, y, tw, th);
          this.renderNow();
          ctx.drawImage(this.canvas, 0, 0, tw, th, x, y, tw, th);
        }
      }
      return { dataUrl: sheet.toDataURL('image/png'), width: w, height: h };
    } finally {
      this.camera.clearViewOffset();
      this.renderer.setPixelRatio(ratio);
      this.renderer.setSize(css.x, css.y, false);
      this.camera.copy(camera);
      this.controls.target.copy(target);
      this.controls.update();
      this.renderNow();
    }
  }

  get currentRenderSpec(): RenderSpec | null {
    return this.renderSpec;
  }

  dispose(): void {
    this.disposed = true;
    this.standIn.dispose();
    this.setAutoRotate(false);
    this.resizeObserver?.disconnect();
    this.controls.dispose();
    this.fabricScene.dispose();
    this.backdrop.dispose();
    this.renderer.dispose();
  }
}
