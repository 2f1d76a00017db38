/**
 * Yarn materials driven by the PBR map set (§5.1 of the fuzzy-yarn paper). The fuzz is a
 * cut-out: the opacity map goes through alphaMap + alphaTest, so hairs are either drawn or
 * discarded and never need sorting, and the same cut-out is used when the yarn is drawn into
 * the shadow map, so shadows carry the fuzz holes (§5.2).
 *
 * Tubes are closed surfaces and render single-sided; ribbon and grooved-ribbon sections are
 * open surfaces (Fig. 6) and render double-sided.
 */
import {
  Color,
  DoubleSide,
  FrontSide,
  MeshBasicMaterial,
  MeshDepthMaterial,
  MeshDistanceMaterial,
  MeshPhysicalMaterial,
  RGBADepthPacking,
  Vector2,
} from 'three';
import type { Material, Side } from 'three';
import type { YarnModel } from '../fabric/spec-types';
import type { YarnTextures } from './textures';

/**
 * How the opacity map is applied. Both are order-independent (nothing is sorted):
 * `cutout`   — alphaTest: a texel is yarn or background;
 * `coverage` — alpha-to-coverage on the MSAA buffer: the fine, anti-aliased hairs of the map
 *              (mostly 5–30 % opaque) become that share of each pixel's samples, so fuzz reads
 *              as a soft halo instead of vanishing under a 50 % cut. Below `alphaTest` a texel
 *              is still discarded.
 */
export type AlphaMode = 'cutout' | 'coverage';

export interface YarnMaterialOptions {
  alphaMode: AlphaMode;
  /** opacity below this is background: the fuzz edge is cut here. */
  alphaTest: number;
  /** coverage mode: alpha is multiplied by this before it becomes coverage (thin hairs read denser). */
  coverageGain: number;
  /** opacity below this lets light through in the shadow map (shadows carry the fuzz holes). */
  shadowAlphaTest: number;
  /** strength of the tangent-space normal map. */
  normalScale: number;
  /** cloth sheen: the soft rim highlight of fibres seen at grazing angles. */
  sheen: number;
  sheenRoughness: number;
  /** how strongly the baked AO map darkens indirect (ambient) light. */
  aoIntensity: number;
  /** environment-free PBR needs a floor on roughness; fibres are never mirror-like. */
  minRoughness: number;
}

export const YARN_MATERIAL_DEFAULTS: YarnMaterialOptions = {
  alphaMode: 'coverage',
  alphaTest: 0.04,
  coverageGain: 2.5,
  shadowAlphaTest: 0.25,
  normalScale: 0.9,
  sheen: 0.6,
  sheenRoughness: 0.6,
  aoIntensity: 1,
  minRoughness: 0.55,
};

export interface YarnMaterialSet {
  /** the material used for drawing. */
  material: Material;
  /** depth material for directional/spot shadow maps, with the same alpha cut-out. */
  depth: MeshDepthMaterial;
  /** distance material for point-light shadows, with the same alpha cut-out. */
  distance: MeshDistanceMaterial;
}

export function sideForModel(model: YarnModel): Side {
  return model === 'tube' ? FrontSide : DoubleSide;
}

export interface YarnMaterialInput {
  textures: YarnTextures;
  model: YarnModel;
  /** sRGB hex tint multiplied into the albedo. */
  color: string;
  /** mean linear colour of the yarn (appearance.meanColor), used for the sheen tint. */
  meanColor: [number, number, number];
  /** true for lighting "none": show the albedo unshaded. */
  unlit: boolean;
}

/**
 * Shadow-pass materials with the yarn's alpha cut-out. three.js copies alphaMap and alphaTest
 * from the drawing material into these before each shadow draw (and forces 0.5 when that
 * material uses alpha-to-coverage), so the cut is made against our own uniform instead.
 */
function shadowMaterials(t: YarnTextures, side: Side, cut: number): { depth: MeshDepthMaterial; distance: MeshDistanceMaterial } {
  const depth = new MeshDepthMaterial({ depthPacking: RGBADepthPacking, alphaMap: t.opacity, alphaTest: cut, side });
  const distance = new MeshDistanceMaterial({ alphaMap: t.opacity, alphaTest: cut, side });
  for (const m of [depth, distance]) {
    m.onBeforeCompile = (shader) => {
      shader.uniforms.shadowAlphaCut = { value: cut };
      shader.fragmentShader = shader.fragmentShader
        .replace('#include <common>', '#include <common>\nuniform float shadowAlphaCut;')
        .replace('#include <alphatest_fragment>', 'if ( diffuseColor.a < shadowAlphaCut ) discard;');
    };
    m.customProgramCacheKey = () => 'yarn-shadow-cut';
  }
  return { depth, distance };
}

/** Coverage mode: keep alpha (scaled) as the fragment's coverage instead of cutting at alphaTest. */
function coverageAlpha(gain: number): { chunk: string; uniforms: Record<string, { value: number }> } {
  return {
    uniforms: { coverageGain: { value: gain } },
    chunk: 'if ( diffuseColor.a < alphaTest ) discard;\ndiffuseColor.a = clamp( diffuseColor.a * coverageGain, 0.0, 1.0 );',
  };
}

export function createYarnMaterial(input: YarnMaterialInput, options: YarnMaterialOptions = YARN_MATERIAL_DEFAULTS): YarnMaterialSet {
  const { textures: t, model } = input;
  const side = sideForModel(model);
  const tint = new Color(input.color);
  let material: Material;
  if (input.unlit) {
    // Fig. 9a "no lighting": the albedo as it is, no shading, no tone mapping.
    material = new MeshBasicMaterial({
      map: t.albedo,
      color: tint,
      alphaMap: t.opacity,
      alphaTest: options.alphaTest,
      side,
      toneMapped: false,
    });
  } else {
    const [r, g, b] = input.meanColor;
    // sheen takes the yarn's own hue, brightened: dyed fibres scatter their colour at the rim.
    const sheenColor = new Color(r, g, b).multiply(tint);
    const max = Math.max(sheenColor.r, sheenColor.g, sheenColor.b, 1e-3);
    sheenColor.multiplyScalar(Math.min(1 / max, 3)).lerp(new Color(1, 1, 1), 0.25);
    const m = new MeshPhysicalMaterial({
      map: t.albedo,
      color: tint,
      alphaMap: t.opacity,
      alphaTest: options.alphaTest,
      roughnessMap: t.roughness,
      roughness: 1,
      metalnessMap: t.metalness,
      metalness: 1,
      normalMap: t.normal,
      normalScale: new Vector2(options.normalScale, options.normalScale),
      aoMap: t.ao,
      aoMapIntensity: options.aoIntensity,
      sheen: options.sheen,
      sheenRoughness: options.sheenRoughness,
      sheenColor,
      specularIntensity: 0.5,
      side,
    });
    applyRoughnessFloor(m, options.minRoughness);
    material = m;
  }
  if (options.alphaMode === 'coverage') {
    material.alphaToCoverage = true;
    const previous = material.onBeforeCompile.bind(material);
    const { chunk, uniforms } = coverageAlpha(options.coverageGain);
    material.onBeforeCompile = (shader, renderer) => {
      previous(shader, renderer);
      Object.assign(shader.uniforms, uniforms);
      shader.fragmentShader = shader.fragmentShader
        .replace('#include <common>', '#include <common>\nuniform float coverageGain;')
        .replace('#include <alphatest_fragment>', chunk);
    };
    const key = material.customProgramCacheKey.bind(material);
    material.customProgramCacheKey = () => `${key()}|yarn-coverage`;
  }
  material.name = `yarn:${t.albedo.name.split(':albedo')[0]}:${model}${input.unlit ? ':unlit' : ''}`;
  const { depth, distance } = shadowMaterials(t, side, options.shadowAlphaTest);
  return { material, depth, distance };
}

/**
 * roughness = max(map, floor): keeps the specular lobe broad even where a map says "smooth",
 * since there is no environment map to make a glossy fibre read as anything but a hot spot.
 */
function applyRoughnessFloor(m: MeshPhysicalMaterial, floor: number): void {
  m.onBeforeCompile = (shader) => {
    shader.uniforms.roughnessFloor = { value: floor };
    shader.fragmentShader = shader.fragmentShader
      .replace('#include <common>', '#include <common>\nuniform float roughnessFloor;')
      .replace('#include <roughnessmap_fragment>', '#include <roughnessmap_fragment>\nroughnessFactor = max(roughnessFactor, roughnessFloor);');
  };
  m.customProgramCacheKey = () => `yarn-roughness-floor`;
}

export function disposeYarnMaterial(set: YarnMaterialSet): void {
  set.material.dispose();
  set.depth.dispose();
  set.distance.dispose();
}
