/**
 * The designer's exports (issue 13 item 5): each format downloads a file that reads back as what
 * is on screen: a GLB that three.js's GLTFLoader loads with the fabric's vertices and materials
 * (and its textures as PNG), OBJ, centerlines as JSON and CSV, a PNG of the chosen width; and a
 * screenshot drawn in tiles is the same picture as one drawn whole.
 */
import { readFileSync } from 'node:fs';
import { NodeIO } from '@gltf-transform/core';
import { EXTMeshGPUInstancing } from '@gltf-transform/extensions';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { strFromU8, unzipSync } from 'fflate';
import { loadSpec, openPage, waitForState } from './page-helpers';

const SPEC = {
  version: 1,
  kind: 'weft-knit',
  wales: 24,
  courses: 24,
  replicate: 'always',
  yarns: [{ id: 'wool', model: 'grooved-ribbon', coreDiameter: 1, appearance: 'builtin:red', color: '#ffe0c0' }],
  mesh: { samplesPerLoop: 12, radialSegments: 6 },
  render: { lighting: 'directional' }, // (no shadow pass: quicker frames)
};

async function exportAs(page: Page, format: string, width?: number): Promise<{ name: string; bytes: Buffer }> {
  await page.selectOption('#export-format', format);
  if (width !== undefined) await page.fill('#export-width', String(width));
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.click('#export')]);
  return { name: download.suggestedFilename(), bytes: readFileSync((await download.path())!) };
}

test('every export of the designer reads back as the fabric on screen', async ({ page }) => {
  test.setTimeout(150_000);
  await openPage(page, 'index.html');
  await waitForState(page, 'ready');
  const { stats } = await loadSpec(page, SPEC);
  expect(stats?.loops).toBe(576);

  const glb = await exportAs(page, 'glb');
  expect(glb.name).toBe('yarnlab-weft-knit-24x24.glb');
  const doc = await new NodeIO().registerExtensions([EXTMeshGPUInstancing]).readBinary(new Uint8Array(glb.bytes));
  expect(doc.getRoot().listExtensionsUsed().map((e) => e.extensionName)).toEqual(['EXT_mesh_gpu_instancing']);
  const textures = doc.getRoot().listTextures();
  expect(textures.map((t) => t.getMimeType())).toEqual(['image/png', 'image/png', 'image/png']);
  expect(PNG.sync.read(Buffer.from(textures[0].getImage()!)).width).toBeGreaterThan(16);
  const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
  const { InstancedMesh, Mesh, Texture } = await import('three');
  const loader = new GLTFLoader();
  loader.register(() => ({ name: 'placeholder-textures', loadTexture: () => Promise.resolve(new Texture()) }) as never); // (no image decoder in Node)
  const gltf = await loader.parseAsync(glb.bytes.buffer.slice(glb.bytes.byteOffset, glb.bytes.byteOffset + glb.bytes.byteLength) as ArrayBuffer, '');
  let vertices = 0;
  const materials = new Set<string>();
  gltf.scene.traverse((o) => {
    if (!(o instanceof Mesh)) return;
    vertices += o.geometry.getAttribute('position').count * (o instanceof InstancedMesh ? o.count : 1);
    materials.add((o.material as { name: string }).name);
  });
  expect(vertices).toBe(stats!.vertices);
  expect([...materials]).toEqual(['wool']);

  const obj = await exportAs(page, 'obj');
  expect(obj.name).toBe('yarnlab-weft-knit-24x24.obj.zip');
  const zip = unzipSync(new Uint8Array(obj.bytes));
  expect(Object.keys(zip).sort()).toEqual([
    'yarnlab-weft-knit-24x24-builtin-red-albedo.png',
    'yarnlab-weft-knit-24x24-builtin-red-normal.png',
    'yarnlab-weft-knit-24x24-builtin-red-opacity.png',
    'yarnlab-weft-knit-24x24-builtin-red-roughness.png',
    'yarnlab-weft-knit-24x24.mtl',
    'yarnlab-weft-knit-24x24.obj',
  ]);
  const objText = strFromU8(zip['yarnlab-weft-knit-24x24.obj']);
  expect(objText.match(/^v /gm)?.length).toBe(stats!.vertices);
  expect(objText.split('\n')[1]).toBe('mtllib yarnlab-weft-knit-24x24.mtl');
  expect(strFromU8(zip['yarnlab-weft-knit-24x24.mtl'])).toContain('newmtl wool\n');
  expect(PNG.sync.read(Buffer.from(zip['yarnlab-weft-knit-24x24-builtin-red-albedo.png'])).width).toBeGreaterThan(16);

  const json = await exportAs(page, 'centerlines-json');
  const dump = JSON.parse(json.bytes.toString('utf8'));
  expect(dump.yarns.length).toBeGreaterThan(0);
  expect(dump.yarns[0]).toMatchObject({ role: 'course', radius: 0.5 });
  const csv = (await exportAs(page, 'centerlines-csv')).bytes.toString('utf8').split('\n');
  expect(csv[0]).toBe('yarn,id,role,color,point,x,y,z,radius');
  expect(csv.filter((l) => l.length > 0).length - 1).toBe(dump.yarns.reduce((n: number, y: { points: unknown[] }) => n + y.points.length, 0));

  // the image: the width asked for, the canvas's aspect; an impossible width is one sentence under the row
  const shot = await exportAs(page, 'png', 960);
  const png = PNG.sync.read(shot.bytes);
  const [cw, ch] = await page.evaluate(() => { const c = document.getElementById('viewport') as HTMLCanvasElement; return [c.width, c.height]; });
  expect([png.width, png.height]).toEqual([960, Math.round(960 / (cw / ch))]);
  await page.fill('#export-width', '9000');
  await page.click('#export');
  await expect(page.locator('#export-row + #message')).toHaveText('The image width must be a whole number of pixels, 16–4096, got 9000.');
  expect(await page.evaluate(() => document.documentElement.dataset.state)).toBe('ready');
});

test('a screenshot drawn in tiles is the picture drawn whole', async ({ page }) => {
  test.setTimeout(90_000);
  await openPage(page, 'embed.html');
  await waitForState(page, 'ready');
  // (directional light without shadows: a quick frame, still shaded)
  await loadSpec(page, { ...SPEC, wales: 8, courses: 6, replicate: 'never' });
  const shot = (tile?: number) => page.evaluate((t) => window.yarnlab!.screenshot({ width: 240, height: 180, tile: t }), tile);
  const decode = (url: string) => PNG.sync.read(Buffer.from(url.split(',')[1], 'base64'));
  const whole = decode(await shot());
  const tiled = decode(await shot(80));
  expect([tiled.width, tiled.height]).toEqual([240, 180]);
  let differ = 0;
  for (let i = 0; i < whole.data.length; i += 4) if (Math.abs(whole.data[i] - tiled.data[i]) + Math.abs(whole.data[i + 1] - tiled.data[i + 1]) + Math.abs(whole.data[i + 2] - tiled.data[i + 2]) > 24) differ++;
  expect(differ / (240 * 180)).toBeLessThan(0.002);
  // (and the measure sees a different picture: the side view)
  await loadSpec(page, { ...SPEC, wales: 8, courses: 6, replicate: 'never', render: { lighting: 'directional', view: 'side' } });
  const side = decode(await shot(80));
  let sideDiffer = 0;
  for (let i = 0; i < whole.data.length; i += 4) if (Math.abs(whole.data[i] - side.data[i]) + Math.abs(whole.data[i + 1] - side.data[i + 1]) + Math.abs(whole.data[i + 2] - side.data[i + 2]) > 24) sideDiffer++;
  expect(sideDiffer / (240 * 180)).toBeGreaterThan(0.05);
});
