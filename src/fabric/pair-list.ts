/** A growing list of index pairs (i, j), flat in a typed array: the contact searches' output, without a number per push on the JS heap. */
export class PairList {
  private data: Uint32Array;
  private used = 0;

  constructor(capacity = 1 << 12) {
    this.data = new Uint32Array(2 * capacity);
  }

  push(i: number, j: number): void {
    if (this.used + 2 > this.data.length) {
      const grown = new Uint32Array(2 * this.data.length);
      grown.set(this.data);
      this.data = grown;
    }
    this.data[this.used++] = i;
    this.data[this.used++] = j;
  }

  /** The pairs so far, i0 j0 i1 j1 … (a view: valid until the next push). */
  view(): Uint32Array {
    return this.data.subarray(0, this.used);
  }
}
