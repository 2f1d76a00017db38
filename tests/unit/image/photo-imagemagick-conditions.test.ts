/**
 * Issue 11, item 6: the real-world conditions drawn by an independent method — ImageMagick 6
 * vector primitives (tests/fixtures/photos/make-imagemagick-conditions.py), not the generator the
 * pipeline was tuned on: a yarn filling the frame, a second yarn touching it, a finger beside it, a
 * 3-strand rope and a braid with near-black grooves, uneven light and vignetting, defocus, camera
 * shake, heavy noise with strong JPEG compression, and a 12 MP phone JPEG stored sideways with an
 * EXIF orientation. Truth by construction in im-conditions.json. Limits as the issue sets them:
 * core within ±8 %, period within ±5 %; ±10 % both where the yarn fills the frame.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { analyzeYarnPhoto } from '../../../src/image/analyze-yarn-photo';
import { decodePhotoFile } from '../../../src/image/decode-node';
import { seeThroughInCore } from './see-through';

const DIR = join(import.meta.dirname, '../../fixtures/photos');
interface Truth {
  coreDiameterPx: number;
  periodPx: number;
  angleDeg: number;
  fillsFrame?: boolean;
  grooves?: boolean;
  exifOrientation?: number;
}
const TRUTH = JSON.parse(readFileSync(join(DIR, 'im-conditions.json'), 'utf8')) as Record<string, Truth>;

describe('photos drawn with ImageMagick, one real-world condition each', () => {
  it.each(Object.entries(TRUTH))('%s', (name, t) => {
    const image = decodePhotoFile(new Uint8Array(readFileSync(join(DIR, name))), name);
    if (t.exifOrientation === 6) expect([image.width, image.height], 'stored 3000 × 4000, viewed 4000 × 3000').toEqual([4000, 3000]);
    const r = analyzeYarnPhoto(image, { name });
    const limit = t.fillsFrame ? 0.1 : 0.08;
    const periodLimit = t.fillsFrame ? 0.1 : 0.05;
    expect(Math.abs(r.report.coreDiameterPx / t.coreDiameterPx - 1), `core ${r.report.coreDiameterPx.toFixed(1)} px, truth ${t.coreDiameterPx}`).toBeLessThanOrEqual(limit);
    expect(Math.abs(r.report.periodPx / t.periodPx - 1), `period ${r.report.periodPx.toFixed(1)} px, truth ${t.periodPx}`).toBeLessThanOrEqual(periodLimit);
    expect(Math.abs(r.report.angleDeg - t.angleDeg), `angle ${r.report.angleDeg}`).toBeLessThanOrEqual(1);
    expect(r.report.quality.verdict, r.report.quality.reasons.join(' ')).not.toBe('poor');
    if (t.grooves) expect(seeThroughInCore(r).texels, 'see-through texels inside the core').toBe(0);
  });
});
