import { describe, expect, it } from 'vitest';
import { SWEEP_DEFAULTS, sweep, sweepIndexCount, sweepInto, sweepVertexCount } from '../../../src/yarn/sweep';
import { tubeSection } from '../../../src/yarn/tube';
import { ribbonSection } from '../../../src/yarn/ribbon';
import { groovedRibbonSection } from '../../../src/yarn/grooved-ribbon';
import type { CrossSection } from '../../../src/yarn/cross-section';
import type { MeshData } from '../../../src/yarn/mesh-data';

/** Centerline + frames built here (not from src/loops): T tangent, N = +z projected ⟂ T, B = T × N. */
function framesFor(positions: Float64Array): Float64Array {
  const n = positions.length / 3;
  const frames = new Float64Array(n * 9);
  for (let i = 0; i < n; i++) {
    const a = Math.max(0, i - 1);
    const b = Math.min(n - 1, i + 1);
    let tx = positions[3 * b] - positions[3 * a];
    let ty = positions[3 * b + 1] - positions[3 * a + 1];
    let tz = positions[3 * b + 2] - positions[3 * a + 2];
    const tl = Math.hypot(tx, ty, tz);
    tx /= tl;
    ty /= tl;
    tz /= tl;
    // N = z − (z·T)T, normalized
    let nx = -tz * tx;
    let ny = -tz * ty;
    let nz = 1 - tz * tz;
    const nl = Math.hypot(nx, ny, nz);
    nx /= nl;
    ny /= nl;
    nz /= nl;
    const bx = ty * nz - tz * ny;
    const by = tz * nx - tx * nz;
    const bz = tx * ny - ty * nx;
    frames.set([tx, ty, tz, nx, ny, nz, bx, by, bz], 9 * i);
  }
  return frames;
}

function straightLine(xs: number[]): Float64Array {
  const p = new Float64Array(xs.length * 3);
  xs.forEach((x, i) => {
    p[3 * i] = x;
    p[3 * i + 1] = 0.25;
    p[3 * i + 2] = -0.5;
  });
  return p;
}

function helix(n: number): Float64Array {
  const p = new Float64Array(n * 3);
  for (let i = 0; i < n; i++) {
    const a = (i / (n - 1)) * 3 * Math.PI;
    p.set([3 * Math.cos(a), 2 * Math.sin(a), 0.4 * a], 3 * i);
  }
  return p;
}

function sections(): [string, CrossSection][] {
  return [
    ['tube', tubeSection(0.4, 8, 0.5)],
    ['tube (odd)', tubeSection(0.4, 7, 0.5)],
    ['ribbon', ribbonSection(1.6)],
    ['ribbon (3 segments)', ribbonSection(1.6, 3)],
    ['grooved ribbon f<2r', groovedRibbonSection(0.4, 0.8 + 2 * 0.5)],
    ['grooved ribbon 2r<f<4r', groovedRibbonSection(0.4, 0.8 + 2 * 1.2)],
    ['grooved ribbon f>5r', groovedRibbonSection(0.4, 0.8 + 2 * 2.5)],
  ];
}

function checkWinding(mesh: MeshData): void {
  const p = mesh.positions;
  const nn = mesh.normals;
  const idx = mesh.indices;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t];
    const b = idx[t + 1];
    const c = idx[t + 2];
    const ux = p[3 * b] - p[3 * a];
    const uy = p[3 * b + 1] - p[3 * a + 1];
    const uz = p[3 * b + 2] - p[3 * a + 2];
    const vx = p[3 * c] - p[3 * a];
    const vy = p[3 * c + 1] - p[3 * a + 1];
    const vz = p[3 * c + 2] - p[3 * a + 2];
    const gx = uy * vz - uz * vy;
    const gy = uz * vx - ux * vz;
    const gz = ux * vy - uy * vx;
    const gl = Math.hypot(gx, gy, gz);
    expect(gl).toBeGreaterThan(0);
    const mx = nn[3 * a] + nn[3 * b] + nn[3 * c];
    const my = nn[3 * a + 1] + nn[3 * b + 1] + nn[3 * c + 1];
    const mz = nn[3 * a + 2] + nn[3 * b + 2] + nn[3 * c + 2];
    expect((gx * mx + gy * my + gz * mz) / gl).toBeGreaterThan(0.3);
  }
}

describe('sweep', () => {
  it('exports defaults', () => {
    expect(SWEEP_DEFAULTS.repeatLength).toBeGreaterThan(0);
    expect(SWEEP_DEFAULTS.uStart).toBe(0);
  });

  for (const [name, sec] of sections()) {
    describe(name, () => {
      const pos = helix(13);
      const frames = framesFor(pos);
      const mesh = sweep(pos, frames, 13, sec, { repeatLength: 2 });

      it('has sampleCount·pointCount vertices and (S−1)(P−1)·6 indices', () => {
        const P = sec.pointCount;
        expect(sweepVertexCount(13, sec)).toBe(13 * P);
        expect(sweepIndexCount(13, sec)).toBe(12 * (P - 1) * 6);
        expect(mesh.positions.length).toBe(13 * P * 3);
        expect(mesh.normals.length).toBe(13 * P * 3);
        expect(mesh.uvs.length).toBe(13 * P * 2);
        expect(mesh.indices.length).toBe(12 * (P - 1) * 6);
      });

      it('has all indices in range and every vertex used', () => {
        const nv = mesh.positions.length / 3;
        const used = new Uint8Array(nv);
        for (const i of mesh.indices) {
          expect(i).toBeLessThan(nv);
          used[i] = 1;
        }
        expect(used.every((u) => u === 1)).toBe(true);
      });

      it('has unit normals and finite values', () => {
        for (let i = 0; i < mesh.normals.length; i += 3) {
          expect(Math.hypot(mesh.normals[i], mesh.normals[i + 1], mesh.normals[i + 2])).toBeCloseTo(1, 6);
        }
        expect(mesh.positions.every(Number.isFinite)).toBe(true);
        expect(mesh.uvs.every(Number.isFinite)).toBe(true);
      });

      it('places vertices at c + s·B + t·N with normals ns·B + nt·N', () => {
        const P = sec.pointCount;
        for (let j = 0; j < 13; j++) {
          for (let k = 0; k < P; k++) {
            const s = sec.points[2 * k];
            const t = sec.points[2 * k + 1];
            const o = 3 * (j * P + k);
            for (let d = 0; d < 3; d++) {
              expect(mesh.positions[o + d]).toBeCloseTo(pos[3 * j + d] + s * frames[9 * j + 6 + d] + t * frames[9 * j + 3 + d], 5);
              expect(mesh.normals[o + d]).toBeCloseTo(
                sec.normals[2 * k] * frames[9 * j + 6 + d] + sec.normals[2 * k + 1] * frames[9 * j + 3 + d],
                6,
              );
            }
            expect(mesh.uvs[2 * (j * P + k) + 1]).toBeCloseTo(sec.v[k], 6);
          }
        }
      });

      it('winds counter-clockwise seen from the normals (straight and curved)', () => {
        checkWinding(mesh);
        const line = straightLine([0, 0.5, 1.25, 2, 3]);
        checkWinding(sweep(line, framesFor(line), 5, sec));
      });
    });
  }

  it('tube vertices lie exactly r from the centerline with radial normals', () => {
    const r = 0.35;
    const sec = tubeSection(r, 9, 0.6);
    const pos = helix(20);
    const mesh = sweep(pos, framesFor(pos), 20, sec);
    const P = sec.pointCount;
    for (let j = 0; j < 20; j++) {
      for (let k = 0; k < P; k++) {
        const o = 3 * (j * P + k);
        const dx = mesh.positions[o] - pos[3 * j];
        const dy = mesh.positions[o + 1] - pos[3 * j + 1];
        const dz = mesh.positions[o + 2] - pos[3 * j + 2];
        expect(Math.hypot(dx, dy, dz)).toBeCloseTo(r, 5);
        expect(mesh.normals[o]).toBeCloseTo(dx / r, 5);
        expect(mesh.normals[o + 1]).toBeCloseTo(dy / r, 5);
        expect(mesh.normals[o + 2]).toBeCloseTo(dz / r, 5);
      }
    }
  });

  it('ribbon mesh spans exactly H across and v 0..1', () => {
    const H = 1.75;
    const line = straightLine([0, 1, 2]);
    const mesh = sweep(line, framesFor(line), 3, ribbonSection(H));
    // straight along +x with N = +z: B = T × N = −y
    expect(mesh.positions[1] - mesh.positions[4]).toBeCloseTo(H, 6);
    expect(mesh.uvs[1]).toBe(0);
    expect(mesh.uvs[3]).toBe(1);
  });

  it('u = arc length / repeatLength (+ uStart) along a straight line', () => {
    const xs = [0, 0.5, 2, 2.25, 4, 7];
    const line = straightLine(xs);
    const sec = tubeSection(0.3, 6, 0.5);
    const mesh = sweep(line, framesFor(line), xs.length, sec, { repeatLength: 0.5, uStart: 3 });
    const P = sec.pointCount;
    xs.forEach((x, j) => {
      for (let k = 0; k < P; k++) expect(mesh.uvs[2 * (j * P + k)]).toBe(Math.fround(3 + x / 0.5));
    });
    const out: MeshData = {
      positions: new Float32Array(mesh.positions.length),
      normals: new Float32Array(mesh.normals.length),
      uvs: new Float32Array(mesh.uvs.length),
      indices: new Uint32Array(mesh.indices.length),
    };
    expect(sweepInto(out, 0, 0, line, framesFor(line), xs.length, sec, { repeatLength: 0.5, uStart: 3 })).toBe(3 + 7 / 0.5);
  });

  it('uStart continues the texture across consecutive pieces written at offsets', () => {
    const pos = helix(21);
    const frames = framesFor(pos);
    const sec = groovedRibbonSection(0.3, 1.5);
    const P = sec.pointCount;
    const whole = sweep(pos, frames, 21, sec, { repeatLength: 1.3, uStart: 0.2 });

    // two pieces sharing sample 10, written into one mesh after 7 unused leading vertices / 12 indices
    const nv = 7 + sweepVertexCount(11, sec) * 2;
    const ni = 12 + sweepIndexCount(11, sec) * 2;
    const out: MeshData = {
      positions: new Float32Array(nv * 3),
      normals: new Float32Array(nv * 3),
      uvs: new Float32Array(nv * 2),
      indices: new Uint32Array(ni),
    };
    const u1 = sweepInto(out, 7, 12, pos, frames, 11, sec, { repeatLength: 1.3, uStart: 0.2 }, 0);
    const v2 = 7 + sweepVertexCount(11, sec);
    const i2 = 12 + sweepIndexCount(11, sec);
    const u2 = sweepInto(out, v2, i2, pos, frames, 11, sec, { repeatLength: 1.3, uStart: u1 }, 10);
    expect(u2).toBeCloseTo(whole.uvs[2 * 20 * P], 5);
    expect(out.indices.subarray(0, 12).every((i) => i === 0)).toBe(true);
    for (let j = 0; j < 21; j++) {
      const o = j <= 10 ? 7 + j * P : v2 + (j - 10) * P;
      for (let k = 0; k < P; k++) {
        expect(out.uvs[2 * (o + k)]).toBeCloseTo(whole.uvs[2 * (j * P + k)], 5);
        expect(out.positions[3 * (o + k) + 2]).toBe(whole.positions[3 * (j * P + k) + 2]);
      }
    }
    // indices of the second piece are absolute and mirror the first piece shifted
    for (let w = 0; w < sweepIndexCount(11, sec); w++) {
      expect(out.indices[i2 + w] - out.indices[12 + w]).toBe(v2 - 7);
    }
    const min = Math.min(...out.indices.subarray(12));
    const max = Math.max(...out.indices.subarray(12));
    expect(min).toBe(7);
    expect(max).toBe(nv - 1);
  });

  it('handles degenerate sample counts and rejects undersized targets', () => {
    const sec = ribbonSection(1);
    expect(sweepIndexCount(1, sec)).toBe(0);
    expect(sweepVertexCount(0, sec)).toBe(0);
    const one = sweep(new Float64Array(3), framesFor(straightLine([0, 1])), 1, sec);
    expect(one.positions.length).toBe(6);
    expect(one.indices.length).toBe(0);
    const line = straightLine([0, 1, 2]);
    const small: MeshData = { positions: new Float32Array(9), normals: new Float32Array(9), uvs: new Float32Array(6), indices: new Uint32Array(12) };
    expect(() => sweepInto(small, 0, 0, line, framesFor(line), 3, sec, SWEEP_DEFAULTS)).toThrow(/vertices/);
    expect(() => sweep(line, framesFor(line), 3, sec, { repeatLength: 0 })).toThrow(/repeatLength/);
    expect(() => sweep(line, framesFor(line), 4, sec)).toThrow(/samples/);
  });
});
