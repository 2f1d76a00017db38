import { insertUnderlapPoints } from '../../loops/cardinal';
import { mod } from '../../math/modulo';
import { CONTACT_DEFAULTS, relaxContacts, type ContactStrand } from '../contact-relaxation';
import type { WarpKnitSpec } from '../spec-types';
import { builtGuides } from './built-guides';
import { COURSE_MARGIN, cellSize } from './cell-size';
import { isThreaded } from './threading';
import { guideControlPoints, type WarpLayout } from './warp-control-points';
import type { WarpPlan } from './warp-plan';

/** One guide's yarn as a Cardinal control polygon, Eq. 5's points in, contacts relaxed. */
export interface GuidePolygon {
  bar: number;
  guide: number;
  points: Float64Array;
  tensions: Float64Array;
  /** index (in points) of each course's first point. */
  courseStarts: Uint32Array;
  /** for diagnostics (withLabels): what each point is, "" for an Eq. 5 point. */
  labels: string[];
}


/**
 * Every threaded guide's control polygon over the whole fabric (or its first `size.guides` guides
 * over its first `size.courses` courses: a replicated build's proxy). Contacts are relaxed
 * (contact-relaxation.ts) on one periodic cell of the structure — the lapping repeat of courses
 * by the threadings' repeat of guides, with margins of whole courses and guides around it so it
 * sees the neighbours the fabric's inside has — and each point of the fabric takes the move of
 * its counterpart in the cell (same bar, guide and course modulo the repeats). So a fabric
 * relaxes in the time of one cell whatever its size, and every repeat stays identical (which
 * replication needs: a replicated build and a whole one give the same yarns). Even a fabric smaller
 * than the cell takes the cell's moves, for that reason.
 */
export function warpPolygons(spec: WarpKnitSpec, plan: WarpPlan, layout: WarpLayout, size: { guides: number; courses: number } = { guides: spec.wales, courses: spec.courses }, withLabels = false): GuidePolygon[] {
  const courseRepeat = plan.lapping.courses / plan.lapping.cycles;
  const guideRepeat = plan.period?.wales ?? 1;
  // bounded by the spec (warp-knit-spec.ts checkCell)
  const { guides: cellGuides, courses: cellCourses, guideMargin } = cellSize(guideRepeat, plan.lapping);
  const fabric = polygons(spec, plan, layout, size.guides, size.courses, withLabels, builtGuides(plan.bars, plan.lapping, size.guides));
  // the cell stands for the fabric's inside: every threaded guide, no edge left out
  const cell = polygons(spec, plan, layout, cellGuides, cellCourses, false, (k, g) => isThreaded(plan.bars[k].threading, g));
  const before = cell.map((p) => p.points.slice());
  // tie each point of the cell to its copies one repeat of guides or courses away
  const classes = new Map<string, number>();
  const tied: number[] = [];
  for (const poly of cell) {
    const g = mod(poly.guide, guideRepeat);
    for (let c = 0; c < poly.courseStarts.length; c++) {
      const end = c + 1 < poly.courseStarts.length ? poly.courseStarts[c + 1] : poly.points.length / 3;
      for (let x = 0; poly.courseStarts[c] + x < end; x++) {
        const key = `${poly.bar} ${g} ${mod(c, courseRepeat)} ${x}`;
        let id = classes.get(key);
        if (id === undefined) classes.set(key, (id = classes.size));
        tied.push(id);
      }
    }
  }
  relax(cell, layout, Int32Array.from(tied));
  const byKey = new Map(cell.map((p, i) => [`${p.bar} ${p.guide}`, i]));
  for (const poly of fabric) {
    const g = guideMargin + mod(poly.guide - guideMargin, guideRepeat);
    const i = byKey.get(`${poly.bar} ${g}`);
    if (i === undefined) throw new Error(`warpPolygons: bar ${poly.bar} guide ${poly.guide} has no counterpart in the periodic cell (its threading repeats every ${guideRepeat} guides).`);
    const model = cell[i];
    const moved = model.points;
    const was = before[i];
    for (let c = 0; c < poly.courseStarts.length; c++) {
      const cc = COURSE_MARGIN + mod(c - COURSE_MARGIN, courseRepeat);
      const from = 3 * poly.courseStarts[c];
      const to = c + 1 < poly.courseStarts.length ? 3 * poly.courseStarts[c + 1] : poly.points.length;
      const src = 3 * model.courseStarts[cc];
      // the course's points and the Eq. 5 points after them: the same in the cell (the last course has none)
      for (let x = 0; from + x < to; x++) poly.points[from + x] += moved[src + x] - was[src + x];
    }
  }
  return fabric;
}

function relax(polys: GuidePolygon[], layout: WarpLayout, tied?: Int32Array): void {
  const strands: ContactStrand[] = polys.map((p) => ({ points: p.points, tensions: p.tensions, radius: layout.diameters[p.bar] / 2 }));
  relaxContacts(strands, CONTACT_DEFAULTS, tied);
}

function polygons(spec: WarpKnitSpec, plan: WarpPlan, layout: WarpLayout, guides: number, courses: number, withLabels: boolean, built: (bar: number, guide: number) => boolean): GuidePolygon[] {
  const out: GuidePolygon[] = [];
  const underlapPoints = spec.spline.underlapPoints;
  plan.bars.forEach((_, k) => {
    for (let g = 0; g < guides; g++) {
      if (!built(k, g)) continue;
      const cp = guideControlPoints(layout, plan.lapping.bars[k], k, g, courses, withLabels);
      // Eq. 5 on the long underlaps (Fig. 9): extra points so the far end does not bend the near one
      const spread = insertUnderlapPoints(Float64Array.from(cp.points), layout.courseHeight, { tensions: Float64Array.from(cp.tensions), segments: underlapPoints ? cp.underlaps : [] });
      const labels: string[] = [];
      if (withLabels) {
        let next = 0;
        for (let p = 0; p < spread.points.length / 3; p++) labels.push(spread.controlPointIndex[next] === p ? cp.labels[next++] : '');
      }
      out.push({ bar: k, guide: g, points: spread.points, tensions: spread.tensions, courseStarts: Uint32Array.from(cp.courseStarts, (i) => spread.controlPointIndex[i]), labels });
    }
  });
  return out;
}
