import '../fabric/weft-knit/cable-table-data'; // a Node entry: the cross tables in at once (cable-tables.ts)
import { once } from 'node:events';
import { open, readdir, stat, writeFile } from 'node:fs/promises';
import { basename, dirname, join } from 'node:path';
import { parseArgs, type ParseArgsConfig } from 'node:util';
import { buildFabric } from '../image/registered-build';
import type { BuiltFabric } from '../fabric/built-fabric';
import { MAX_DUMP_POINTS, centerlineChains, centerlineDumpPoints } from '../fabric/centerline-dump';
import { mtlFiles, objChunks } from '../fabric/obj-export';
import { ExportLimitError, glbBytes, glbVertices } from '../fabric/glb-export';
import { encodePng } from './png-encode';
import { centerlineCsvChunks } from '../fabric/centerline-csv';
import { readGuideBar } from '../fabric/warp-knit/guide-bar';
import { lapsDump } from '../fabric/warp-knit/lapping';
import { SPEC_LIMITS, SpecError, parseSpec } from '../fabric/spec';
import { appearanceById, REGISTERED_APPEARANCES } from '../image/appearance-registry';
import { oneLineMessage, quoteUserText } from '../math/user-text';
import { PhotoError } from '../image/photo-error';
import { interlacementDump, wovenCells } from '../fabric/woven/woven-cells';
import { UsageError, argsError } from './cli-error';
import { loadSpecFile } from './load-spec';
import { prepareOutputFile, prepareOutputFolder } from './output-path';
import { installParallelSweep } from './parallel-sweeper';
import type { FabricSpec } from '../fabric/spec-types';

const USAGE = `usage:
  yarnlab build  <spec.json | draft.wif | pattern.png> [--set key=value]… [--stats] [--dump centerlines|interlacement|laps] [--out fabric.obj|fabric.glb|centerlines.csv] [--instancing gpu|nodes]
  yarnlab maps   <photo.png|jpg> --out <dir> [--threshold 0-255] [--px-per-mm N | --tex N] [--angle DEG] [--crop x,y,w,h]
  yarnlab render <spec.json> --out shot.png [--set key=value]… [--width W --height H --view front|back|side|iso --lighting none|ambient|directional|vsm]
  yarnlab render <spec.json | folder>… --out <folder> [--view front,iso,…] [same options]   (one PNG per spec and view, one browser)
  yarnlab bench  [--json]`;

let watchingStdout = false;

/** `yarnlab build … --dump centerlines | head`: a reader that stops early is not an error. */
function watchStdoutPipe(): void {
  if (watchingStdout) return;
  watchingStdout = true;
  process.stdout.on('error', (error: NodeJS.ErrnoException) => {
    if (error.code === 'EPIPE') process.exit(0);
    throw error;
  });
}

/** Run the CLI; returns the exit code (0 ok, 2 bad input, 1 internal failure). */
export async function main(argv: string[]): Promise<number> {
  watchStdoutPipe();
  const [command, ...rest] = argv;
  try {
    if (command !== undefined && COMMANDS.includes(command) && (rest.includes('--help') || rest.includes('-h'))) {
      process.stdout.write(USAGE + '\n');
      return 0;
    }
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
        throw new UsageError('no command given; the commands are build, maps, render and bench (yarnlab --help).');
      case 'help':
      case '--help':
      case '-h':
        process.stdout.write(USAGE + '\n');
        return 0;
      default:
        throw new UsageError(`unknown command ${quoteUserText(command)}; the commands are build, maps, render and bench (yarnlab --help).`);
    }
  } catch (err) {
    if (err instanceof UsageError || err instanceof SpecError || err instanceof PhotoError) {
      process.stderr.write(`error: ${oneLineMessage(err.message)}\n`);
      return 2;
    }
    const message = err instanceof Error ? err.message : String(err);
    process.stderr.write(`yarnlab: internal failure: ${oneLineMessage(message)}\n`);
    if (process.env.YARNLAB_DEBUG && err instanceof Error) process.stderr.write(`${err.stack}\n`);
    return 1;
  }
}

const COMMANDS = ['build', 'maps', 'render', 'bench'];

function parse(command: string, args: string[], options: NonNullable<ParseArgsConfig['options']>): ReturnType<typeof parseArgs> {
  try {
    return parseArgs({ args, options, allowPositionals: true, strict: true });
  } catch (err) {
    throw argsError(command, err);
  }
}

function onePositional(positionals: string[], what: string): string {
  if (positionals.length !== 1) throw new UsageError(`expected one ${what}, got ${positionals.length}.`);
  return positionals[0];
}

async function buildCommand(args: string[]): Promise<number> {
  const { values, positionals } = parse('build', args, {
    set: { type: 'string', multiple: true },
    stats: { type: 'boolean' },
    dump: { type: 'string' },
    out: { type: 'string' },
    instancing: { type: 'string' },
  });
  const file = onePositional(positionals, 'spec file (spec.json, draft.wif or pattern.png)');
  // the workers load while the input is read; a build too small to share, or done before they are up, is swept here
  installParallelSweep();
  const instancing = values.instancing as string | undefined;
  if (instancing !== undefined && instancing !== 'gpu' && instancing !== 'nodes') {
    throw new UsageError(`--instancing ${quoteUserText(instancing)} is not a choice; use gpu (EXT_mesh_gpu_instancing, the default) or nodes (a node per copy).`);
  }
  const dump = values.dump as string | undefined;
  if (dump !== undefined && !['centerlines', 'laps', 'interlacement'].includes(dump)) {
    throw new UsageError(`--dump ${quoteUserText(dump)} is not a dump; use centerlines, laps (warp knits) or interlacement (woven).`);
  }
  const out = values.out as string | undefined;
  const format = out === undefined ? undefined : outFormat(out);
  const { spec } = await loadSpecFile(file, (values.set as string[] | undefined) ?? []);
  if (dump === 'laps' || dump === 'interlacement') {
    const wanted = dump === 'laps' ? 'warp-knit' : 'woven';
    if (spec.kind !== wanted) throw new UsageError(`--dump ${dump} is for ${wanted === 'warp-knit' ? 'warp knits' : 'woven fabrics'}; this spec is a ${spec.kind} (use --dump centerlines).`);
  }
  if (dump === 'interlacement' && spec.kind === 'woven') {
    // the draft's drawdown needs no yarn geometry
    process.stdout.write(JSON.stringify(interlacementDump(wovenCells(spec))) + '\n');
    if (out === undefined && !values.stats) return 0;
  }
  if (out !== undefined) await prepareOutputFile(out);
  const fabric = buildFabric(spec);
  const glb = { instancing: (instancing ?? 'gpu') as 'gpu' | 'nodes' };
  if (instancing !== undefined && format !== 'glb') throw new UsageError('--instancing is for --out fabric.glb.');
  if (out !== undefined) checkOutSize(out, format, fabric, glb.instancing);
  if (dump === 'centerlines') checkDumpSize(fabric);
  if (out !== undefined) await writeOut(out, format, fabric, glb.instancing);
  if (dump === 'centerlines') await streamCenterlines(fabric);
  if (dump === 'laps' && spec.kind === 'warp-knit') process.stdout.write(JSON.stringify(lapsDump(spec.bars.map((b, i) => ({ name: b.name, movements: readGuideBar(i, b.name, b.chain, b.threading, 'bars', { cycles: spec.beds }).movements })), 'bars', spec.beds)) + '\n');
  if (values.stats || (dump === undefined && out === undefined)) {
    process.stdout.write(JSON.stringify(fabric.stats) + '\n');
  }
  return 0;
}

type OutFormat = 'obj' | 'glb' | 'csv';

function outFormat(out: string): OutFormat {
  const ext = /\.(obj|glb|csv)$/i.exec(out)?.[1].toLowerCase();
  if (ext === undefined) throw new UsageError(`--out ${out}: unknown file type; use .obj (Wavefront OBJ), .glb (binary glTF) or .csv (centerline points).`);
  return ext as OutFormat;
}

function checkOutSize(out: string, format: OutFormat | undefined, fabric: BuiltFabric, instancing: 'gpu' | 'nodes'): void {
  if (format === 'csv') {
    // the CSV writes centerline points, not meshes: the dump's limit
    const points = centerlineDumpPoints(fabric);
    if (points > MAX_DUMP_POINTS) throw new UsageError(`--out ${out}: the fabric has up to ${points.toLocaleString('en-US')} centerline points, over the ${MAX_DUMP_POINTS.toLocaleString('en-US')} a CSV export writes; lower wales, courses or mesh.samplesPerLoop.`);
  } else if (format === 'glb') {
    // a GLB with GPU instancing stores each replicated mesh once; with nodes viewers expand them
    const vertices = glbVertices(fabric, instancing);
    if (vertices > SPEC_LIMITS.maxVertices) {
      const what = instancing === 'gpu' ? 'vertices' : 'vertices once its instances are expanded';
      throw new UsageError(`--out ${out}: the fabric has ${vertices.toLocaleString('en-US')} ${what}, over the ${SPEC_LIMITS.maxVertices.toLocaleString('en-US')} a GLB export writes; lower wales or courses.`);
    }
  } else if (fabric.stats.vertices > SPEC_LIMITS.maxVertices) {
    // OBJ has no instancing: the whole fabric counts
    throw new UsageError(`--out ${out}: the fabric has ${fabric.stats.vertices.toLocaleString('en-US')} vertices once its instances are expanded, over the ${SPEC_LIMITS.maxVertices.toLocaleString('en-US')} an OBJ export writes; lower wales or courses.`);
  }
}

async function writeOut(out: string, format: OutFormat | undefined, fabric: BuiltFabric, instancing: 'gpu' | 'nodes'): Promise<void> {
  const meanColorOf = (id: string) => appearanceById(id).meanColor;
  if (format === 'glb') {
    try {
      await writeFile(out, await glbBytes(fabric, { appearanceOf: appearanceById, encodePng, instancing }));
    } catch (err) {
      if (err instanceof ExportLimitError) throw new UsageError(`--out ${out}: ${err.message}`);
      throw err;
    }
    return;
  }
  // an OBJ comes with its material library and textures beside it (fabric.mtl, fabric-<yarn>-albedo.png, …)
  const base = basename(out).replace(/\.obj$/i, '');
  const handle = await open(out, 'w');
  try {
    for (const chunk of format === 'csv' ? centerlineCsvChunks(fabric, meanColorOf) : objChunks(fabric, 20000, `${base}.mtl`)) await handle.write(chunk);
  } finally {
    await handle.close();
  }
  if (format === 'obj') {
    for (const file of mtlFiles(fabric, base, appearanceById)) await writeFile(join(dirname(out), file.name), 'text' in file ? file.text : encodePng(file.image));
  }
}

function checkDumpSize(fabric: BuiltFabric): void {
  const points = centerlineDumpPoints(fabric);
  if (points > MAX_DUMP_POINTS) {
    throw new UsageError(`--dump centerlines: the fabric has up to ${points.toLocaleString('en-US')} centerline points, over the ${MAX_DUMP_POINTS.toLocaleString('en-US')} a dump prints; lower wales, courses or mesh.samplesPerLoop.`);
  }
}

/**
 * The dump as the same bytes as JSON.stringify of the whole object, written a chunk at a time
 * with backpressure; a yarn's points are made as they are written (one continuous yarn can be
 * the whole fabric).
 */
async function streamCenterlines(fabric: BuiltFabric): Promise<void> {
  const CHUNK = 1 << 20;
  let buffer = '{"yarns":[';
  const flush = async (): Promise<void> => {
    if (!process.stdout.write(buffer)) await once(process.stdout, 'drain');
    buffer = '';
  };
  let firstYarn = true;
  for (const chain of centerlineChains(fabric, (id) => appearanceById(id).meanColor)) {
    buffer += (firstYarn ? '' : ',') + JSON.stringify(chain.head).slice(0, -1) + ',"points":[';
    firstYarn = false;
    let firstPoint = true;
    for (const [x, y, z] of chain.points()) {
      // String(n) is JSON's number text for every finite number
      buffer += `${firstPoint ? '' : ','}[${x},${y},${z}]`;
      firstPoint = false;
      if (buffer.length >= CHUNK) await flush();
    }
    buffer += ']}';
  }
  process.stdout.write(buffer + ']}\n');
}

/** Spec files a folder given to `render` holds: JSON specs and WIF drafts (pattern images are left to `build`). */
const RENDERABLE = /\.(json|wif)$/i;

async function renderCommand(args: string[]): Promise<number> {
  const { values, positionals } = parse('render', args, {
    set: { type: 'string', multiple: true },
    out: { type: 'string' },
    width: { type: 'string' },
    height: { type: 'string' },
    view: { type: 'string' },
    lighting: { type: 'string' },
  });
  if (positionals.length === 0) throw new UsageError('render needs a spec file (spec.json, draft.wif or pattern.png) or a folder of them.');
  const out = values.out as string | undefined;
  const width = pixels(values.width as string | undefined, '--width', 1024);
  const height = pixels(values.height as string | undefined, '--height', 768);
  const overrides = [...((values.set as string[] | undefined) ?? [])];
  const views = values.view === undefined ? [undefined] : (values.view as string).split(',').map((v) => v.trim());
  const files: string[] = [];
  for (const input of positionals) {
    if ((await stat(input).catch(() => null))?.isDirectory()) {
      const inside = (await readdir(input)).filter((f) => RENDERABLE.test(f)).sort();
      if (inside.length === 0) throw new UsageError(`${input} holds no spec files (.json or .wif).`);
      files.push(...inside.map((f) => join(input, f)));
    } else files.push(input);
  }
  // one image: --out shot.png as ever; several (files, a folder or views): --out is a folder
  const batch = files.length > 1 || views.length > 1 || positionals.some((p) => files.indexOf(p) < 0);
  if (!out) throw new UsageError(batch ? 'render of several specs or views needs --out <folder>.' : 'render needs --out shot.png.');
  if (!batch && !/\.png$/i.test(out)) throw new UsageError('render needs --out shot.png.');
  if (batch && /\.png$/i.test(out)) throw new UsageError(`render of several specs or views writes one PNG each: --out ${out} must be a folder.`);
  // every spec is read and checked before the browser starts: a bad one stops the batch with its one sentence
  const jobs: { spec: FabricSpec; out: string; file: string; view: string }[] = [];
  for (const file of files) {
    try {
      const { document } = await loadSpecFile(file, overrides);
      const doc = document as Record<string, unknown>;
      for (const view of views) {
        const renderBlock = { ...((doc.render as Record<string, unknown> | undefined) ?? {}) };
        if (view !== undefined) renderBlock.view = view;
        if (values.lighting !== undefined) renderBlock.lighting = values.lighting;
        const spec = parseSpec({ ...doc, render: renderBlock }, REGISTERED_APPEARANCES);
        const name = `${basename(file).replace(/\.[^.]+$/, '')}${views.length > 1 ? `-${spec.render.view}` : ''}.png`;
        jobs.push({ spec, out: batch ? join(out, name) : out, file, view: spec.render.view });
      }
    } catch (err) {
      // in a batch the sentence says which file it is about (a file's own messages may name it already)
      const message = err instanceof Error ? err.message : '';
      if (batch && (err instanceof SpecError || err instanceof UsageError) && !message.includes(file)) throw new UsageError(`${file}: ${message}`);
      throw err;
    }
  }
  const names = new Set<string>();
  for (const job of jobs) {
    if (names.has(job.out)) throw new UsageError(`two specs would both be written to ${job.out}; give them different file names.`);
    names.add(job.out);
  }
  // checked (and its folder made) once the specs are known good, before the browser starts
  if (batch) await prepareOutputFolder(out, '--out', 'the images');
  else await prepareOutputFile(out);
  const { renderBatch } = await import('./render-command');
  const log = (line: string) => process.stderr.write(line + '\n');
  await renderBatch({
    jobs,
    width,
    height,
    log,
    onImage: (job, i, stats, ms) => {
      const j = jobs[i];
      if (!batch) {
        process.stdout.write(JSON.stringify(stats) + '\n');
        return;
      }
      log(`[${i + 1}/${jobs.length}] ${job.out} (${j.file}, ${j.view}) ${(ms / 1000).toFixed(1)} s`);
      process.stdout.write(JSON.stringify({ file: job.out, spec: j.file, view: j.view, stats }) + '\n');
    },
  });
  return 0;
}

function pixels(text: string | undefined, flag: string, fallback: number): number {
  if (text === undefined) return fallback;
  const n = Number(text);
  if (!Number.isInteger(n) || n < 16 || n > 8192) throw new UsageError(`${flag} must be an integer 16–8192, got "${text}".`);
  return n;
}

async function benchCommand(args: string[]): Promise<number> {
  const { values, positionals } = parse('bench', args, { json: { type: 'boolean' } });
  if (positionals.length > 0) throw new UsageError(`bench takes no file, got ${quoteUserText(positionals[0])}.`);
  const { runBench } = await import('../../bench/run-bench');
  await runBench({ json: Boolean(values.json) });
  return 0;
}
