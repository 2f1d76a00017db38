/** A file the page made (an export, a project), and offering it to the user as a download. */
export interface ExportedFile {
  name: string;
  blob: Blob;
}

export function download(file: ExportedFile): void {
  const url = URL.createObjectURL(file.blob);
  const a = Object.assign(document.createElement('a'), { href: url, download: file.name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}
