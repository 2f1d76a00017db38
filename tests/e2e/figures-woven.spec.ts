/**
 * Golden screenshots of the segment-filling paper's woven fabrics (issue 10 item 5), rendered on
 * embed.html:
 *
 *   Fig. 10 — a segment filling insertion fabric (src/fabric/woven/presets.ts: a disc and two
 *             side bands on a ground, each region woven by its own weft) front and back — the
 *             floats between the side bands and behind the disc show on the back only — at two
 *             weft densities, F1 and F2 (the same warp density);
 *   and a plain weave, a 2/2 twill and a 5-end satin, and a real WIF draft (Handweaving.net's
 *   8452 via ThunderLoom: a 28-shaft leaf pattern).
 * Each figure's pair is checked to differ (front and back, F1 and F2), and one golden has a
 * geometry negative (the picks 10 % further apart) and the colour negatives (figure-checks.ts).
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test } from '@playwright/test';
import { segmentFillingDocument } from '../../src/fabric/woven/presets';
import { wifSpecDocument, TINTED_BASE } from '../../src/fabric/woven/draft-spec';
import { readWif } from '../../src/fabric/woven/wif/wif-draft';
import { appearanceById } from '../../src/image/appearance-registry';
import { checkColourNegatives, checkGolden, render, type Spec } from './figure-checks';
import { COMPARE_DEFAULTS, compareWithExistingGolden, describeDiff, diffImages } from './golden';
import { openPage, QUIET_START } from './page-helpers';

const COTTON = { id: 'w', model: 'tube', coreDiameter: 1, appearance: 'builtin:cotton', color: '#f2ead8' };
const RED = { id: 'r', model: 'tube', coreDiameter: 1, appearance: 'builtin:red' };

function cloth(weave: string): Spec {
  return { version: 1, kind: 'woven', ends: 14, picks: 14, yarns: [COTTON, RED], weave, warp: { yarns: ['w'] }, weft: { yarns: ['r'] }, mesh: { samplesPerLoop: 24, radialSegments: 8 }, replicate: 'never', seed: 1, render: { view: 'front', lighting: 'vsm' } };
}

const view = (spec: Spec, v: string): Spec => ({ ...spec, render: { view: v, lighting: 'vsm' } });
const differ = (a: Buffer, b: Buffer): void => expect(diffImages(a, b).fraction).toBeGreaterThan(COMPARE_DEFAULTS.maxDiffFraction * 4);

test.describe.configure({ timeout: 300_000 });

test.beforeEach(async ({ page }) => {
  await openPage(page, `embed.html${QUIET_START}`);
});

test('woven Fig. 10 — segment filling F1 and F2, front and back', async ({ page }, info) => {
  const f1 = { ...segmentFillingDocument(24), mesh: { samplesPerLoop: 24, radialSegments: 8 }, render: { view: 'front', lighting: 'vsm' } } as Spec;
  // F2: the same warp density, the picks a third further apart
  const normalizedWeft = 1.25 * (0.5 + 0.5);
  const f2 = { ...f1, weft: { spacing: normalizedWeft * 1.35 } } as Spec;
  const f1Front = await checkGolden(page, info, 'wv-fig10-f1-front', f1);
  const f1Back = await checkGolden(page, info, 'wv-fig10-f1-back', view(f1, 'back'));
  differ(f1Front, f1Back);
  const f2Front = await checkGolden(page, info, 'wv-fig10-f2-front', f2);
  await checkGolden(page, info, 'wv-fig10-f2-back', view(f2, 'back'));
  differ(f1Front, f2Front);
  // the geometry negative: picks 10 % further apart must not pass as F1
  const sparser = await render(page, { ...f1, weft: { spacing: normalizedWeft * 1.1 } } as Spec);
  const r = compareWithExistingGolden('wv-fig10-f1-front', sparser);
  info.annotations.push({ type: 'negative', description: `picks 10 % apart vs ${describeDiff('wv-fig10-f1-front', r)}` });
  expect(r.match, `picks 10 % further apart must not pass as ${describeDiff('wv-fig10-f1-front', r)}`).toBe(false);
  await checkColourNegatives(page, info, 'wv-fig10-f1-front', f1);
});

test('woven weaves — plain, twill 2/2, satin 5; a real WIF draft', async ({ page }, info) => {
  const plain = await checkGolden(page, info, 'wv-plain-front', cloth('plain'));
  const twill = await checkGolden(page, info, 'wv-twill-2-2-front', cloth('twill 2/2'));
  const satin = await checkGolden(page, info, 'wv-satin-5-front', cloth('satin 5'));
  differ(plain, twill);
  differ(twill, satin);
  await checkGolden(page, info, 'wv-satin-5-back', view(cloth('satin 5'), 'back'));
  const text = readFileSync(join(import.meta.dirname, '..', 'fixtures', 'wif', '8452.wif'), 'utf8');
  const draft = wifSpecDocument(readWif(text), '8452.wif', appearanceById(TINTED_BASE).meanColor) as Spec;
  await checkGolden(page, info, 'wv-wif-8452-front', { ...draft, mesh: { samplesPerLoop: 12, radialSegments: 6 } } as Spec);
});
