import type { BuiltFabric } from './built-fabric';
import { centerlineChains } from './centerline-dump';

export const CENTERLINE_CSV_HEADER = 'yarn,id,role,color,point,x,y,z,radius';

/**
 * The centerline dump as CSV for FEM/CFD tools, one row per point: `yarn` is the dump entry's
 * index, `point` the index along it, x y z in mm, `radius` the yarn's core radius (mm). Same
 * points and order as `--dump centerlines`. Yields text chunks of about `chunkChars` so a huge
 * fabric never becomes one string (a yarn's points are made as they are written). No quoting: ids are letters, digits, "-" and "_" (spec.ts),
 * roles are words and colours "#rrggbb".
 */
export function* centerlineCsvChunks(
  fabric: BuiltFabric,
  meanColorOf: (appearanceId: string) => [number, number, number],
  chunkChars = 1 << 20,
): Generator<string> {
  let buffer = CENTERLINE_CSV_HEADER + '\n';
  let index = 0;
  for (const chain of centerlineChains(fabric, meanColorOf)) {
    const entry = chain.head;
    const head = `${index},${entry.id},${entry.role},${entry.color},`;
    const tail = `,${entry.radius}\n`;
    let i = 0;
    for (const [x, y, z] of chain.points()) {
      buffer += `${head}${i++},${x},${y},${z}${tail}`;
      // checked per point: one course of a wide fabric alone can be megabytes
      if (buffer.length >= chunkChars) {
        yield buffer;
        buffer = '';
      }
    }
    index++;
  }
  yield buffer;
}
