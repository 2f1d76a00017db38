/**
 * Undo and redo of design edits (issue 13 item 6). Every state the designer shows is recorded;
 * a state recorded with `merge` (a frame of a slider drag, a colour being picked: the caller knows
 * the control has not let go) replaces the current one instead of making a step, so an undo goes
 * back to before the drag, not one frame of it. A state equal to the current one (an undo's own
 * state coming back on screen, a re-render) is not a step.
 */
export class EditHistory<T> {
  private past: T[] = [];
  private future: T[] = [];
  private current: T | null = null;
  private currentKey = '';
  /** true right after an undo or redo: the next state is a step of its own even if it merges. */
  private fresh = true;

  constructor(
    private readonly keyOf: (state: T) => string,
    private readonly limit = 200,
  ) {}

  /** A state shown; `merge`: it continues the edit that made the current state (see above). */
  record(state: T, merge = false): void {
    const key = this.keyOf(state);
    if (key === this.currentKey) return;
    if (this.current !== null && (!merge || this.fresh)) {
      this.past.push(this.current);
      if (this.past.length > this.limit) this.past.shift();
    }
    this.current = state;
    this.currentKey = key;
    this.fresh = false;
    this.future = [];
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }

  /** The state before the current one (now current), or null. */
  undo(): T | null {
    const previous = this.past.pop();
    if (previous === undefined || this.current === null) return null;
    this.future.push(this.current);
    return this.become(previous);
  }

  /** The state an undo left (now current), or null. */
  redo(): T | null {
    const next = this.future.pop();
    if (next === undefined || this.current === null) return null;
    this.past.push(this.current);
    return this.become(next);
  }

  private become(state: T): T {
    this.current = state;
    this.currentKey = this.keyOf(state);
    this.fresh = true;
    return state;
  }
}
