/**
 * Autosave of the design (issue 13 item 6): the spec on screen and the photo appearances it uses,
 * kept in IndexedDB (structured clones, maps included) so a reload, a crash or a closed tab comes
 * back to the last design. Writes are debounced; every failure (private mode, a full disk, no
 * IndexedDB) is silent: autosave is a safety net, never an error in the designer's way.
 */
import type { FabricSpec } from '../fabric/spec-types';
import type { YarnAppearance } from '../yarn/appearance';

const DB = 'yarnlab';
const STORE = 'autosave';
const KEY = 'last';

export interface SavedDesign {
  spec: FabricSpec;
  appearances: YarnAppearance[];
  savedAt: number;
}

function open(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DB, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error ?? new Error('IndexedDB did not open.'));
  });
}

async function run<T>(mode: IDBTransactionMode, action: (store: IDBObjectStore) => IDBRequest<T>): Promise<T> {
  const db = await open();
  try {
    return await new Promise<T>((resolve, reject) => {
      const tx = db.transaction(STORE, mode);
      const request = action(tx.objectStore(STORE));
      tx.oncomplete = () => resolve(request.result);
      tx.onerror = tx.onabort = () => reject(tx.error ?? new Error('The autosave transaction failed.'));
    });
  } finally {
    db.close();
  }
}

/** The last autosaved design, or null (none, or IndexedDB unavailable). */
export async function readAutosave(): Promise<SavedDesign | null> {
  if (typeof indexedDB === 'undefined') return null;
  try {
    const saved = (await run('readonly', (s) => s.get(KEY))) as SavedDesign | undefined;
    return saved && typeof saved === 'object' && saved.spec ? saved : null;
  } catch {
    return null;
  }
}

export class Autosave {
  private timer = 0;
  private lastKey = '';
  /** the write in flight (tests and the page wait on it). */
  pending: Promise<void> = Promise.resolve();

  constructor(private readonly delayMs = 500) {}

  /** Saves `spec` (and `appearances`) after `delayMs` without a newer call. */
  schedule(spec: FabricSpec, appearances: () => YarnAppearance[]): void {
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => {
      const key = JSON.stringify(spec);
      if (key === this.lastKey || typeof indexedDB === 'undefined') return;
      this.lastKey = key;
      const design: SavedDesign = { spec, appearances: appearances(), savedAt: Date.now() };
      this.pending = run('readwrite', (s) => s.put(design, KEY)).then(
        () => undefined,
        () => undefined,
      );
    }, this.delayMs);
  }
}
