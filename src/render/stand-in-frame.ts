import { Box3, Vector3 } from 'three';
import type { InstancedMesh, Mesh } from 'three';

/** Where the far view's stand-in goes (fabric-stand-in.ts), mm, fabric coordinates. */
export interface ImpostorFrame {
  /** one period of the copies, seamless, as the stand-in's texture shows it. */
  window: { x: number; y: number; dx: number; dy: number };
  /** per drawn mesh (in order), the copies the window's picture needs; empty for a whole loop-by-loop fabric (every mesh in the picture). */
  blocks: number[][];
  /** what the copies cover. */
  region: { x0: number; x1: number; y0: number; y1: number };
  /** middle, front and back depth of the copies. */
  z: number;
  front: number;
  back: number;
}

/** What periodFrame reads of a drawn yarn: its mesh, and every copy's matrix when it is replicated. */
export interface FramedYarn {
  mesh: Mesh | InstancedMesh;
  copies?: Float32Array;
}

/**
 * The stand-in frame of a replicated fabric: the period of the copies (dx, dy, mm: the smallest
 * steps between their offsets), the window of one period centred on the copy nearest the middle
 * (seamless: it is cut from a block of that copy and its neighbours), the copies of that block per
 * drawn mesh, the region the copies cover, and the depths. Null when nothing is replicated.
 */
export function periodFrame(drawn: readonly FramedYarn[]): ImpostorFrame | null {
  // the period and the middle copy come from the patch with the most copies (the inner tile;
  // edge patches repeat along one side only)
  let main: FramedYarn | null = null;
  for (const d of drawn) if (d.copies && (!main || d.copies.length > (main.copies as Float32Array).length)) main = d;
  if (!main || !main.copies) return null;
  const copies = main.copies;
  const n = copies.length / 16;
  const step = (axis: number): number => {
    const values = [...new Set(Array.from({ length: n }, (_, i) => Math.round(copies[16 * i + 12 + axis] * 1000)))].sort((a, b) => a - b);
    let d = Infinity;
    for (let i = 1; i < values.length; i++) d = Math.min(d, values[i] - values[i - 1]);
    return d / 1000;
  };
  const mainBox = main.mesh.geometry.boundingBox as Box3;
  const mainSize = mainBox.getSize(new Vector3());
  const dx = Number.isFinite(step(0)) ? step(0) : mainSize.x;
  const dy = Number.isFinite(step(1)) ? step(1) : mainSize.y;
  let mx = 0, my = 0;
  for (let i = 0; i < n; i++) [mx, my] = [mx + copies[16 * i + 12] / n, my + copies[16 * i + 13] / n];
  let best = 0, bestD = Infinity;
  for (let i = 0; i < n; i++) {
    const dd = (copies[16 * i + 12] - mx) ** 2 + (copies[16 * i + 13] - my) ** 2;
    if (dd < bestD) [best, bestD] = [i, dd];
  }
  const c = mainBox.getCenter(new Vector3());
  const wx = c.x + copies[16 * best + 12], wy = c.y + copies[16 * best + 13];
  const window = { x: wx - dx / 2, y: wy - dy / 2, dx, dy };
  // every copy (of any patch) that reaches into the window, and what all copies cover
  const region = { x0: Infinity, x1: -Infinity, y0: Infinity, y1: -Infinity };
  let front = -Infinity, back = Infinity;
  const blocks = drawn.map((d) => {
    if (!d.copies) return [];
    const box = d.mesh.geometry.boundingBox as Box3;
    front = Math.max(front, box.max.z);
    back = Math.min(back, box.min.z);
    const out: number[] = [];
    for (let i = 0; i < d.copies.length / 16; i++) {
      const ox = d.copies[16 * i + 12], oy = d.copies[16 * i + 13];
      region.x0 = Math.min(region.x0, box.min.x + ox);
      region.x1 = Math.max(region.x1, box.max.x + ox);
      region.y0 = Math.min(region.y0, box.min.y + oy);
      region.y1 = Math.max(region.y1, box.max.y + oy);
      if (box.max.x + ox > window.x && box.min.x + ox < window.x + dx && box.max.y + oy > window.y && box.min.y + oy < window.y + dy) out.push(i);
    }
    return out;
  });
  return { window, blocks, region, z: c.z, front, back };
}
