import { FRAME_STRIDE, fabricAlignedFrames, rotationMinimizingFrames } from '../../loops/frames';
import type { YarnAppearance } from '../../yarn/appearance';
import { repeatLengthMm } from '../../yarn/appearance';
import { mapCoreBandToCore } from '../../yarn/core-band-mapping';
import type { CrossSection } from '../../yarn/cross-section';
import type { MeshData } from '../../yarn/mesh-data';
import { sectionForModel } from '../../yarn/section-for-model';
import { sweepIndexCount, sweepInto, sweepVertexCount } from '../../yarn/sweep';
import { giveBack, takeFloat32, takeUint32 } from '../../yarn/typed-array-pool';
import type { BuiltYarn, YarnPiece } from '../built-fabric';
import type { FabricSpec, YarnSpec } from '../spec-types';
import { knitCenterlines } from './knit-centerlines';

/** What the builder needs to know of a yarn's appearance (the rest is for render/). */
export type AppearanceInfo = Pick<YarnAppearance, 'aspect' | 'coreRatio'>;

export interface WeftKnitGeometry {
  yarns: BuiltYarn[];
  controlPoints: number;
}

/** The section a yarn is swept with, its texture core band mapped onto its geometric core. */
export function yarnSection(yarn: YarnSpec, radialSegments: number, appearance: AppearanceInfo): CrossSection {
  const section = sectionForModel({ model: yarn.model, coreDiameter: yarn.coreDiameter, fuzzWidth: yarn.fuzzWidth, radialSegments, coreRatio: appearance.coreRatio });
  return yarn.model === 'tube' ? section : mapCoreBandToCore(section, yarn.coreDiameter, yarn.fuzzWidth, appearance.coreRatio);
}

/**
 * Plain weft knit (jersey), loop by loop: every course is a chain of 9-point NURBS loops,
 * sampled, framed (rotation-minimizing for tubes, fabric-aligned for ribbons so they face the
 * viewer as in Fig. 7) and swept. Courses take the spec's yarns in turn (course i uses
 * yarns[i mod n]); all courses of one yarn are merged into one mesh.
 */
export function buildWeftKnit(spec: FabricSpec, appearanceOf: (yarn: YarnSpec) => AppearanceInfo): WeftKnitGeometry {
  const { wales, courses, loop, mesh } = spec;
  const lines = knitCenterlines(spec.chart, wales, courses, loop, mesh.samplesPerLoop);
  const n = lines.samplesPerCourse;
  const frames = new Float64Array(n * FRAME_STRIDE);
  const yarns: BuiltYarn[] = [];

  spec.yarns.forEach((yarn, yi) => {
    const courseList: number[] = [];
    for (let c = yi; c < courses; c += spec.yarns.length) courseList.push(c);
    if (courseList.length === 0) return;
    const appearance = appearanceOf(yarn);
    const section = yarnSection(yarn, mesh.radialSegments, appearance);
    // The texture's core band (share k of its width) is the yarn's core D, so the whole texture
    // spans D/k mm across and the tile D/k·aspect mm along the yarn, whatever the model.
    const repeatLength = repeatLengthMm(appearance, yarn.coreDiameter / Math.max(appearance.coreRatio, 1e-3));
    const vPerCourse = sweepVertexCount(n, section);
    const iPerCourse = sweepIndexCount(n, section);
    // Pooled storage (see typed-array-pool.ts): the sweep writes every element.
    const target: MeshData = {
      positions: takeFloat32(vPerCourse * courseList.length * 3),
      normals: takeFloat32(vPerCourse * courseList.length * 3),
      uvs: takeFloat32(vPerCourse * courseList.length * 2),
      indices: takeUint32(iPerCourse * courseList.length),
    };
    const centerlines: Float64Array[] = [];
    const pieces: YarnPiece[] = [];
    courseList.forEach((c, k) => {
      const positions = lines.positions.subarray(c * n * 3, (c + 1) * n * 3);
      const tangents = lines.tangents.subarray(c * n * 3, (c + 1) * n * 3);
      if (yarn.model === 'tube') rotationMinimizingFrames(positions, tangents, n, frames);
      else fabricAlignedFrames(positions, tangents, n, frames);
      sweepInto(target, k * vPerCourse, k * iPerCourse, positions, frames, n, section, { repeatLength });
      centerlines.push(positions);
      pieces.push({ course: c, firstSample: 0, sampleCount: n, firstVertex: k * vPerCourse, centerline: positions });
    });
    yarns.push({ yarn, role: 'course', mesh: target, centerlines, pieces, instances: null, radius: yarn.coreDiameter / 2 });
  });
  // Centerline samples stay alive in the yarns' `centerlines`; the rest is scratch.
  giveBack(lines.controlPoints, lines.tangents);
  return { yarns, controlPoints: lines.pointsPerCourse * courses };
}
