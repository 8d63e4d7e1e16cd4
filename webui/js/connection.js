// Connection: one WebSocket to /ws, reconnecting with exponential backoff. The server
// sends every tile again (a resync) to each new connection, so a reconnect needs nothing
// else. Views never touch the socket; they get messages through the callbacks.
export class Connection {
  constructor({ onText, onBinary, onState }) {
    this.onText = onText;
    this.onBinary = onBinary;
    this.onState = onState;
    this.backoffMs = 500;
    this.socket = null;
  }

  url() {
    // location.protocol decides ws:// or wss://, so the page works with and without TLS.
    const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
    // A commander opens the console with ?token=...; the WebSocket carries it (PROTOCOL.md).
    const token = new URLSearchParams(location.search).get('token');
    return `${scheme}//${location.host}/ws` + (token ? `?token=${encodeURIComponent(token)}` : '');
  }

  start() {
    const socket = new WebSocket(this.url());
    socket.binaryType = 'arraybuffer';
    this.socket = socket;
    socket.onopen = () => {
      this.backoffMs = 500;
      this.onState('online');
    };
    socket.onmessage = (event) => {
      if (typeof event.data === 'string') {
        try {
          this.onText(JSON.parse(event.data));
        } catch (e) {
          console.warn('bad text message', e);
        }
      } else {
        this.onBinary(new Uint8Array(event.data));
      }
    };
    socket.onclose = () => {
      this.socket = null;
      this.onState('offline', this.backoffMs);
      setTimeout(() => this.start(), this.backoffMs);
      this.backoffMs = Math.min(this.backoffMs * 2, 8000);
    };
    socket.onerror = () => socket.close();
  }

  send(object) {
    if (this.socket && this.socket.readyState === WebSocket.OPEN) this.socket.send(JSON.stringify(object));
  }
}
