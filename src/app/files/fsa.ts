// The few File System Access API members used here (Chromium has them; TypeScript's DOM library
// does not declare the pickers), so tests can stand in fakes.

export interface WritableLike {
  write(data: Uint8Array | Blob | string): Promise<void>;
  close(): Promise<void>;
  abort?(): Promise<void>;
}

/** A file handle from `showOpenFilePicker` / `showSaveFilePicker`. */
export interface FileHandle {
  kind: 'file';
  name: string;
  getFile(): Promise<File>;
  createWritable(): Promise<WritableLike>;
  queryPermission?(descriptor: { mode: 'read' | 'readwrite' }): Promise<PermissionState>;
  requestPermission?(descriptor: { mode: 'read' | 'readwrite' }): Promise<PermissionState>;
}

interface PickerType {
  description: string;
  accept: Record<string, string[]>;
}

interface PickerWindow {
  showOpenFilePicker?(options: { types?: PickerType[]; multiple?: boolean; id?: string; excludeAcceptAllOption?: boolean }): Promise<FileHandle[]>;
  showSaveFilePicker?(options: { types?: PickerType[]; suggestedName?: string; id?: string }): Promise<FileHandle>;
}

export const ADL_PICKER_TYPES: PickerType[] = [
  { description: 'ADL files', accept: { 'text/plain': ['.properties', '.adl', '.txt'] } },
];

const picker = (): PickerWindow => window as unknown as PickerWindow;

export function canOpenFile(): boolean {
  return typeof picker().showOpenFilePicker === 'function';
}

export function canSaveFile(): boolean {
  return typeof picker().showSaveFilePicker === 'function';
}

/** True when the artist cancelled a picker (not a failure worth a message). */
export function isAbort(e: unknown): boolean {
  return !!e && typeof e === 'object' && (e as { name?: unknown }).name === 'AbortError';
}

/** Asks for one ADL file; null when cancelled. Throws on other failures. */
export async function pickAdlFile(): Promise<FileHandle | null> {
  try {
    const [handle] = await picker().showOpenFilePicker!({ types: ADL_PICKER_TYPES, multiple: false, id: 'adl-studio' });
    return handle ?? null;
  } catch (e) {
    if (isAbort(e)) return null;
    throw e;
  }
}

/** Asks where to save; null when cancelled. Throws on other failures. */
export async function pickSaveFile(suggestedName: string): Promise<FileHandle | null> {
  try {
    return await picker().showSaveFilePicker!({ types: ADL_PICKER_TYPES, suggestedName, id: 'adl-studio' });
  } catch (e) {
    if (isAbort(e)) return null;
    throw e;
  }
}

/** Writes bytes over the handle's file, asking for write permission first when the browser wants it. */
export async function writeHandle(handle: FileHandle, bytes: Uint8Array): Promise<void> {
  if (handle.queryPermission && (await handle.queryPermission({ mode: 'readwrite' })) !== 'granted') {
    const granted = handle.requestPermission ? await handle.requestPermission({ mode: 'readwrite' }) : 'denied';
    if (granted !== 'granted') throw new Error('permission to write the file was not given');
  }
  // The browser writes to a copy and swaps it in on close(): a failed write leaves the file as it was.
  const w = await handle.createWritable();
  try {
    await w.write(bytes);
  } catch (e) {
    await w.abort?.().catch(() => undefined);
    throw e;
  }
  await w.close();
}

/** A short reason for a failure, for messages. */
export function reason(e: unknown): string {
  if (e instanceof Error && e.message) return e.message;
  if (e && typeof e === 'object' && 'name' in e) return String((e as { name: unknown }).name);
  return String(e);
}
