/**
 * Page state for tests and embedding pages (DESIGN.md "Page test API"):
 * `document.documentElement.dataset.state` is `loading`, `ready` or `error`.
 */
export type PageState = 'loading' | 'ready' | 'error';

export function setPageState(state: PageState): void {
  document.documentElement.dataset.state = state;
}

/** The one-sentence message area (`#message`, role=alert); null clears it. */
export function showMessage(text: string | null): void {
  const el = document.getElementById('message');
  if (!el) return;
  el.textContent = text ?? '';
  el.hidden = text === null;
}

/** One sentence for the user, never a stack trace (DESIGN.md "Conventions"). */
export function userMessage(error: unknown): string {
  const text = error instanceof Error ? error.message : String(error);
  const firstLine = text.split('\n')[0].trim();
  if (firstLine.length === 0) return 'The fabric could not be built.';
  return /[.!?]$/.test(firstLine) ? firstLine : `${firstLine}.`;
}
