import { srgbToLinear, type Rgb } from './photo-light';

/**
 * What lies beside the yarn in a real photo (issue 11): the rest of the skein or a coil behind it,
 * a second yarn, a finger. Drawn behind the yarn (its core, hairs and loops cover them), shaded by
 * the scene's key light, in yarn-local coordinates (a along the axis, b across, px).
 */
export interface Neighbour {
  /** 'yarn': a straight plain yarn parallel to the axis; 'blob': an ellipse, like a fingertip. */
  kind: 'yarn' | 'blob';
  /** its centre across the axis, px (signed, as b). */
  b: number;
  /** yarn: its diameter; blob: its radius across, px. */
  size: number;
  /** blob only: its centre along the axis and its radius along, px. */
  a?: number;
  length?: number;
  /** sRGB 0..1. */
  color: [number, number, number];
}

export interface NeighbourLayer {
  /** Mix what lies at (a, b) over the background colour in `rgb` (linear), in place. */
  shade(a: number, b: number, rgb: Float64Array): void;
  /** how far from the axis (|b|) anything of theirs reaches, px. */
  reach: number;
}

export function neighbourLayer(list: readonly Neighbour[], light: Rgb): NeighbourLayer {
  const items = list.map((n) => ({ ...n, lin: n.color.map(srgbToLinear) as Rgb }));
  const reach = Math.max(0, ...list.map((n) => Math.abs(n.b) + (n.kind === 'yarn' ? n.size / 2 : n.size) + 1));
  return {
    reach,
    shade(a, b, rgb) {
      for (const n of items) {
        let cov: number;
        let nb: number; // the surface normal's component across, −1..1
        let na = 0;
        if (n.kind === 'yarn') {
          const r = n.size / 2;
          const d = b - n.b;
          cov = Math.min(1, Math.max(0, r + 0.5 - Math.abs(d)));
          nb = Math.max(-1, Math.min(1, d / r));
        } else {
          const da = (a - (n.a ?? 0)) / (n.length ?? n.size);
          const db = (b - n.b) / n.size;
          const q = Math.hypot(da, db);
          cov = Math.min(1, Math.max(0, (1 - q) * Math.min(n.size, n.length ?? n.size) + 0.5));
          const s = q > 1e-9 ? Math.min(1, q) / q : 0;
          na = da * s;
          nb = db * s;
        }
        if (cov <= 0) continue;
        const nz = Math.sqrt(Math.max(0, 1 - na * na - nb * nb));
        // a plain yarn shows faint ply stripes; a blob is smooth
        const stripes = n.kind === 'yarn' ? 0.85 + 0.15 * Math.cos((2 * Math.PI * (a + 0.8 * (b - n.b))) / (1.3 * n.size)) : 1;
        const lit = (0.35 + 0.65 * Math.max(0, na * light[0] + nb * light[1] + nz * light[2])) * stripes;
        for (let c = 0; c < 3; c++) rgb[c] += (n.lin[c] * lit - rgb[c]) * cov;
      }
    },
  };
}
