/**
 * Spec → fabric on screen. Parses (parseSpec), builds (buildFabric), shows and renders; on an
 * invalid spec it shows the one-sentence message, sets data-state=error and keeps the last good
 * fabric on screen. A spec that differs from the current one only in `render` re-lights or
 * re-frames the scene without rebuilding the geometry. A spec naming a shipped sample yarn
 * (`sample:mohair`) that is not analysed yet waits for the appearance loader (the photo worker)
 * before it is parsed, since parsing reads the appearance registry synchronously.
 *
 * Large builds run in the build worker (issue 4 item 7; fabric-build-client.ts), small ones
 * synchronously here so a slider drag renders in the same frame; build-estimate.ts decides and
 * documents the threshold. While a worker build runs the page keeps drawing, `onBuildProgress`
 * reports its share done, and data-state stays `loading` until the first frame of the new
 * spec has been rendered.
 *
 * Newest wins: every load() / applyLive() supersedes the calls before it. A worker build of a
 * superseded spec is stopped (the worker is terminated: a CPU-bound build reads no messages)
 * and never shown; a superseded load() REJECTS with SupersededError ("The spec was superseded
 * by a newer spec before it was shown."), which is neither shown in #message nor sets
 * data-state (the newer call owns them). Exception: a newer spec with the same geometry as the
 * build in flight (only `render` differs) takes that build over instead of restarting it. A
 * load() whose first frame was already drawn when it was superseded still resolves.
 */
import { buildFabric } from '../image/registered-build';
import { cableTablesInstalled, loadCableTables, needsCableTables } from '../fabric/weft-knit/cable-tables';
import type { BuiltFabric } from '../fabric/built-fabric';
import { appearanceById, isKnownAppearance, REGISTERED_APPEARANCES } from '../image/appearance-registry';
import { parseSpec } from '../fabric/spec';
import { parseJsonDocument } from '../fabric/spec-json';
import type { FabricSpec, FabricStats } from '../fabric/spec-types';
import type { FabricViewer } from '../render/fabric-viewer';
import { buildsInWorker } from './build-estimate';
import { BuildCancelledError, FabricBuildClient } from './fabric-build-client';
import type { BuildRequest } from './fabric-build-protocol';
import { setPageState, showMessage, userMessage } from './page-state';

/** Makes appearance ids known to the registry (analyses samples); rejects with one sentence. */
export type AppearanceLoader = (ids: readonly string[]) => Promise<void>;

export interface ControllerHooks {
  /**
   * a new spec is on screen (the panel reflects it, the URL may follow it); `live`: it came
   * from applyLive (a control of the panel), also when its build finished later in the worker.
   */
  onSpec?(spec: FabricSpec, live: boolean): void;
  /** a worker build's share done (0..1) while it runs; null when none runs (hide the bar). */
  onBuildProgress?(fraction: number | null): void;
  /**
   * shows the one sentence (null: clears it) instead of #message as it is; `cause` is the error
   * behind it (a SpecError names its JSON path), when there is one. The designer words it and
   * puts it under the control it is about.
   */
  onMessage?(message: string | null, cause?: unknown): void;
}

export interface ControllerOptions {
  /** false: every build on the main thread (also the case where Web Workers do not exist). */
  worker?: boolean;
}

/** A load() or applyLive() that a newer one replaced before its fabric was shown. */
export class SupersededError extends Error {
  constructor() {
    super('The spec was superseded by a newer spec before it was shown.');
    this.name = 'SupersededError';
  }
}

export function isSuperseded(error: unknown): boolean {
  return error instanceof SupersededError;
}

function nextFrame(): Promise<void> {
  return new Promise((resolve) => requestAnimationFrame(() => resolve()));
}

function geometryKey(spec: FabricSpec): string {
  return JSON.stringify({ ...spec, render: undefined });
}

/** The build in the worker, shared by the calls whose specs have its geometry. */
interface WorkerJob {
  key: string;
  promise: Promise<BuiltFabric>;
}

export class FabricController {
  private spec: FabricSpec | null = null;
  private lastStats: FabricStats | null = null;
  private loader: AppearanceLoader | null = null;
  /** bumped by every load() / applyLive(); a call whose number is not current is superseded. */
  private generation = 0;
  private builds: FabricBuildClient | null;
  private job: WorkerJob | null = null;
  /** fabrics built in the worker: their storage goes back to it when retired. */
  private readonly fromWorker = new WeakSet<BuiltFabric>();

  constructor(
    private readonly viewer: FabricViewer,
    private readonly hooks: ControllerHooks = {},
    options: ControllerOptions = {},
  ) {
    this.builds = options.worker === false || typeof Worker === 'undefined' ? null : new FabricBuildClient();
  }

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
   * rendered; rejects with the one-sentence message when the spec is invalid, and with
   * SupersededError when a newer load()/applyLive() replaced it first.
   */
  load(input: unknown): Promise<FabricStats> {
    return this.run(input, ++this.generation, false);
  }

  /**
   * For live edits (slider drags): a small build is applied synchronously and rendered in this
   * frame (returns true); errors are shown, not thrown (returns false). A large one starts in
   * the worker and shows when done, unless superseded first (returns false: not applied yet).
   */
  applyLive(input: unknown): boolean {
    if (this.loader && missingSamples(input).length > 0) {
      // a sample picked for the first time is analysed first (in the worker), then built.
      this.load(input).catch(() => undefined);
      return false;
    }
    const gen = ++this.generation;
    let spec: FabricSpec;
    try {
      spec = this.parse(input);
    } catch {
      return false;
    }
    if (this.inWorker(spec)) {
      this.runInWorker(spec, gen, true).catch(() => undefined);
      return false;
    }
    if (this.awaitsCableTables(spec)) {
      // the first cross: its tables load first (cable-tables.ts), then it builds
      this.load(input).catch(() => undefined);
      return false;
    }
    this.cancelBuild();
    try {
      this.applySync(spec, true);
    } catch {
      return false;
    }
    this.viewer.renderNow();
    setPageState('ready');
    return true;
  }

  /** Shows an error without touching the fabric (e.g. a ?spec= that is not JSON); `cause`: the error behind it. */
  reportError(message: string, cause?: unknown): void {
    this.showMessage(message, cause);
    setPageState('error');
  }

  private showMessage(message: string | null, cause?: unknown): void {
    if (this.hooks.onMessage) this.hooks.onMessage(message, cause);
    else showMessage(message);
  }

  private async run(input: unknown, gen: number, live: boolean): Promise<FabricStats> {
    setPageState('loading');
    const missing = this.loader ? missingSamples(input) : [];
    if (missing.length > 0 && this.loader) {
      this.cancelBuild(); // newest wins, also while its samples are analysed
      try {
        await this.loader(missing);
      } catch (error) {
        this.check(gen);
        throw this.fail(error);
      }
      this.check(gen);
    }
    // Parsed at once (no sample to wait for: in the same task as the load() call), so a
    // superseded worker build stops now, not a frame later.
    const spec = this.parse(input);
    if (this.inWorker(spec)) return this.runInWorker(spec, gen, live);
    if (this.awaitsCableTables(spec)) {
      this.cancelBuild();
      try {
        await loadCableTables();
      } catch (error) {
        this.check(gen);
        // (a browser keeps a failed import failed until the page reloads)
        throw this.fail(new Error(`The cable crossings' shapes could not be loaded (${error instanceof Error ? error.message : String(error)}); check the connection and reload the page.`));
      }
      this.check(gen);
    }
    return this.runHere(spec, gen, live);
  }

  /** A build here (not in the worker, which has them) of a chart with a cross, before the cross tables are in. */
  private awaitsCableTables(spec: FabricSpec): boolean {
    return !cableTablesInstalled() && needsCableTables(spec);
  }

  private async runHere(spec: FabricSpec, gen: number, live: boolean): Promise<FabricStats> {
    this.cancelBuild();
    // let the browser paint the loading state before a long synchronous build.
    await nextFrame();
    this.check(gen);
    const stats = this.applySync(spec, live);
    this.viewer.renderNow();
    await this.viewer.whenDrawn(); // the GPU has finished the frame: its pixels are on the canvas
    if (gen === this.generation) setPageState('ready');
    return stats;
  }

  private async runInWorker(spec: FabricSpec, gen: number, live: boolean): Promise<FabricStats> {
    const builds = this.builds as FabricBuildClient;
    setPageState('loading');
    const key = geometryKey(spec);
    let job = this.job;
    if (!job || job.key !== key) {
      this.cancelBuild();
      let appearances: BuildRequest['appearances'];
      try {
        appearances = spec.yarns.map((y) => {
          const a = appearanceById(y.appearance);
          return { id: y.id, info: { aspect: a.aspect, coreRatio: a.coreRatio } };
        });
      } catch (error) {
        throw this.fail(error);
      }
      const created: WorkerJob = { key, promise: Promise.resolve(null as unknown as BuiltFabric) };
      try {
        created.promise = builds.build(spec, appearances, (fraction) => {
          if (this.job === created) this.hooks.onBuildProgress?.(fraction);
        });
      } catch {
        // no worker here (e.g. a policy forbids it): build on the page from now on.
        this.builds = null;
        return this.runHere(spec, gen, live);
      }
      job = this.job = created;
      this.hooks.onBuildProgress?.(0);
    }
    let built: BuiltFabric;
    try {
      built = await job.promise;
    } catch (error) {
      if (this.job === job) this.endJob();
      if (error instanceof BuildCancelledError) throw new SupersededError();
      this.check(gen);
      throw this.fail(error);
    }
    if (this.job === job) this.endJob();
    // superseded with a result in hand: a newer call with this geometry shows it.
    this.check(gen);
    built.spec = spec;
    this.show(spec, built, live, true);
    this.viewer.renderNow();
    await this.viewer.whenDrawn(); // the GPU has finished the frame: its pixels are on the canvas
    if (gen === this.generation) setPageState('ready');
    return built.stats;
  }

  private inWorker(spec: FabricSpec): boolean {
    if (!this.builds || this.sameGeometry(spec)) return false;
    return buildsInWorker(spec);
  }

  private sameGeometry(spec: FabricSpec): boolean {
    return this.spec !== null && this.lastStats !== null && geometryKey(spec) === geometryKey(this.spec);
  }

  /** Stops the worker build in flight (its calls reject as superseded). */
  private cancelBuild(): void {
    if (!this.job) return;
    this.endJob();
    this.builds?.cancel();
  }

  private endJob(): void {
    this.job = null;
    this.hooks.onBuildProgress?.(null);
  }

  private check(gen: number): void {
    if (gen !== this.generation) throw new SupersededError();
  }

  /** Shows the one sentence, sets data-state=error; returns the Error to throw. */
  private fail(error: unknown): Error {
    const message = userMessage(error);
    this.reportError(message, error);
    return new Error(message, { cause: error });
  }

  /** parseSpec (JSON text or a document); an invalid spec also stops the build in flight. */
  private parse(input: unknown): FabricSpec {
    try {
      const doc = typeof input === 'string' ? parseJson(input) : input;
      return parseSpec(doc, REGISTERED_APPEARANCES);
    } catch (error) {
      this.cancelBuild();
      throw this.fail(error);
    }
  }

  /** A render-only change, or a small build here and now. */
  private applySync(spec: FabricSpec, live: boolean): FabricStats {
    if (this.sameGeometry(spec)) {
      this.viewer.setRenderSpec(spec.render);
      this.accept(spec, live);
      return this.lastStats as FabricStats;
    }
    let built: BuiltFabric;
    try {
      built = buildFabric(spec, { sweep: spec.mesh.sweep });
    } catch (error) {
      throw this.fail(error);
    }
    this.show(spec, built, live, false);
    return built.stats;
  }

  private show(spec: FabricSpec, built: BuiltFabric, live: boolean, workerBuilt: boolean): void {
    const previous = this.viewer.fabric;
    if (workerBuilt) this.fromWorker.add(built);
    try {
      this.viewer.show(built, spec.render);
    } catch (error) {
      throw this.fail(error);
    } finally {
      // the viewer disposed the old geometry (and gave main-thread arrays back to this
      // thread's pool); a worker-built fabric's arrays go back to the worker's pool.
      if (previous && previous !== built && this.viewer.fabric !== previous && this.fromWorker.has(previous)) {
        this.fromWorker.delete(previous);
        this.builds?.recycle(previous);
      }
    }
    this.lastStats = built.stats;
    this.accept(spec, live);
  }

  private accept(spec: FabricSpec, live: boolean): void {
    this.spec = spec;
    this.showMessage(null);
    this.hooks.onSpec?.(spec, live);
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
  return parseJsonDocument(text, 'The spec');
}
