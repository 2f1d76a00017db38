import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { yarnlabProcess } from './run-yarnlab';
import { buildFabric } from '../../../src/image/registered-build';
import { dumpCenterlines } from '../../../src/fabric/centerline-dump';
import { TURN_SAMPLES } from '../../../src/fabric/weft-knit/knit-strands';
import { CAST_ON } from '../../../src/fabric/weft-knit/knit-centerlines';
import { applyOverride, parseSpec } from '../../../src/fabric/spec';
import { appearanceById, REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';

const MINIMAL = '{"version":1,"kind":"weft-knit","wales":20,"courses":20,"yarns":[{"id":"a","model":"tube","coreDiameter":1.0}],"mesh":{"samplesPerLoop":24,"radialSegments":8},"replicate":"never","seed":1}';

const yarnlab = (...args: string[]) => yarnlabProcess(args);

const dir = mkdtempSync(join(tmpdir(), 'yarnlab-cli-'));
const specPath = join(dir, 'minimal.json');
writeFileSync(specPath, MINIMAL);

describe('yarnlab build', () => {
  it('prints the stats object of DESIGN.md for the minimal spec', async () => {
    const { code, stdout } = await yarnlab('build', specPath, '--stats');
    expect(code).toBe(0);
    const stats = JSON.parse(stdout);
    // DESIGN.md's keys, then this version's extensions (replication: period, instances, stored vertices, GPU bytes)
    const design = ['buildMs', 'controlPoints', 'kind', 'loops', 'replicated', 'tile', 'triangles', 'vertices', 'yarns'];
    expect(Object.keys(stats).sort()).toEqual([...design, 'period', 'instances', 'storedVertices', 'geometryBytes'].sort());
    expect(stats).toMatchObject({ kind: 'weft-knit', loops: 400, controlPoints: 3220, replicated: false, tile: null });
  });

  // issue 12, item 4: the default everywhere, the CLI included; "cutCables": "error" refuses
  it('a cable the fabric\'s edge cuts is knitted plain, with a warning line (exit 0), or refused with "cutCables": "error"', async () => {
    const { code, stdout, stderr } = await yarnlab('build', specPath, '--stats', '--set', 'wales=16', '--set', 'chart.preset="cable-6"');
    expect(code).toBe(0);
    expect(JSON.parse(stdout).loops).toBe(320);
    expect(stderr.trimEnd().split('\n')).toEqual([expect.stringMatching(/^warning: .*minimal\.json: A cable cross at wale 13–16 \(chart row 4 from the bottom\) would run off the fabric's edge, so it is knitted plain; make wales a multiple of the chart width 10 to keep it\.$/)]);
    const strict = await yarnlab('build', specPath, '--stats', '--set', 'wales=16', '--set', 'chart.preset="cable-6"', '--set', 'chart.cutCables="error"');
    expect(strict.code).toBe(2);
    expect(strict.stderr).toMatch(/^error: .*chart\.rows\[4\] \(chart row 4 from the bottom\), columns 3–8: the cable runs off the fabric's edge at wale 16/);
  });

  it('applies --set overrides', async () => {
    const { stdout } = await yarnlab('build', specPath, '--stats', '--set', 'wales=50', '--set', 'courses=50');
    expect(JSON.parse(stdout).controlPoints).toBe(20050);
  });

  it('dumps a one-yarn fabric as one continuous yarn: its courses joined by the selvedge turns, in mm', async () => {
    const { code, stdout } = await yarnlab('build', specPath, '--dump', 'centerlines', '--set', 'wales=3', '--set', 'courses=2');
    expect(code).toBe(0);
    const dump = JSON.parse(stdout);
    expect(dump.yarns).toHaveLength(1);
    const points = dump.yarns[0].points as number[][];
    // course 0, the turn at the right side (its end points shared), course 1 walked right to left
    expect(points).toHaveLength(2 * (3 * 24 + 1) + TURN_SAMPLES - 2);
    // the cast-on: the first sinker hangs below the course (knit-centerlines.ts CAST_ON)
    expect(points[0][1]).toBeCloseTo(-CAST_ON.drop * 3.3, 4);
    expect(points[3 * 24 + TURN_SAMPLES - 1]).toEqual([12, 3.3, -1]); // course 1 starts at the right
    expect(points[points.length - 1]).toEqual([0, 3.3, -1]); // and ends at the left
  });

  it('dumps centerlines of every course, in mm (cut edges)', async () => {
    const { code, stdout } = await yarnlab('build', specPath, '--dump', 'centerlines', '--set', 'wales=3', '--set', 'courses=2', '--set', 'edges=cut');
    expect(code).toBe(0);
    const dump = JSON.parse(stdout);
    expect(dump.yarns).toHaveLength(2);
    expect(dump.yarns[0]).toMatchObject({ id: 'a', role: 'course', radius: 0.5 });
    expect(dump.yarns[0].color).toMatch(/^#[0-9a-f]{6}$/);
    expect(dump.yarns[0].points).toHaveLength(3 * 24 + 1);
    expect(dump.yarns[0].points[0]).toEqual([0, 0, -1]); // P1 of the first loop (clamped end)
    expect(dump.yarns[1].points[0][1]).toBeCloseTo(3.3, 6); // the next course, one course height up
  });

  it('streams a multi-megabyte dump with the same bytes as the whole object', async () => {
    const { code, stdout } = await yarnlab('build', specPath, '--dump', 'centerlines', '--set', 'wales=80', '--set', 'courses=60', '--set', 'replicate=auto');
    expect(code).toBe(0);
    expect(stdout.length).toBeGreaterThan(2 * (1 << 20)); // several 1 MB chunks
    const spec = parseSpec(applyOverride(applyOverride(applyOverride(JSON.parse(MINIMAL), 'wales=80'), 'courses=60'), 'replicate=auto'), REGISTERED_APPEARANCES);
    const fabric = buildFabric(spec);
    expect(fabric.stats.replicated).toBe(true);
    expect(stdout).toBe(JSON.stringify(dumpCenterlines(fabric, (id) => appearanceById(id).meanColor)) + '\n');
  });

  it('writes a Wavefront OBJ', async () => {
    const out = join(dir, 'fabric.obj');
    const { code } = await yarnlab('build', specPath, '--set', 'wales=2', '--set', 'courses=2', '--out', out);
    expect(code).toBe(0);
    const text = readFileSync(out, 'utf8');
    const v = text.split('\n').filter((l) => l.startsWith('v ')).length;
    const f = text.split('\n').filter((l) => l.startsWith('f ')).length;
    // two courses and the selvedge turn between them, 9 vertices a ring
    expect(v).toBe((2 * (2 * 24 + 1) + TURN_SAMPLES) * 9);
    expect(f).toBe((2 * 2 * 24 + TURN_SAMPLES - 1) * 8 * 2);
    expect(text).toContain('o a\n');
    // with its material library and textures beside it, as three's OBJ and MTL loaders read them
    expect(text.split('\n')[1]).toBe('mtllib fabric.mtl');
    expect(text).toContain('usemtl a\n');
    const mtl = readFileSync(join(dir, 'fabric.mtl'), 'utf8');
    const { MTLLoader } = await import('three/examples/jsm/loaders/MTLLoader.js');
    const { OBJLoader } = await import('three/examples/jsm/loaders/OBJLoader.js');
    const info = new MTLLoader().parse(mtl, '').materialsInfo as Record<string, Record<string, string>>;
    expect(Object.keys(info)).toEqual(['a']);
    for (const key of ['map_kd', 'map_d', 'map_bump']) {
      const png = PNG.sync.read(readFileSync(join(dir, info.a[key])));
      expect(png.width, key).toBeGreaterThan(8);
    }
    const object = new OBJLoader().parse(text);
    const meshes = object.children as unknown as { material: { name: string }; geometry: { getAttribute(n: string): { count: number; getY(i: number): number } } }[];
    expect(meshes.map((m) => m.material.name)).toEqual(['a']);
    expect(meshes[0].geometry.getAttribute('position').count).toBe(f * 3); // (OBJLoader unindexes the faces)
  });

  it.each([
    [['build', specPath, '--set', 'wales=-3'], /^error: wales must be an integer 1–2000, got -3\.\n$/],
    [['build', join(dir, 'missing.json')], /^error: .*missing\.json does not exist\.\n$/],
    [['build', specPath, '--dump', 'laps'], /^error: --dump laps is for warp knits; this spec is a weft-knit/],
    [['build', specPath, '--out', join(dir, 'x.glb'), '--instancing', 'instanced'], /^error: --instancing "instanced" is not a choice; use gpu \(EXT_mesh_gpu_instancing, the default\) or nodes \(a node per copy\)\.\n$/],
    [['build', specPath, '--out', join(dir, 'x.obj'), '--instancing', 'nodes'], /^error: --instancing is for --out fabric\.glb\.\n$/],
    [['build', specPath, '--bogus'], /^error: build has no option "--bogus"; see yarnlab build --help\.\n$/],
    [['frobnicate'], /^error: unknown command "frobnicate"/],
  ])('rejects bad input with one error line and exit code 2: %j', async (args, pattern) => {
    const { code, stderr, stdout } = await yarnlab(...args);
    expect(code).toBe(2);
    expect(stderr).toMatch(pattern);
    expect(stdout).toBe('');
  });

  it('names the line and column of broken JSON', async () => {
    const bad = join(dir, 'bad.json');
    writeFileSync(bad, '{\n  "version": 1,\n  "wales": 20,,\n}');
    const { code, stderr } = await yarnlab('build', bad);
    expect(code).toBe(2);
    expect(stderr).toMatch(/^error: .*bad\.json is not valid JSON: line 3, column 15: a property name in double quotes is expected\.\n$/);
  });
});
