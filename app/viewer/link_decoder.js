// The stridecam link framing, read in the browser (and in Node for tests):
//   COBS( version:u8 | sequence:u8 | payload | crc32:u32 LE ) 0x00
// Same rules as app/protocol/stream_decoder.cpp: a block is believed only if
// its COBS is well formed, its CRC-32 (zlib) matches and its version is
// known; anything else is counted and skipped to the next 0x00. Bytes before
// the first delimiter are a join mid-stream, not an error.
(function (global) {
  "use strict";

  const PROTOCOL_VERSION = 1;
  const MAX_ENCODED_FRAME_BYTES = 480;  // > kMaxEncodedFrameBytes (473)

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

  class LinkDecoder {
    // onPayload(payload: Uint8Array, sequence: number); onError(kind: string)
    constructor(onPayload, onError) {
      this.onPayload = onPayload;
      this.onError = onError || (() => {});
      this.block = new Uint8Array(MAX_ENCODED_FRAME_BYTES);
      this.length = 0;
      this.overflow = false;
      this.seenDelimiter = false;
      this.lastSequence = -1;
      this.counters = { bytes: 0, frames: 0, crcErrors: 0, malformed: 0, resyncs: 0, missed: 0 };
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
      const sequence = raw[1];
      if (this.lastSequence >= 0) this.counters.missed += (sequence - this.lastSequence - 1) & 0xff;
      this.lastSequence = sequence;
      this.counters.frames++;
      // Copy: the block buffer is reused for the next frame.
      this.onPayload(raw.slice(2, covered), sequence);
    }
  }

  const api = { LinkDecoder, crc32, cobsDecode, PROTOCOL_VERSION };
  if (typeof module !== "undefined" && module.exports) module.exports = api;
  else global.StridecamLink = api;
})(typeof window !== "undefined" ? window : globalThis);
