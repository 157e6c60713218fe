// The document's identity and the held images live in the editor state, and the asset set the
// studio reads follows them in the same transaction (src/app/files/document-state.ts).
import { EditorState } from '@codemirror/state';
import { describe, expect, it } from 'vitest';
import { assetsField } from '../src/editor/index.ts';
import { emptyHeld } from '../src/app/files/assets.ts';
import { documentState, heldOf, identityOf, setHeld, setIdentity } from '../src/app/files/document-state.ts';

const image = { width: 1, height: 1, data: new Uint8Array([255, 0, 0, 255]) };
const fresh = () => EditorState.create({ doc: 'A=1', extensions: [assetsField, documentState] });

describe('document state', () => {
  it('holds images: the asset set follows them, with the file name', () => {
    const held = emptyHeld({ images: new Map([['kit_head.tga', image]]), unreadable: new Map() });
    const state = fresh().update({ effects: setHeld.of(held) }).state;
    expect(heldOf(state)).toBe(held);
    const assets = state.field(assetsField);
    expect(assets.images.get('kit_head.tga')).toBe(image);
    expect(assets.ready).toBe(true);
    expect(assets.fileName).toBe('untitled.properties');
  });
  it('a new name changes the asset set (a _glow name makes a layer file); the same name leaves it', () => {
    const start = fresh().update({ effects: setHeld.of(emptyHeld()) }).state;
    const named = start.update({ effects: setIdentity.of({ fileName: 'kit_glow.properties', handle: null, lastSavedText: 'A=1', lineEnding: '\r\n' }) }).state;
    expect(identityOf(named).lineEnding).toBe('\r\n');
    expect(named.field(assetsField).fileName).toBe('kit_glow.properties');
    const saved = named.update({ effects: setIdentity.of({ ...identityOf(named), lastSavedText: 'A=2' }) }).state;
    expect(saved.field(assetsField)).toBe(named.field(assetsField));
  });
  it('without the file features a state has no identity and holds nothing', () => {
    const plain = EditorState.create({ doc: '' });
    expect(identityOf(plain).fileName).toBeNull();
    expect(heldOf(plain).parts.images.size).toBe(0);
  });
});
