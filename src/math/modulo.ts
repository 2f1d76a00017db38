/** v modulo m in [0, m) for any integer v (JavaScript's % keeps the sign of v): positions in a repeat. */
export function mod(v: number, m: number): number {
  return ((v % m) + m) % m;
}
