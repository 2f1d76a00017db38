/**
 * Level of detail (issue 13 item 8): the textured plane that stands in for a fabric when what
 * is in view would draw more than LOD_TRIANGLES (fabric-viewer.ts). For a replicated fabric it
 * shows a picture of one period of the copies (cut from a block of neighbours, so it repeats
 * without a seam); for a loop-by-loop one, its whole front. The picture is taken once with the
 * fabric's own materials and lights, drawn unlit (its pixels are already lit and tone mapped) and
 * mip-mapped, so a far view is a few triangles and its loops average instead of aliasing; the
 * fuzz passes are not drawn then either. Up close the yarn comes back. The picture is taken again
 * when the fabric, its lighting, background, fuzz or side (back view) changes.
 */
import { CanvasTexture, DoubleSide, Mesh, MeshBasicMaterial, OrthographicCamera, PlaneGeometry, RepeatWrapping, SRGBColorSpace, Vector2 } from 'three';
import type { Object3D, Scene, WebGLRenderer } from 'three';
import type { BuiltFabric } from '../fabric/built-fabric';
import type { RenderSpec } from '../fabric/spec-types';
import type { FabricScene, ImpostorFrame } from './fabric-scene';

/** Width of the picture of one period. */
const PERIOD_PIXELS = 256;
/** Longer side of the picture of a whole loop-by-loop fabric. */
const WHOLE_PIXELS = 2048;

export class FabricStandIn {
  private current: { mesh: Mesh; fabric: BuiltFabric | null; key: string } | null = null;

  constructor(
    private readonly renderer: WebGLRenderer,
    private readonly scene: Scene,
    private readonly canvas: HTMLCanvasElement,
    private readonly fabricScene: FabricScene,
    /** what the picture leaves out (the backdrop). */
    private readonly backdrop: Object3D,
    /** the stand-in's onAfterRender (it counts its triangles with the fabric's). */
    private readonly onAfterRender: Object3D['onAfterRender'],
  ) {}

  /** Shows the stand-in (`far`: what is in view is over the budget) or the fabric's own meshes (as cullInstances left them). */
  use(far: boolean, render: RenderSpec): void {
    const frame = far ? (this.fabricScene.impostorFrame() ?? this.fabricScene.wholeFrame()) : null;
    if (frame === null) {
      if (this.current) this.current.mesh.visible = false;
      for (const m of this.fabricScene.copyMeshes) m.visible = true;
      return;
    }
    const standsFor = frame.blocks.length > 0 ? this.fabricScene.copyMeshes : this.fabricScene.allMeshes;
    const back = render.view === 'back';
    const key = `${render.lighting}|${render.background}|${render.fuzz}|${back}`;
    if (!this.current || this.current.fabric !== this.fabricScene.current || this.current.key !== key) {
      this.dispose();
      const texture = this.picture(frame, back);
      const { region, window: w } = frame;
      texture.repeat.set((region.x1 - region.x0) / w.dx, (region.y1 - region.y0) / w.dy);
      texture.offset.set((region.x0 - w.x) / w.dx, (region.y0 - w.y) / w.dy);
      const mesh = new Mesh(new PlaneGeometry(region.x1 - region.x0, region.y1 - region.y0), new MeshBasicMaterial({ map: texture, toneMapped: false, side: DoubleSide }));
      mesh.position.set((region.x0 + region.x1) / 2, (region.y0 + region.y1) / 2, frame.z);
      mesh.castShadow = true;
      mesh.name = 'fabric-stand-in';
      mesh.onAfterRender = this.onAfterRender;
      this.scene.add(mesh);
      this.current = { mesh, fabric: this.fabricScene.current, key };
    }
    this.current.mesh.visible = true;
    for (const m of standsFor) m.visible = false;
  }

  /** The picture: the block of copies alone (or the whole fabric), from the front (or the back, mirrored to read along +x), orthographic. */
  private picture(frame: ImpostorFrame, back: boolean): CanvasTexture {
    const w = frame.window;
    const replicated = frame.blocks.length > 0;
    const long = replicated ? PERIOD_PIXELS : WHOLE_PIXELS;
    const px = replicated ? long : Math.max(16, Math.round(w.dx >= w.dy ? long : (long * w.dx) / w.dy));
    const py = Math.max(16, Math.min(4 * long, Math.round((px * w.dy) / w.dx)));
    const camera = new OrthographicCamera(-w.dx / 2, w.dx / 2, w.dy / 2, -w.dy / 2, 0.1, 10 * (frame.front - frame.back) + 1000);
    const cx = w.x + w.dx / 2, cy = w.y + w.dy / 2;
    camera.position.set(cx, cy, back ? frame.back - 100 : frame.front + 100);
    camera.up.set(0, 1, 0);
    camera.lookAt(cx, cy, frame.z);
    camera.updateMatrixWorld();
    const hide = [...(replicated ? this.fabricScene.plainMeshes : []), this.backdrop].filter((m) => m.visible);
    for (const m of hide) m.visible = false;
    for (const m of replicated ? this.fabricScene.copyMeshes : this.fabricScene.allMeshes) m.visible = true;
    if (replicated) this.fabricScene.showBlock(frame.blocks);
    const css = this.renderer.getSize(new Vector2());
    const ratio = this.renderer.getPixelRatio();
    const sheet = document.createElement('canvas');
    Object.assign(sheet, { width: px, height: py });
    try {
      this.renderer.setPixelRatio(1);
      this.renderer.setSize(px, py, false);
      this.renderer.render(this.scene, camera);
      const ctx = sheet.getContext('2d') as CanvasRenderingContext2D;
      if (back) ctx.setTransform(-1, 0, 0, 1, px, 0); // seen from behind, +x runs leftward: mirrored back
      ctx.drawImage(this.canvas, 0, 0, px, py, 0, 0, px, py);
    } finally {
      for (const m of hide) m.visible = true;
      this.renderer.setPixelRatio(ratio);
      this.renderer.setSize(css.x, css.y, false);
    }
    // (the block's copies stay in the instance buffers until the next cull puts the view's back)
    const texture = new CanvasTexture(sheet);
    texture.colorSpace = SRGBColorSpace;
    texture.wrapS = texture.wrapT = RepeatWrapping;
    texture.anisotropy = 8;
    return texture;
  }

  dispose(): void {
    if (!this.current) return;
    this.scene.remove(this.current.mesh);
    this.current.mesh.geometry.dispose();
    const material = this.current.mesh.material as MeshBasicMaterial;
    material.map?.dispose();
    material.dispose();
    this.current = null;
  }
}
