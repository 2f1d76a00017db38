/**
 * Minimal-period replication on screen: a replicated fabric is drawn as instanced tile patches
 * (one instanced draw per stored patch, shadow pass included) and looks like the same fabric
 * built loop by loop — framing, shading and VSM shadows of every copy.
 */
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { diffImages } from './golden';
import { canvasShot, loadSpec, openPage, pixelStats, waitForState, QUIET_START } from './page-helpers';

interface Info {
  geometries: number;
  drawCalls: number;
  instancedMeshes: number;
  instances: number;
  geometryBytes: number;
  instancedPrograms: string[];
}

const renderInfo = (page: Page) => page.evaluate(() => window.yarnlab!.renderInfo() as unknown as Info);

const BACKGROUND = '#1e2226';

function jersey(n: number, replicate: 'always' | 'never', render: Record<string, unknown> = {}) {
  return {
    version: 1,
    wales: n,
    courses: n,
    replicate,
    yarns: [{ id: 'a', model: 'grooved-ribbon', coreDiameter: 1 }],
    mesh: { samplesPerLoop: 12, radialSegments: 6 },
    render: { view: 'front', lighting: 'vsm', background: BACKGROUND, ...render },
  };
}

/** The box (fractions of the frame) of the pixels farther than 24/255 from the background. */
function foregroundBox(png: Buffer, bg: number[]): { x0: number; x1: number; y0: number; y1: number } {
  const img = PNG.sync.read(png);
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let y = 0; y < img.height; y++) {
    for (let x = 0; x < img.width; x++) {
      const i = 4 * (y * img.width + x);
      if (Math.max(...[0, 1, 2].map((k) => Math.abs(img.data[i + k] - bg[k]))) <= 24) continue;
      x0 = Math.min(x0, x); x1 = Math.max(x1, x);
      y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
  }
  return { x0: x0 / (img.width - 1), x1: x1 / (img.width - 1), y0: y0 / (img.height - 1), y1: y1 / (img.height - 1) };
}

test('a replicated 60×60 jersey is drawn as instanced tile patches, shadows included', async ({ page }) => {
  await openPage(page, `index.html${QUIET_START}`);
  await waitForState(page, 'ready');
  const { stats, error } = await loadSpec(page, jersey(60, 'always'));
  expect(error).toBeNull();
  expect(stats?.loops).toBe(3600);
  const info = await renderInfo(page);
  expect(info.instancedMeshes).toBeGreaterThan(0);
  expect(info.instances).toBeGreaterThan(info.instancedMeshes);
  // the drawing pass and the VSM shadow pass both ran instanced programs.
  expect(info.instancedPrograms).toEqual(expect.arrayContaining(['MeshDepthMaterial', 'MeshPhysicalMaterial']));
  // one draw per stored patch and pass, however many copies it has.
  expect(info.drawCalls).toBeGreaterThan(0);
  expect(info.drawCalls).toBeLessThan(info.instances);

  const shot = await canvasShot(page);
  const bg = [0x1e, 0x22, 0x26];
  expect(pixelStats(shot).foreground).toBeGreaterThan(0.2);
  // the whole fabric is framed (not the stored tile): it lies inside the frame, centred, and
  // fills the tighter axis (VIEW_DEFAULTS.fill = 0.9).
  const box = foregroundBox(shot, bg);
  expect(box.x0).toBeGreaterThan(0);
  expect(box.x1).toBeLessThan(1);
  expect(box.y0).toBeGreaterThan(0);
  expect(box.y1).toBeLessThan(1);
  expect(Math.max(box.x1 - box.x0, box.y1 - box.y0)).toBeGreaterThan(0.8);
  expect((box.x0 + box.x1) / 2).toBeCloseTo(0.5, 1);
  expect((box.y0 + box.y1) / 2).toBeCloseTo(0.5, 1);

  // lit → unlit (the lighting control) swaps the materials of every instanced patch.
  await page.locator('#lighting').selectOption('none');
  await expect.poll(async () => (await renderInfo(page)).instancedPrograms).toContain('MeshBasicMaterial');
  await waitForState(page, 'ready');
  expect((await renderInfo(page)).instancedMeshes).toBe(info.instancedMeshes);
  const unlit = await canvasShot(page);
  expect(pixelStats(unlit).foreground).toBeGreaterThan(0.2);
  expect(diffImages(unlit, shot).fraction).toBeGreaterThan(0.02);
});

test('replicated and loop-by-loop builds of one fabric render alike, and replacing frees the instances', async ({ page }) => {
  test.slow(); // four SwiftShader renders with VSM
  await openPage(page, `embed.html${QUIET_START}`);
  await waitForState(page, 'ready');
  let firstPlain: Info | null = null;
  for (const view of ['front', 'iso'] as const) {
    expect((await loadSpec(page, jersey(24, 'never', { view }))).error).toBeNull();
    const plain = await canvasShot(page);
    const plainInfo = await renderInfo(page);
    firstPlain ??= plainInfo;
    expect(plainInfo.instancedMeshes).toBe(0);

    expect((await loadSpec(page, jersey(24, 'always', { view }))).error).toBeNull();
    const replicated = await canvasShot(page);
    const info = await renderInfo(page);
    expect(info.instancedMeshes).toBeGreaterThan(0);
    expect(info.geometryBytes).toBeLessThan(plainInfo.geometryBytes);
    // same framing, shading and backdrop shadow: a copy missing from the shadow pass (or a
    // camera framed on the tile alone) would differ over a large part of the frame.
    const diff = diffImages(replicated, plain, { threshold: 0.1, maxDiffFraction: 0.01 });
    expect(diff.fraction, `${view}: replicated vs loop by loop`).toBeLessThan(0.01);
  }
  // back to the loop-by-loop fabric: no instanced meshes, and exactly the geometry it had
  // before (the patches' geometries were freed).
  await loadSpec(page, jersey(24, 'never'));
  const after = await renderInfo(page);
  expect(after.instancedMeshes).toBe(0);
  expect(after.geometries).toBe(firstPlain!.geometries);
  expect(after.geometryBytes).toBe(firstPlain!.geometryBytes);
});

test('renderInfo().triangles: what the main pass drew, every instance counted, the fuzz pass too, the shadow pass not', async ({ page }) => {
  await openPage(page, `index.html${QUIET_START}`);
  await waitForState(page, 'ready');
  const triangles = () => page.evaluate(() => window.yarnlab!.renderInfo().triangles);
  for (const replicate of ['never', 'always'] as const) {
    const { stats } = await loadSpec(page, jersey(30, replicate, { fuzz: 'cutout' }));
    expect(await triangles(), replicate).toBe(stats!.triangles); // one pass, the whole fabric in view
    await loadSpec(page, jersey(30, replicate, { fuzz: 'cutout', lighting: 'ambient' }));
    expect(await triangles(), `${replicate}, no shadow pass`).toBe(stats!.triangles);
    await loadSpec(page, jersey(30, replicate, { fuzz: 'soft' }));
    expect(await triangles(), `${replicate}, soft fuzz: the core pass and the fuzz pass`).toBe(2 * stats!.triangles);
  }
});
