/**
 * A text field (textarea or input) whose user text survives the panel's `reflect()`.
 *
 * The panel reads every control into a spec on each edit; a rejected spec leaves the last good
 * one on screen, and later reflects (a photo dropped, a sample analysed) hand that last good
 * spec back to the panel. Writing it into a field the user is still fixing would throw their
 * text away, so a field remembers the value last accepted (shown from a spec, or applied from
 * the panel) and whether the user has typed since: a reflect that only brings the accepted
 * value back keeps the draft; a reflect with a new value (another chart loaded) replaces it.
 */
export type TextField = HTMLTextAreaElement | HTMLInputElement;

export class TextDraft {
  /** the value last shown from a spec or accepted from the panel, normalized. */
  private accepted: string | null = null;
  /** the user typed since that value. */
  private dirty = false;

  /**
   * @param normalize turns the field's text into the form a spec holds (e.g. rows without
   *   spaces), so "k p" typed and "kp" reflected count as the same value.
   */
  constructor(readonly field: TextField, private readonly normalize: (text: string) => string) {
    field.addEventListener('input', () => {
      this.dirty = true;
    });
  }

  get value(): string {
    return this.field.value;
  }

  /** Writes `value` from a spec unless the user's draft is still pending against the same value. */
  show(value: string): void {
    if (this.normalize(this.field.value) === value) {
      // the text already says this (perhaps spaced differently): keep the user's layout.
      this.accepted = value;
      this.dirty = false;
      return;
    }
    if (this.dirty && value === this.accepted) return;
    this.set(value);
  }

  /** Writes `value` (a preset picked, letters renamed): it replaces any draft. */
  set(value: string): void {
    if (this.field.value !== value) this.field.value = value;
    this.accepted = value;
    this.dirty = false;
  }

  /** The panel's edit was applied with this value: the draft is no longer pending. */
  accept(value: string): void {
    this.accepted = value;
    if (this.normalize(this.field.value) === value) this.dirty = false;
  }
}
