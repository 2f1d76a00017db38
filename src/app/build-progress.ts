/**
 * The thin bar shown while a fabric is built in the worker (issue 4 item 7): `#build-progress`
 * in index.html and embed.html, role=progressbar with aria-valuenow 0–100, hidden when no
 * worker build runs. Styled by build-progress.css. A builder that never reports progress
 * leaves the bar at its small minimum until the build is done.
 */
export class BuildProgress {
  private readonly bar: HTMLElement | null;

  constructor(private readonly el: HTMLElement | null) {
    this.bar = el?.querySelector<HTMLElement>('.build-progress-bar') ?? null;
  }

  /** fraction 0..1 shows the bar at that share; null hides it. */
  set(fraction: number | null): void {
    const el = this.el;
    if (!el) return;
    if (fraction === null) {
      el.hidden = true;
      el.setAttribute('aria-valuenow', '0');
      if (this.bar) this.bar.style.width = '0';
      return;
    }
    const share = Math.min(1, Math.max(0, fraction));
    const percent = Math.round(share * 100);
    el.setAttribute('aria-valuenow', String(percent));
    el.setAttribute('aria-valuetext', `Building the fabric: ${percent}%`);
    if (this.bar) this.bar.style.width = `${Math.max(2, share * 100)}%`;
    el.hidden = false;
  }
}
