/**
 * WebGLRenderer and orbit controls. preserveDrawingBuffer keeps the last frame readable for
 * screenshots (headless tests, "save image"); Neutral tone mapping keeps the yarn's photographed
 * hue while rolling off highlights; output is sRGB.
 */
import { NeutralToneMapping, PCFShadowMap, PerspectiveCamera, SRGBColorSpace, WebGLRenderer } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export interface RendererOptions {
  antialias: boolean;
  /** cap on devicePixelRatio: beyond 2 the fuzz costs more than it shows. */
  maxPixelRatio: number;
  exposure: number;
}

export const RENDERER_DEFAULTS: RendererOptions = { antialias: true, maxPixelRatio: 2, exposure: 1 };

export function createRenderer(canvas: HTMLCanvasElement, options: RendererOptions = RENDERER_DEFAULTS): WebGLRenderer {
  const renderer = new WebGLRenderer({
    canvas,
    antialias: options.antialias,
    preserveDrawingBuffer: true,
    alpha: false,
    powerPreference: 'high-performance',
  });
  renderer.setPixelRatio(Math.min(globalThis.devicePixelRatio || 1, options.maxPixelRatio));
  renderer.outputColorSpace = SRGBColorSpace;
  renderer.toneMapping = NeutralToneMapping;
  renderer.toneMappingExposure = options.exposure;
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = PCFShadowMap;
  return renderer;
}

export function createControls(camera: PerspectiveCamera, canvas: HTMLCanvasElement, onChange: () => void): OrbitControls {
  const controls = new OrbitControls(camera, canvas);
  // no damping: damping needs a frame loop, and the viewer renders only on demand.
  controls.enableDamping = false;
  controls.screenSpacePanning = true;
  controls.addEventListener('change', onChange);
  return controls;
}
