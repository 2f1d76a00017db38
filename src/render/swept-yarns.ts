/**
 * What FabricScene keeps for the GPU-swept yarns of the fabric on screen (issue 14 item 2): per
 * GpuSweep its textures and geometries (swept-geometry.ts), and per drawn yarn its own material
 * set patched to read them (sweep-shader.ts). Programs are shared — one compile per material
 * kind, whatever the yarn — but uniforms are not, so each swept yarn has its own four materials.
 * All of it goes when the fabric is replaced.
 */
import type { Box3, BufferGeometry } from 'three';
import type { GpuSweep } from '../yarn/gpu-sweep';
import { addGpuSweep, type SweepUniforms } from './sweep-shader';
import { disposeSweepUniforms, sweepUniforms, sweptGeometries } from './swept-geometry';
import { disposeYarnMaterial, type YarnMaterialSet } from './yarn-material';

interface Swept {
  uniforms: SweepUniforms;
  geometries: BufferGeometry[];
}

export class SweptYarns {
  private readonly entries = new Map<GpuSweep, Swept>();
  private sets: YarnMaterialSet[] = [];

  private entry(gpu: GpuSweep): Swept {
    let e = this.entries.get(gpu);
    if (!e) {
      e = { uniforms: sweepUniforms(gpu), geometries: [] };
      this.entries.set(gpu, e);
    }
    return e;
  }

  /** The yarn's geometry (`chunked`: in pieces when it is big, for culling a loop-by-loop fabric), made once per GpuSweep. */
  geometries(gpu: GpuSweep, bounds: Box3, chunked: boolean): BufferGeometry[] {
    const e = this.entry(gpu);
    if (e.geometries.length === 0) e.geometries = sweptGeometries(gpu, bounds, chunked);
    return e.geometries;
  }

  /** A fresh material set (from `make`) patched to draw `gpu`. */
  materials(gpu: GpuSweep, make: () => YarnMaterialSet): YarnMaterialSet {
    const set = make();
    const { uniforms } = this.entry(gpu);
    for (const m of [set.material, set.fuzz, set.depth, set.distance]) if (m) addGpuSweep(m, uniforms);
    this.sets.push(set);
    return set;
  }

  get geometryCount(): number {
    let n = 0;
    for (const e of this.entries.values()) n += e.geometries.length;
    return n;
  }

  /** Bytes the textures upload (the samples and the section). */
  get bytes(): number {
    let b = 0;
    for (const gpu of this.entries.keys()) b += gpu.samples.byteLength + gpu.section.byteLength;
    return b;
  }

  clear(): void {
    for (const e of this.entries.values()) {
      disposeSweepUniforms(e.uniforms);
      for (const g of e.geometries) g.dispose();
    }
    this.entries.clear();
    for (const set of this.sets) disposeYarnMaterial(set);
    this.sets = [];
  }
}
