/**
 * Reads a pattern image file (PNG or JPEG) in Node and divides it into colour regions. The
 * header is checked against the pattern size limit before any pixel is decoded; every refusal,
 * decoding ones included, is a PatternError (one sentence naming the file), so the CLI catches
 * one class.
 */
import { decodePhotoFile } from './decode-node';
import { readImageHeader } from './image-header';
import { PatternError, checkPatternSize, quantizePattern, type PatternRegions } from './pattern-image';
import { PhotoError } from './photo-error';

export function readPatternFile(bytes: Uint8Array, name: string, options?: { maxColors?: number; tolerance?: number }): PatternRegions {
  let image;
  try {
    const header = readImageHeader(bytes, name);
    checkPatternSize(header.width, header.height, name); // EXIF rotation swaps sides, not their maximum
    image = decodePhotoFile(bytes, name);
  } catch (err) {
    if (err instanceof PhotoError) throw new PatternError(err.message);
    throw err;
  }
  return quantizePattern(image.data, image.width, image.height, name, options);
}
