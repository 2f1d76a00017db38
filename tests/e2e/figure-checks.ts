/**
 * The golden checks every figure test uses (tests/e2e/figures*.spec.ts): render a spec on the
 * open page, require that it shows yarn, compare with its golden (geometry and colour); and the
 * negative checks, which the same comparator must REJECT:
 *  - geometry: the same scene with the loop 10 % taller;
 *  - colour and light: the shot with its yarn ×0.9 and ×1.1 as bright and hue-shifted by
 *    R+20/B−20 (of 255); the scene with the VSM shadow off (lighting "directional"); the
 *    scene without its fuzz layer (every fuzz width 0), and, for a fuzz-rich yarn, with its fuzz
 *    drawn as a hard cut-out (`render.fuzz: "cutout"`) instead of the soft halo.
 * Every golden shows its own scene: two names for one spec fail (a duplicate proves nothing).
 */
import { expect } from '@playwright/test';
import type { Page, TestInfo } from '@playwright/test';
import { PNG } from 'pngjs';
import { recolourYarn } from './colour-metric';
import { COMPARE_DEFAULTS, compareWithExistingGolden, compareWithGolden, describeDiff, diffPngs, goldenPath } from './golden';
import { canvasShot, currentSpec, loadSpec, pixelStats } from './page-helpers';
import { readFileSync } from 'node:fs';

export type Spec = Record<string, unknown> & { loop?: { width: number; height: number; depth: number } };

/** `YARNLAB_SWEEP=cpu` draws every figure from the CPU mesh instead of the GPU sweep (the default): the goldens hold on both paths. */
const SWEEP = process.env.YARNLAB_SWEEP;

/**
 * What each page has drawn: spec (as sent) → its shot and normalized spec. Drawing is
 * deterministic (the goldens rely on it), so a negative check that needs a scene already drawn on
 * this page reads it here instead of drawing it again (each draw is seconds in SwiftShader).
 */
const drawn = new WeakMap<Page, Map<string, { shot: Buffer; normalized: Spec }>>();

function drawnOn(page: Page): Map<string, { shot: Buffer; normalized: Spec }> {
  let m = drawn.get(page);
  if (!m) drawn.set(page, (m = new Map()));
  return m;
}

/** Draws `spec` on the page; `reuse`: or, if this page drew it before, its shot then (the page may show another scene). */
async function draw(page: Page, spec: Spec, reuse = false): Promise<{ shot: Buffer; normalized: Spec }> {
  const sent = SWEEP ? { ...spec, mesh: { ...((spec.mesh as object | undefined) ?? {}), sweep: SWEEP } } : spec;
  const key = JSON.stringify(sent);
  const seen = drawnOn(page).get(key);
  if (seen && reuse) return seen;
  const { error } = await loadSpec(page, sent);
  expect(error, 'the figure spec is valid').toBeNull();
  const result = { shot: await canvasShot(page), normalized: (await currentSpec(page)) as Spec };
  drawnOn(page).set(key, result);
  return result;
}

export async function render(page: Page, spec: Spec): Promise<Buffer> {
  return (await draw(page, spec)).shot;
}

/** Scene (normalized spec) → golden name, for this worker's run. */
const scenes = new Map<string, string>();

/** Returns the shot, for comparisons between panels. */
export async function checkGolden(page: Page, info: TestInfo, name: string, spec: Spec): Promise<Buffer> {
  const { shot, normalized } = await draw(page, spec);
  const scene = JSON.stringify(normalized);
  const other = scenes.get(scene);
  expect(other === undefined || other === name, `${name} shows the same scene as ${other}; give each golden its own scene`).toBe(true);
  scenes.set(scene, name);
  // a golden of an empty frame would prove nothing.
  expect(pixelStats(shot).foreground, `${name} shows yarn`).toBeGreaterThan(0.01);
  const r = compareWithGolden(name, shot);
  info.annotations.push({ type: 'golden', description: r.status === 'created' ? `${name}: golden written` : describeDiff(name, r) });
  if (!r.match) {
    await info.attach(`${name}-actual.png`, { body: shot, contentType: 'image/png' });
    if (r.diffPng) await info.attach(`${name}-diff.png`, { body: r.diffPng, contentType: 'image/png' });
  }
  expect(r.match, describeDiff(name, r)).toBe(true);
  return shot;
}

/** Same scene, loop height +10 %: the comparator must call it a mismatch. */
export async function checkNegative(page: Page, info: TestInfo, name: string, spec: Spec): Promise<void> {
  const { normalized } = await draw(page, spec, true);
  const taller: Spec = { ...spec, loop: { ...normalized.loop!, height: normalized.loop!.height * 1.1 } };
  const shot = await render(page, taller);
  const r = compareWithExistingGolden(name, shot);
  info.annotations.push({ type: 'negative', description: `loop height +10 % vs ${describeDiff(name, r)}` });
  expect(r.match, `loop height +10 % must not pass as ${describeDiff(name, r)}`).toBe(false);
  expect(r.fraction).toBeGreaterThan(COMPARE_DEFAULTS.maxDiffFraction * 2);
}

/** Appearances whose fuzz is a visible halo (the built-in fuzzy yarn and the mohair and bouclé samples). */
const FUZZ_RICH = new Set(['builtin:fuzzy', 'sample:mohair', 'sample:boucle']);

const RECOLOURINGS: [string, (r: number, g: number, b: number) => [number, number, number]][] = [
  ['brightness ×0.9', (r, g, b) => [r * 0.9, g * 0.9, b * 0.9]],
  ['brightness ×1.1', (r, g, b) => [r * 1.1, g * 1.1, b * 1.1]],
  ['hue shift R+20 B−20', (r, g, b) => [r + 20, g, b - 20]],
];

function expectRejected(info: TestInfo, name: string, what: string, r: ReturnType<typeof compareWithExistingGolden>): void {
  info.annotations.push({ type: 'negative', description: `${what} vs ${describeDiff(name, r)}` });
  expect(r.match, `${what} must not pass as ${describeDiff(name, r)}`).toBe(false);
}

/**
 * The colour-and-light negatives on the golden `name` of `spec` (whose shot already matched):
 * recoloured yarn fails the colour metric even where geometry passes, and so do the scene
 * without VSM shadows (when it has them) and without fuzz (when a yarn has any).
 */
export async function checkColourNegatives(page: Page, info: TestInfo, name: string, spec: Spec): Promise<void> {
  const golden = PNG.sync.read(readFileSync(goldenPath(name)));
  const drawnScene = await draw(page, spec, true);
  const shot = PNG.sync.read(drawnScene.shot);
  for (const [what, f] of RECOLOURINGS) {
    const r = diffPngs(recolourYarn(shot, golden, f), golden);
    expectRejected(info, name, what, r);
    expect(r.colour?.match, `${what}: the colour metric itself rejects it`).toBe(false);
  }
  const normalized = drawnScene.normalized as Spec & { render: { lighting: string }; yarns: { model: string; fuzzWidth: number; appearance: string }[] };
  if (normalized.render.lighting === 'vsm') {
    const flat = await render(page, { ...spec, render: { ...normalized.render, lighting: 'directional' } });
    expectRejected(info, name, 'VSM shadows off', compareWithExistingGolden(name, flat));
  }
  if (normalized.yarns.some((y) => y.model !== 'tube' && y.fuzzWidth > 0)) {
    const bald = await render(page, { ...spec, yarns: normalized.yarns.map((y) => ({ ...y, fuzzWidth: 0 })) });
    expectRejected(info, name, 'fuzz layer off', compareWithExistingGolden(name, bald));
  }
  // the soft halo is part of the picture of a fuzz-rich yarn: its fuzz as a hard cut-out is not
  // the golden (a nearly bald yarn, such as the cotton sample, looks the same either way)
  if (normalized.yarns.some((y) => y.model !== 'tube' && y.model !== 'plied' && y.fuzzWidth > 0 && FUZZ_RICH.has(y.appearance))) {
    const cut = await render(page, { ...spec, render: { ...normalized.render, fuzz: 'cutout' } });
    expectRejected(info, name, 'fuzz as a hard cut-out', compareWithExistingGolden(name, cut));
  }
}
