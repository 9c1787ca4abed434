// The stridecam link framing, read in the browser (and in Node for tests):
//   COBS( version:u8 | sequence:u8 | payload | crc32:u32 LE ) 0x00
// Same rules as app/protocol/stream_decoder.cpp: a block is believed only if
// its COBS is well formed, its CRC-32 (zlib) matches and its version is
// known; anything else is counted and skipped to the next 0x00. Bytes before
// the first delimiter are a join mid-stream, not an error. The full sequence
// number is Packet field 15 (the header byte is its low 8 bits): gaps count
// the packets lost, a packet seen before is a duplicate and not passed on.
(function (global) {
  "use strict";

  const PROTOCOL_VERSION = 1;
  const MAX_ENCODED_FRAME_BYTES = 480;  // >= kMaxEncodedFrameBytes (479)
  const SEQUENCE_FIELD = 15;           // Packet.sequence
  const REORDER_WINDOW = 64;           // as StreamDecoder::kReorderWindow

  const CRC_TABLE = (() => {
    const table = new Uint32Array(256);
    for (let i = 0; i < 256; i++) {
      let c = i;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      table[i] = c >>> 0;
    }
    return table;
  })();

  function crc32(bytes) {
    let c = 0xffffffff;
    for (let i = 0; i < bytes.length; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  }

  // Returns the decoded bytes, or null when the block is malformed.
  function cobsDecode(block) {
    const out = new Uint8Array(block.length);
    let read = 0;
    let write = 0;
    while (read < block.length) {
      const code = block[read++];
      if (code === 0 || read + code - 1 > block.length) return null;
      for (let i = 1; i < code; i++) out[write++] = block[read++];
      if (code !== 0xff && read < block.length) out[write++] = 0;
    }
    return out.subarray(0, write);
  }

  // Packet.sequence from an encoded Packet (a top-level varint field), or
  // null when absent (older devices) or the bytes are not protobuf.
  function packetSequence(payload) {
    let i = 0;
    let found = null;
    const varint = () => {
      let value = 0;
      for (let shift = 0; shift < 64; shift += 7) {
        if (i >= payload.length) return null;
        const b = payload[i++];
        if (shift < 35) value += (b & 0x7f) * 2 ** shift;
        if ((b & 0x80) === 0) return value;
      }
      return null;
    };
    while (i < payload.length) {
      const key = varint();
      if (key === null) return null;
      const field = Math.floor(key / 8);
      const wire = key % 8;
      if (wire === 0) {
        const value = varint();
        if (value === null) return null;
        if (field === SEQUENCE_FIELD) found = value % 2 ** 32;
      } else if (wire === 1 || wire === 5) {
        i += wire === 1 ? 8 : 4;
      } else if (wire === 2) {
        const length = varint();
        if (length === null) return null;
        i += length;
      } else {
        return null;
      }
    }
    return i === payload.length ? found : null;
  }

  class LinkDecoder {
    // onPayload(payload: Uint8Array, sequence: number); onError(kind: string)
    constructor(onPayload, onError) {
      this.onPayload = onPayload;
      this.onError = onError || (() => {});
      this.block = new Uint8Array(MAX_ENCODED_FRAME_BYTES);
      this.length = 0;
      this.overflow = false;
      this.seenDelimiter = false;
      this.highest = -1;  // highest sequence number received
      this.received = [];  // received[i]: highest - i was received (reorder window)
      this.counters = { bytes: 0, frames: 0, crcErrors: 0, malformed: 0, resyncs: 0, missed: 0,
                        duplicates: 0, late: 0, restarts: 0 };
    }

    feed(bytes) {
      for (let i = 0; i < bytes.length; i++) {
        const b = bytes[i];
        this.counters.bytes++;
        if (b !== 0) {
          if (this.length < this.block.length) this.block[this.length++] = b;
          else this.overflow = true;
          continue;
        }
        this.finishBlock();
        this.length = 0;
        this.overflow = false;
        this.seenDelimiter = true;
      }
    }

    reject(kind) {
      if (!this.seenDelimiter) return;  // joined mid-frame
      if (kind === "crc") this.counters.crcErrors++;
      else this.counters.malformed++;
      this.counters.resyncs++;
      this.onError(kind);
    }

    finishBlock() {
      if (this.overflow) return this.reject("oversize");
      if (this.length === 0) return;
      const raw = cobsDecode(this.block.subarray(0, this.length));
      if (raw === null || raw.length < 6) return this.reject("malformed");
      const covered = raw.length - 4;
      const crc = (raw[covered] | (raw[covered + 1] << 8) | (raw[covered + 2] << 16) |
                   (raw[covered + 3] << 24)) >>> 0;
      if (crc32(raw.subarray(0, covered)) !== crc) return this.reject("crc");
      if (raw[0] !== PROTOCOL_VERSION) return this.reject("version");
      // Copy: the block buffer is reused for the next frame.
      const payload = raw.slice(2, covered);
      let sequence = packetSequence(payload);
      if (sequence === null) {
        // An older device: the header byte, the smallest step forward.
        sequence = this.highest < 0 ? raw[1] : this.highest + ((raw[1] - this.highest) & 0xff);
      } else if ((sequence & 0xff) !== raw[1]) {
        return this.reject("malformed");
      }
      if (!this.track(sequence)) return;
      this.counters.frames++;
      this.onPayload(payload, sequence);
    }

    // Counts gaps, duplicates, late packets and restarts as StreamDecoder
    // does; false for a duplicate (not passed on).
    track(sequence) {
      const c = this.counters;
      const ahead = (sequence - this.highest + 2 ** 32) % 2 ** 32;
      const behind = (this.highest - sequence + 2 ** 32) % 2 ** 32;
      if (this.highest >= 0 && ahead !== 0 && ahead < 2 ** 31) {
        c.missed += ahead - 1;
        const gap = Math.min(ahead - 1, REORDER_WINDOW);
        this.received = [true].concat(new Array(gap).fill(false), this.received)
                              .slice(0, REORDER_WINDOW);
        this.highest = sequence;
        return true;
      }
      if (this.highest >= 0 && behind < REORDER_WINDOW) {
        if (this.received[behind] !== false) {
          c.duplicates++;
          return false;
        }
        this.received[behind] = true;
        c.missed--;
        c.late++;
        return true;
      }
      if (this.highest >= 0) c.restarts++;
      this.highest = sequence;
      this.received = [true];  // nothing below the first packet is a known gap
      return true;
    }
  }

  const api = { LinkDecoder, crc32, cobsDecode, packetSequence, PROTOCOL_VERSION };
  if (typeof module !== "undefined" && module.exports) module.exports = api;
  else global.StridecamLink = api;
})(typeof window !== "undefined" ? window : globalThis);
