// Tabs of the same origin tell each other they opened (BroadcastChannel): a tab already open learns
// of the new one, which otherwise only the new tab would know (it sees the old one's Web Lock).
import type { Notices } from './notices.ts';

export const TAB_CHANNEL = 'adl-studio-tabs';

interface Hello {
  type: 'hello';
  id: string;
  fileName: string;
}

const isHello = (x: unknown): x is Hello => typeof x === 'object' && x !== null && (x as Hello).type === 'hello'
  && typeof (x as Hello).id === 'string' && typeof (x as Hello).fileName === 'string';

/** Announces this tab (id, the file it shows) and shows a notice when another tab announces itself. */
export function announceTab(id: string, fileName: string, notices: Pick<Notices, 'show'>): void {
  if (typeof BroadcastChannel !== 'function') return;
  let channel: BroadcastChannel;
  try { channel = new BroadcastChannel(TAB_CHANNEL); } catch { return; }
  channel.addEventListener('message', (e: MessageEvent) => {
    if (!isHello(e.data) || e.data.id === id) return;
    notices.show({
      kind: 'info', key: 'tabs',
      title: 'ADL Studio is also open in another tab',
      lines: [
        { path: e.data.fileName, text: 'opened there' },
        { text: 'Each tab keeps its own session: what you type here does not change the other tab.' },
      ],
    });
  });
  channel.postMessage({ type: 'hello', id, fileName } satisfies Hello);
}
