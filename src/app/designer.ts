/**
 * index.html: the designer page — side panel + canvas. Control changes rebuild live while
 * dragging, coalesced to at most one rebuild per animation frame.
 */
import { BUILTIN_YARNS } from '../image/procedural-yarn';
import type { FabricSpec, FabricStats } from '../fabric/spec-types';
import { boot } from './boot';
import { Panel } from './panel';
import { urlForSpec } from './url-spec';

const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const panelRoot = document.getElementById('controls') as HTMLElement;
const statsEl = document.getElementById('stats');

let fromPanel = false;
let urlTimer = 0;

function showStats(stats: FabricStats | null): void {
  if (!statsEl || !stats) return;
  statsEl.textContent = `${stats.loops.toLocaleString('en-US')} loops · ${stats.vertices.toLocaleString('en-US')} vertices · ${stats.triangles.toLocaleString('en-US')} triangles · built in ${stats.buildMs} ms`;
}

const { controller, viewer } = boot(canvas, {
  onSpec(spec) {
    if (!fromPanel) panel.reflect(spec);
    showStats(controller.stats());
    // keep the address bar shareable, but not on every frame of a drag.
    clearTimeout(urlTimer);
    urlTimer = window.setTimeout(() => history.replaceState(null, '', urlForSpec(spec)), 400);
  },
});

let pending: FabricSpec | null = null;
let scheduled = 0;
const appearances = Object.entries(BUILTIN_YARNS).map(([id, y]) => ({ id, label: y.label }));
const panel = new Panel(panelRoot, appearances, (spec) => {
  pending = spec;
  if (scheduled) return;
  scheduled = requestAnimationFrame(() => {
    scheduled = 0;
    const next = pending;
    pending = null;
    if (!next) return;
    fromPanel = true;
    try {
      controller.applyLive(next);
    } finally {
      fromPanel = false;
    }
  });
});

document.getElementById('reset-view')?.addEventListener('click', () => {
  const spec = controller.current;
  if (spec) {
    viewer.setRenderSpec(spec.render);
  }
});
document.getElementById('copy-link')?.addEventListener('click', () => {
  const spec = controller.current;
  if (spec) void navigator.clipboard?.writeText(urlForSpec(spec));
});
