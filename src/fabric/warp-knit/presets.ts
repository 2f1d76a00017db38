/**
 * Guide-bar presets of well-known warp-knit structures, bars listed front (GB1) to back, chains
 * in the notation of chain-notation.ts and threadings of threading.ts.
 *
 * `source` says where each lapping comes from and how sure we are:
 * - "textbook": the notation as standard textbooks give it (Spencer, Knitting Technology,
 *   3rd ed., ch. 24 "warp knitted structures"), written here from that literature.
 * - "reconstructed": the structure (which bars knit, which lay in, how they are threaded) is the
 *   textbook's, but the exact chain links and the threading phase are ours, worked out so that
 *   every needle is lapped by exactly one ground yarn in every course (a needle left unlapped
 *   would press its loop off) and neighbouring wales are joined. Check these against a
 *   reference before relying on them; tests/unit/fabric/warp-knit/presets.test.ts checks the
 *   lapping property above, not the textbook.
 */
export interface WarpPresetBar {
  name: string;
  chain: string;
  threading: string;
}

export interface WarpPreset {
  bars: readonly WarpPresetBar[];
  /** needle beds (a spec's "beds"); 1 when absent. */
  beds?: 1 | 2;
  source: 'textbook' | 'reconstructed';
  note: string;
}

export const WARP_KNIT_PRESETS = {
  // Two-bar (full) tricot: both bars 1×1 tricot, counter-lapped, fully threaded (Spencer ch. 24).
  tricot: {
    source: 'textbook',
    note: 'two-bar tricot, counter-lapped 1×1 tricot in both bars',
    bars: [
      { name: 'GB1', chain: '1-0/1-2//', threading: 'full' },
      { name: 'GB2', chain: '1-2/1-0//', threading: 'full' },
    ],
  },
  // Locknit (charmeuse): front bar 2×1 (two-needle underlap), back bar 1×1 tricot, counter-lapped
  // (Spencer ch. 24: front 2-3/1-0//, back 1-0/1-2//). The long front underlaps show on the back.
  locknit: {
    source: 'textbook',
    note: 'locknit: front bar 2×1, back bar 1×1 tricot, counter-lapped',
    bars: [
      { name: 'GB1', chain: '2-3/1-0//', threading: 'full' },
      { name: 'GB2', chain: '1-0/1-2//', threading: 'full' },
    ],
  },
  // Sharkskin: front bar 1×1 tricot, back bar 3×1 (three-needle underlap) — the textbook pairing.
  // Unsure: the course phase (we start the back bar counter-lapped to the front, 3-4 against
  // 1-0); some sources write the back bar 1-0/3-4//, which is the same bar one course later.
  sharkskin: {
    source: 'textbook',
    note: 'sharkskin: front 1×1 tricot, back 3×1; relative phase (counter-lapped) assumed',
    bars: [
      { name: 'GB1', chain: '1-0/1-2//', threading: 'full' },
      { name: 'GB2', chain: '3-4/1-0//', threading: 'full' },
    ],
  },
  // Queenscord: front bar open-lap pillar (chain) stitch, back bar 3×1 underlaps held by the
  // pillars — the textbook pairing. Unsure: the phase of the back bar, as for sharkskin.
  queenscord: {
    source: 'textbook',
    note: 'queenscord: front pillar 1-0/0-1, back 3×1; relative phase assumed',
    bars: [
      { name: 'GB1', chain: '1-0/0-1//', threading: 'full' },
      { name: 'GB2', chain: '3-4/1-0//', threading: 'full' },
    ],
  },
  // 1×1 net: two half-set bars lapping 1×1, counter to each other and threaded in opposition, so
  // each needle gets one yarn a course and each yarn joins one pair of wales. Unsure: the name
  // and the exact notation are our reading; no textbook notation was checked.
  'net-1x1': {
    source: 'reconstructed',
    note: 'half-set 1×1 net, bars counter-lapped and threaded in opposition (reconstructed)',
    bars: [
      { name: 'GB1', chain: '1-0/1-2//', threading: '1 in 1 out' },
      { name: 'GB2', chain: '0-1/2-1//', threading: '.|' },
    ],
  },
  // Hexagonal net (the paper's Fig. 12-b): two half-set bars knit three-course pillars and then
  // change wale, GB1 between wales 1–2, GB2 between wales 2–3, so the wales are joined only every
  // third course and the openings form. Reconstructed (see the header); the set-up — two half-set
  // bars, pillar-and-shift laps over six courses — is the textbook one, the links are ours.
  hexnet: {
    source: 'reconstructed',
    note: 'hexagonal net: half-set bars, 3-course pillars then a one-needle shift (reconstructed)',
    bars: [
      { name: 'GB1', chain: '1-0/0-1/1-0/1-2/2-1/1-2//', threading: '1 in 1 out' },
      { name: 'GB2', chain: '0-1/1-0/0-1/2-1/1-2/2-1//', threading: '.|' },
    ],
  },
  // Powernet (the paper's Fig. 12-a): "four half-sett threaded guide bars … the two front bars
  // knit the nylon ground and the two back bars inlay the elastane yarn" (Spencer ch. 28,
  // elasticised fabrics). Reconstructed links: the ground bars lap a four-course 1×1/2×1 net
  // counter to each other, the elastane bars lay in over one needle, counter to each other.
  powernet: {
    source: 'reconstructed',
    note: 'powernet: two half-set ground bars + two half-set elastane inlay bars (reconstructed links)',
    bars: [
      { name: 'GB1', chain: '1-0/1-2/2-3/2-1//', threading: '1 in 1 out' },
      { name: 'GB2', chain: '2-3/2-1/1-0/1-2//', threading: '.|' },
      { name: 'GB3', chain: '0-0/1-1//', threading: '1 in 1 out' },
      { name: 'GB4', chain: '1-1/0-0//', threading: '.|' },
    ],
  },
  // Spacer fabric on two needle beds (the paper's Fig. 14): a ground bar on each bed and a pile bar
  // lapping both, joining them across the gap. Chains a-b-c-d (front bed, then back bed). The
  // set-up — ground on each bed, pile between — is the textbook one (Spencer ch. 27, double
  // needle bar raschel); the links are ours: both grounds 1×1 tricot, the pile a pillar that
  // overlaps the same wale on each bed every course.
  spacer: {
    source: 'reconstructed',
    note: 'double-bed spacer: tricot ground on each bed, pile bar lapping both (reconstructed links)',
    beds: 2,
    bars: [
      { name: 'GB1', chain: '1-0-0-0/1-2-2-2//', threading: 'full' },
      { name: 'GB2', chain: '1-0-0-1//', threading: 'full' },
      { name: 'GB3', chain: '1-1-1-0/1-1-1-2//', threading: 'full' },
    ],
  },
} as const satisfies Record<string, WarpPreset>;

export type WarpKnitPreset = keyof typeof WARP_KNIT_PRESETS;

export const WARP_KNIT_PRESET_NAMES = Object.keys(WARP_KNIT_PRESETS) as WarpKnitPreset[];
