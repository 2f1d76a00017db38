/**
 * FabricScene builds its three.js scene graph in Node (no WebGL needed): plain meshes for
 * yarns drawn once, one InstancedMesh per replicated tile patch, shared materials whose
 * shaders keep three's instancing chunks, and disposal of what a new fabric replaces.
 */
import { describe, expect, it } from 'vitest';
import { InstancedMesh, Matrix4, Mesh, MeshBasicMaterial, ShaderChunk, ShaderLib, Vector3 } from 'three';
import type { Material, WebGLProgramParametersWithUniforms } from 'three';
import { parseSpec } from '../../../src/fabric/spec';
import type { BuiltFabric, BuiltYarn, YarnInstances } from '../../../src/fabric/built-fabric';
import type { FabricSpec, YarnSpec } from '../../../src/fabric/spec-types';
import type { YarnAppearance, RgbaImage } from '../../../src/yarn/appearance';
import type { MeshData } from '../../../src/yarn/mesh-data';
import { FabricScene, instanceMatrices, type YarnLook } from '../../../src/render/fabric-scene';
import { drawnTriangles } from '../../../src/render/swept-geometry';
import { framingBounds, fitView } from '../../../src/render/views';
import { YARN_MATERIAL_DEFAULTS, createYarnMaterial } from '../../../src/render/yarn-material';
import { createYarnTextures } from '../../../src/render/textures';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';

function image(): RgbaImage {
  return { width: 2, height: 2, data: new Uint8ClampedArray(16).fill(200) };
}

function appearance(id: string): YarnAppearance {
  return {
    id,
    label: id,
    maps: { albedo: image(), opacity: image(), roughness: image(), metalness: image(), height: image(), normal: image(), ao: image() },
    coreRatio: 0.6,
    aspect: 2,
    meanColor: [0.5, 0.5, 0.5],
  };
}

const resolve = (id: string): YarnAppearance => appearance(id);

/** Two triangles (a quad in the z = 0 plane, 1 mm square) at x0. */
function quad(x0: number): MeshData {
  return {
    positions: new Float32Array([x0, 0, 0, x0 + 1, 0, 0, x0 + 1, 1, 0, x0, 1, 0]),
    normals: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]),
    uvs: new Float32Array([0, 0, 1, 0, 1, 1, 0, 1]),
    indices: new Uint32Array([0, 1, 2, 0, 2, 3]),
  };
}

function instances(offsets: number[][]): YarnInstances {
  return {
    count: offsets.length,
    steps: new Int32Array(offsets.flatMap((_, i) => [0, i])),
    offsets: new Float32Array(offsets.flat()),
    offsetsMm: new Float64Array(offsets.flat()),
  };
}

function builtYarn(yarn: YarnSpec, mesh: MeshData, inst: YarnInstances | null, centerline = [0, 0.5, 0, 1, 0.5, 0]): BuiltYarn {
  const line = new Float64Array(centerline);
  return {
    yarn,
    role: 'course',
    mesh,
    centerlines: [line],
    pieces: [{ course: 0, firstSample: 0, sampleCount: line.length / 3, firstVertex: 0, centerline: line }],
    instances: inst,
    radius: yarn.coreDiameter / 2,
  };
}

function spec(): FabricSpec {
  return parseSpec({
    version: 1,
    wales: 3,
    courses: 1,
    yarns: [
      { id: 'a', model: 'tube', coreDiameter: 0.5, fuzzWidth: 0 },
      { id: 'b', model: 'ribbon', coreDiameter: 0.5, fuzzWidth: 0.25, color: '#ff0000' },
    ],
  }, REGISTERED_APPEARANCES);
}

function fabricOf(s: FabricSpec, yarns: BuiltYarn[], bounds: BuiltFabric['bounds']): BuiltFabric {
  return {
    spec: s,
    yarns,
    bounds,
    stats: {
      kind: 'weft-knit',
      loops: 3,
      yarns: yarns.length,
      controlPoints: 0,
      vertices: 0,
      triangles: 0,
      replicated: yarns.some((y) => y.instances !== null),
      tile: null,
      buildMs: 0,
      period: { wales: 1, courses: 1 },
      instances: 0,
      storedVertices: 0,
      geometryBytes: 0,
    },
    storage: [],
  };
}

/** lit, one cut-out pass per yarn (the scene-graph tests below count one mesh per yarn). */
const CUTOUT: YarnLook = { unlit: false, fuzz: 'cutout' };
const SOFT: YarnLook = { unlit: false, fuzz: 'soft' };

const OFFSETS = [
  [0, 0, 0],
  [4, 0, 0],
  [8, 3.3, 0.5],
];

/** [instanced tile of yarn a, empty yarn b, plain yarn b]: the empty one is skipped when drawn. */
function mixedFabric(): BuiltFabric {
  const s = spec();
  const [a, b] = s.yarns;
  const empty: MeshData = { positions: new Float32Array(0), normals: new Float32Array(0), uvs: new Float32Array(0), indices: new Uint32Array(0) };
  return fabricOf(
    s,
    [builtYarn(a, quad(0), instances(OFFSETS)), builtYarn(b, empty, null, []), builtYarn(b, quad(20), null, [20, 0.5, 0, 21, 0.5, 0])],
    { min: [0, 0, 0], max: [21, 4.3, 0.5] },
  );
}

describe('FabricScene', () => {
  it('draws a yarn with instances as one InstancedMesh with a translation per instance', () => {
    const scene = new FabricScene(resolve);
    const fabric = mixedFabric();
    scene.setFabric(fabric, CUTOUT);
    const meshes = scene.meshes;
    expect(meshes).toHaveLength(2);
    expect(scene.group.children).toEqual(meshes);

    const im = meshes[0] as InstancedMesh;
    expect(im).toBeInstanceOf(InstancedMesh);
    expect(im.count).toBe(3);
    expect(im.instanceMatrix.count).toBe(3);
    const m = new Matrix4();
    for (let i = 0; i < 3; i++) {
      im.getMatrixAt(i, m);
      expect(m.elements).toEqual(new Matrix4().makeTranslation(new Vector3(...OFFSETS[i].map(Math.fround))).elements);
    }
    // the tile geometry wraps the MeshData arrays without copying.
    expect(im.geometry.getAttribute('position').array).toBe(fabric.yarns[0].mesh.positions);
    expect(im.geometry.index!.array).toBe(fabric.yarns[0].mesh.indices);
    expect(im.castShadow).toBe(true);
    expect(im.receiveShadow).toBe(true);
    expect(im.customDepthMaterial).toBeDefined();
    expect(im.customDistanceMaterial).toBeDefined();
    // culled as a whole: its bounds are the fabric's, not the tile's.
    expect(im.boundingBox!.min.toArray()).toEqual([0, 0, 0]);
    expect(im.boundingBox!.max.toArray()).toEqual([21, 4.3, 0.5]);
    expect(im.boundingSphere!.containsPoint(new Vector3(21, 4.3, 0.5))).toBe(true);
    // the tile's own bounds (per-copy raycasts) are the quad's.
    expect(im.geometry.boundingBox!.max.toArray()).toEqual([1, 1, 0]);

    const plain = meshes[1];
    expect(plain).toBeInstanceOf(Mesh);
    expect(plain).not.toBeInstanceOf(InstancedMesh);
    expect(plain.name).toBe('yarn:b');
    expect(plain.castShadow && plain.receiveShadow).toBe(true);
    expect(plain.material).not.toBe(im.material);
    scene.dispose();
  });

  it('reports geometry counts and bytes, sharing a MeshData used by two built yarns', () => {
    const scene = new FabricScene(resolve);
    const fabric = mixedFabric();
    scene.setFabric(fabric, CUTOUT);
    const quadBytes = 4 * 12 + 4 * 12 + 4 * 8 + 4 * 6;
    expect(scene.geometryInfo()).toEqual({
      meshes: 1,
      instancedMeshes: 1,
      fuzzMeshes: 0,
      instances: 3,
      geometries: 2,
      vertexBytes: 2 * (4 * 12 + 4 * 12 + 4 * 8),
      indexBytes: 2 * 4 * 6,
      sweepBytes: 0,
      instanceBytes: 3 * 16 * 4,
      bytes: 2 * quadBytes + 3 * 64,
    });

    // an edge strip and a corner that reuse one stored mesh upload it once.
    const s = spec();
    const shared = quad(0);
    scene.setFabric(fabricOf(s, [builtYarn(s.yarns[0], shared, instances(OFFSETS)), builtYarn(s.yarns[0], shared, instances([[0, 10, 0]]))], { min: [0, 0, 0], max: [9, 11, 0.5] }), CUTOUT);
    const info = scene.geometryInfo();
    expect(info.geometries).toBe(1);
    expect(info.instancedMeshes).toBe(2);
    expect(info.instances).toBe(4);
    expect(info.bytes).toBe(quadBytes + 4 * 64);
    expect(scene.meshes[0].geometry).toBe(scene.meshes[1].geometry);
    scene.dispose();
  });

  it('draws a GPU-swept fabric: six vertices a quad from its textures, no mesh uploaded, every material patched (the fuzz pass’s shadow ones too)', async () => {
    const { buildFabric, releaseFabric } = await import('../../../src/image/registered-build');
    const doc = { version: 1, kind: 'weft-knit', wales: 30, courses: 30, chart: { preset: 'seed' }, yarns: [{ id: 'a', model: 'grooved-ribbon', appearance: 'builtin:fuzzy' }], mesh: { samplesPerLoop: 12 }, replicate: 'always' };
    const spec = parseSpec(doc, REGISTERED_APPEARANCES);
    const gpu = buildFabric(spec, { sweep: 'gpu' });
    const cpu = buildFabric(spec, { sweep: 'cpu' });
    const scene = new FabricScene(resolve);
    scene.setFabric(gpu, { unlit: false, fuzz: 'soft' });
    const info = scene.geometryInfo();
    expect(info.vertexBytes).toBeLessThan(100 * gpu.yarns.length); // (one stand-in vertex each)
    expect(info.indexBytes).toBe(0);
    expect(info.sweepBytes).toBe(gpu.yarns.reduce((b, y) => b + y.gpu!.samples.byteLength + y.gpu!.section.byteLength, 0));
    gpu.yarns.forEach((y, i) => {
      const mesh = scene.meshes[i];
      const quads = (y.gpu!.sampleCount - 1) * (y.gpu!.pointCount - 1);
      expect(mesh.geometry.index).toBeNull();
      expect(mesh.geometry.drawRange).toEqual({ start: 0, count: 6 * quads });
      expect(mesh.geometry.getAttribute('position').count).toBe(6 * quads);
      // the same box as the CPU mesh's
      expect(mesh.geometry.boundingBox!.min.toArray()).toEqual(cpu.yarns[i].meshBounds!.min);
    });
    // what a frame draws, counted without the empty quads between strands: the fabric's triangles
    const drawn = scene.meshes.reduce((t, m) => t + drawnTriangles(m.geometry) * (m instanceof InstancedMesh ? m.count : 1), 0);
    expect(drawn).toBe(gpu.stats.triangles);
    const keys = [...scene.meshes, ...scene.fuzzMeshes].flatMap((m) => [m.material as Material, m.customDepthMaterial!, m.customDistanceMaterial!]).map((m) => m.customProgramCacheKey());
    expect(keys.length).toBe(6 * gpu.yarns.length);
    for (const key of keys) expect(key).toContain('yarn-gpu-sweep');
    // three's own shaders, patched: the vertex comes from the samples, not from the attributes
    for (const m of [scene.meshes[0].material as Material, scene.fuzzMeshes[0].material as Material, scene.meshes[0].customDepthMaterial!, scene.fuzzMeshes[0].customDistanceMaterial!]) {
      const { vertex } = patchedShaders(m);
      expect(vertex).toContain('sweepVertex();');
      expect(vertex).toContain('vec3 transformed = sweptPosition;');
      expect(vertex).not.toMatch(/vec3\( position \)/);
    }
    // lit to unlit: every mesh of a yarn (its pieces, its fuzz pass) gets the one new set of that yarn
    scene.setLook({ unlit: true, fuzz: 'soft' });
    expect(new Set(scene.meshes.map((m) => m.material)).size).toBe(gpu.yarns.length);
    expect((scene.meshes[0].material as Material).customProgramCacheKey()).toContain('yarn-gpu-sweep');
    // a GPU whose textures are too small for the samples: one sentence, and the fabric on screen stays
    const small = new FabricScene(resolve);
    small.setFabric(cpu, { unlit: false, fuzz: 'soft' });
    small.maxTextureSize = 16;
    expect(() => small.setFabric(gpu, { unlit: false, fuzz: 'soft' })).toThrow(/^The yarn "a" needs a \d+ × \d+ texture of samples, over this GPU's limit of 16; lower wales, courses or samples per loop, or draw it as a CPU mesh \("mesh": \{ "sweep": "cpu" \}\)\.$/);
    expect(small.current).toBe(cpu);
    expect(small.meshes.length).toBeGreaterThan(0);
    small.dispose();
    scene.dispose();
    releaseFabric(gpu);
  });

  it('draws a big GPU-swept yarn in pieces of one stream, and a change of look gives them all one new set', async () => {
    const { buildFabric } = await import('../../../src/image/registered-build');
    const spec = parseSpec({ version: 1, kind: 'weft-knit', wales: 110, courses: 110, yarns: [{ id: 'a', model: 'tube', appearance: 'builtin:smooth' }], replicate: 'never', edges: 'cut' }, REGISTERED_APPEARANCES);
    const gpu = buildFabric(spec, { sweep: 'gpu' });
    const scene = new FabricScene(resolve);
    scene.setFabric(gpu, CUTOUT);
    expect(scene.meshes.length).toBeGreaterThan(100);
    expect(scene.meshes.reduce((t, m) => t + drawnTriangles(m.geometry), 0)).toBe(gpu.stats.triangles);
    // the pieces run on from each other along the one stream
    scene.meshes.forEach((m, i) => i > 0 && expect(m.geometry.drawRange.start).toBe(scene.meshes[i - 1].geometry.drawRange.start + scene.meshes[i - 1].geometry.drawRange.count));
    scene.setLook({ ...CUTOUT, unlit: true });
    expect(new Set(scene.meshes.map((m) => m.material)).size).toBe(1);
    scene.dispose();
  });

  it('draws a yarn without instances as a plain Mesh', () => {
    const scene = new FabricScene(resolve);
    const s = spec();
    scene.setFabric(fabricOf(s, [builtYarn(s.yarns[0], quad(0), null)], { min: [0, 0, 0], max: [1, 1, 0] }), CUTOUT);
    expect(scene.meshes).toHaveLength(1);
    expect(scene.meshes[0]).not.toBeInstanceOf(InstancedMesh);
    expect(scene.geometryInfo().instancedMeshes).toBe(0);
    scene.dispose();
  });

  it('disposes the geometries and instance buffers a new fabric replaces', () => {
    const scene = new FabricScene(resolve);
    scene.setFabric(mixedFabric(), CUTOUT);
    const old = scene.meshes.slice();
    const disposed: string[] = [];
    old.forEach((m, i) => {
      m.geometry.addEventListener('dispose', () => disposed.push(`geometry${i}`));
      m.addEventListener('dispose', () => disposed.push(`mesh${i}`));
    });
    // (an InstancedMesh's 'dispose' event is what makes three free its instance-matrix buffer)
    scene.setFabric(mixedFabric(), CUTOUT);
    expect(disposed.sort()).toEqual(['geometry0', 'geometry1', 'mesh0', 'mesh1']);
    for (const m of old) expect(scene.group.children).not.toContain(m);
    expect(scene.meshes).toHaveLength(2);
    scene.dispose();
    expect(scene.group.children).toHaveLength(0);
  });

  it('swaps lit and unlit materials per drawn yarn, skipping empty ones', () => {
    const scene = new FabricScene(resolve);
    scene.setFabric(mixedFabric(), CUTOUT);
    const lit = scene.meshes.map((m) => m.material as Material);
    scene.setLook({ unlit: true, fuzz: 'cutout' });
    const [im, plain] = scene.meshes;
    for (const m of [im, plain]) expect(m.material).toBeInstanceOf(MeshBasicMaterial);
    // each mesh got its own yarn's material: a's is white, b's red.
    expect((im.material as MeshBasicMaterial).color.getHexString()).toBe('ffffff');
    expect((plain.material as MeshBasicMaterial).color.getHexString()).toBe('ff0000');
    expect(im.customDepthMaterial).not.toBe(plain.customDepthMaterial);
    scene.setLook(CUTOUT);
    expect(scene.meshes.map((m) => m.material)).toEqual(lit);
    scene.dispose();
  });
});

describe('instanceMatrices', () => {
  it('writes column-major translations (elements 12–14)', () => {
    const m = instanceMatrices(instances([[1, 2, 3], [-4, 5, 0]]));
    expect(Array.from(m.subarray(0, 16))).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]);
    expect(Array.from(m.subarray(16, 32))).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -4, 5, 0, 1]);
  });
});

/** `#include <name>` resolved against ShaderChunk, recursively (as WebGLProgram does). */
function resolveIncludes(source: string): string {
  return source.replace(/^[ \t]*#include +<([\w\d./]+)>/gm, (_, name: string) => {
    const chunk = (ShaderChunk as Record<string, string>)[name];
    if (chunk === undefined) throw new Error(`no chunk ${name}`);
    return resolveIncludes(chunk);
  });
}

const SHADER_OF: Record<string, keyof typeof ShaderLib> = {
  MeshPhysicalMaterial: 'physical',
  MeshBasicMaterial: 'basic',
  MeshDepthMaterial: 'depth',
  MeshDistanceMaterial: 'distance',
};

/** The vertex and fragment source three would compile for `material`, after our onBeforeCompile patches. */
function patchedShaders(material: Material): { vertex: string; fragment: string } {
  const lib = ShaderLib[SHADER_OF[material.type]];
  const shader = { vertexShader: lib.vertexShader, fragmentShader: lib.fragmentShader, uniforms: { ...lib.uniforms } } as unknown as WebGLProgramParametersWithUniforms;
  material.onBeforeCompile(shader, undefined as never);
  return { vertex: resolveIncludes(shader.vertexShader), fragment: resolveIncludes(shader.fragmentShader) };
}

describe('FabricScene, soft fuzz', () => {
  it('draws a fuzzy yarn twice over one geometry: an opaque pass, then a blended fuzz pass; a tube once', () => {
    const scene = new FabricScene(resolve);
    const fabric = mixedFabric();
    scene.setFabric(fabric, SOFT);
    // yarn a is a tube (no fuzz band): no fuzz pass; yarn b (ribbon) has one.
    expect(scene.meshes).toHaveLength(2);
    const fuzz = scene.fuzzMeshes;
    expect(fuzz).toHaveLength(1);
    const [, plain] = scene.meshes;
    expect(fuzz[0].name).toBe('yarn:b:fuzz');
    expect(fuzz[0].geometry).toBe(plain.geometry);
    expect(scene.group.children).toEqual([scene.meshes[0], plain, fuzz[0]]);
    const m = fuzz[0].material as Material;
    expect(m.transparent).toBe(true);
    expect(m.depthWrite).toBe(false);
    expect((plain.material as Material).transparent).toBe(false);
    expect((plain.material as Material).alphaToCoverage).toBe(false);
    // the opaque pass casts the shadow; the fuzz pass only receives it.
    expect(plain.castShadow).toBe(true);
    expect(fuzz[0].castShadow).toBe(false);
    expect(fuzz[0].receiveShadow).toBe(true);
    // (a VSM map draws receivers too: the fuzz pass with the same hashed materials, not three's
    // own depth material, which would cut the fuzz at its alpha test and cast it near solid)
    expect(fuzz[0].customDepthMaterial).toBe(plain.customDepthMaterial);
    expect(fuzz[0].customDistanceMaterial).toBe(plain.customDistanceMaterial);
    expect(scene.geometryInfo().fuzzMeshes).toBe(1);
    scene.dispose();
    expect(scene.group.children).toHaveLength(0);
  });

  it('gives an instanced fuzzy tile a fuzz pass drawing the same copies', () => {
    const s = spec();
    const b = s.yarns[1];
    const scene = new FabricScene(resolve);
    scene.setFabric(fabricOf(s, [builtYarn(b, quad(0), instances(OFFSETS))], { min: [0, 0, 0], max: [9, 4.3, 0.5] }), SOFT);
    const [im] = scene.meshes as InstancedMesh[];
    const [fz] = scene.fuzzMeshes as InstancedMesh[];
    expect(fz).toBeInstanceOf(InstancedMesh);
    expect(fz.instanceMatrix).toBe(im.instanceMatrix);
    expect(fz.count).toBe(3);
    expect(fz.geometry).toBe(im.geometry);
    expect(fz.boundingBox!.max.toArray()).toEqual([9, 4.3, 0.5]);
    scene.dispose();
  });

  it('adds and drops the fuzz pass when the fuzz rendering changes, keeping the geometry', () => {
    const scene = new FabricScene(resolve);
    scene.setFabric(mixedFabric(), CUTOUT);
    const geometry = scene.meshes[1].geometry;
    expect(scene.fuzzMeshes).toHaveLength(0);
    scene.setLook(SOFT);
    expect(scene.fuzzMeshes).toHaveLength(1);
    expect(scene.meshes[1].geometry.getAttribute('position').array).toBe(geometry.getAttribute('position').array);
    scene.setLook({ unlit: true, fuzz: 'soft' });
    expect(scene.fuzzMeshes[0].material).toBeInstanceOf(MeshBasicMaterial);
    expect((scene.fuzzMeshes[0].material as Material).transparent).toBe(true);
    scene.setLook(CUTOUT);
    expect(scene.fuzzMeshes).toHaveLength(0);
    expect(scene.group.children).toEqual(scene.meshes);
    scene.dispose();
  });

  it('patches the opaque, fuzz and hashed-shadow shaders', () => {
    const set = createYarnMaterial(
      { textures: createYarnTextures(appearance('builtin:test')), model: 'grooved-ribbon', color: '#ffffff', meanColor: [0.5, 0.5, 0.5], coreRatio: 0.6, unlit: false },
      { ...YARN_MATERIAL_DEFAULTS, alphaMode: 'soft' },
    );
    expect(patchedShaders(set.material).fragment).toMatch(/diffuseColor\.a \* coverageGain < opaqueCut \) discard;\s*diffuseColor\.a = 1\.0;/);
    expect(patchedShaders(set.fuzz!).fragment).toMatch(/diffuseColor\.a >= opaqueCut \|\| diffuseColor\.a < fuzzFloor \) discard;/);
    for (const m of [set.depth, set.distance]) {
      const { fragment } = patchedShaders(m);
      expect(fragment).toMatch(/diffuseColor\.a \* shadowGain <= shadowHash \) discard;/);
      // the opacity read at the full-detail map's mip level, whatever the map's size (lights.ts shadowTextureLodBias)
      expect(fragment).toContain('diffuseColor.a *= texture2D( alphaMap, vAlphaMapUv, shadowTextureLodBias ).g;');
      expect(fragment).not.toContain('texture2D( alphaMap, vAlphaMapUv ).g');
    }
    // a tube has no fuzz band: one cut-out pass even in soft mode.
    const tube = createYarnMaterial({ textures: createYarnTextures(appearance('builtin:test')), model: 'tube', color: '#ffffff', meanColor: [0.5, 0.5, 0.5], coreRatio: 0.6, unlit: false });
    expect(tube.fuzz).toBeNull();
    expect(tube.material.alphaToCoverage).toBe(true);
    // its shadow's cut, too, reads the opacity at the full-detail map's mip level
    expect(patchedShaders(tube.depth).fragment).toMatch(/texture2D\( alphaMap, vAlphaMapUv, shadowTextureLodBias \)\.g;[\s\S]*diffuseColor\.a < shadowAlphaCut \) discard;/);
  });
});

describe('yarn materials under instancing', () => {
  it.each([
    ['lit grooved ribbon', 'grooved-ribbon', false],
    ['lit tube', 'tube', false],
    ['unlit ribbon', 'ribbon', true],
  ] as const)('%s: drawing, depth and distance shaders apply instanceMatrix to positions (and normals)', (_, model, unlit) => {
    const set = createYarnMaterial({ textures: createYarnTextures(appearance('builtin:test')), model, color: '#ffffff', meanColor: [0.5, 0.5, 0.5], coreRatio: 0.6, unlit });
    for (const material of [set.material, ...(set.fuzz ? [set.fuzz] : []), set.depth, set.distance]) {
      const { vertex, fragment } = patchedShaders(material);
      // project_vertex: the clip-space position goes through the instance matrix.
      expect(vertex, material.type).toMatch(/#ifdef USE_INSTANCING\s+mvPosition = instanceMatrix \* mvPosition;/);
      if (material.type !== 'MeshDepthMaterial') {
        // worldpos_vertex: world positions (shadow lookups, distance) too.
        expect(vertex, material.type).toMatch(/#ifdef USE_INSTANCING\s+worldPosition = instanceMatrix \* worldPosition;/);
      }
      if (material.type === 'MeshPhysicalMaterial') expect(vertex).toMatch(/USE_INSTANCING[\s\S]*instanceMatrix[\s\S]*transformedNormal/);
      // our fragment patches took (the cut-outs of the drawing and shadow passes).
      expect(fragment).toMatch(material === set.material || material === set.fuzz ? /coverageGain/ : /shadowAlphaCut|shadowGain/);
    }
  });
});

describe('framingBounds with instances', () => {
  it('frames the whole replicated fabric, not just the stored tile', () => {
    const s = spec();
    const a = s.yarns[0];
    // tile centerline x ∈ [0, 1], y = 0.5; copies at x + 0, 4, 8 and y + 0, 0, 3.3.
    const fabric = fabricOf(s, [builtYarn(a, quad(0), instances(OFFSETS))], { min: [0, 0, 0], max: [9, 4.3, 0.5] });
    const b = framingBounds(fabric);
    const grow = a.coreDiameter / 2 + a.fuzzWidth;
    expect(b.min[0]).toBeCloseTo(0 - grow, 6);
    expect(b.max[0]).toBeCloseTo(9 + grow, 6);
    expect(b.min[1]).toBeCloseTo(0.5 - grow, 6);
    expect(b.max[1]).toBeCloseTo(0.5 + 3.3 + grow, 6);
    expect(b.min[2]).toBeCloseTo(0 - grow, 6);
    expect(b.max[2]).toBeCloseTo(0.5 + grow, 6);

    // every view fits the same box: its centre is the target, for front, back, side and iso.
    for (const view of ['front', 'back', 'side', 'iso'] as const) {
      const fitted = fitView(b, view, 4 / 3);
      expect(fitted.target.x).toBeCloseTo(4.5, 6);
      const loopByLoop = fitView(framingBounds(fabricOf(s, [builtYarn(a, quad(0), null)], fabric.bounds)), view, 4 / 3);
      expect(fitted.position.distanceTo(fitted.target)).toBeGreaterThan(loopByLoop.position.distanceTo(loopByLoop.target));
    }
  });

  it('matches the framing of the same centerlines stored loop by loop', () => {
    const s = spec();
    const a = s.yarns[0];
    const tile = [0, 0.5, 0, 1, 0.5, 0.2];
    const replicated = fabricOf(s, [builtYarn(a, quad(0), instances(OFFSETS), tile)], { min: [0, 0, 0], max: [9, 4.3, 0.7] });
    const expanded = OFFSETS.map((o) => builtYarn(a, quad(0), null, tile.map((v, i) => v + o[i % 3])));
    const plain = fabricOf(s, expanded, replicated.bounds);
    const r = framingBounds(replicated);
    const p = framingBounds(plain);
    for (let k = 0; k < 3; k++) {
      expect(r.min[k]).toBeCloseTo(p.min[k], 5);
      expect(r.max[k]).toBeCloseTo(p.max[k], 5);
    }
  });
});
