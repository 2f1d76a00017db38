/**
 * Yarn materials driven by the PBR map set (§5.1 of the fuzzy-yarn paper): albedo (tinted by
 * the yarn colour), roughness, metalness, normal and AO maps on a MeshPhysicalMaterial whose
 * sheen gives the soft rim highlight of fibres.
 *
 * The fuzz (Fig. 10–11: a soft translucent halo) is graded transparency in two passes, the
 * usual split for hair: the opaque pass draws the texels whose (gained) opacity reaches
 * `opaqueCut` — the core and dense hair — with depth writes; the fuzz pass draws every texel
 * below it alpha-blended, without depth writes, after all opaque yarns. Mip-mapped opacity turns
 * the fine hairs seen from afar into their mean coverage, so at fabric scale the halo is a
 * graded veil instead of a few crisp one-pixel hairs. The fuzz pass needs no sorting to look
 * right: it is depth-tested against every core, and faint hairs of one yarn blended in either
 * order differ by little. The shadow pass keeps each texel with probability equal to its
 * opacity (hashed alpha) and the VSM blur averages that into a soft, partial fuzz shadow (§5.2).
 *
 * Tubes are closed surfaces and render single-sided; ribbon and grooved-ribbon sections are
 * open surfaces (Fig. 6) and render double-sided.
 */
import { Color, DoubleSide, FrontSide, MeshBasicMaterial, MeshDepthMaterial, MeshDistanceMaterial, MeshPhysicalMaterial, RGBADepthPacking, Vector2 } from 'three';
import type { Material, Side } from 'three';
import type { FuzzRendering, YarnModel } from '../fabric/spec-types';
import { applyFuzzShading } from './fuzz-shading';
import { addShaderPatch, replaceInShader } from './shader-patch';
import type { YarnTextures } from './textures';

/**
 * How the opacity map is applied (`render.fuzz` of the spec):
 * `soft`   — the two passes above: graded transparency, soft fuzz shadows;
 * `cutout` — one pass, alpha-to-coverage on the MSAA buffer: each texel covers its (gained)
 *            share of a pixel's samples. Cheaper, but at fabric scale a 4-sample pixel rounds
 *            the faint mean coverage of the hairs to nothing: a crisp rim, not a halo.
 */
export type AlphaMode = FuzzRendering;

export interface YarnMaterialOptions {
  alphaMode: AlphaMode;
  /** opacity below this is background: discarded. */
  alphaTest: number;
  /** opacity is multiplied by this before it is used (thin hairs read denser). */
  coverageGain: number;
  /** soft mode: gained opacity from which a texel is drawn opaque (below: the blended fuzz pass). */
  opaqueCut: number;
  /** cutout mode: opacity below this lets light through in the shadow map (shadows carry the fuzz holes). */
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
  alphaMode: 'soft',
  alphaTest: 0.02,
  coverageGain: 2.5,
  opaqueCut: 0.9,
  shadowAlphaTest: 0.25,
  normalScale: 0.9,
  sheen: 0.6,
  sheenRoughness: 0.6,
  aoIntensity: 1,
  minRoughness: 0.6,
  specularIntensity: 0.35,
};

export interface YarnMaterialSet {
  /** the material used for drawing (soft mode: the opaque pass). */
  material: Material;
  /** soft mode, fuzzy models: the blended fuzz pass, drawn with the same geometry; else null. */
  fuzz: Material | null;
  /** depth material for directional/spot shadow maps, with the same alpha cut-out (soft mode: hashed; the fuzz pass casts with it too). */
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

/** Closed sections show only the core (Fig. 7a/d): they have no fuzz band. */
function hasFuzzBand(model: YarnModel): boolean {
  return model !== 'tube' && model !== 'plied';
}

export function createYarnMaterial(input: YarnMaterialInput, options: YarnMaterialOptions = YARN_MATERIAL_DEFAULTS): YarnMaterialSet {
  const { textures: t, model } = input;
  const side = sideForModel(model);
  const soft = options.alphaMode === 'soft' && hasFuzzBand(model);
  const material = baseMaterial(input, options);
  let fuzz: Material | null = null;
  if (soft) {
    addOpaquePass(material, options.coverageGain, options.opaqueCut);
    fuzz = baseMaterial(input, options);
    addFuzzPass(fuzz, options.coverageGain, options.alphaTest, options.opaqueCut, !input.unlit);
  } else {
    addCoverageAlpha(material, options.coverageGain);
  }
  material.name = `yarn:${t.albedo.name.replace(/:albedo$/, '')}:${model}${input.unlit ? ':unlit' : ''}`;
  if (fuzz) fuzz.name = `${material.name}:fuzz`;
  const { depth, distance } = soft ? hashedShadowMaterials(t, side, options.coverageGain) : shadowMaterials(t, side, options.shadowAlphaTest);
  depth.name = `${material.name}:depth`;
  distance.name = `${material.name}:distance`;
  return { material, fuzz, depth, distance };
}

function baseMaterial(input: YarnMaterialInput, options: YarnMaterialOptions): Material {
  const { textures: t, model } = input;
  const side = sideForModel(model);
  const tint = new Color(input.color);
  if (input.unlit) {
    // Fig. 9a "no lighting": the albedo as it is, no shading, no tone mapping.
    return new MeshBasicMaterial({ map: t.albedo, color: tint, alphaMap: t.opacity, alphaTest: options.alphaTest, side, toneMapped: false });
  }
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
  if (hasFuzzBand(model)) applyFuzzShading(m, input.coreRatio);
  return m;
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

/**
 * Replaces three's alpha test of `material` with `code`, declaring `uniforms` (floats) for it;
 * every alpha treatment below is one of these.
 */
function patchAlphaTest(material: Material, key: string, uniforms: Record<string, number>, code: string, defines = ''): void {
  addShaderPatch(material, key, (shader) => {
    for (const [name, value] of Object.entries(uniforms)) shader.uniforms[name] = { value };
    const declarations = Object.keys(uniforms).map((name) => `uniform float ${name};`).join('\n');
    const fs = replaceInShader(shader.fragmentShader, '#include <common>', `#include <common>\n${declarations}`);
    shader.fragmentShader = defines + replaceInShader(fs, '#include <alphatest_fragment>', code);
  });
}

/** Coverage mode: alpha (scaled) becomes the fragment's MSAA coverage instead of a hard cut. */
function addCoverageAlpha(material: Material, gain: number): void {
  material.alphaToCoverage = true;
  patchAlphaTest(material, 'yarn-coverage', { coverageGain: gain }, 'if ( diffuseColor.a < alphaTest ) discard;\ndiffuseColor.a = clamp( diffuseColor.a * coverageGain, 0.0, 1.0 );');
}

/** Soft mode, opaque pass: only texels whose gained opacity reaches `cut`, drawn solid. */
function addOpaquePass(material: Material, gain: number, cut: number): void {
  patchAlphaTest(material, 'yarn-opaque-pass', { coverageGain: gain, opaqueCut: cut }, 'if ( diffuseColor.a * coverageGain < opaqueCut ) discard;\ndiffuseColor.a = 1.0;');
}

/**
 * Soft mode, fuzz pass: the texels the opaque pass left out, alpha-blended over what lies
 * behind them. No depth writes, so hairs never hide other hairs; depth-tested, so a core in
 * front hides them. Lit, the fuzz band is a thin layer of hair, not a sheet: a ray crossing it
 * at an angle meets 1/cos θ times as many hairs (Beer–Lambert), so α becomes 1 − (1 − α)^(1/cos θ)
 * with cos θ = |N·V| of the fuzz surface. That is why fuzz reads as a halo at the silhouette,
 * where the fuzz wings are seen edge-on (Fig. 10–11), and as a light veil where seen face-on.
 */
function addFuzzPass(material: Material, gain: number, floor: number, cut: number, pathLength: boolean): void {
  material.transparent = true;
  material.depthWrite = false;
  const slant = pathLength
    ? // the face's own normal from screen derivatives of the view position (cheap, per triangle)
      '\nfloat fuzzFacing = abs( dot( normalize( cross( dFdx( vViewPosition ), dFdy( vViewPosition ) ) ), normalize( vViewPosition ) ) );' +
      '\ndiffuseColor.a = 1.0 - pow( 1.0 - diffuseColor.a, 1.0 / max( fuzzFacing, MIN_FUZZ_FACING ) );'
    : '';
  patchAlphaTest(
    material,
    pathLength ? 'yarn-fuzz-pass-lit' : 'yarn-fuzz-pass',
    { coverageGain: gain, opaqueCut: cut, fuzzFloor: floor },
    'diffuseColor.a *= coverageGain;\nif ( diffuseColor.a >= opaqueCut || diffuseColor.a < fuzzFloor ) discard;' + slant,
    `#define MIN_FUZZ_FACING ${MIN_FUZZ_FACING.toFixed(3)}\n`,
  );
}

/** the path-length boost stops at 1/this (a wing seen exactly edge-on would turn opaque). */
const MIN_FUZZ_FACING = 0.35;

/**
 * Soft mode, shadow pass: a texel casts shadow with probability equal to its gained opacity
 * (hashed alpha, a fixed hash of the shadow-map texel), so a fuzz band 20 % opaque blocks about
 * 20 % of the texels under it and the VSM blur turns that into a light, soft fuzz shadow rather
 * than the hard-edged holes of a cut.
 */
function hashedShadowMaterials(t: YarnTextures, side: Side, gain: number): { depth: MeshDepthMaterial; distance: MeshDistanceMaterial } {
  const depth = new MeshDepthMaterial({ depthPacking: RGBADepthPacking, alphaMap: t.opacity, alphaTest: 0.01, side });
  const distance = new MeshDistanceMaterial({ alphaMap: t.opacity, alphaTest: 0.01, side });
  const hash = 'float shadowHash = fract( 52.9829189 * fract( dot( floor( gl_FragCoord.xy ), vec2( 0.06711056, 0.00583715 ) ) ) );\n';
  for (const m of [depth, distance]) {
    patchAlphaTest(m, 'yarn-shadow-hashed', { shadowGain: gain }, hash + 'if ( diffuseColor.a * shadowGain <= shadowHash ) discard;');
    readOpacityAtFullDetail(m);
  }
  return { depth, distance };
}

/**
 * The shadow pass's texture LOD bias (LightRig.shadowTextureLodBias), shared by every yarn
 * shadow material of the page (one viewer a page: the embed and the designer each have one).
 * The gain above lifts the opacity read from the mip level of a shadow texel's footprint; a
 * coarser map reads a coarser level, whose hairs and gaps are already averaged, and
 * min(1, gain · mean) ≥ mean of min(1, gain · α): its fuzz shadow would come out denser. Read at
 * the level the full-detail map would read, each texel casts with the same probability at any
 * map size, and the blur (kept in mm) averages them to the same density.
 */
export const SHADOW_TEXTURE_LOD_BIAS = { value: 0 };

function readOpacityAtFullDetail(material: Material): void {
  addShaderPatch(material, 'yarn-shadow-lod', (shader) => {
    shader.uniforms.shadowTextureLodBias = SHADOW_TEXTURE_LOD_BIAS;
    const fs = replaceInShader(shader.fragmentShader, '#include <common>', '#include <common>\nuniform float shadowTextureLodBias;');
    shader.fragmentShader = replaceInShader(fs, '#include <alphamap_fragment>', '#ifdef USE_ALPHAMAP\n\tdiffuseColor.a *= texture2D( alphaMap, vAlphaMapUv, shadowTextureLodBias ).g;\n#endif');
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
    patchAlphaTest(m, 'yarn-shadow-cut', { shadowAlphaCut: cut }, 'if ( diffuseColor.a < shadowAlphaCut ) discard;');
    readOpacityAtFullDetail(m); // (the cut, too, would pass more of a coarser mip)
  }
  return { depth, distance };
}

export function disposeYarnMaterial(set: YarnMaterialSet): void {
  set.material.dispose();
  set.fuzz?.dispose();
  set.depth.dispose();
  set.distance.dispose();
}
