/**
 * One viewer = renderer + scene + camera + lights + the current fabric. It renders on demand
 * (a change or a control move schedules one frame), never in a busy loop, so headless pages
 * stay idle between screenshots.
 */
import { Color, PerspectiveCamera, Scene, Vector2 } from 'three';
import type { WebGLRenderer } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { BuiltFabric } from '../fabric/built-fabric';
import type { RenderSpec } from '../fabric/spec-types';
import { Backdrop } from './backdrop';
import { FabricScene } from './fabric-scene';
import type { AppearanceResolver, FabricGeometryInfo, YarnLook } from './fabric-scene';
import { applyLighting, createLightRig, shadowMapTypeFor } from './lights';
import type { LightRig } from './lights';
import { createControls, createRenderer } from './renderer';
import { applyView, fitView, framingBounds } from './views';

/** Lighting "none" is the unlit Fig. 9a material; the fuzz key picks soft or cut-out fuzz. */
function lookOf(render: RenderSpec): YarnLook {
  return { unlit: render.lighting === 'none', fuzz: render.fuzz };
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
  private readonly resizeObserver: ResizeObserver | null = null;
  /** the user turned, panned or zoomed the camera since the view was last fitted: a resize keeps their camera. */
  private moved = false;
  /** told when the camera leaves its fitted view (true) or is fitted again (false). */
  onCameraMoved: ((moved: boolean) => void) | null = null;
  /** frames drawn so far (tests and the page API can tell a new frame happened). */
  frames = 0;
  /** draw calls of the last frame: shadow pass, VSM blur passes and the scene. */
  drawCalls = 0;

  constructor(readonly canvas: HTMLCanvasElement, resolveAppearance: AppearanceResolver) {
    this.renderer = createRenderer(canvas);
    this.fabricScene = new FabricScene(resolveAppearance);
    this.rig = createLightRig();
    this.scene.add(this.fabricScene.group, this.rig.group, this.backdrop.mesh);
    this.controls = createControls(this.camera, canvas, () => this.requestRender());
    // (a click with no drag starts and ends without a change: the camera did not move)
    let interacting = false;
    this.controls.addEventListener('start', () => (interacting = true));
    this.controls.addEventListener('end', () => (interacting = false));
    this.controls.addEventListener('change', () => {
      if (interacting) this.setMoved(true);
    });
    // a double click puts the fitted view back (the embed has no panel to pick a view with)
    canvas.addEventListener('dblclick', () => this.resetView());
    this.resize();
    if (typeof ResizeObserver !== 'undefined') {
      this.resizeObserver = new ResizeObserver(() => this.fitToSize());
      this.resizeObserver.observe(canvas);
    }
  }

  /**
   * After the canvas may have changed size: the drawing buffer follows it and, unless the user
   * has moved the camera, the fabric is framed again for the new aspect (narrowing the window
   * used to crop it).
   */
  fitToSize(): void {
    if (!this.resize()) return;
    const fabric = this.fabricScene.current;
    if (!this.moved && fabric && this.renderSpec) this.applyRenderSpec(this.renderSpec, fabric);
    else this.requestRender();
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

  /** Matches the drawing buffer to the canvas's CSS size; true when it changed. */
  resize(): boolean {
    const w = Math.max(1, Math.round(this.canvas.clientWidth || this.canvas.width));
    const h = Math.max(1, Math.round(this.canvas.clientHeight || this.canvas.height));
    const size = this.renderer.getSize(new Vector2());
    if (size.x === w && size.y === h) return false;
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
    applyLighting(this.rig, render.lighting, fabric.bounds, fitted.frame, receiver);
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
    this.renderer.render(this.scene, this.camera);
    this.drawCalls = this.renderer.info.render.calls;
    this.frames++;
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

  get currentRenderSpec(): RenderSpec | null {
    return this.renderSpec;
  }

  dispose(): void {
    this.resizeObserver?.disconnect();
    this.controls.dispose();
    this.fabricScene.dispose();
    this.backdrop.dispose();
    this.renderer.dispose();
  }
}
