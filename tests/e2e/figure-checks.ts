/**
 * The golden check every figure test uses (tests/e2e/figures*.spec.ts): render a spec on the
 * open page, require that it shows yarn, compare with its golden; and the negative check: the
 * same scene with the loop 10 % taller must be reported as a mismatch by the same comparator.
 */
import { expect } from '@playwright/test';
import type { Page, TestInfo } from '@playwright/test';
import { COMPARE_DEFAULTS, compareWithExistingGolden, compareWithGolden, describeDiff } from './golden';
import { canvasShot, currentSpec, loadSpec, pixelStats } from './page-helpers';

export type Spec = Record<string, unknown> & { loop?: { width: number; height: number; depth: number } };

export async function render(page: Page, spec: Spec): Promise<Buffer> {
  const { error } = await loadSpec(page, spec);
  expect(error, 'the figure spec is valid').toBeNull();
  return canvasShot(page);
}

/** Returns the shot, for comparisons between panels. */
export async function checkGolden(page: Page, info: TestInfo, name: string, spec: Spec): Promise<Buffer> {
  const shot = await render(page, spec);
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
  await loadSpec(page, spec);
  const normalized = (await currentSpec(page)) as Spec;
  const taller: Spec = { ...spec, loop: { ...normalized.loop!, height: normalized.loop!.height * 1.1 } };
  const shot = await render(page, taller);
  const r = compareWithExistingGolden(name, shot);
  info.annotations.push({ type: 'negative', description: `loop height +10 % vs ${describeDiff(name, r)}` });
  expect(r.match, `loop height +10 % must not pass as ${describeDiff(name, r)}`).toBe(false);
  expect(r.fraction).toBeGreaterThan(COMPARE_DEFAULTS.maxDiffFraction * 2);
}

