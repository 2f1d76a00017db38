/**
 * Fuzz is a cloud of fine hairs, not a sheet: light passing a hair scatters to every side, so a
 * fuzz wing turned away from the key light still glows instead of going black like a solid
 * surface would. In the fuzz bands of the texture (|v − ½| > k/2, k = core ratio, Eq. 3–4 of
 * the fuzzy-yarn paper) the direct-light cosine N·L is replaced by a wrapped, two-sided term
 * w + (1 − w)·|N·L|; on the core it stays the ordinary clamped N·L.
 */
import { ShaderChunk } from 'three';
import type { MeshPhysicalMaterial, MeshStandardMaterial } from 'three';
import { addShaderPatch, replaceInShader } from './shader-patch';

export interface FuzzShadingOptions {
  /** share of the light a fuzz hair scatters regardless of its orientation. */
  wrap: number;
}

export const FUZZ_SHADING_DEFAULTS: FuzzShadingOptions = { wrap: 0.45 };

export function applyFuzzShading(
  material: MeshPhysicalMaterial | MeshStandardMaterial,
  coreRatio: number,
  options: FuzzShadingOptions = FUZZ_SHADING_DEFAULTS,
): void {
  const half = Math.min(Math.max(coreRatio, 0), 1) / 2;
  addShaderPatch(material, 'yarn-fuzz-shading', (shader) => {
    shader.uniforms.fuzzCoreHalf = { value: half };
    shader.uniforms.fuzzWrap = { value: options.wrap };
    const lights = replaceInShader(
      ShaderChunk.lights_physical_pars_fragment,
      'float dotNL = saturate( dot( geometryNormal, directLight.direction ) );',
      'float dotNLRaw = dot( geometryNormal, directLight.direction );\n' +
        '\tfloat dotNL = mix( saturate( dotNLRaw ), fuzzWrap + ( 1.0 - fuzzWrap ) * abs( dotNLRaw ), yarnFuzz );',
    );
    let fs = shader.fragmentShader;
    fs = replaceInShader(fs, '#include <common>', '#include <common>\nuniform float fuzzCoreHalf;\nuniform float fuzzWrap;\nfloat yarnFuzz = 0.0;');
    fs = replaceInShader(fs, '#include <lights_physical_pars_fragment>', lights);
    fs = replaceInShader(
      fs,
      '#include <alphamap_fragment>',
      '#include <alphamap_fragment>\n#ifdef USE_ALPHAMAP\n\tyarnFuzz = smoothstep( fuzzCoreHalf - 0.01, fuzzCoreHalf + 0.04, abs( vAlphaMapUv.y - 0.5 ) );\n#endif',
    );
    // a hair cloud has no mirror-like sheet surface: no specular lobe (and no white Fresnel
    // rim where the inclined fuzz wings are seen edge-on).
    fs = replaceInShader(
      fs,
      '#include <lights_physical_fragment>',
      '#include <lights_physical_fragment>\n\tmaterial.specularColor *= 1.0 - yarnFuzz;\n\tmaterial.specularColorBlended *= 1.0 - yarnFuzz;\n\tmaterial.specularF90 *= 1.0 - yarnFuzz;',
    );
    shader.fragmentShader = fs;
  });
}
