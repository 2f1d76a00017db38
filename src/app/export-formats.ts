/** The designer's export formats (export-fabric.ts makes them; it loads only when one is asked for). */
export type ExportFormat = 'glb' | 'obj' | 'centerlines-json' | 'centerlines-csv' | 'png';

export const EXPORT_FORMATS: ReadonlyArray<{ format: ExportFormat; label: string }> = [
  { format: 'png', label: 'Image (PNG)' },
  { format: 'glb', label: '3D model (GLB)' },
  { format: 'obj', label: '3D model (OBJ)' },
  { format: 'centerlines-json', label: 'Yarn centerlines (JSON)' },
  { format: 'centerlines-csv', label: 'Yarn centerlines (CSV)' },
];

/** The widest PNG the designer writes. */
export const MAX_EXPORT_WIDTH = 4096;
