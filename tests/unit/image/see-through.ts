import type { YarnPhotoResult } from '../../../src/image/analyze-yarn-photo';

/** Texels of a result's tile within 0.9 of the core's half width (about its middle row) that are not opaque (alpha < 250). */
export function seeThroughInCore(r: YarnPhotoResult): { texels: number; rows: number } {
  const { width, height, data } = r.tile;
  const radius = (r.report.coreRatio * height) / 2;
  let texels = 0;
  let rows = 0;
  for (let y = Math.ceil(height / 2 - 0.9 * radius); y <= Math.floor(height / 2 + 0.9 * radius); y++, rows++) for (let x = 0; x < width; x++) if (data[(y * width + x) * 4 + 3] < 250) texels++;
  return { texels, rows };
}
