import type { Rng } from '../../src/image/prng';
import { srgbToLinear, type Rgb } from './photo-light';
import type { SyntheticYarnPhotoOptions } from './photo-options';
import { toPhoto, type Frame, type StrokeLayer } from './stroke-layer';

/** The hairs of a synthetic photo: curved anti-aliased strokes rooted at the core edge. */

export function drawHairs(o: SyntheticYarnPhotoOptions, F: Frame, layer: StrokeLayer, rng: Rng, aMin: number, aMax: number): void {
  const D = o.coreDiameterPx;
  const R = D / 2;
  const cap = o.fuzzLength * D;
  if (cap < 2 || o.fuzzDensity <= 0) return;
  const mean = 0.5 * cap;
  const count = Math.round((o.fuzzDensity * (aMax - aMin)) / 100);
  const yarn = o.yarnColor.map(srgbToLinear) as Rgb;
  const dark = o.background === 'dark';
  const long = Math.min(1, o.fuzzLength / 2);
  const leanBias = 0.7 + 0.15 * long; // brushed / spun fibres mostly point one way along the yarn
  const overShare = 0.05 + 0.15 * long; // hairs lying back across the front of the core
  const col: Rgb = [0, 0, 0];
  for (let h = 0; h < count; h++) {
    const a0 = rng.range(aMin, aMax);
    const side = rng.next() < 0.5 ? 1 : -1;
    // exponential-ish length with mean cap/2, capped: the path length never exceeds the cap,
    // so a hair rooted at the core edge stays within coreDiameterPx/2 + cap of the axis
    const len = Math.min(cap, -Math.log(1 - rng.next() * 0.999) * mean);
    const lean = rng.next() < leanBias ? 1 : -1;
    const over = rng.next() < overShare;
    // leaves at a shallow random angle, then flattens toward the axis (long hairs) or curls
    const psi0 = over ? -rng.range(0.03, 0.25) : rng.range(0.1, 0.25 + 0.85 * rng.next());
    const bend = (rng.normal() * (0.8 - 0.4 * long) - long * rng.range(0, 0.7) * psi0) / Math.max(len, 12);
    const waveAmp = rng.range(0, 0.14 + 0.04 * long);
    const waveLen = rng.range(30, 80 + 120 * long);
    const wavePh = rng.range(0, 2 * Math.PI);
    // depth of field: hairs off the focal plane are wider and fainter
    const defocus = Math.abs(rng.normal()) * (0.4 + 0.9 * long);
    const width = rng.range(0.7, 1.35) + 1.3 * defocus;
    const alpha = (dark ? rng.range(0.35, 0.8) : rng.range(0.55, 0.95)) / (1 + 0.9 * defocus);
    // lighter or darker than the core; on a dark ground fine fibres catch the light
    const tone = Math.exp(0.22 * rng.normal()) * (dark ? 1.2 : 0.85);
    const white = dark ? rng.range(0, 0.3) : rng.range(0, 0.06);
    for (let c = 0; c < 3; c++) col[c] = Math.min(1, yarn[c] * tone * (1 - white) + white * 0.8);
    if (len < 3) continue;
    let a = a0;
    let b = side * (R - rng.range(0.5, Math.max(1, (over ? 0.04 : 0.1) * D)));
    let [x0, y0] = toPhoto(F, a, b);
    const nSteps = Math.max(2, Math.ceil(len / 1.5));
    const ds = len / nSteps;
    for (let i = 0; i < nSteps; i++) {
      const sArc = (i + 0.5) * ds;
      const psi = psi0 + bend * sArc + waveAmp * Math.sin(wavePh + (2 * Math.PI * sArc) / waveLen);
      a += lean * Math.cos(psi) * ds;
      b += side * Math.sin(psi) * ds;
      const x1 = F.cx + a * F.ux + b * F.nx;
      const y1 = F.cy + a * F.uy + b * F.ny;
      const u = sArc / len;
      layer.segment(x0, y0, x1, y1, width * (1 - 0.4 * u), alpha * (1 - 0.75 * u * u), 1);
      x0 = x1;
      y0 = y1;
    }
    layer.flush(col);
  }
}
