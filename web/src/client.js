// A small client of the Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1), JSON
// encoding only: serverInfo, advertise, subscribe, binary message data (opcode 0x01: uint32
// subscription id, uint64 timestamp in ns, little-endian, then the payload) and time (0x02).
// Playback uses swarmmap's playbackControl / playbackState messages (docs/viewer.md); a live
// server's unadvertise (when its run ends) drops those channels' subscriptions.

export const SUBPROTOCOL = 'foxglove.websocket.v1';

export class FoxgloveClient {
  constructor(url, handlers) {
    this.handlers = handlers;
    this.channels = new Map(); // channel id -> channel
    this.subs = new Map(); // subscription id -> channel
    this.nextSub = 1;
    this.decoder = new TextDecoder();
    this.ws = new WebSocket(url, [SUBPROTOCOL]);
    this.ws.binaryType = 'arraybuffer';
    this.ws.onopen = () => handlers.open?.();
    this.ws.onclose = (e) => handlers.close?.(e);
    this.ws.onmessage = (e) => this.receive(e.data);
  }

  receive(data) {
    if (typeof data === 'string') {
      const msg = JSON.parse(data);
      if (msg.op === 'unadvertise') {
        // Live mode's end: the live channels go (the finished run's are advertised next).
        const gone = new Set(msg.channelIds);
        for (const id of gone) this.channels.delete(id);
        for (const [sub, c] of this.subs) if (gone.has(c.id)) this.subs.delete(sub);
      }
      if (msg.op === 'advertise') {
        const fresh = [];
        for (const c of msg.channels) {
          this.channels.set(c.id, c);
          fresh.push(c);
        }
        this.subscribe(fresh);
      }
      this.handlers[msg.op]?.(msg);
      return;
    }
    const view = new DataView(data);
    const op = view.getUint8(0);
    if (op === 0x01) {
      const channel = this.subs.get(view.getUint32(1, true));
      if (!channel) return;
      const t = Number(view.getBigUint64(5, true));
      const payload = JSON.parse(this.decoder.decode(new Uint8Array(data, 13)));
      this.handlers.message?.(channel, payload, t);
    } else if (op === 0x02) {
      this.handlers.time?.(Number(view.getBigUint64(1, true)));
    }
  }

  subscribe(channels) {
    const subscriptions = channels.map((c) => {
      const id = this.nextSub++;
      this.subs.set(id, c);
      return { id, channelId: c.id };
    });
    if (subscriptions.length) this.send({ op: 'subscribe', subscriptions });
  }

  control(fields) {
    this.send({ op: 'playbackControl', ...fields });
  }

  send(obj) {
    if (this.ws.readyState === WebSocket.OPEN) this.ws.send(JSON.stringify(obj));
  }
}

/// A foxglove.Grid with one int8 field as {width, height, cell, x0, y0, cells: Int8Array}.
export function decodeGrid(g) {
  const bin = atob(g.data);
  const cells = new Int8Array(bin.length);
  for (let i = 0; i < bin.length; i++) cells[i] = bin.charCodeAt(i) << 24 >> 24;
  const width = g.column_count;
  return {
    width,
    height: width > 0 ? Math.floor(cells.length / g.row_stride) : 0,
    cell: g.cell_size.x,
    x0: g.pose.position.x,
    y0: g.pose.position.y,
    cells,
  };
}

/// Yaw (rad) of a quaternion that rotates about z only.
export function yawOf(q) {
  return 2 * Math.atan2(q.z, q.w);
}
