/**
 * The key light's shadow map (lights.ts): its resolution follows the fabric's size in mm and, where
 * the fabric covers few pixels on screen, its scale there (two texels a pixel), within the bounds.
 */
import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { LIGHTING_DEFAULTS, applyLighting, createLightRig, shadowMapSizeFor } from '../../../src/render/lights';

const front = { right: new Vector3(1, 0, 0), up: new Vector3(0, 1, 0), back: new Vector3(0, 0, 1) };
const bounds = (mm: number) => ({ min: [0, 0, -1] as [number, number, number], max: [mm, mm, 1] as [number, number, number] });

describe('shadowMapSizeFor', () => {
  it('gives 32 texels a mm, as a power of two, when the screen shows at least half of them', () => {
    expect(shadowMapSizeFor(40)).toBe(2048); // 1280 texels wanted
    expect(shadowMapSizeFor(40, 16)).toBe(2048);
    expect(shadowMapSizeFor(20, 100)).toBe(1024); // 640
  });

  it('gives two texels a screen pixel where the fabric covers fewer pixels than that', () => {
    expect(shadowMapSizeFor(60, 6)).toBe(1024); // 720 texels: a 60 mm fabric 360 pixels tall
    expect(shadowMapSizeFor(60, 3)).toBe(512);
    expect(shadowMapSizeFor(60, 12)).toBe(2048); // 1440
  });

  it('stays within its bounds', () => {
    expect(shadowMapSizeFor(1000)).toBe(LIGHTING_DEFAULTS.shadowMapMax);
    expect(shadowMapSizeFor(2, 1)).toBe(LIGHTING_DEFAULTS.shadowMapMin);
    expect(shadowMapSizeFor(60, 0)).toBe(LIGHTING_DEFAULTS.shadowMapMin);
  });
});

describe('applyLighting', () => {
  it('sizes the VSM map for the screen scale it is given, and keeps the penumbra in mm', () => {
    const sharp = createLightRig();
    applyLighting(sharp, 'vsm', bounds(50), front);
    const coarse = createLightRig();
    applyLighting(coarse, 'vsm', bounds(50), front, null, 4);
    expect(sharp.key.shadow.mapSize.x).toBe(2048);
    expect(coarse.key.shadow.mapSize.x).toBe(512);
    expect(coarse.shadowExtentMm).toBeCloseTo(sharp.shadowExtentMm, 9);
    expect(coarse.shadowExtentMm).toBeGreaterThan(50);
    // the blur radius is the penumbra in texels of each map (at least 1.5 texels)
    const texelsPerMm = (rig: typeof sharp) => rig.key.shadow.mapSize.x / rig.shadowExtentMm;
    expect(sharp.key.shadow.radius).toBeCloseTo(LIGHTING_DEFAULTS.shadowPenumbraMm * texelsPerMm(sharp), 9);
    expect(coarse.key.shadow.radius).toBe(1.5);
    // textures the shadow pass reads are read at the full-detail map's mip level: two levels finer for a map a quarter as fine
    expect(sharp.shadowTextureLodBias).toBe(0);
    expect(coarse.shadowTextureLodBias).toBe(-2);
    applyLighting(coarse, 'vsm', bounds(50), front, null, 8);
    expect([coarse.key.shadow.mapSize.x, coarse.shadowTextureLodBias]).toEqual([1024, -1]);
  });

  it('says no shadow extent where the preset casts no shadow', () => {
    const rig = createLightRig();
    applyLighting(rig, 'vsm', bounds(50), front);
    applyLighting(rig, 'directional', bounds(50), front);
    expect(rig.shadowExtentMm).toBe(0);
    expect(rig.shadowTextureLodBias).toBe(0);
    expect(rig.key.castShadow).toBe(false);
  });
});
