import { open } from 'node:fs/promises';
import { parseArgs, type ParseArgsConfig } from 'node:util';
import { buildFabric } from '../fabric/build';
import { dumpCenterlines } from '../fabric/centerline-dump';
import { objChunks } from '../fabric/obj-export';
import { SPEC_LIMITS, SpecError, parseSpec } from '../fabric/spec';
import { appearanceById } from '../image/appearance-registry';
import { UsageError } from './cli-error';
import { loadSpecFile } from './load-spec';

const USAGE = `usage:
  yarnlab build  <spec.json> [--set key=value]… [--stats] [--dump centerlines] [--out fabric.obj]
  yarnlab maps   <photo.png|jpg> --out <dir> [--threshold 0-255] [--px-per-mm N | --tex N] [--angle DEG] [--crop x,y,w,h]
  yarnlab render <spec.json> --out shot.png [--set key=value]… [--width W --height H --view front|back|side|iso --lighting none|ambient|directional|vsm]
  yarnlab bench  [--json]`;

/** Run the CLI; returns the exit code (0 ok, 2 bad input, 1 internal failure). */
export async function main(argv: string[]): Promise<number> {
  // `yarnlab build … --dump centerlines | head`: a reader that stops early is not an error.
  process.stdout.once('error', (error: NodeJS.ErrnoException) => {
    if (error.code === 'EPIPE') process.exit(0);
    throw error;
  });
  const [command, ...rest] = argv;
  try {
    switch (command) {
      case 'build':
        return await buildCommand(rest);
      case 'maps': {
        const { mapsCommand } = await import('./maps-command');
        return await mapsCommand(rest);
      }
      case 'render':
        return await renderCommand(rest);
      case 'bench':
        return await benchCommand(rest);
      case undefined:
      case 'help':
      case '--help':
      case '-h':
        process.stdout.write(USAGE + '\n');
        return command === undefined ? 2 : 0;
      default:
        throw new UsageError(`unknown command "${command}"; the commands are build, maps, render and bench.`);
    }
  } catch (err) {
    if (err instanceof UsageError || err instanceof SpecError) {
      process.stderr.write(`error: ${err.message}\n`);
      return 2;
    }
    const message = err instanceof Error ? err.message : String(err);
    process.stderr.write(`yarnlab: internal failure: ${message}\n`);
    if (process.env.YARNLAB_DEBUG && err instanceof Error) process.stderr.write(`${err.stack}\n`);
    return 1;
  }
}

function parse(args: string[], options: NonNullable<ParseArgsConfig['options']>): ReturnType<typeof parseArgs> {
  try {
    return parseArgs({ args, options, allowPositionals: true, strict: true });
  } catch (err) {
    throw new UsageError(`${(err as Error).message.replace(/\.$/, '')}.\n${USAGE}`);
  }
}

function onePositional(positionals: string[], what: string): string {
  if (positionals.length !== 1) throw new UsageError(`expected one ${what}, got ${positionals.length}.`);
  return positionals[0];
}

async function buildCommand(args: string[]): Promise<number> {
  const { values, positionals } = parse(args, {
    set: { type: 'string', multiple: true },
    stats: { type: 'boolean' },
    dump: { type: 'string' },
    out: { type: 'string' },
  });
  const file = onePositional(positionals, 'spec file (spec.json)');
  const dump = values.dump as string | undefined;
  if (dump !== undefined && dump !== 'centerlines') {
    throw new UsageError(`--dump ${dump} is not available for weft knits; use --dump centerlines.`);
  }
  const out = values.out as string | undefined;
  if (out !== undefined && !/\.obj$/i.test(out)) {
    throw new UsageError(`--out ${out}: this version writes Wavefront OBJ (.obj); GLB export comes with embedding.`);
  }
  const { spec } = await loadSpecFile(file, (values.set as string[] | undefined) ?? []);
  const fabric = buildFabric(spec);
  if (out !== undefined && fabric.stats.vertices > SPEC_LIMITS.maxVertices) {
    // OBJ has no instancing: a replicated fabric is written out whole.
    throw new UsageError(`--out ${out}: the fabric has ${fabric.stats.vertices.toLocaleString('en-US')} vertices once its instances are expanded, over the ${SPEC_LIMITS.maxVertices.toLocaleString('en-US')} an OBJ export writes; lower wales or courses.`);
  }
  if (out !== undefined) {
    const handle = await open(out, 'w');
    try {
      for (const chunk of objChunks(fabric)) await handle.write(chunk);
    } finally {
      await handle.close();
    }
  }
  if (dump === 'centerlines') {
    process.stdout.write(JSON.stringify(dumpCenterlines(fabric, (id) => appearanceById(id).meanColor)) + '\n');
  }
  if (values.stats || (dump === undefined && out === undefined)) {
    process.stdout.write(JSON.stringify(fabric.stats) + '\n');
  }
  return 0;
}

async function renderCommand(args: string[]): Promise<number> {
  const { values, positionals } = parse(args, {
    set: { type: 'string', multiple: true },
    out: { type: 'string' },
    width: { type: 'string' },
    height: { type: 'string' },
    view: { type: 'string' },
    lighting: { type: 'string' },
  });
  const file = onePositional(positionals, 'spec file (spec.json)');
  const out = values.out as string | undefined;
  if (!out || !/\.png$/i.test(out)) throw new UsageError('render needs --out shot.png.');
  const width = pixels(values.width as string | undefined, '--width', 1024);
  const height = pixels(values.height as string | undefined, '--height', 768);
  const overrides = [...((values.set as string[] | undefined) ?? [])];
  const { document } = await loadSpecFile(file, overrides);
  const doc = document as Record<string, unknown>;
  const renderBlock = { ...((doc.render as Record<string, unknown> | undefined) ?? {}) };
  if (values.view !== undefined) renderBlock.view = values.view;
  if (values.lighting !== undefined) renderBlock.lighting = values.lighting;
  const spec = parseSpec({ ...doc, render: renderBlock });
  const { renderToPng } = await import('./render-command');
  const stats = await renderToPng({ spec, out, width, height, log: (line) => process.stderr.write(line + '\n') });
  process.stdout.write(JSON.stringify(stats) + '\n');
  return 0;
}

function pixels(text: string | undefined, flag: string, fallback: number): number {
  if (text === undefined) return fallback;
  const n = Number(text);
  if (!Number.isInteger(n) || n < 16 || n > 8192) throw new UsageError(`${flag} must be an integer 16–8192, got "${text}".`);
  return n;
}

async function benchCommand(args: string[]): Promise<number> {
  const { values, positionals } = parse(args, { json: { type: 'boolean' } });
  if (positionals.length > 0) throw new UsageError(`bench takes no file, got "${positionals[0]}".`);
  const { runBench } = await import('../../bench/run-bench');
  await runBench({ json: Boolean(values.json) });
  return 0;
}
