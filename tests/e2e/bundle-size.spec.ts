/**
 * The embed's download budget (issue 13 item 8): the JavaScript embed.html loads before its first
 * frame stays within 250 KB gzipped, and the <yarnlab-viewer> script is one small file. Measured on
 * the build the browser tests run against (npm run test:e2e builds dist/ first), as `npm run bench` reports it.
 */
import { join } from 'node:path';
import { expect, test } from '@playwright/test';
import { EMBED_GZIP_LIMIT, measureEntry } from '../../bench/bundle-size';
import { QUIET_START, currentSpec, loadSpec, openPage } from './page-helpers';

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

// The cross tables (~27 KB gzipped) are one of those later loads: fetched the first time a spec
// has a cable cross, before it is built, and never for a fabric without one.
const jersey = { version: 1, kind: 'weft-knit', wales: 8, courses: 6, render: { lighting: 'none' } };

test('the embed fetches the cable tables only for a chart with a cross, once', async ({ page }) => {
  const fetched: string[] = [];
  page.on('request', (r) => {
    if (r.url().includes('cable-table-data')) fetched.push(r.url());
  });
  await openPage(page, `/embed.html${QUIET_START}`);
  expect((await loadSpec(page, jersey)).error).toBeNull();
  expect(fetched, 'no cable tables for jersey').toEqual([]);
  const cable = { ...jersey, wales: 12, courses: 10, chart: { preset: 'cable-6' } };
  const online = await loadSpec(page, cable);
  expect(online.error).toBeNull();
  expect(online.stats?.loops).toBe(120);
  expect(fetched).toHaveLength(1);
});

test('offline, a cable spec says its crosses could not be loaded and the fabric shown stays', async ({ page }) => {
  await page.route('**/cable-table-data-*.js', (route) => route.abort('internetdisconnected'));
  await openPage(page, `/embed.html${QUIET_START}`);
  expect((await loadSpec(page, jersey)).error).toBeNull();
  const offline = await loadSpec(page, { ...jersey, chart: { preset: 'cable-6' }, wales: 12 });
  expect(offline.error).toMatch(/^The cable crossings' shapes could not be loaded \(.+\); check the connection and reload the page\.$/);
  expect((await currentSpec(page)).wales, 'the jersey is still shown').toBe(8);
  await expect(page.locator('html')).toHaveAttribute('data-state', 'error');
});
