import type { RgbaImage, YarnAppearance } from '../yarn/appearance';
import type { BuiltFabric } from './built-fabric';

/**
 * Wavefront OBJ of a built fabric, one `o` object per built mesh and instance (mm, +z toward the
 * viewer; replicated patches expanded, since OBJ has no instancing), with texture coordinates
 * (v up, as OBJ reads them: 1 − the renderer's v) and normals; with `mtl`, a `mtllib` line and each
 * object's material (`usemtl <yarn id>`, see mtlFiles). Yields text chunks so a 2-million-vertex
 * fabric never becomes one giant string.
 */
export function* objChunks(fabric: BuiltFabric, chunkLines = 20000, mtl?: string): Generator<string> {
  yield `# Yarnlab ${fabric.spec.kind} ${fabric.spec.wales}x${fabric.spec.courses}, units: mm\n${mtl ? `mtllib ${mtl}\n` : ''}`;
  let base = 1;
  for (const y of fabric.yarns) for (let copy = 0; copy < (y.instances?.count ?? 1); copy++) {
    const { positions, normals, uvs, indices } = y.mesh;
    const n = positions.length / 3;
    const o = y.instances ? [y.instances.offsets[3 * copy], y.instances.offsets[3 * copy + 1], y.instances.offsets[3 * copy + 2]] : [0, 0, 0];
    yield `o ${y.yarn.id}\n# model ${y.yarn.model}, appearance ${y.yarn.appearance}, colour ${y.yarn.color}\n${mtl ? `usemtl ${y.yarn.id}\n` : ''}`;
    let lines: string[] = [];
    const flush = function* (): Generator<string> {
      if (lines.length > 0) {
        yield lines.join('\n') + '\n';
        lines = [];
      }
    };
    for (let i = 0; i < n; i++) {
      lines.push(`v ${fmt(positions[3 * i] + o[0])} ${fmt(positions[3 * i + 1] + o[1])} ${fmt(positions[3 * i + 2] + o[2])}`);
      if (lines.length >= chunkLines) yield* flush();
    }
    for (let i = 0; i < n; i++) {
      lines.push(`vt ${fmt(uvs[2 * i])} ${fmt(1 - uvs[2 * i + 1])}`);
      if (lines.length >= chunkLines) yield* flush();
    }
    for (let i = 0; i < n; i++) {
      lines.push(`vn ${fmt(normals[3 * i])} ${fmt(normals[3 * i + 1])} ${fmt(normals[3 * i + 2])}`);
      if (lines.length >= chunkLines) yield* flush();
    }
    for (let t = 0; t < indices.length; t += 3) {
      const a = indices[t] + base;
      const b = indices[t + 1] + base;
      const c = indices[t + 2] + base;
      lines.push(`f ${a}/${a}/${a} ${b}/${b}/${b} ${c}/${c}/${c}`);
      if (lines.length >= chunkLines) yield* flush();
    }
    yield* flush();
    base += n;
  }
}

function fmt(x: number): string {
  return Number.isInteger(x) ? String(x) : x.toFixed(5).replace(/0+$/, '').replace(/\.$/, '');
}

/** A file of an OBJ export beside the .obj: its MTL (text) or a texture (an image to encode as PNG). */
export type ObjSideFile = { name: string; text: string } | { name: string; image: RgbaImage };

/**
 * The material library of objChunks(…, mtl) and its textures, named after `base` (the .obj's
 * name without extension): one material per spec yarn (the yarn's colour as Kd, the
 * appearance's albedo as map_Kd, opacity as map_d, the normal map as map_Bump and norm,
 * roughness as map_Pr, as Blender's OBJ importer reads them), one set of textures per appearance.
 */
export function mtlFiles(fabric: BuiltFabric, base: string, appearanceOf: (id: string) => YarnAppearance): ObjSideFile[] {
  const files: ObjSideFile[] = [];
  const written = new Set<string>();
  const lines = ['# Yarnlab materials (one per yarn)'];
  const done = new Set<string>();
  for (const { yarn } of fabric.yarns) {
    if (done.has(yarn.id)) continue;
    done.add(yarn.id);
    const a = appearanceOf(yarn.appearance);
    const tag = `${base}-${a.id.replace(/[^A-Za-z0-9_.-]/g, '-')}`;
    const tex = (map: 'albedo' | 'opacity' | 'normal' | 'roughness'): string => {
      const name = `${tag}-${map}.png`;
      if (!written.has(name)) {
        written.add(name);
        files.push({ name, image: a.maps[map] });
      }
      return name;
    };
    const rgb = [1, 3, 5].map((i) => fmt(parseInt(yarn.color.slice(i, i + 2), 16) / 255)).join(' ');
    lines.push('', `newmtl ${yarn.id}`, `Kd ${rgb}`, 'Ks 0 0 0', 'Pm 0', 'd 1', 'illum 1', `map_Kd ${tex('albedo')}`, `map_d ${tex('opacity')}`, `map_Bump ${tex('normal')}`, `norm ${tex('normal')}`, `map_Pr ${tex('roughness')}`);
  }
  files.unshift({ name: `${base}.mtl`, text: lines.join('\n') + '\n' });
  return files;
}
