/**
 * A pattern image (PNG, JPEG or WebP) → colour regions, in the browser: the header is checked
 * against the pattern size limit before any pixel is decoded (image-header.ts), the pixels come
 * from createImageBitmap drawn on an OffscreenCanvas (a page canvas where there is none), and
 * quantizePattern divides them into regions. Colours are read as stored — no premultiplied
 * alpha, no colour-space conversion — so a region's colour is the designer's. Every refusal is a
 * PatternError, one sentence naming the file. Runs in the pattern worker, or on the page where
 * no worker can be started.
 */
import { readImageHeader } from '../image/image-header';
import { MAX_PATTERN_COLORS, PatternError, checkPatternSize, quantizePattern, type PatternRegions } from '../image/pattern-image';
import { PhotoError } from '../image/photo-error';

/** Pattern files larger than this are refused unread (a 2000 × 2000 PNG of a few colours is far under it; the CLI's limit). */
export const MAX_PATTERN_FILE_BYTES = 64 * 1024 * 1024;

/** Colours a pattern may have in the designer (one yarn per region plus the warp's, as the CLI). */
export const DESIGNER_PATTERN_COLORS = MAX_PATTERN_COLORS;

const FORMAT_NAMES: Record<string, string> = { gif: 'GIF', bmp: 'BMP', tiff: 'TIFF', heic: 'HEIC/AVIF' };

export async function readPatternImage(blob: Blob, name: string, maxColors = DESIGNER_PATTERN_COLORS): Promise<PatternRegions> {
  if (blob.size > MAX_PATTERN_FILE_BYTES) {
    throw new PatternError(`${name} is ${(blob.size / 1024 / 1024).toFixed(0)} MB; pattern images up to ${MAX_PATTERN_FILE_BYTES / 1024 / 1024} MB are read.`);
  }
  const bytes = new Uint8Array(await blob.arrayBuffer());
  let width: number;
  let height: number;
  try {
    const header = readImageHeader(bytes, name);
    if (header.format !== 'png' && header.format !== 'jpeg' && header.format !== 'webp') {
      throw new PatternError(`${name} is a ${FORMAT_NAMES[header.format] ?? header.format} image; use a PNG or JPEG pattern.`);
    }
    ({ width, height } = header);
  } catch (err) {
    if (err instanceof PhotoError) throw new PatternError(err.message);
    throw err;
  }
  checkPatternSize(width, height, name); // EXIF rotation swaps the sides, not their maximum
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(blob, { imageOrientation: 'from-image', premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
  } catch {
    throw new PatternError(`${name} could not be decoded: the image file is truncated or corrupt.`);
  }
  try {
    const w = bitmap.width;
    const h = bitmap.height;
    const canvas = typeof OffscreenCanvas !== 'undefined' ? new OffscreenCanvas(w, h) : Object.assign(document.createElement('canvas'), { width: w, height: h });
    const ctx = canvas.getContext('2d', { willReadFrequently: true }) as OffscreenCanvasRenderingContext2D | CanvasRenderingContext2D | null;
    if (!ctx) throw new PatternError(`${name} could not be decoded: this browser cannot read image pixels here.`);
    ctx.drawImage(bitmap, 0, 0);
    const data = ctx.getImageData(0, 0, w, h).data;
    return quantizePattern(data, w, h, name, { maxColors });
  } finally {
    bitmap.close();
  }
}
