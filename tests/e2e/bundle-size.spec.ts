/**
 * The embed's download budget (issue 13 item 8): the JavaScript embed.html loads before its first
 * frame stays within 250 KB gzipped, and the <yarnlab-viewer> script is one small file. Measured on
 * the build the browser tests run against (npm run test:e2e builds dist/ first), as `npm run bench` reports it.
 */
import { join } from 'node:path';
import { expect, test } from '@playwright/test';
import { EMBED_GZIP_LIMIT, measureEntry } from '../../bench/bundle-size';

const DIST = join(import.meta.dirname, '..', '..', 'dist');

test('embed.html loads at most 250 KB of gzipped JavaScript before its first frame; the element script is one file of a few KB', () => {
  const embed = measureEntry(DIST, 'embed.html');
  expect(embed.files.length).toBeGreaterThan(0);
  expect(embed.jsGzipBytes, `embed.html: ${embed.files.join(', ')}`).toBeLessThanOrEqual(EMBED_GZIP_LIMIT);
  const element = measureEntry(DIST, 'yarnlab-viewer.js');
  expect(element.files).toEqual(['yarnlab-viewer.js']);
  expect(element.jsGzipBytes).toBeLessThan(5000);
  // the measure sees the whole page: the designer loads more than the embed
  expect(measureEntry(DIST, 'index.html').jsGzipBytes).toBeGreaterThan(embed.jsGzipBytes);
});
