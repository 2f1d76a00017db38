/**
 * The embed's "Reset view" button over the canvas (the designer has one in its panel): shown once
 * the user has turned, panned or zoomed the camera, it puts the fitted view back, as a double
 * click on the canvas does. While it shows, a resize keeps the user's camera (FabricViewer.fitToSize).
 */
import type { FabricViewer } from '../render/fabric-viewer';

export function installViewReset(viewer: FabricViewer, canvas: HTMLCanvasElement): HTMLButtonElement {
  const button = document.createElement('button');
  Object.assign(button, { type: 'button', id: 'view-reset', textContent: 'Reset view', title: 'Frame the whole fabric again (or double-click it)', hidden: true });
  button.addEventListener('click', () => viewer.resetView());
  canvas.after(button);
  viewer.onCameraMoved = (moved) => {
    button.hidden = !moved;
  };
  return button;
}
