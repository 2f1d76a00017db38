/**
 * Spec → fabric on screen. Parses (parseSpec), builds (buildFabric), shows and renders; on an
 * invalid spec it shows the one-sentence message, sets data-state=error and keeps the last good
 * fabric on screen. A spec that differs from the current one only in `render` re-lights or
 * re-frames the scene without rebuilding the geometry. A spec naming a shipped sample yarn
 * (`sample:mohair`) that is not analysed yet waits for the appearance loader (the photo worker)
 * before it is parsed, since parsing and building read the appearance registry synchronously.
 */
import { buildFabric } from '../fabric/build';
import { isKnownAppearance } from '../image/appearance-registry';
import { parseSpec } from '../fabric/spec';
import type { FabricSpec, FabricStats } from '../fabric/spec-types';
import type { FabricViewer } from '../render/fabric-viewer';
import { setPageState, showMessage, userMessage } from './page-state';

/** Makes appearance ids known to the registry (analyses samples); rejects with one sentence. */
export type AppearanceLoader = (ids: readonly string[]) => Promise<void>;

export interface ControllerHooks {
  /** a new spec is on screen (the panel reflects it, the URL may follow it). */
  onSpec?(spec: FabricSpec): void;
}

function nextFrame(): Promise<void> {
  return new Promise((resolve) => requestAnimationFrame(() => resolve()));
}

function geometryKey(spec: FabricSpec): string {
  return JSON.stringify({ ...spec, render: undefined });
}

export class FabricController {
  private spec: FabricSpec | null = null;
  private lastStats: FabricStats | null = null;
  private queue: Promise<unknown> = Promise.resolve();
  private loader: AppearanceLoader | null = null;

  constructor(private readonly viewer: FabricViewer, private readonly hooks: ControllerHooks = {}) {}

  get current(): FabricSpec | null {
    return this.spec;
  }

  stats(): FabricStats | null {
    return this.lastStats;
  }

  setAppearanceLoader(loader: AppearanceLoader | null): void {
    this.loader = loader;
  }

  /**
   * The page API's load(): resolves with the stats after the first frame of this spec has been
   * rendered; rejects with the one-sentence message when the spec is invalid.
   */
  load(input: unknown): Promise<FabricStats> {
    const run = async (): Promise<FabricStats> => {
      setPageState('loading');
      const missing = this.loader ? missingSamples(input) : [];
      if (missing.length > 0 && this.loader) {
        try {
          await this.loader(missing);
        } catch (error) {
          const message = userMessage(error);
          this.reportError(message);
          throw new Error(message, { cause: error });
        }
      }
      // let the browser paint the loading state before a long synchronous build.
      await nextFrame();
      const stats = this.applyOrThrow(input);
      this.viewer.renderNow();
      await nextFrame();
      setPageState('ready');
      return stats;
    };
    const p = this.queue.then(run, run);
    this.queue = p.catch(() => undefined);
    return p;
  }

  /**
   * For live edits (slider drags): apply synchronously and render in this frame; errors are
   * shown, not thrown. Returns whether the spec was applied.
   */
  applyLive(input: unknown): boolean {
    if (this.loader && missingSamples(input).length > 0) {
      // a sample picked for the first time is analysed first (in the worker), then built.
      this.load(input).catch(() => undefined);
      return false;
    }
    try {
      this.applyOrThrow(input);
      this.viewer.renderNow();
      setPageState('ready');
      return true;
    } catch {
      return false;
    }
  }

  /** Shows an error without touching the fabric (e.g. a ?spec= that is not JSON). */
  reportError(message: string): void {
    showMessage(message);
    setPageState('error');
  }

  private applyOrThrow(input: unknown): FabricStats {
    let spec: FabricSpec;
    try {
      const doc = typeof input === 'string' ? parseJson(input) : input;
      spec = parseSpec(doc);
      if (this.spec && this.lastStats && geometryKey(spec) === geometryKey(this.spec)) {
        this.viewer.setRenderSpec(spec.render);
      } else {
        const built = buildFabric(spec);
        this.viewer.show(built, spec.render);
        this.lastStats = built.stats;
      }
    } catch (error) {
      const message = userMessage(error);
      this.reportError(message);
      throw new Error(message, { cause: error });
    }
    this.spec = spec;
    showMessage(null);
    this.hooks.onSpec?.(spec);
    return this.lastStats as FabricStats;
  }
}

/** `sample:` appearance ids a spec document names that the registry does not know yet. */
export function missingSamples(input: unknown): string[] {
  let doc: unknown = input;
  if (typeof input === 'string') {
    try {
      doc = JSON.parse(input);
    } catch {
      return []; // the parser reports it
    }
  }
  const yarns = (doc as { yarns?: unknown } | null)?.yarns;
  if (!Array.isArray(yarns)) return [];
  const ids = new Set<string>();
  for (const y of yarns) {
    const id = (y as { appearance?: unknown } | null)?.appearance;
    if (typeof id === 'string' && id.startsWith('sample:') && !isKnownAppearance(id)) ids.add(id);
  }
  return [...ids];
}

function parseJson(text: string): unknown {
  try {
    return JSON.parse(text);
  } catch (error) {
    const detail = error instanceof Error ? error.message.split('\n')[0].replace(/\.$/, '') : 'syntax error';
    throw new Error(`The spec is not valid JSON (${detail}).`, { cause: error });
  }
}
