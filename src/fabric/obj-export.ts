import type { BuiltFabric } from './built-fabric';

/**
 * Wavefront OBJ of a built fabric, one `o` object per built mesh and instance (mm, +z toward the
 * viewer; replicated patches expanded, since OBJ has no instancing), with texture coordinates and
 * normals. Yields text chunks so a 2-million-vertex fabric never becomes one giant string.
 */
export function* objChunks(fabric: BuiltFabric, chunkLines = 20000): Generator<string> {
  yield `# Yarnlab ${fabric.spec.kind} ${fabric.spec.wales}x${fabric.spec.courses}, units: mm\n`;
  let base = 1;
  for (const y of fabric.yarns) for (let copy = 0; copy < (y.instances?.count ?? 1); copy++) {
    const { positions, normals, uvs, indices } = y.mesh;
    const n = positions.length / 3;
    const o = y.instances ? [y.instances.offsets[3 * copy], y.instances.offsets[3 * copy + 1], y.instances.offsets[3 * copy + 2]] : [0, 0, 0];
    yield `o ${y.yarn.id}\n# model ${y.yarn.model}, appearance ${y.yarn.appearance}, colour ${y.yarn.color}\n`;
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
      lines.push(`vt ${fmt(uvs[2 * i])} ${fmt(uvs[2 * i + 1])}`);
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
