/**
 * Yarn materials driven by the PBR map set (§5.1 of the fuzzy-yarn paper): albedo (tinted by
 * the yarn colour), roughness, metalness, normal and AO maps on a MeshPhysicalMaterial whose
 * sheen gives the soft rim highlight of fibres. The fuzz is a cut-out: the opacity map goes
 * through alphaMap, and nothing is sorted. The same cut-out is used when the yarn is drawn into
 * the shadow map, so shadows carry the fuzz holes (§5.2).
 *
 * Tubes are closed surfaces and render single-sided; ribbon and grooved-ribbon sections are
 * open surfaces (Fig. 6) and render double-sided.
 */
import { Color, DoubleSide, FrontSide, MeshBasicMaterial, MeshDepthMaterial, MeshDistanceMaterial, MeshPhysicalMaterial, RGBADepthPacking, Vector2 } from 'three';
import type { Material, Side } from 'three';
import type { YarnModel } from '../fabric/spec-types';
import { applyFuzzShading } from './fuzz-shading';
import { addShaderPatch, replaceInShader } from './shader-patch';
import type { YarnTextures } from './textures';

/**
 * How the opacity map is applied. Both are order-independent:
 * `cutout`   — alphaTest: a texel is yarn or background;
 * `coverage` — alpha-to-coverage on the MSAA buffer: the fine, anti-aliased hairs of the map
 *              (mostly 5–30 % opaque) cover that share of each pixel's samples, so fuzz reads
 *              as a soft halo instead of vanishing under a 50 % cut. Below `alphaTest` a texel
 *              is still discarded.
 */
export type AlphaMode = 'cutout' | 'coverage';

export interface YarnMaterialOptions {
  alphaMode: AlphaMode;
  /** opacity below this is background: discarded. */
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
  /** no environment map lights the specular lobe, so fibres are kept from looking like plastic. */
  minRoughness: number;
  specularIntensity: number;
}

export const YARN_MATERIAL_DEFAULTS: YarnMaterialOptions = {
  alphaMode: 'coverage',
  alphaTest: 0.02,
  coverageGain: 2.5,
  shadowAlphaTest: 0.25,
  normalScale: 0.9,
  sheen: 0.6,
  sheenRoughness: 0.6,
  aoIntensity: 1,
  minRoughness: 0.6,
  specularIntensity: 0.35,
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
  return model === 'tube' || model === 'plied' ? FrontSide : DoubleSide; // closed sections: one side
}

export interface YarnMaterialInput {
  textures: YarnTextures;
  model: YarnModel;
  /** sRGB hex tint multiplied into the albedo. */
  color: string;
  /** mean linear colour of the yarn (appearance.meanColor), used for the sheen tint. */
  meanColor: [number, number, number];
  /** the texture's core share k (appearance.coreRatio): outside it lies fuzz. */
  coreRatio: number;
  /** true for lighting "none": show the albedo unshaded. */
  unlit: boolean;
}

export function createYarnMaterial(input: YarnMaterialInput, options: YarnMaterialOptions = YARN_MATERIAL_DEFAULTS): YarnMaterialSet {
  const { textures: t, model } = input;
  const side = sideForModel(model);
  const tint = new Color(input.color);
  let material: Material;
  if (input.unlit) {
    // Fig. 9a "no lighting": the albedo as it is, no shading, no tone mapping.
    material = new MeshBasicMaterial({ map: t.albedo, color: tint, alphaMap: t.opacity, alphaTest: options.alphaTest, side, toneMapped: false });
  } else {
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
      sheenColor: sheenColorFor(input.meanColor, tint),
      specularIntensity: options.specularIntensity,
      side,
    });
    addRoughnessFloor(m, options.minRoughness);
    // the tube shows only the core (Fig. 7a/d): no fuzz band to light differently.
    if (model !== 'tube' && model !== 'plied') applyFuzzShading(m, input.coreRatio);
    material = m;
  }
  if (options.alphaMode === 'coverage') addCoverageAlpha(material, options.coverageGain);
  material.name = `yarn:${t.albedo.name.replace(/:albedo$/, '')}:${model}${input.unlit ? ':unlit' : ''}`;
  const { depth, distance } = shadowMaterials(t, side, options.shadowAlphaTest);
  depth.name = `${material.name}:depth`;
  distance.name = `${material.name}:distance`;
  return { material, depth, distance };
}

/** Sheen takes the yarn's own hue, brightened: dyed fibres scatter their colour at the rim. */
function sheenColorFor(meanColor: [number, number, number], tint: Color): Color {
  const c = new Color(meanColor[0], meanColor[1], meanColor[2]).multiply(tint);
  const max = Math.max(c.r, c.g, c.b, 1e-3);
  return c.multiplyScalar(Math.min(1 / max, 3)).lerp(new Color(1, 1, 1), 0.4);
}

function addRoughnessFloor(m: MeshPhysicalMaterial, floor: number): void {
  addShaderPatch(m, 'yarn-roughness-floor', (shader) => {
    shader.uniforms.roughnessFloor = { value: floor };
    let fs = replaceInShader(shader.fragmentShader, '#include <common>', '#include <common>\nuniform float roughnessFloor;');
    fs = replaceInShader(fs, '#include <roughnessmap_fragment>', '#include <roughnessmap_fragment>\nroughnessFactor = max( roughnessFactor, roughnessFloor );');
    shader.fragmentShader = fs;
  });
}

/** Coverage mode: alpha (scaled) becomes the fragment's MSAA coverage instead of a hard cut. */
function addCoverageAlpha(material: Material, gain: number): void {
  material.alphaToCoverage = true;
  addShaderPatch(material, 'yarn-coverage', (shader) => {
    shader.uniforms.coverageGain = { value: gain };
    let fs = replaceInShader(shader.fragmentShader, '#include <common>', '#include <common>\nuniform float coverageGain;');
    fs = replaceInShader(
      fs,
      '#include <alphatest_fragment>',
      'if ( diffuseColor.a < alphaTest ) discard;\ndiffuseColor.a = clamp( diffuseColor.a * coverageGain, 0.0, 1.0 );',
    );
    shader.fragmentShader = fs;
  });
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
    addShaderPatch(m, 'yarn-shadow-cut', (shader) => {
      shader.uniforms.shadowAlphaCut = { value: cut };
      let fs = replaceInShader(shader.fragmentShader, '#include <common>', '#include <common>\nuniform float shadowAlphaCut;');
      fs = replaceInShader(fs, '#include <alphatest_fragment>', 'if ( diffuseColor.a < shadowAlphaCut ) discard;');
      shader.fragmentShader = fs;
    });
  }
  return { depth, distance };
}

export function disposeYarnMaterial(set: YarnMaterialSet): void {
  set.material.dispose();
  set.depth.dispose();
  set.distance.dispose();
}
