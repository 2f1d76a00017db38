import { readFile } from 'node:fs/promises';
import { extname } from 'node:path';
import { applyOverride, parseSpec } from '../fabric/spec';
import type { FabricSpec } from '../fabric/spec-types';
import { UsageError } from './cli-error';
import { registerSampleAppearances } from './sample-appearances';

/** Read a spec document from a file, apply `--set` overrides in order, validate. */
export async function loadSpecFile(path: string, overrides: readonly string[]): Promise<{ spec: FabricSpec; document: unknown }> {
  const ext = extname(path).toLowerCase();
  if (ext === '.wif') throw new UsageError(`${path}: WIF weaving drafts are not built yet; this version builds weft-knit specs (.json).`);
  if (ext === '.png' || ext === '.jpg' || ext === '.jpeg') {
    throw new UsageError(`${path}: pattern images are not built yet; this version builds weft-knit specs (.json).`);
  }
  let text: string;
  try {
    text = await readFile(path, 'utf8');
  } catch (err) {
    const code = (err as NodeJS.ErrnoException).code;
    throw new UsageError(code === 'ENOENT' ? `${path} does not exist.` : `${path} cannot be read (${code ?? 'unknown error'}).`);
  }
  let document: unknown;
  try {
    document = JSON.parse(text);
  } catch (err) {
    throw new UsageError(`${path} is not valid JSON: ${jsonErrorWhere(text, err)}.`);
  }
  for (const o of overrides) document = applyOverride(document, o);
  await registerSampleAppearances(document);
  return { spec: parseSpec(document), document };
}

/** "line 3, column 7: Unexpected token" from V8's position-based message. */
function jsonErrorWhere(text: string, err: unknown): string {
  const message = err instanceof Error ? err.message : String(err);
  const m = /position (\d+)/.exec(message);
  const short = message.replace(/ in JSON at position \d+.*$/, '').replace(/\s*\(line \d+ column \d+\)$/, '');
  if (!m) return short;
  const pos = Number(m[1]);
  const before = text.slice(0, pos);
  const line = before.split('\n').length;
  const column = pos - before.lastIndexOf('\n');
  return `line ${line}, column ${column}: ${short}`;
}
