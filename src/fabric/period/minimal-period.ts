import type { StitchChart } from '../chart/stitch-chart';
import type { YarnAssignment } from '../layout/yarn-layout';

/**
 * The smallest 2-D period of stitch chart × yarn assignment (§5.3 of the fuzzy-yarn paper:
 * "minimal-period replication"). Both grids repeat over the fabric from its bottom-left stitch,
 * so their product repeats every lcm(widths) wales and lcm(heights) courses; a smaller period is
 * a divisor of those under which every cell — stitch, cable cross start (size and direction),
 * yarn — is unchanged. A chart typed as "kkkk" over four rows is a 1 × 1 jersey.
 */
export interface Period {
  wales: number;
  courses: number;
}

function gcd(a: number, b: number): number {
  while (b) [a, b] = [b, a % b];
  return a;
}

function lcm(a: number, b: number): number {
  return (a / gcd(a, b)) * b;
}

/** Periods beyond this (in loops) are as good as none: the fabric is never that large. */
const MAX_PERIOD = 4000;

export function minimalPeriod(chart: StitchChart, yarns: YarnAssignment): Period | null {
  const W = lcm(chart.width, yarns.width);
  const C = lcm(chart.height, yarns.height);
  if (W > MAX_PERIOD || C > MAX_PERIOD) return null;
  // One code per cell of the W × C torus.
  const code = new Int32Array(W * C);
  const crossAt = new Int32Array(chart.width * chart.height);
  chart.cables.forEach((list, row) => {
    for (const x of list ?? []) crossAt[row * chart.width + x.column] = 2 * x.half + (x.direction > 0 ? 1 : 0);
  });
  for (let c = 0; c < C; c++) {
    const cr = (c % chart.height) * chart.width;
    const yr = (c % yarns.height) * yarns.width;
    for (let w = 0; w < W; w++) {
      const cc = cr + (w % chart.width);
      code[c * W + w] = chart.cells[cc] + 16 * crossAt[cc] + 1024 * yarns.cells[yr + (w % yarns.width)];
    }
  }
  const wales = smallestShift(W, (d) => {
    for (let c = 0; c < C; c++) for (let w = 0; w < W; w++) if (code[c * W + w] !== code[c * W + ((w + d) % W)]) return false;
    return true;
  });
  const courses = smallestShift(C, (d) => {
    for (let c = 0; c < C; c++) for (let w = 0; w < W; w++) if (code[c * W + w] !== code[((c + d) % C) * W + w]) return false;
    return true;
  });
  return { wales, courses };
}

/** The smallest divisor d of n (d = n always works) for which the grid is invariant under a shift by d. */
function smallestShift(n: number, invariant: (d: number) => boolean): number {
  for (let d = 1; d < n; d++) if (n % d === 0 && invariant(d)) return d;
  return n;
}
