import type { CrossSection } from './cross-section';

/**
 * Make the texture's core band land on the geometric core of a ribbon section.
 *
 * A ribbon section's v runs 0..1 over its full width H = 2r + 2f, so the geometric core spans
 * v ∈ [f/H, (f+2r)/H]. The yarn image's core band spans v ∈ [(1−k)/2, (1+k)/2] with k the core
 * ratio X/N of Eq. 3–4 of the fuzzy-yarn paper. When the spec's fuzz width differs from the
 * photo's, a plain 0..1 mapping would paint fuzz onto the core (or core onto the fuzz); this
 * piecewise-linear remap keeps core on core and stretches each fuzz band over its fuzz edge.
 * Returns a new section (the input is not modified).
 */
export function mapCoreBandToCore(section: CrossSection, coreDiameter: number, fuzzWidth: number, textureCoreRatio: number): CrossSection {
  const width = coreDiameter + 2 * fuzzWidth;
  const g0 = fuzzWidth / width;
  const g1 = (fuzzWidth + coreDiameter) / width;
  const k = Math.min(1, Math.max(0, textureCoreRatio));
  const t0 = (1 - k) / 2;
  const t1 = (1 + k) / 2;
  const v = new Float64Array(section.pointCount);
  for (let i = 0; i < section.pointCount; i++) v[i] = remap(section.v[i], g0, g1, t0, t1);
  return { ...section, v };
}

function remap(v: number, g0: number, g1: number, t0: number, t1: number): number {
  if (v <= g0) return g0 > 0 ? (v / g0) * t0 : t0;
  if (v >= g1) return g1 < 1 ? t1 + ((v - g1) / (1 - g1)) * (1 - t1) : t1;
  return t0 + ((v - g0) / (g1 - g0)) * (t1 - t0);
}
