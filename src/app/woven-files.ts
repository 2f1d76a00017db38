/**
 * The two woven inputs that are files, not specs — a WIF draft and a pattern image — into the
 * page, the same way as the CLI reads them (cli/load-spec.ts): a WIF through readWif and
 * wifSpecDocument (its drawdown cut to its repeat, woven-document.ts), a pattern through the
 * pattern worker (decode, quantizePattern) and patternSpecDocument, plain weave in every region.
 * The file brings the structure and its yarns (white cotton tinted to each thread's colour); the
 * fabric on screen keeps its mesh, rendering and seed. The document then takes the path of every
 * spec (FabricController.load), so the panel, the URL and the page API see a woven spec.
 *
 * Bad input — a WifError (section and line), a PatternError (too many colours, no regions), a
 * spec the draft makes that the parser refuses — is one sentence in #message, data-state
 * "error", and nothing already loaded is lost: the fabric, the panel and the last draft's
 * notes stay. A WIF's warnings (forgiven problems) never block; they come back with the result.
 */
import { TINTED_BASE, patternSpecDocument, wifSpecDocument } from '../fabric/woven/draft-spec';
import { readWif } from '../fabric/woven/wif/wif-draft';
import { MAX_WIF_BYTES, WifError } from '../fabric/woven/wif/wif-sections';
import type { FabricStats } from '../fabric/spec-types';
import { appearanceById } from '../image/appearance-registry';
import { PatternError } from '../image/pattern-image';
import { isSuperseded, type FabricController } from './fabric-controller';
import { setPageState, userMessage } from './page-state';
import { PatternCancelledError, PatternClient } from './pattern-client';
import { compactDraft, withSettingsOf } from './woven-document';

/** What a loaded draft or pattern was, for the panel's note beside the weave. */
export interface DraftInfo {
  kind: 'wif' | 'pattern';
  name: string;
  ends: number;
  picks: number;
  /** a WIF's forgiven problems, each naming its section and line. */
  warnings: string[];
  /** a pattern's regions: symbol and mean colour of its pixels (#rrggbb). */
  regions: Array<{ symbol: string; color: string }>;
}

export interface DraftResult {
  stats: FabricStats;
  info: DraftInfo;
}

export interface DraftHooks {
  /** a draft or pattern is on screen. */
  onDraft?(info: DraftInfo): void;
}

/** Whether a file is a WIF draft (by its name: browsers give .wif files no type). */
export function isWifFile(file: { name: string; type?: string }): boolean {
  return /\.wif$/i.test(file.name) || file.type === 'application/x-wif';
}

function toBlob(input: unknown, what: string): Blob {
  if (input instanceof Blob) return input;
  if (typeof input === 'string') return new Blob([input], { type: 'text/plain' });
  if (input instanceof ArrayBuffer) return new Blob([input]);
  if (ArrayBuffer.isView(input)) return new Blob([new Uint8Array(input.buffer as ArrayBuffer, input.byteOffset, input.byteLength)]);
  throw new Error(`${what} must be given as a Blob, an ArrayBuffer or a Uint8Array${what.includes('WIF') ? ' (or its text)' : ''}.`);
}

/** A WIF file's text: UTF-8, or Windows-1252 (what most weaving programs write) when it is not valid UTF-8. */
async function wifText(blob: Blob, name: string): Promise<string> {
  if (blob.size > MAX_WIF_BYTES) throw new WifError(`${name} is ${(blob.size / 1024 / 1024).toFixed(1)} MB; WIF files up to ${MAX_WIF_BYTES / 1024 / 1024} MB are read.`);
  const bytes = new Uint8Array(await blob.arrayBuffer());
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return new TextDecoder('windows-1252').decode(bytes);
  }
}

const baseMean = (): [number, number, number] => appearanceById(TINTED_BASE).meanColor;

export class DraftController {
  private readonly patterns = new PatternClient();
  /** bumped by every file read: an older read that finishes later is dropped. */
  private generation = 0;

  constructor(
    private readonly fabric: FabricController,
    private readonly hooks: DraftHooks = {},
  ) {}

  /** A WIF draft (file, bytes or text) as the woven cloth on screen; resolves after its first frame. */
  async loadWif(input: unknown, name = 'the WIF file'): Promise<DraftResult> {
    const gen = ++this.generation;
    this.patterns.cancel();
    setPageState('loading');
    let doc: Record<string, unknown>;
    let warnings: string[];
    let size: { ends: number; picks: number };
    try {
      const text = await wifText(toBlob(input, 'a WIF draft'), name);
      const draft = readWif(text);
      warnings = draft.warnings;
      size = { ends: draft.ends, picks: draft.picks };
      doc = compactDraft(wifSpecDocument(draft, name, baseMean()));
    } catch (error) {
      throw this.refuse(error, gen, (m) => (error instanceof WifError && !m.startsWith(name) ? `${name}: ${m}` : m));
    }
    return this.show(doc, gen, { kind: 'wif', name, ...size, warnings, regions: [] });
  }

  /** A pattern image (PNG, JPEG or WebP) woven by segment filling; resolves after its first frame. */
  async loadPattern(input: unknown, name = 'the pattern image'): Promise<DraftResult> {
    const gen = ++this.generation;
    setPageState('loading');
    let doc: Record<string, unknown>;
    let info: DraftInfo;
    try {
      const regions = await this.patterns.read(toBlob(input, 'a pattern image'), name);
      this.check(gen);
      doc = patternSpecDocument(regions, baseMean());
      info = { kind: 'pattern', name, ends: regions.width, picks: regions.height, warnings: [], regions: regions.symbols.map((symbol, i) => ({ symbol, color: regions.colors[i] })) };
    } catch (error) {
      throw this.refuse(error, gen);
    }
    return this.show(doc, gen, info);
  }

  private async show(doc: Record<string, unknown>, gen: number, info: DraftInfo): Promise<DraftResult> {
    this.check(gen);
    // the controller shows its own errors (a spec the parser refuses) and keeps the fabric
    const stats = await this.fabric.load(withSettingsOf(doc, this.fabric.current));
    this.hooks.onDraft?.(info);
    return { stats, info };
  }

  private check(gen: number): void {
    if (gen !== this.generation) throw new PatternCancelledError();
  }

  /** Shows a file's one sentence (unless a newer read replaced it) and returns the Error to throw. */
  private refuse(error: unknown, gen: number, phrase: (message: string) => string = (m) => m): Error {
    if (error instanceof PatternCancelledError || isSuperseded(error) || gen !== this.generation) return error instanceof Error ? error : new PatternCancelledError();
    const known = error instanceof WifError || error instanceof PatternError;
    const message = phrase(known ? (error as Error).message : userMessage(error));
    this.fabric.reportError(message, error);
    return new Error(message, { cause: error });
  }
}
