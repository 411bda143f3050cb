// Drag and drop anywhere on the page: one file, several files (a .gltf with its .bin and
// images) or a whole folder. Paths are kept relative so the loader can match URIs.

import type { InputFile } from '../gltf/load';

async function readEntry(entry: FileSystemEntry, out: { file: File; path: string }[]): Promise<void> {
  if (entry.isFile) {
    const file = await new Promise<File>((res, rej) => (entry as FileSystemFileEntry).file(res, rej));
    out.push({ file, path: entry.fullPath.replace(/^\//, '') });
  } else if (entry.isDirectory) {
    const reader = (entry as FileSystemDirectoryEntry).createReader();
    // readEntries returns at most ~100 entries per call: keep reading until empty.
    for (;;) {
      const batch = await new Promise<FileSystemEntry[]>((res, rej) => reader.readEntries(res, rej));
      if (!batch.length) break;
      for (const e of batch) await readEntry(e, out);
    }
  }
}

/** Files of a drop, with their relative paths (folders walked). */
export async function filesFromDataTransfer(dt: DataTransfer): Promise<InputFile[]> {
  const collected: { file: File; path: string }[] = [];
  const entries = [...dt.items]
    .filter((i) => i.kind === 'file')
    .map((i) => (typeof i.webkitGetAsEntry === 'function' ? i.webkitGetAsEntry() : null));
  if (entries.length && entries.every((e) => e)) {
    for (const e of entries) await readEntry(e!, collected);
  } else {
    for (const f of dt.files) collected.push({ file: f, path: f.webkitRelativePath || f.name });
  }
  return Promise.all(collected.map(async ({ file, path }) => ({ name: path, bytes: new Uint8Array(await file.arrayBuffer()) })));
}

export function installDropZone(target: HTMLElement, hint: HTMLElement, onFiles: (files: InputFile[]) => void): () => void {
  let depth = 0;
  const hasFiles = (e: DragEvent) => !!e.dataTransfer && [...e.dataTransfer.types].includes('Files');
  const enter = (e: DragEvent) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    depth++;
    hint.hidden = false;
  };
  const over = (e: DragEvent) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    e.dataTransfer!.dropEffect = 'copy';
  };
  const leave = () => {
    depth = Math.max(0, depth - 1);
    if (depth === 0) hint.hidden = true;
  };
  const drop = async (e: DragEvent) => {
    e.preventDefault();
    depth = 0;
    hint.hidden = true;
    if (!e.dataTransfer) return;
    onFiles(await filesFromDataTransfer(e.dataTransfer));
  };
  target.addEventListener('dragenter', enter);
  target.addEventListener('dragover', over);
  target.addEventListener('dragleave', leave);
  target.addEventListener('drop', drop);
  return () => {
    target.removeEventListener('dragenter', enter);
    target.removeEventListener('dragover', over);
    target.removeEventListener('dragleave', leave);
    target.removeEventListener('drop', drop);
  };
}
