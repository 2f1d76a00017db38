/**
 * `--out` paths are checked, and missing folders made, before any work (issue 8): a file where a
 * folder is wanted, a folder where a file is wanted or a place that cannot be written is one
 * sentence in milliseconds, not a failure after a long analysis or render. Folders are made one
 * level at a time (Node's recursive mkdir retries forever where mkdir answers ENOENT, as in /proc).
 */
import { mkdir, open, rm, stat } from 'node:fs/promises';
import { dirname, join, resolve } from 'node:path';
import { UsageError } from './cli-error';

const REASONS: Record<string, string> = {
  EACCES: 'permission denied',
  EPERM: 'permission denied',
  EROFS: 'the file system is read-only',
  ENOSPC: 'the disk is full',
  ENOENT: 'that place cannot hold files',
  ENOTDIR: 'a part of the path is a file',
  EISDIR: 'it is a folder',
  ENAMETOOLONG: 'the name is too long',
};

function reason(err: unknown): string {
  const code = (err as NodeJS.ErrnoException).code ?? '';
  return REASONS[code] ?? (code || 'unknown error');
}

async function kindOf(path: string): Promise<'file' | 'folder' | 'other' | 'missing'> {
  try {
    const s = await stat(path);
    return s.isDirectory() ? 'folder' : s.isFile() ? 'file' : 'other';
  } catch (err) {
    const code = (err as NodeJS.ErrnoException).code;
    if (code === 'ENOENT') return 'missing';
    if (code === 'ENOTDIR') throw new UsageError(`cannot use ${path}: a part of the path is a file, not a folder.`);
    throw new UsageError(`cannot use ${path}: ${reason(err)}.`);
  }
}

/** Make `folder` and any missing parents, one level at a time; `flag` names the option in errors. */
async function ensureFolder(folder: string, flag: string): Promise<void> {
  const missing: string[] = [];
  let at = resolve(folder);
  for (;;) {
    const kind = await kindOf(at);
    if (kind === 'folder') break;
    if (kind !== 'missing') throw new UsageError(`${flag} ${folder}: ${at} is a file, not a folder.`);
    missing.unshift(at);
    const parent = dirname(at);
    if (parent === at) break;
    at = parent;
  }
  for (const dir of missing) {
    try {
      await mkdir(dir);
    } catch (err) {
      if ((err as NodeJS.ErrnoException).code === 'EEXIST' && (await kindOf(dir)) === 'folder') continue;
      throw new UsageError(`${flag} ${folder}: cannot make the folder ${dir} (${reason(err)}).`);
    }
  }
}

/** Proves a file can be written at `path` by opening it for appending (nothing is truncated); a probe file it made is removed. */
async function probeWrite(path: string, flag: string, shown: string, existed: boolean): Promise<void> {
  try {
    const handle = await open(path, 'a');
    await handle.close();
  } catch (err) {
    throw new UsageError(`${flag} ${shown}: cannot write there (${reason(err)}).`);
  }
  if (!existed) await rm(path, { force: true });
}

/** An output file: not a folder, its folder made, writable. */
export async function prepareOutputFile(path: string, flag = '--out'): Promise<void> {
  if (/[\\/]$/.test(path)) throw new UsageError(`${flag} ${path} names a folder; give a file name such as ${join(path, 'out')}.`);
  const kind = await kindOf(path);
  if (kind === 'folder') throw new UsageError(`${flag} ${path} is a folder; give a file name inside it.`);
  if (kind === 'other') throw new UsageError(`${flag} ${path} is not a regular file; give a file name.`);
  await ensureFolder(dirname(path), flag);
  await probeWrite(path, flag, path, kind === 'file');
}

/** An output folder: not a file, made with its parents, writable. */
export async function prepareOutputFolder(folder: string, flag = '--out', purpose = 'the maps'): Promise<void> {
  const kind = await kindOf(folder);
  if (kind === 'file' || kind === 'other') throw new UsageError(`${flag} ${folder} is a file; give a folder for ${purpose}.`);
  await ensureFolder(folder, flag);
  await probeWrite(join(folder, `.yarnlab-write-check-${process.pid}`), flag, folder, false);
}
