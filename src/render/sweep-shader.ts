/**
 * The GPU sweep's vertex shader (issue 14 item 2, yarn/gpu-sweep.ts): a patch on three.js's own
 * material shaders (physical, basic, depth, distance), so every yarn model, instancing, the VSM
 * shadow pass and the fuzz passes work unchanged on it. Vertex gl_VertexID is corner `corner`
 * of quad `quad` = (sample j, ring step k); it reads sample j (or j + 1) and section point k (or
 * k + 1) and places the vertex as sweep.ts does: c + s·B + t·N, normal ns·B + nt·N, uv (u, v).
 * A quad whose lower sample ends its strand is moved past the far plane: nothing is drawn there.
 */
import type { Material, Texture } from 'three';
import { addShaderPatch, replaceInShader } from './shader-patch';

export interface SweepUniforms {
  sweepSamples: { value: Texture | null };
  sweepSection: { value: Texture | null };
  /** ring steps (section points − 1). */
  sweepRing: { value: number };
  /** samples a texture row holds. */
  sweepRow: { value: number };
}

const SWEEP_GLSL = /* glsl */ `
uniform highp sampler2D sweepSamples;
uniform highp sampler2D sweepSection;
uniform int sweepRing;
uniform int sweepRow;
vec3 sweptPosition;
vec3 sweptNormal;
vec2 sweptUv;
bool sweptEmpty;
ivec2 sweepTexel( int at, int part ) {
	int row = at / sweepRow;
	return ivec2( 3 * ( at - row * sweepRow ) + part, row );
}
void sweepVertex() {
	int quad = gl_VertexID / 6;
	int corner = gl_VertexID - 6 * quad;
	int j = quad / sweepRing;
	int k = quad - j * sweepRing;
	// triangles (a, b, c), (b, d, c) of quad a = (j, k), b = (j, k+1), c = (j+1, k), d = (j+1, k+1), as sweep.ts indexes them
	int dj = ( corner == 2 || corner == 4 || corner == 5 ) ? 1 : 0;
	int dk = ( corner == 1 || corner == 3 || corner == 4 ) ? 1 : 0;
	sweptEmpty = texelFetch( sweepSamples, sweepTexel( j, 1 ), 0 ).w != 0.0;
	vec4 c = texelFetch( sweepSamples, sweepTexel( j + dj, 0 ), 0 );
	vec3 n = texelFetch( sweepSamples, sweepTexel( j + dj, 1 ), 0 ).xyz;
	vec3 b = texelFetch( sweepSamples, sweepTexel( j + dj, 2 ), 0 ).xyz;
	vec4 section = texelFetch( sweepSection, ivec2( k + dk, 0 ), 0 );
	sweptPosition = c.xyz + section.x * b + section.y * n;
	sweptNormal = section.z * b + section.w * n;
	sweptUv = vec2( c.w, texelFetch( sweepSection, ivec2( k + dk, 1 ), 0 ).x );
}
`;

/** Makes `material` draw a GPU-swept yarn whose textures `uniforms` hold (shared by the yarn's four materials). */
export function addGpuSweep(material: Material, uniforms: SweepUniforms): void {
  addShaderPatch(material, 'yarn-gpu-sweep', (shader) => {
    Object.assign(shader.uniforms, uniforms);
    let vs = replaceInShader(shader.vertexShader, 'void main() {', `${SWEEP_GLSL}\nvoid main() {\n\tsweepVertex();`);
    // every later use of the uv attribute (the maps' uv transforms) reads the swept uv instead
    vs = replaceInShader(vs, '#include <uv_vertex>', '#define uv sweptUv\n#include <uv_vertex>');
    vs = replaceInShader(vs, '#include <begin_vertex>', 'vec3 transformed = sweptPosition;');
    // (the depth and distance shaders take no normal)
    if (vs.includes('#include <beginnormal_vertex>')) vs = vs.replace('#include <beginnormal_vertex>', 'vec3 objectNormal = sweptNormal;');
    vs = replaceInShader(vs, '#include <project_vertex>', '#include <project_vertex>\n\tif ( sweptEmpty ) gl_Position = vec4( 0.0, 0.0, 2.0, 1.0 );');
    shader.vertexShader = vs;
  });
}
