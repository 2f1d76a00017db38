/**
 * Small, composable edits of three.js built-in material shaders (onBeforeCompile), each with a
 * stable program-cache key so materials with the same edits share one compiled program.
 */
import type { Material, WebGLProgramParametersWithUniforms } from 'three';

export type ShaderPatch = (shader: WebGLProgramParametersWithUniforms) => void;

interface Patched {
  yarnPatches?: { key: string; patch: ShaderPatch }[];
}

export function addShaderPatch(material: Material, key: string, patch: ShaderPatch): void {
  const m = material as Material & Patched;
  if (!m.yarnPatches) {
    const list: { key: string; patch: ShaderPatch }[] = [];
    m.yarnPatches = list;
    m.onBeforeCompile = (shader) => {
      for (const p of list) p.patch(shader);
    };
    m.customProgramCacheKey = () => list.map((p) => p.key).join('|');
  }
  m.yarnPatches.push({ key, patch });
  m.needsUpdate = true;
}

/** Replaces `#include <name>` (or any exact text) and fails loudly if three.js renamed it. */
export function replaceInShader(source: string, find: string, replacement: string): string {
  if (!source.includes(find)) throw new Error(`Shader patch: "${find}" not found; three.js changed its shader chunks.`);
  return source.replace(find, replacement);
}
