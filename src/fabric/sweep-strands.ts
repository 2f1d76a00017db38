import { FRAME_STRIDE } from '../loops/frames';
import { repeatLengthMm } from '../yarn/appearance';
import { mapCoreBandToCore } from '../yarn/core-band-mapping';
import type { CrossSection } from '../yarn/cross-section';
import type { MeshData } from '../yarn/mesh-data';
import { sectionForModel } from '../yarn/section-for-model';
import { gpuRowSamples, gpuSampleFloats, gpuSection, type GpuSweep } from '../yarn/gpu-sweep';
import { sweepIndexCount } from '../yarn/sweep';
import { emptyExtent, sweepStrandJob, type StrandJob, type StrandOutput } from './strand-job';
import { strandSweeper } from './strand-sweeper';
import { keepIndices, keptIndices, topologyKey } from './topology-indices';
import { giveBack, takeFloat32, takeFloat64, takeUint32 } from '../yarn/typed-array-pool';
import type { BuiltYarn, YarnInstances, YarnPiece } from './built-fabric';
import type { AppearanceInfo, FamilyGeometry, Patch } from './family';
import type { FabricSpec, SweepKind, YarnSpec } from './spec-types';
import { SPEC_LIMITS } from './spec-limits';
import { SpecError } from './spec-error';

/** The section a yarn is swept with, its texture core band mapped onto its geometric core. */
export function yarnSection(yarn: YarnSpec, radialSegments: number, appearance: AppearanceInfo): CrossSection {
  const section = sectionForModel({ model: yarn.model, coreDiameter: yarn.coreDiameter, fuzzWidth: yarn.fuzzWidth, radialSegments, coreRatio: appearance.coreRatio, plies: yarn.plies, flatness: yarn.flatness });
  // tube and plied sections show only the core and map only its band already
  return yarn.model === 'tube' || yarn.model === 'plied' ? section : mapCoreBandToCore(section, yarn.coreDiameter, yarn.fuzzWidth, appearance.coreRatio);
}

/**
 * The texture's repeat along a yarn, mm: its core band (share k of its width) is the yarn's core
 * D, so the whole texture spans D/k mm across and the tile D/k·aspect mm along the yarn.
 */
export function baseRepeatLength(yarn: YarnSpec, appearance: AppearanceInfo): number {
  return repeatLengthMm(appearance, yarn.coreDiameter / Math.max(appearance.coreRatio, 1e-3));
}

/** A patch's instances: GPU offsets (Float32), the same in double for dumps, and steps in rows and samples. */
function instancesOf(list: Patch['instances']): YarnInstances | null {
  if (list === null) return null;
  const count = list.length;
  const out: YarnInstances = { count, steps: new Int32Array(2 * count), offsets: new Float32Array(3 * count), offsetsMm: new Float64Array(3 * count) };
  list.forEach((inst, i) => {
    out.steps[2 * i] = inst.row;
    out.steps[2 * i + 1] = inst.sample;
    out.offsetsMm[3 * i] = inst.x;
    out.offsetsMm[3 * i + 1] = inst.y;
    out.offsets[3 * i] = out.offsetsMm[3 * i];
    out.offsets[3 * i + 1] = out.offsetsMm[3 * i + 1];
  });
  return out;
}

/**
 * The shared build of every family: each patch's strands, grouped by yarn, framed loop by loop
 * (loop-frames.ts) and swept with the yarn's section into one pooled mesh per patch and yarn,
 * drawn at the patch's instances. The strands are swept by the installed StrandSweeper
 * (strand-sweeper.ts) if it takes them, else here. The scratch arrays go back to the pool when
 * all is swept.
 */
export function sweepStrands(spec: FabricSpec, geometry: FamilyGeometry, appearanceOf: (yarn: YarnSpec) => AppearanceInfo, onProgress?: (fraction: number) => void, sweep: SweepKind = 'cpu'): BuiltYarn[] {
  const sections = spec.yarns.map((yarn) => yarnSection(yarn, spec.mesh.radialSegments, appearanceOf(yarn)));
  let longest = 0;
  for (const patch of geometry.patches) for (const s of patch.strands) longest = Math.max(longest, s.offset + s.count);
  if (sweep === 'cpu') checkCpuMesh(geometry, sections, spec.mesh.sweep);
  const planned: PlannedYarn[] = [];
  for (const patch of geometry.patches) {
    const instances = instancesOf(patch.instances);
    // one mesh per yarn and role (a woven yarn may serve as warp and as weft)
    const roles = [...new Set(patch.strands.map((s) => s.role ?? geometry.role))];
    for (const role of roles) {
      spec.yarns.forEach((yarn, yi) => {
        const mine = patch.strands.filter((s) => s.yarn === yi && (s.role ?? geometry.role) === role);
        if (mine.length > 0) planned.push(planYarn(mine, yarn, sections[yi], instances, role, sweep));
      });
    }
  }
  const outputs = planned.map((p) => p.output);
  const jobs: StrandJob[] = [];
  planned.forEach((p, output) => {
    for (const j of p.jobs) jobs.push({ ...j, output });
  });
  const sweeper = strandSweeper();
  if (!sweeper?.sweep(jobs, outputs)) sweepHere(jobs, outputs, longest, onProgress);
  onProgress?.(1);
  giveBack(...geometry.scratch);
  return planned.map((p) => finishYarn(p));
}

/** The sweep on this thread, strand after strand; progress from 0.25 (the family's strands) to 1, by strands swept. */
function sweepHere(jobs: readonly StrandJob[], outputs: readonly StrandOutput[], longest: number, onProgress?: (fraction: number) => void): void {
  const frames = takeFloat64(longest * FRAME_STRIDE);
  jobs.forEach((job, i) => {
    const out = outputs[job.output];
    sweepStrandJob(job, out, frames, out.extent);
    if (onProgress && i % 64 === 63) onProgress(0.25 + (0.75 * (i + 1)) / jobs.length);
  });
  giveBack(frames);
}

/** A CPU mesh must fit a tab (SPEC_LIMITS.maxVertices) even where the spec, drawn by the GPU sweep, may make more. */
function checkCpuMesh(geometry: FamilyGeometry, sections: CrossSection[], drawnBy: SweepKind): void {
  let vertices = 0;
  for (const patch of geometry.patches) for (const s of patch.strands) vertices += s.count * sections[s.yarn].pointCount;
  if (vertices <= SPEC_LIMITS.maxVertices) return;
  const gpu = drawnBy === 'gpu' ? `; the viewer's GPU sweep draws it, up to ${SPEC_LIMITS.maxGpuVertices.toLocaleString('en-US')}` : '';
  throw new SpecError('mesh', `the fabric's mesh would need ${vertices.toLocaleString('en-US')} vertices, over the limit of ${SPEC_LIMITS.maxVertices.toLocaleString('en-US')} for a CPU mesh (exports, dumps and builds outside the viewer)${gpu}; lower wales, courses or mesh.samplesPerLoop.`);
}

/** A mesh with nothing in it: a GPU-swept yarn's (its geometry is in BuiltYarn.gpu). */
const NO_MESH: MeshData = { positions: new Float32Array(0), normals: new Float32Array(0), uvs: new Float32Array(0), indices: new Uint32Array(0) };

/** A yarn's mesh before its strands are swept: its storage, its pieces and where each strand goes. */
interface PlannedYarn {
  built: BuiltYarn;
  output: StrandOutput;
  jobs: Omit<StrandJob, 'output'>[];
}

function planYarn(strands: Patch['strands'], yarn: YarnSpec, section: CrossSection, instances: YarnInstances | null, role: BuiltYarn['role'], sweep: SweepKind): PlannedYarn {
  const P = section.pointCount;
  let samples = 0;
  let indices = 0;
  for (const s of strands) {
    samples += s.count;
    indices += sweepIndexCount(s.count, section);
  }
  // Pooled storage (see typed-array-pool.ts): the sweep writes every element (the GPU samples' row padding is never read).
  // A CPU mesh's indices depend on its topology alone: kept from a build of the same one, or written with the vertices and kept.
  const key = sweep === 'gpu' ? '' : topologyKey(section, strands.map((s) => s.count));
  const known = sweep === 'gpu' ? undefined : keptIndices(key, indices);
  const target: MeshData = sweep === 'gpu' ? NO_MESH : { positions: takeFloat32(samples * P * 3), normals: takeFloat32(samples * P * 3), uvs: takeFloat32(samples * P * 2), indices: known ?? takeUint32(indices) };
  if (sweep !== 'gpu' && !known) keepIndices(key, target.indices);
  const gpu: GpuSweep | undefined = sweep === 'gpu' ? { samples: takeFloat32(gpuSampleFloats(samples)), sampleCount: samples, rowSamples: gpuRowSamples(samples), section: gpuSection(section), pointCount: P } : undefined;
  const pieces: YarnPiece[] = [];
  const jobs: PlannedYarn['jobs'] = [];
  let at = 0;
  let index = 0;
  for (const s of strands) {
    jobs.push({ strand: s, at, index });
    const piece: YarnPiece = { course: s.row, firstSample: s.firstSample, sampleCount: s.count, firstVertex: at * P, centerline: s.positions.subarray(s.offset * 3, (s.offset + s.count) * 3) };
    if (s.carry) piece.carry = true;
    pieces.push(piece);
    at += s.count;
    index += sweepIndexCount(s.count, section);
  }
  const built: BuiltYarn = { yarn, role, mesh: target, centerlines: pieces.map((p) => p.centerline), pieces, instances, radius: yarn.coreDiameter / 2 };
  const output: StrandOutput = { mesh: target, writeIndices: sweep !== 'gpu' && !known, section, extent: emptyExtent() };
  if (gpu) built.gpu = output.gpu = gpu;
  return { built, output, jobs };
}

/** The yarn's bounds, from the extent its strands' sweep took (exactly its Float32 positions': fround is monotonic). */
function finishYarn(p: PlannedYarn): BuiltYarn {
  const e = p.output.extent;
  const f = Math.fround;
  p.built.meshBounds = { min: [f(e[0]), f(e[1]), f(e[2])], max: [f(e[3]), f(e[4]), f(e[5])] };
  return p.built;
}
