/**
 * Photo decoding in Node (the CLI, tests, bench): PNG with pngjs (every bit depth and colour
 * type → RGBA8), JPEG with jpeg-js (EXIF orientation applied, memory capped; CMYK and YCCK
 * JPEGs with Adobe's APP14 marker are converted to RGB by the naive ink formula, there being
 * no colour management here — close to what an editor shows without a profile). The header is
 * read first (image-header.ts) so a huge declared size is refused before pixels are decoded.
 * The browser decodes with createImageBitmap instead; this file is Node-only.
 */
import { decode as decodeJpeg } from 'jpeg-js';
import { PNG } from 'pngjs';
import type { RgbaImage } from '../yarn/appearance';
import { applyExifOrientation } from './exif-orientation';
import { MAX_PHOTO_PIXELS, readImageHeader } from './image-header';
import { PhotoError } from './photo-error';

/** jpeg-js working memory cap: a 50 MP photo needs ~200 MB RGBA + ~150 MB of component planes. */
const JPEG_MAX_MEMORY_MB = 1024;

/** Decodes a PNG or JPEG file's bytes into RGBA8; throws PhotoError (one sentence naming `name`). */
export function decodePhotoFile(bytes: Uint8Array, name: string, maxPixels = MAX_PHOTO_PIXELS): RgbaImage {
  const header = readImageHeader(bytes, name, maxPixels);
  switch (header.format) {
    case 'png':
      return decodePng(bytes, name);
    case 'jpeg': {
      if (header.components === 4 && header.adobeTransform !== 0 && header.adobeTransform !== 2) {
        // CMYK/YCCK with Adobe's APP14 marker (Photoshop, ImageMagick) converts; without it the
        // ink convention (inverted or not) is unknown and the colours would be guessed
        throw new PhotoError(`${name} is a CMYK JPEG without Adobe's colour marker, so its colours cannot be converted reliably; save it as an RGB (sRGB) JPEG or PNG.`);
      }
      if (header.components !== 1 && header.components !== 3 && header.components !== 4) {
        throw new PhotoError(`${name} is a JPEG with ${header.components} colour components; save it as an RGB JPEG or PNG.`);
      }
      if (header.sofMarker !== undefined && header.sofMarker >= 0xc9) {
        throw new PhotoError(`${name} is an arithmetic-coded JPEG, which is not supported; save it as an ordinary JPEG or PNG.`);
      }
      if (header.bitDepth !== 8) {
        throw new PhotoError(`${name} is a ${header.bitDepth}-bit JPEG; only 8-bit JPEGs are supported.`);
      }
      return applyExifOrientation(decodeJpegBytes(bytes, name), header.orientation);
    }
    case 'webp':
      throw new PhotoError(`${name} is a WebP image, which only the browser version decodes; convert it to PNG or JPEG for the command line.`);
    default:
      throw new PhotoError(`${name} is a ${header.format.toUpperCase()} file; use a PNG or JPEG photo.`);
  }
}

function decodePng(bytes: Uint8Array, name: string): RgbaImage {
  let png: PNG;
  try {
    // pngjs expands palette, gray and gray+alpha to RGBA and rescales 16-bit samples to 8 bits
    png = PNG.sync.read(Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength));
  } catch (err) {
    throw new PhotoError(`${name} is a truncated or corrupt PNG (${oneLine(err)}).`);
  }
  const n = png.width * png.height * 4;
  if (png.data.length < n) throw new PhotoError(`${name} is a truncated PNG (pixel data ends early).`);
  return { width: png.width, height: png.height, data: new Uint8ClampedArray(png.data.buffer.slice(png.data.byteOffset, png.data.byteOffset + n)) };
}

function decodeJpegBytes(bytes: Uint8Array, name: string): RgbaImage {
  if (!hasEndOfImage(bytes)) throw new PhotoError(`${name} is a truncated JPEG (the end-of-image marker is missing).`);
  let raw: { width: number; height: number; data: Uint8Array };
  try {
    raw = decodeJpeg(bytes, {
      useTArray: true,
      formatAsRGBA: true,
      tolerantDecoding: false,
      maxResolutionInMP: MAX_PHOTO_PIXELS / 1e6,
      maxMemoryUsageInMB: JPEG_MAX_MEMORY_MB,
    });
  } catch (err) {
    throw new PhotoError(`${name} is a corrupt JPEG (${oneLine(err)}).`);
  }
  return { width: raw.width, height: raw.height, data: new Uint8ClampedArray(raw.data.buffer, raw.data.byteOffset, raw.width * raw.height * 4) };
}

/** EOI (FF D9) within the last bytes: cameras and editors may append a little padding after it. */
function hasEndOfImage(b: Uint8Array): boolean {
  for (let i = b.length - 2; i >= Math.max(2, b.length - 4096); i--) if (b[i] === 0xff && b[i + 1] === 0xd9) return true;
  return false;
}

function oneLine(err: unknown): string {
  const m = err instanceof Error ? err.message : String(err);
  return m.split('\n')[0].replace(/\.$/, '').slice(0, 120);
}
