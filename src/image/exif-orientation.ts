/**
 * Applies an EXIF orientation (1–8, read from the JPEG APP1 segment by image-header.ts) to
 * decoded pixels, so a phone photo taken in portrait is analysed the way it is seen. The
 * browser's createImageBitmap does this itself; decoders in Node (jpeg-js) do not.
 */
import type { RgbaImage } from '../yarn/appearance';

/**
 * The image as displayed. Orientation o maps a displayed pixel (x, y) to a stored pixel:
 * 2 mirror, 3 rotate 180°, 4 flip, 5 transpose, 6 rotate 90° clockwise to display, 7 transverse,
 * 8 rotate 90° counter-clockwise to display (TIFF/EXIF 2.3 tag 0x0112).
 */
export function applyExifOrientation(img: RgbaImage, orientation: number): RgbaImage {
  if (!(orientation >= 2 && orientation <= 8)) return img;
  const { width: sw, height: sh, data: src } = img;
  const swap = orientation >= 5;
  const dw = swap ? sh : sw;
  const dh = swap ? sw : sh;
  const out = new Uint8ClampedArray(dw * dh * 4);
  const aligned = src.byteOffset % 4 === 0 ? src : src.slice();
  const s32 = new Uint32Array(aligned.buffer, aligned.byteOffset, sw * sh);
  const d32 = new Uint32Array(out.buffer, 0, dw * dh);
  for (let y = 0; y < dh; y++) {
    for (let x = 0; x < dw; x++) {
      let sx: number;
      let sy: number;
      switch (orientation) {
        case 2: sx = sw - 1 - x; sy = y; break;
        case 3: sx = sw - 1 - x; sy = sh - 1 - y; break;
        case 4: sx = x; sy = sh - 1 - y; break;
        case 5: sx = y; sy = x; break;
        case 6: sx = y; sy = sh - 1 - x; break;
        case 7: sx = sw - 1 - y; sy = sh - 1 - x; break;
        default: sx = sw - 1 - y; sy = x; break; // 8
      }
      d32[y * dw + x] = s32[sy * sw + sx];
    }
  }
  return { width: dw, height: dh, data: out };
}
