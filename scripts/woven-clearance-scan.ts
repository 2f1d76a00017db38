/**
 * The woven clearance scan: seeded patterns of overlapping rectangles woven as segment filling
 * insertion (plain, and twill and satin regions), each measured as woven-clearance.test.ts does —
 * the least distance between two yarns' centerlines over the sum of their radii — and those below
 * 0.9 listed. Four corpora, 1,080 patterns, about a minute:
 *   npx tsx scripts/woven-clearance-scan.ts [--verbose]
 */
import { dumpCenterlines } from '../src/fabric/centerline-dump';
import { parseSpec } from '../src/fabric/spec';
import type { WovenSpec } from '../src/fabric/spec-types';
import { REGISTERED_APPEARANCES, appearanceById } from '../src/image/appearance-registry';
import { buildFabric, releaseFabric } from '../src/image/registered-build';
import { patternDoc, rectanglePatterns } from '../tests/unit/fabric/woven/woven-docs';
import { minClearance } from '../tests/unit/fabric/yarn-clearance';

type Corpus = { name: string; sets: Array<[seed: number, count: number, maxW: number, maxH: number, rectangles: number]> };
const corpora: Corpus[] = [
  { name: 'seeds 7919·k, up to 20 × 18', sets: Array.from({ length: 8 }, (_, k) => [7919 * (k + 1), 30, 20, 18, 4]) },
  { name: 'seeds 104729·k, up to 26 × 16', sets: Array.from({ length: 8 }, (_, k) => [104729 * (k + 1), 30, 12 + 2 * k, 16, 3 + (k % 3)]) },
  { name: 'seeds 15485863·k, up to 23 × 21', sets: Array.from({ length: 10 }, (_, k) => [15485863 * (k + 1), 30, 14 + k, 12 + k, 3 + (k % 3)]) },
  { name: 'seeds 982451653·k, up to 28 × 26', sets: Array.from({ length: 10 }, (_, k) => [982451653 * (k + 3), 30, 10 + 2 * k, 8 + 2 * k, 2 + (k % 4)]) },
];
const verbose = process.argv.includes('--verbose');
const mesh = { samplesPerLoop: 96, radialSegments: 3 };

for (const { name, sets } of corpora) {
  const ratios: number[] = [];
  const below: string[] = [];
  for (const [seed, count, maxW, maxH, rectangles] of sets) {
    rectanglePatterns(seed, count, maxW, maxH, rectangles).forEach((rows, i) => {
      const weaves: Record<string, string> = i % 2 === 0 ? {} : { b: 'twill 2/1', c: 'satin 5/2' };
      const spec = parseSpec({ ...patternDoc(rows, weaves), mesh }, REGISTERED_APPEARANCES) as WovenSpec;
      const fabric = buildFabric(spec);
      const dump = dumpCenterlines(fabric, (id) => appearanceById(id).meanColor);
      releaseFabric(fabric);
      const lines = dump.yarns.map((y, k) => ({ points: Float64Array.from(y.points.flat()), radius: y.radius, flatness: y.flatness, name: `${y.role} ${k} (${y.id})` }));
      const c = minClearance(lines, 3 * Math.max(spec.warp.spacing, spec.weft.spacing));
      ratios.push(c.ratio);
      if (c.ratio < 0.9) below.push(`  ${c.ratio.toFixed(3)}  seed ${seed} #${i}: ${c.where}\n    ${JSON.stringify(rows)} ${JSON.stringify(weaves)}`);
    });
  }
  ratios.sort((a, b) => a - b);
  console.log(`${name}: ${ratios.length} patterns, ${below.length} below 0.9; the least ${ratios.slice(0, 5).map((r) => r.toFixed(3)).join(', ')}`);
  if (verbose && below.length > 0) console.log(below.join('\n'));
}
