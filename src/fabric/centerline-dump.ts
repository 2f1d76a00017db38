import type { BuiltFabric, YarnRole } from './built-fabric';

/** `--dump centerlines` (DESIGN.md "CLI"): every yarn piece of the whole fabric, mm. */
export interface CenterlineDump {
  yarns: Array<{ id: string; role: YarnRole; color: string; radius: number; points: Array<[number, number, number]> }>;
}

/**
 * One entry per continuous yarn piece (a course of a weft knit), in fabric order. `color` is the
 * yarn's effective colour: the appearance's mean colour times the spec's tint, as sRGB hex.
 */
export function dumpCenterlines(fabric: BuiltFabric, meanColorOf: (appearanceId: string) => [number, number, number]): CenterlineDump {
  const entries: Array<{ order: number; entry: CenterlineDump['yarns'][number] }> = [];
  const n = fabric.spec.yarns.length;
  fabric.yarns.forEach((y) => {
    const si = fabric.spec.yarns.indexOf(y.yarn);
    const color = tintedHex(meanColorOf(y.yarn.appearance), y.yarn.color);
    y.centerlines.forEach((line, k) => {
      const points: Array<[number, number, number]> = [];
      for (let i = 0; i < line.length; i += 3) points.push([round(line[i]), round(line[i + 1]), round(line[i + 2])]);
      // weft knit: spec yarn si takes courses si, si + n, si + 2n, …
      entries.push({ order: si + k * n, entry: { id: y.yarn.id, role: y.role, color, radius: y.radius, points } });
    });
  });
  entries.sort((a, b) => a.order - b.order);
  return { yarns: entries.map((e) => e.entry) };
}

function round(x: number): number {
  return Math.round(x * 1e4) / 1e4;
}

/** A linear mean colour (0..1) times an sRGB "#rrggbb" tint, as sRGB "#rrggbb". */
export function tintedHex(meanLinear: [number, number, number], tint: string): string {
  const t = [1, 3, 5].map((i) => srgbToLinear(parseInt(tint.slice(i, i + 2), 16) / 255));
  return '#' + meanLinear.map((m, i) => Math.round(linearToSrgb(Math.min(1, Math.max(0, m * t[i]))) * 255).toString(16).padStart(2, '0')).join('');
}

function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

function linearToSrgb(c: number): number {
  return c <= 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055;
}
