import { readFile, stat } from 'node:fs/promises';
import { extname } from 'node:path';
import { applyOverrides, parseSpec } from '../fabric/spec';
import { parseJsonDocument } from '../fabric/spec-json';
import { isWeftKnit, type FabricSpec } from '../fabric/spec-types';
import { chartOf } from '../fabric/weft-knit/chart/chart-spec';
import { chartEdgeNotice } from '../fabric/weft-knit/chart/tiled-chart';
import { UsageError } from './cli-error';
import { registerSampleAppearances } from './sample-appearances';
import { REGISTERED_APPEARANCES, appearanceById } from '../image/appearance-registry';
import { PatternError } from '../image/pattern-image';
import { readPatternFile } from '../image/pattern-file';
import { TINTED_BASE, patternSpecDocument, wifSpecDocument } from '../fabric/woven/draft-spec';
import { readWif } from '../fabric/woven/wif/wif-draft';
import { MAX_WIF_BYTES, WifError } from '../fabric/woven/wif/wif-sections';

/** Spec files larger than this are refused unread (the largest real spec, a 200 × 200 chart, is ~50 kB). */
export const MAX_SPEC_FILE_BYTES = 4 * 1024 * 1024;

/** Read a spec document from a file, apply `--set` overrides in order, validate. */
export async function loadSpecFile(path: string, overrides: readonly string[]): Promise<{ spec: FabricSpec; document: unknown }> {
  const ext = extname(path).toLowerCase();
  const parsed = ext === '.wif' ? await wifDocument(path) : ext === '.png' || ext === '.jpg' || ext === '.jpeg' ? await patternDocument(path) : parseJsonDocument(await readSpecText(path), path);
  // overrides go on one checked copy (a file holding a non-object is reported by parseSpec)
  const document = overrides.length > 0 ? applyOverrides(parsed, overrides) : parsed;
  await registerSampleAppearances(document);
  const spec = parseSpec(document, REGISTERED_APPEARANCES);
  // a chart the fabric's edge cuts, and its cables knitted plain there: said, not refused ("cutCables": "error" refuses those)
  const notice = isWeftKnit(spec) ? chartEdgeNotice(chartOf(spec.chart), spec.wales) : null;
  if (notice) process.stderr.write(`warning: ${path}: ${notice}\n`);
  return { spec, document };
}

const baseMean = (): [number, number, number] => appearanceById(TINTED_BASE).meanColor;

/** A WIF draft as a woven spec document; its warnings (forgiven problems, with section and line) go to stderr. */
async function wifDocument(path: string): Promise<unknown> {
  const text = await readSpecText(path, MAX_WIF_BYTES, 'WIF files');
  try {
    const draft = readWif(text);
    const warnings = [...draft.warnings];
    const doc = wifSpecDocument(draft, path, baseMean(), warnings);
    for (const w of warnings) process.stderr.write(`warning: ${path}: ${w}\n`);
    return doc;
  } catch (err) {
    if (err instanceof WifError) throw new UsageError(`${path}: ${err.message}`);
    throw err;
  }
}

/** A pattern image as a segment filling spec document (plain weave in every region unless --set says otherwise). */
async function patternDocument(path: string): Promise<unknown> {
  const bytes = await readSpecBytes(path, MAX_PATTERN_FILE_BYTES, 'pattern images');
  try {
    return patternSpecDocument(readPatternFile(bytes, path), baseMean());
  } catch (err) {
    if (err instanceof PatternError) throw new UsageError(err.message);
    throw err;
  }
}

/** Pattern images larger than this are refused unread (a 2000 × 2000 PNG of a few colours is well under it). */
const MAX_PATTERN_FILE_BYTES = 64 * 1024 * 1024;

async function readSpecText(path: string, limit = MAX_SPEC_FILE_BYTES, what = 'spec files'): Promise<string> {
  return new TextDecoder().decode(await readSpecBytes(path, limit, what));
}

async function readSpecBytes(path: string, limit: number, what: string): Promise<Uint8Array> {
  try {
    const info = await stat(path);
    if (info.isDirectory()) throw new UsageError(`${path} is a folder; give a spec file (spec.json).`);
    if (!info.isFile()) throw new UsageError(`${path} is not a regular file; give a spec file (spec.json).`);
    if (info.size > limit) {
      throw new UsageError(`${path} is ${(info.size / 1024 / 1024).toFixed(1)} MB; ${what} up to ${limit / 1024 / 1024} MB are read.`);
    }
    return new Uint8Array(await readFile(path));
  } catch (err) {
    if (err instanceof UsageError) throw err;
    const code = (err as NodeJS.ErrnoException).code;
    throw new UsageError(code === 'ENOENT' ? `${path} does not exist.` : `${path} cannot be read (${code ?? 'unknown error'}).`);
  }
}
