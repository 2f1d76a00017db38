import { PNG } from 'pngjs';
import type { RgbaImage } from '../yarn/appearance';

/** An RGBA image as PNG bytes (8-bit RGBA), for `yarnlab maps` and the textures of a GLB export. */
export function encodePng(img: RgbaImage): Buffer {
  const png = new PNG({ width: img.width, height: img.height });
  png.data = Buffer.from(img.data.buffer, img.data.byteOffset, img.data.byteLength);
  return PNG.sync.write(png, { colorType: 6 });
}
