/** A uniform grid hashed into a table (counting sort), for neighbours within one cell. */
export class SpatialHash {
  readonly start: Uint32Array;
  readonly entries: Uint32Array;
  private readonly size: number;

  constructor(n: number) {
    this.size = 2 * n + 1;
    this.start = new Uint32Array(this.size + 1);
    this.entries = new Uint32Array(n);
  }

  private key(ix: number, iy: number, iz: number): number {
    const h = Math.imul(ix, 92837111) ^ Math.imul(iy, 689287499) ^ Math.imul(iz, 283923481);
    return (h >>> 0) % this.size;
  }

  build(pos: Float64Array, cell: number): void {
    const n = pos.length / 3;
    this.start.fill(0);
    const keys = new Uint32Array(n);
    for (let i = 0; i < n; i++) {
      keys[i] = this.key(Math.floor(pos[3 * i] / cell), Math.floor(pos[3 * i + 1] / cell), Math.floor(pos[3 * i + 2] / cell));
      this.start[keys[i]]++;
    }
    let sum = 0;
    for (let k = 0; k <= this.size; k++) {
      sum += this.start[k];
      this.start[k] = sum;
    }
    for (let i = 0; i < n; i++) this.entries[--this.start[keys[i]]] = i;
  }

  /** The distinct table slots of the 27 cells around (x, y, z), into keys; returns how many. */
  nearKeys(x: number, y: number, z: number, cell: number, keys: Int32Array): number {
    const ix = Math.floor(x / cell);
    const iy = Math.floor(y / cell);
    const iz = Math.floor(z / cell);
    let count = 0;
    for (let a = -1; a <= 1; a++) {
      for (let b = -1; b <= 1; b++) {
        for (let c = -1; c <= 1; c++) {
          const k = this.key(ix + a, iy + b, iz + c);
          let seen = false;
          for (let q = 0; q < count && !seen; q++) seen = keys[q] === k;
          if (!seen) keys[count++] = k;
        }
      }
    }
    return count;
  }

  /**
   * The table slots of the 27 cells around (x, y, z), into keys (27 of them), without removing
   * repeats: cheaper where a slot shared by two of those cells (rare: the table has 2n + 1 slots)
   * may be visited twice.
   */
  nearCells(x: number, y: number, z: number, cell: number, keys: Int32Array): void {
    const ix = Math.floor(x / cell);
    const iy = Math.floor(y / cell);
    const iz = Math.floor(z / cell);
    let count = 0;
    for (let a = -1; a <= 1; a++) for (let b = -1; b <= 1; b++) for (let c = -1; c <= 1; c++) keys[count++] = this.key(ix + a, iy + b, iz + c);
  }
}
