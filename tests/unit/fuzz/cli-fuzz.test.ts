/**
 * The CLI contract under arbitrary arguments (issue 8 item 6), in process: every run of build,
 * maps, render and bench exits 0 or 2, never 1; a 2 prints exactly one `error:` line of at most a
 * few hundred characters and nothing on stdout. The browser render and the bench are stubbed
 * (they are tested on their own); everything before them — flags, spec, output path — is real.
 */
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fc, test } from '@fast-check/vitest';
import { encode as encodeJpeg } from 'jpeg-js';
import { afterEach, describe, expect, vi } from 'vitest';
import { main } from '../../../src/cli/main';
import { syntheticYarnPhoto } from '../../../samples/synthetic-photo/synthetic-yarn-photo';
import { fuzzRuns, fuzzTimeout } from './fuzz-settings';

vi.mock('../../../src/cli/render-command', () => ({
  renderToPng: async () => ({ stubbed: true }),
  renderBatch: async (req: { jobs: unknown[]; onImage(job: unknown, i: number, stats: unknown, ms: number): void }) => req.jobs.forEach((job, i) => req.onImage(job, i, { stubbed: true }, 0)),
}));
vi.mock('../../../bench/run-bench', () => ({ runBench: async () => undefined }));

const dir = mkdtempSync(join(tmpdir(), 'yarnlab-cli-fuzz-'));
const spec = join(dir, 'spec.json');
writeFileSync(spec, JSON.stringify({ version: 1, wales: 6, courses: 4, yarns: [{ id: 'a', model: 'tube', appearance: 'builtin:smooth' }], mesh: { samplesPerLoop: 8, radialSegments: 4 } }));
writeFileSync(join(dir, 'broken.json'), '{"version": 1,');
writeFileSync(join(dir, 'not-a-photo.png'), 'hello');
mkdirSync(join(dir, 'a-folder'), { recursive: true });
const image = syntheticYarnPhoto({ seed: 5, width: 160, height: 96, coreDiameterPx: 16, twistPeriodPx: 24, fuzzLength: 0.5, fuzzDensity: 30, angleDeg: 3 }).image;
const photo = join(dir, 'yarn.jpg');
writeFileSync(photo, encodeJpeg({ width: image.width, height: image.height, data: image.data }, 90).data);

interface Run {
  code: number;
  stdout: string;
  stderr: string;
}

async function runMain(argv: string[]): Promise<Run> {
  let stdout = '';
  let stderr = '';
  const out = vi.spyOn(process.stdout, 'write').mockImplementation((chunk: string | Uint8Array) => ((stdout += String(chunk)), true));
  const err = vi.spyOn(process.stderr, 'write').mockImplementation((chunk: string | Uint8Array) => ((stderr += String(chunk)), true));
  try {
    const code = await main(argv);
    return { code, stdout, stderr };
  } finally {
    out.mockRestore();
    err.mockRestore();
  }
}

afterEach(() => vi.restoreAllMocks());

function expectContract(r: Run, argv: string[]): void {
  const where = JSON.stringify(argv).slice(0, 300);
  expect(r.code, `${where}: ${r.stderr}`).not.toBe(1);
  expect([0, 2], where).toContain(r.code);
  if (r.code === 2) {
    expect(r.stderr, where).toMatch(/^error: [^\n\r]{1,300}\n$/);
    expect(r.stdout, where).toBe('');
  }
}

const files = fc.constantFrom(spec, join(dir, 'broken.json'), join(dir, 'missing.json'), join(dir, 'a-folder'), photo, join(dir, 'not-a-photo.png'), 'draft.wif', '', '-');
const outPaths = fc.constantFrom(join(dir, 'o.obj'), join(dir, 'shot.png'), join(dir, 'maps'), join(dir, 'a-folder'), join(dir, 'new', 'o.obj'), join(dir, 'new-maps'), join(spec, 'x.obj'), '/proc/x.png', join(dir, 'o.glb'), '');
const text = fc.oneof(fc.string({ maxLength: 16, unit: 'binary' }), fc.constantFrom('0', '-1', '16', '8192', '99999', '1e3', 'NaN', 'front', 'vsm', 'centerlines', 'laps', '10,10,50,50'));
const setArg = fc.oneof(fc.constantFrom('wales=8', 'courses=3', 'yarns[0].model=ribbon', 'yarns[1].id=b', 'chart.preset=rib-2x2', 'render.view=back', 'mesh.samplesPerLoop=3'), fc.tuple(fc.string({ maxLength: 12, unit: 'binary' }), text).map(([k, v]) => `${k}=${v}`));

function flagArbitrary(flags: Record<string, fc.Arbitrary<string> | null>): fc.Arbitrary<string[]> {
  const one = fc.oneof(
    ...Object.entries(flags).map(([flag, value]) => (value === null ? fc.constant([flag]) : value.map((v) => [flag, v]))),
    fc.constantFrom(['--bogus'], ['--help'], ['-x'], ['--'], ['extra-positional']),
    text.map((t) => [t]),
  );
  return fc.array(one, { maxLength: 4 }).map((parts) => parts.flat());
}

/** Mostly a well-formed call (the real file, an --out) with a few flags added, sometimes anything at all. */
function command(file: string, out: string | null, flags: Record<string, fc.Arbitrary<string> | null>): fc.Arbitrary<string[]> {
  const rest = flagArbitrary(flags);
  const wellFormed = fc.tuple(fc.constant(file), out ? fc.oneof({ weight: 3, arbitrary: fc.constant(join(dir, out)) }, { weight: 1, arbitrary: outPaths }).map((o) => ['--out', o]) : fc.constant([]), rest).map(([f, o, r]) => [f, ...o, ...r]);
  const anything = fc.tuple(files, rest).map(([f, r]) => [f, ...r]);
  return fc.oneof({ weight: 3, arbitrary: wellFormed }, { weight: 1, arbitrary: anything });
}

const COMMANDS: Record<string, fc.Arbitrary<string[]>> = {
  build: command(spec, null, { '--set': setArg, '--stats': null, '--dump': fc.oneof(text, fc.constant('centerlines')), '--out': outPaths }),
  maps: command(photo, 'maps-out', { '--threshold': text, '--px-per-mm': text, '--tex': text, '--angle': text, '--crop': text }),
  render: command(spec, 'render-out.png', { '--set': setArg, '--width': text, '--height': text, '--view': text, '--lighting': text }),
  bench: flagArbitrary({ '--json': null }),
};

describe('CLI contract fuzz', () => {
  for (const [command, args] of Object.entries(COMMANDS)) {
    const runs = command === 'maps' ? 60 : 120;
    test.prop([args], { ...fuzzRuns(runs), timeout: 20_000 })(
      `${command}: exit 0 or 2, one error line`,
      async (rest) => {
        const argv = [command, ...rest];
        expectContract(await runMain(argv), argv);
      },
      fuzzTimeout(runs, command === 'maps' ? 150 : 20),
    );
  }

  test.prop([fc.array(text, { maxLength: 4 })], fuzzRuns(100))('unknown commands and stray arguments', async (argv) => {
    expectContract(await runMain(argv), argv);
  });
});
