/**
 * `<yarnlab-viewer>`: the embed (embed.html) as a custom element, for a shop page that includes
 * one script (dist/yarnlab-viewer.js, a classic script or a module) and writes
 *
 *   <yarnlab-viewer spec='{"version":1,"kind":"weft-knit","wales":20,"courses":16}' view="iso" autorotate
 *                   style="width: 480px; height: 360px"></yarnlab-viewer>
 *
 * Attributes mirror embed.html's URL parameters (embed-params.ts): spec (JSON or base64url), src
 * (a spec file on the viewer's site, relative to embed.html),
 * view, lighting, background, controls, autorotate, poster, loading (lazy also defers loading the
 * frame), plus `viewer`, the address of embed.html (default: next to this script). Methods
 * load(spec), set(path, value), view(options) resolve with the stats once the fabric is on the
 * canvas, screenshot(options) with a PNG data URL; each rejects with the viewer's one sentence.
 * Events (CustomEvent, `detail` the message): `yarnlab:ready` ({ stats }) whenever a fabric is
 * shown, `yarnlab:error` ({ message }).
 *
 * The viewer runs in an iframe in the element's shadow root, so none of its CSS, globals or
 * WebGL state reaches the page, and removing the element frees its WebGL context. It allows the
 * page's own origin (only) to drive it. This file imports nothing and keeps everything in one
 * function scope, so the build emits one plain script that adds no global but the element.
 */

(() => {
  const REQUEST_TIMEOUT_MS = 10 * 60_000;
  /** Attributes that change what the frame shows without reloading it. */
  const LIVE = ['spec', 'view', 'lighting', 'background', 'controls', 'autorotate'];
  /** Attributes read only when the frame is (re)loaded. */
  const RELOAD = ['src', 'poster', 'loading', 'viewer'];

  interface Pending {
    resolve(value: unknown): void;
    reject(error: Error): void;
    timer: ReturnType<typeof setTimeout>;
  }

  interface ViewerMessage {
    type?: string;
    id?: number;
    stats?: unknown;
    message?: string;
    dataUrl?: string;
  }

  /** This script's address (a classic script knows it; a module is found among the page's scripts). */
  const SCRIPT_URL =
    (document.currentScript as HTMLScriptElement | null)?.src ||
    Array.from(document.querySelectorAll<HTMLScriptElement>('script[src]'), (s) => s.src).find((src) => /\/yarnlab-viewer(\.[\w-]+)?\.js([?#]|$)/.test(src)) ||
    location.href;

  function base64url(text: string): string {
    const bytes = new TextEncoder().encode(text);
    let binary = '';
    for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  }

  /** The spec attribute's JSON text (it may be written as base64url of it, as the frame's parameter may). */
  function specText(value: string): string {
    const t = value.trim();
    if (t.startsWith('{')) return t;
    try {
      const binary = atob(t.replace(/-/g, '+').replace(/_/g, '/'));
      return new TextDecoder().decode(Uint8Array.from(binary, (c) => c.charCodeAt(0)));
    } catch {
      return t; // the viewer says what is wrong with it
    }
  }

  /** A boolean attribute as the frame's parameter: present (or "true"/"on"/"1") is on. */
  function flag(value: string | null): string {
    return value !== null && !/^(0|false|off|no)$/i.test(value.trim()) ? '1' : '0';
  }

  class YarnlabViewerElement extends HTMLElement {
    static observedAttributes = [...LIVE, ...RELOAD];
    private frame: HTMLIFrameElement | null = null;
    private viewerOrigin = '';
    /** messages waiting for the frame's first yarnlab:ready / yarnlab:error (before it, the frame cannot hear them). */
    private queue: object[] = [];
    private listening = false;
    private nextId = 1;
    private readonly pending = new Map<number, Pending>();
    private lastStats: unknown = null;
    private readonly onMessage = (event: MessageEvent): void => this.receive(event);

    /** The stats of the fabric on screen (null until the first is shown). */
    get stats(): unknown {
      return this.lastStats;
    }

    connectedCallback(): void {
      if (!this.shadowRoot) {
        const root = this.attachShadow({ mode: 'open' });
        const css = ':host { display: block; position: relative; width: 300px; height: 150px; } iframe { display: block; border: 0; width: 100%; height: 100%; }';
        // a constructed style sheet: a page whose Content-Security-Policy refuses inline styles still takes it
        if ('adoptedStyleSheets' in root && typeof CSSStyleSheet.prototype.replaceSync === 'function') {
          const sheet = new CSSStyleSheet();
          sheet.replaceSync(css);
          root.adoptedStyleSheets = [sheet];
        } else root.append(Object.assign(document.createElement('style'), { textContent: css }));
      }
      window.addEventListener('message', this.onMessage);
      this.openFrame();
    }

    disconnectedCallback(): void {
      window.removeEventListener('message', this.onMessage);
      this.closeFrame(new Error('The viewer was removed from the page.'));
    }

    attributeChangedCallback(name: string, old: string | null, value: string | null): void {
      if (!this.frame || old === value) return;
      if (RELOAD.includes(name) || (name === 'spec' && value === null)) {
        this.closeFrame(new Error('The viewer was reloaded.'));
        this.openFrame();
      } else if (name === 'spec') this.request({ type: 'yarnlab:load', spec: specText(value as string) }).catch(() => undefined);
      else if (name === 'controls' || name === 'autorotate') this.request({ type: 'yarnlab:view', [name]: flag(value) === '1' }).catch(() => undefined);
      else if (value !== null) this.request({ type: 'yarnlab:view', [name]: value }).catch(() => undefined);
    }

    /** Shows another fabric (a FabricSpec object or its JSON text). */
    load(spec: unknown): Promise<unknown> {
      return this.request({ type: 'yarnlab:load', spec });
    }

    /** Changes one value of the spec on screen, e.g. set('yarns[0].color', '#aa3322'). */
    set(path: string, value: unknown): Promise<unknown> {
      return this.request({ type: 'yarnlab:set', path, value });
    }

    /** { view, lighting, background, controls, autorotate, reset }: any of them. */
    view(options: Record<string, unknown>): Promise<unknown> {
      return this.request({ type: 'yarnlab:view', ...options });
    }

    /** A PNG data URL of the view ({ width, height } in pixels, up to 4096, optional). */
    async screenshot(options: { width?: number; height?: number } = {}): Promise<string> {
      const reply = (await this.request({ type: 'yarnlab:screenshot', ...options }, true)) as ViewerMessage;
      return reply.dataUrl as string;
    }

    private openFrame(): void {
      const viewer = new URL(this.getAttribute('viewer') ?? 'embed.html', SCRIPT_URL);
      this.viewerOrigin = viewer.origin;
      const q = viewer.searchParams;
      for (const name of ['view', 'lighting', 'background', 'poster', 'src', 'loading']) {
        const value = this.getAttribute(name);
        // (src names a file on the viewer's site, as embed.html's parameter does; a poster may be anywhere)
      if (value !== null) q.set(name, name === 'poster' ? new URL(value, location.href).href : value);
      }
      if (this.hasAttribute('controls')) q.set('controls', flag(this.getAttribute('controls')));
      if (this.hasAttribute('autorotate')) q.set('autorotate', flag(this.getAttribute('autorotate')));
      // the page's own origin drives the frame (a file: page has none: any may)
      q.set('origins', location.origin === 'null' ? '*' : location.origin);
      const spec = this.getAttribute('spec');
      if (spec !== null && spec.trim() !== '') {
        const encoded = spec.trim().startsWith('{') ? base64url(spec) : spec.trim();
        // a long spec goes in the fragment, which never reaches the server (url-spec.ts)
        if (encoded.length <= 6000) q.set('spec', encoded);
        else viewer.hash = new URLSearchParams({ spec: encoded }).toString();
      }
      const frame = document.createElement('iframe');
      frame.title = this.getAttribute('aria-label') ?? 'Fabric viewer';
      frame.allow = 'fullscreen';
      if (this.getAttribute('loading') === 'lazy') frame.loading = 'lazy';
      frame.src = viewer.href;
      this.frame = frame;
      this.queue = [];
      this.shadowRoot!.append(frame);
    }

    private closeFrame(reason: Error): void {
      for (const [id, p] of this.pending) {
        clearTimeout(p.timer);
        p.reject(reason);
        this.pending.delete(id);
      }
      this.frame?.remove(); // its document, and its WebGL context, go with it
      this.frame = null;
      this.listening = false;
    }

    private request(message: object, whole = false): Promise<unknown> {
      if (!this.frame) return Promise.reject(new Error('The viewer is not on the page.'));
      const id = this.nextId++;
      return new Promise((resolve, reject) => {
        const timer = setTimeout(() => {
          this.pending.delete(id);
          reject(new Error('The viewer did not answer.'));
        }, REQUEST_TIMEOUT_MS);
        this.pending.set(id, { resolve: (reply) => resolve(whole ? reply : (reply as ViewerMessage).stats), reject, timer });
        this.send({ ...message, id });
      });
    }

    private send(message: object): void {
      if (this.listening) this.frame?.contentWindow?.postMessage(message, this.viewerOrigin);
      else this.queue.push(message);
    }

    private receive(event: MessageEvent): void {
      if (!this.frame || event.source !== this.frame.contentWindow || event.origin !== this.viewerOrigin) return;
      const data = event.data as ViewerMessage | null;
      if (!data || typeof data.type !== 'string') return;
      if (!this.listening && (data.type === 'yarnlab:ready' || data.type === 'yarnlab:error')) {
        this.listening = true;
        for (const m of this.queue.splice(0)) this.send(m);
      }
      const pending = data.id === undefined ? undefined : this.pending.get(data.id);
      if (data.type === 'yarnlab:ready') {
        this.lastStats = data.stats ?? null;
        this.dispatchEvent(new CustomEvent('yarnlab:ready', { detail: { stats: data.stats } }));
      } else if (data.type === 'yarnlab:error' && !(pending && 'superseded' in data)) {
        this.dispatchEvent(new CustomEvent('yarnlab:error', { detail: { message: data.message } }));
      }
      if (!pending || data.type === 'yarnlab:loaded') return;
      this.pending.delete(data.id as number);
      clearTimeout(pending.timer);
      if (data.type === 'yarnlab:error') pending.reject(new Error(data.message));
      else pending.resolve(data);
    }
  }

  if (!customElements.get('yarnlab-viewer')) customElements.define('yarnlab-viewer', YarnlabViewerElement);
})();
