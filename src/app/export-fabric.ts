/**
 * The designer's exports of the fabric on screen (issue 13 item 5), the CLI's formats made in the
 * browser: GLB (glb-export.ts: PBR maps as PNG, replicated tiles by EXT_mesh_gpu_instancing), OBJ,
 * the yarn centerlines with their radius as JSON (`--dump centerlines`) or CSV, and a PNG of the
 * view up to 4096 px wide (tiled where the GPU draws less). Each answers a file, or throws one
 * sentence (a fabric over an export's limit).
 */
import '../fabric/weft-knit/cable-table-data'; // exports build the CPU mesh here, cables included (a chunk loaded on demand)
import { centerlineCsvChunks } from '../fabric/centerline-csv';
import { MAX_DUMP_POINTS, centerlineDumpPoints, dumpCenterlines } from '../fabric/centerline-dump';
import { ExportLimitError, glbBytes, glbVertices } from '../fabric/glb-export';
import type { BuiltFabric } from '../fabric/built-fabric';
import { mtlFiles, objChunks } from '../fabric/obj-export';
import { strToU8, zipSync } from 'fflate';
import { SPEC_LIMITS } from '../fabric/spec-limits';
import { appearanceById } from '../image/appearance-registry';
import { buildFabric, releaseFabric } from '../image/registered-build';
import type { RgbaImage } from '../yarn/appearance';
import type { FabricViewer } from '../render/fabric-viewer';

import type { ExportedFile } from './download';
import { MAX_EXPORT_WIDTH, type ExportFormat } from './export-formats';

const meanColorOf = (id: string) => appearanceById(id).meanColor;

/** PNG bytes of an RGBA image through a 2D canvas (the browser's encoder). */
async function canvasPng(image: RgbaImage): Promise<Uint8Array> {
  const canvas = new OffscreenCanvas(image.width, image.height);
  const ctx = canvas.getContext('2d') as OffscreenCanvasRenderingContext2D;
  ctx.putImageData(new ImageData(new Uint8ClampedArray(image.data), image.width, image.height), 0, 0);
  return new Uint8Array(await (await canvas.convertToBlob({ type: 'image/png' })).arrayBuffer());
}

const glbOptions = { appearanceOf: appearanceById, encodePng: canvasPng };

/**
 * `write` on the fabric's CPU meshes: a GPU-swept fabric (the viewer's default, whose meshes the
 * vertex shader makes) is built again with `mesh.sweep: "cpu"` for the export, then let go.
 */
async function withCpuMeshes<T>(fabric: BuiltFabric, write: (f: BuiltFabric) => T | Promise<T>): Promise<T> {
  if (!fabric.yarns.some((y) => y.gpu)) return write(fabric);
  const meshes = buildFabric(fabric.spec, { sweep: 'cpu' });
  try {
    return await write(meshes);
  } finally {
    releaseFabric(meshes);
  }
}

function checkVertices(fabric: BuiltFabric, vertices: number, what: string): void {
  if (vertices > SPEC_LIMITS.maxVertices) {
    throw new Error(`The fabric has ${vertices.toLocaleString('en-US')} ${what}, over the ${SPEC_LIMITS.maxVertices.toLocaleString('en-US')} this export writes; lower wales or courses.`);
  }
}

export async function exportFabric(format: ExportFormat, fabric: BuiltFabric, viewer: FabricViewer, pngWidth = 2048): Promise<ExportedFile> {
  const { spec } = fabric;
  const base = `yarnlab-${spec.kind}-${spec.wales}x${spec.courses}`;
  switch (format) {
    case 'glb':
      try {
        // (over the limit, glbBytes says so before it reads a vertex)
        const bytes = glbVertices(fabric) > SPEC_LIMITS.maxVertices ? await glbBytes(fabric, glbOptions) : await withCpuMeshes(fabric, (f) => glbBytes(f, glbOptions));
        return { name: `${base}.glb`, blob: new Blob([bytes as Uint8Array<ArrayBuffer>], { type: 'model/gltf-binary' }) };
      } catch (error) {
        if (error instanceof ExportLimitError) throw new Error(`${error.message[0].toUpperCase()}${error.message.slice(1)}`, { cause: error });
        throw error;
      }
    case 'obj': {
      // the OBJ, its material library and textures, in one zip (a page offers one download at a time)
      checkVertices(fabric, fabric.stats.vertices, 'vertices once its instances are expanded');
      const files: Record<string, Uint8Array> = { [`${base}.obj`]: await withCpuMeshes(fabric, (f) => strToU8([...objChunks(f, 20000, `${base}.mtl`)].join(''))) };
      for (const f of mtlFiles(fabric, base, appearanceById)) files[f.name] = 'text' in f ? strToU8(f.text) : await canvasPng(f.image);
      return { name: `${base}.obj.zip`, blob: new Blob([zipSync(files, { level: 6 }) as Uint8Array<ArrayBuffer>], { type: 'application/zip' }) };
    }
    case 'centerlines-json':
    case 'centerlines-csv': {
      const points = centerlineDumpPoints(fabric);
      if (points > MAX_DUMP_POINTS) throw new Error(`The fabric has up to ${points.toLocaleString('en-US')} centerline points, over the ${MAX_DUMP_POINTS.toLocaleString('en-US')} an export writes; lower wales, courses or samples per loop.`);
      if (format === 'centerlines-csv') return { name: `${base}-centerlines.csv`, blob: new Blob([...centerlineCsvChunks(fabric, meanColorOf)], { type: 'text/csv' }) };
      return { name: `${base}-centerlines.json`, blob: new Blob([JSON.stringify(dumpCenterlines(fabric, meanColorOf))], { type: 'application/json' }) };
    }
    case 'png': {
      if (!Number.isInteger(pngWidth) || pngWidth < 16 || pngWidth > MAX_EXPORT_WIDTH) throw new Error(`The image width must be a whole number of pixels, 16–${MAX_EXPORT_WIDTH}, got ${pngWidth}.`);
      const { dataUrl } = viewer.snapshot(pngWidth);
      return { name: `${base}-${spec.render.view}.png`, blob: dataUrlBlob(dataUrl) };
    }
  }
}

/** The bytes of a base64 data URL (no fetch: a page's connect-src may refuse data:). */
function dataUrlBlob(dataUrl: string): Blob {
  const [head, body] = dataUrl.split(',', 2);
  const binary = atob(body);
  return new Blob([Uint8Array.from(binary, (c) => c.charCodeAt(0))], { type: /^data:([^;,]+)/.exec(head)?.[1] ?? 'application/octet-stream' });
}
