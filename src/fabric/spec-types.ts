/**
 * FabricSpec v1 (DESIGN.md "Contracts"): one JSON document describes a fabric everywhere —
 * UI state, `?spec=` in a URL, a postMessage payload, a saved project, a CLI input.
 * `FabricSpecInput` is what a user writes (most keys optional); `FabricSpec` is the
 * normalized form with every default filled in, produced by `parseSpec` in spec.ts.
 */

export type FabricKind = 'weft-knit' | 'warp-knit' | 'woven';
export type YarnModel = 'tube' | 'ribbon' | 'grooved-ribbon' | 'plied';
export type ReplicateMode = 'auto' | 'never' | 'always';
export type ViewName = 'front' | 'back' | 'side' | 'iso';
export type LightingPreset = 'none' | 'ambient' | 'directional' | 'vsm';

export interface YarnSpec {
  /** referenced by the structure (courses, bars, ends, picks). */
  id: string;
  model: YarnModel;
  /** core diameter 2r in mm. */
  coreDiameter: number;
  /**
   * fuzz width on each side of the core in mm: texture width H = coreDiameter + 2·fuzzWidth.
   * Input may say "auto" (the default): taken from the appearance's core ratio.
   */
  fuzzWidth: number;
  /** which appearance (map set) the yarn uses: "builtin:fuzzy", "sample:mohair", "photo:<id>" */
  appearance: string;
  /** sRGB hex tint multiplied into the albedo ("#ffffff" keeps the photo's colour). */
  color: string;
  /**
   * models "tube" and "plied" only: the section's thickness over its width (0.2–1; absent, round).
   * coreDiameter is then the width across; the yarn lies flat in the cloth (its frame's N is the cloth normal).
   */
  flatness?: number;
  /** model "plied" only: how many plies (circles around the axis, warp-knit paper Eq. 15), 2–8. */
  plies?: number;
}

export interface LoopSpec {
  /** wale spacing: distance between neighbouring loops of a course, mm. */
  width: number;
  /** course spacing: how far each course sits above the previous one, mm. */
  height: number;
  /** loop depth: z amplitude of the interlacing (legs in front, head and sinker behind), mm. */
  depth: number;
}

export interface MeshSpec {
  /** centerline samples per loop (per 8 control points). */
  samplesPerLoop: number;
  /** segments around a tube section. */
  radialSegments: number;
  /**
   * Where the viewer's mesh is made: "gpu" (default) — the vertex shader sweeps the section
   * along uploaded centerline samples and frames (a tenth of the bytes); "cpu" — the full mesh
   * is built and uploaded (the fallback). Exports, dumps and the CLI's builds are always CPU meshes.
   */
  sweep: SweepKind;
}

/** Where a mesh is swept: on the CPU into vertex arrays, or on the GPU from samples (yarn/gpu-sweep.ts). */
export type SweepKind = 'gpu' | 'cpu';

/**
 * How fuzz is drawn: "soft" — graded transparency (an opaque core pass, then the fuzz
 * alpha-blended) with soft fuzz shadows; "cutout" — one alpha-to-coverage pass, cheaper, with a
 * crisp rim at fabric scale.
 */
export type FuzzRendering = 'soft' | 'cutout';

export interface RenderSpec {
  view: ViewName;
  lighting: LightingPreset;
  /** CSS colour of the background. */
  background: string;
  fuzz: FuzzRendering;
}

export interface ChartSpecValue {
  /** the preset the rows came from, or null for a user chart. */
  preset: string | null;
  /** chart rows as drawn (top row first, spaces removed). */
  rows: string[];
  /** "error": a cable the fabric's edge cuts is an error; absent: it is knitted plain, with a notice (tiled-chart.ts). */
  cutCables?: 'error';
}

/** Per-stitch yarns (intarsia-like colour blocks), the spec's `blocks` key. */
export interface YarnBlocks {
  /** one-character symbols, drawn like the chart (top row first), repeated like it. */
  rows: string[];
  /** symbol → yarn id. */
  key: Record<string, string>;
}

/** The keys every family's spec has. */
export interface CommonSpec {
  version: 1;
  kind: FabricKind;
  /** loops per course (weft knit), needles (warp knit). */
  wales: number;
  courses: number;
  yarns: YarnSpec[];
  mesh: MeshSpec;
  replicate: ReplicateMode;
  seed: number;
  render: RenderSpec;
}

/** A weft knit: a stitch chart over wales × courses, knitted with one or more yarns. */
export interface WeftKnitSpec extends CommonSpec {
  kind: 'weft-knit';
  /** stitch chart, repeated over the fabric (default: jersey). */
  chart: ChartSpecValue;
  /**
   * Which yarn knits each stitch (multi-yarn fabrics, Fig. 11–12), at most one of the two:
   * `stripes`, a yarn id per course in knitting order (first course first), repeated upward;
   * `blocks`, a yarn id per stitch. With neither, course i is knitted with yarns[i mod n].
   */
  stripes?: string[];
  blocks?: YarnBlocks;
  loop: LoopSpec;
  /**
   * The fabric's sides: "selvedge" (knitted flat: each course's yarn turns into its next course
   * there, a yarn not in use is carried up the side) or "cut" (every course ends in a cut).
   */
  edges: KnitEdges;
}

export type KnitEdges = 'selvedge' | 'cut';

/** One guide bar of a warp knit, normalized (the texts as the parser prints them back). */
export interface WarpBarSpec {
  /** GB1 is the front bar; bars are listed front to back. */
  name: string;
  /** lapping movements per course in chain notation, e.g. "1-0/1-2//". */
  chain: string;
  /** which guides carry a yarn: "full", "1 in 1 out" or an explicit pattern ("|."). */
  threading: string;
  /** the yarn id this bar's guides carry. */
  yarn: string;
  /** twist of the bar's yarns, rad per mm of yarn (Fig. 13: the recursive frame turned about T); 0 untwisted. */
  twist: number;
  /**
   * Elastane draw: the bar's underlaps act as springs whose rest length is (1 − draw) × their
   * laid length, pulling the loops into shape (warp-knit paper, loop deformation, Fig. 6); 0 none.
   */
  draw: number;
}

/** A warp knit: guide bars lapping over `wales` needles for `courses` courses (the warp-knit paper). */
export interface WarpKnitSpec extends CommonSpec {
  kind: 'warp-knit';
  bars: WarpBarSpec[];
  /** needle pitch (width) and course height, mm. */
  loop: { width: number; height: number };
  /** needle beds: 1, or 2 (a double-bed fabric: chains a-b-c-d, front then back bed; Fig. 14). */
  beds: 1 | 2;
  /** beds 2 only: the gap between the two beds' fabrics, mm (the spacer's pile spans it). */
  spacer?: number;
  /**
   * The yarn path's Cardinal spline (Eq. 4–7): the tension of the loops' roots p1p2 and p7p8
   * (the paper's 1, straight; 0 as smooth as elsewhere: Fig. 8), and whether long underlaps and
   * inlays get Eq. 5's extra points (Fig. 9).
   */
  spline: { rootTension: number; underlapPoints: boolean };
}

/** A weave as the spec keeps it: the built-in name it came from (or null) and its matrix rows. */
export interface WeaveSpec {
  preset: string | null;
  /** the interlacement matrix as drawn, top row (the last pick of the repeat) first: "+" weft over, "-" under, "." absent. */
  rows: string[];
}

/** One thread system of a woven fabric. */
export interface ThreadsSpec {
  /** a yarn id per thread (end from the left, or pick from the first), repeated across the fabric. */
  yarns: string[];
  /** centre to centre distance of neighbouring threads, mm (the sett is 10 / spacing threads per cm). */
  spacing: number;
}

/** One colour region's yarn and weave in a segment filling insertion fabric. */
export interface RegionKeySpec {
  yarn: string;
  weave: WeaveSpec;
}

/**
 * Segment filling insertion (the segment-filling paper): the pattern cell by cell, one symbol per
 * end and pick (top row = last pick first, as drawn), each symbol a region woven by its own weft.
 */
export interface RegionsSpec {
  rows: string[];
  key: Record<string, RegionKeySpec>;
}

/**
 * A woven fabric: `ends` warp threads by `picks` weft threads (CommonSpec's wales and courses are
 * the same numbers), interlaced by a weave repeated over the cloth, or by a region pattern.
 */
export interface WovenSpec extends CommonSpec {
  kind: 'woven';
  ends: number;
  picks: number;
  weave: WeaveSpec;
  warp: ThreadsSpec;
  /** `selvedge`: "turn", one continuous weft turning at the edges (a shuttle loom), or "cut" (each pick its own, Fig. 1). */
  weft: ThreadsSpec & { selvedge: 'turn' | 'cut' };
  regions?: RegionsSpec;
}

/** FabricSpec v1: one family's spec, discriminated by `kind`. */
export type FabricSpec = WeftKnitSpec | WarpKnitSpec | WovenSpec;

/** The statistics object of DESIGN.md (`--stats`, `window.yarnlab.stats()`). */
export interface FabricStats {
  kind: FabricKind;
  loops: number;
  yarns: number;
  controlPoints: number;
  /** vertices of the whole fabric as drawn (instances expanded). */
  vertices: number;
  /** triangles of the whole fabric as drawn (instances expanded). */
  triangles: number;
  replicated: boolean;
  /** the tile that is built once and instanced (a multiple of the period); null loop by loop. */
  tile: { wales: number; courses: number } | null;
  buildMs: number;
  /** the smallest 2-D period of stitch chart × yarn assignment, in loops (extension). */
  period: { wales: number; courses: number };
  /** instanced copies drawn, over all patches (0 loop by loop) (extension). */
  instances: number;
  /** vertices held in meshes: all of them loop by loop, the tile and edge patches replicated (extension). */
  storedVertices: number;
  /** bytes of geometry for the GPU: vertex attributes, indices and instance matrices (extension). */
  geometryBytes: number;
}

/** Whether a spec is a weft knit (the designer panel's chart, stripes and blocks apply to it). */
export function isWeftKnit(spec: FabricSpec): spec is WeftKnitSpec {
  return spec.kind === 'weft-knit';
}
