// stridecam phone viewer: connects to the device's stream (Web Bluetooth to a
// Nordic UART Service bridge, or Web Serial), or opens a capture file, decodes
// it with protobuf.js from the repository's own .proto, and shows live
// joint-angle traces, the latest stride and the link's health. No account,
// no network beyond the page's own origin.
(function () {
  "use strict";

  const NUS_SERVICE = "6e400001-b5a3-f393-e0a9-e50e24dcca9e";
  const NUS_TX = "6e400003-b5a3-f393-e0a9-e50e24dcca9e";  // device -> phone, notify
  const TRACE_WINDOW_S = 5;
  const MAX_FRAMES = 120 * 60 * 60;  // an hour at 120 fps; older frames are forgotten live
  const MAX_CAPTURE_BYTES = 64 << 20;  // what "Save capture" keeps of a live session
  // Segment order on the wire (contract section 1).
  const TRUNK = 0, R_THIGH = 2, L_THIGH = 3, R_SHANK = 4, L_SHANK = 5, R_FOOT = 6, L_FOOT = 7;

  const $ = (id) => document.getElementById(id);
  let Packet = null;
  let decoder = null;
  let renderQueued = false;
  let reviewing = false;
  let captured = [];  // live bytes as received, for "Save capture"
  let capturedBytes = 0;
  const session = {
    start: null, frames: [], strides: 0, lastStride: null, status: null, summary: null,
    packets: 0,
  };

  function showError(text) { $("error").textContent = text; }

  async function loadProto() {
    const response = await fetch("stridecam_link.proto");
    if (!response.ok) throw new Error("stridecam_link.proto not found next to the page");
    const root = protobuf.parse(await response.text(), { keepCase: true }).root;
    Packet = root.lookupType("stridecam.link.Packet");
  }

  function resetSession() {
    session.start = null;
    session.frames = [];
    session.strides = 0;
    session.lastStride = null;
    session.status = null;
    session.summary = null;
    session.packets = 0;
    decoder = new StridecamLink.LinkDecoder(onPayload);
    captured = [];
    capturedBytes = 0;
    $("save-capture").hidden = true;
  }

  function addFrame(frame, timeUs, valid, cdeg) {
    session.frames.push({ frame, t: timeUs / 1e6, valid, seg: valid ? cdeg.map((v) => v / 100) : null });
    if (session.frames.length > MAX_FRAMES) session.frames.splice(0, session.frames.length - MAX_FRAMES);
  }

  function onPayload(payload) {
    let message;
    try {
      message = Packet.toObject(Packet.decode(payload),
                                { longs: Number, enums: String, defaults: true, oneofs: true });
    } catch (e) {
      return;  // CRC passed but not a Packet: a newer protocol or a freak; skip it
    }
    session.packets++;
    switch (message.body) {
      case "session_start": session.start = message.session_start; break;
      case "frame": {
        const f = message.frame;
        addFrame(f.frame, f.sensor_time_us, f.valid, f.segment_cdeg);
        break;
      }
      case "frame_batch": {
        const b = message.frame_batch;
        let t = b.first_sensor_time_us;
        let k = 0;
        for (let i = 0; i < b.entry_count; i++) {
          if (i > 0) t += b.sensor_time_delta_us[i - 1];
          const valid = ((b.valid_mask >>> i) & 1) === 1;
          addFrame(b.first_frame + i * b.frame_step, t, valid,
                   valid ? b.segment_cdeg.slice(k, k + 8) : null);
          if (valid) k += 8;
        }
        break;
      }
      case "stride": session.strides++; session.lastStride = message.stride; break;
      case "status": session.status = message.status; break;
      case "summary": session.summary = message.summary; session.status = message.summary.link; break;
      default: break;
    }
    queueRender();
  }

  function feed(bytes) {
    if (!reviewing && capturedBytes + bytes.length <= MAX_CAPTURE_BYTES) {
      captured.push(bytes.slice());
      capturedBytes += bytes.length;
      $("save-capture").hidden = false;
    }
    decoder.feed(bytes);
  }

  function saveCapture() {
    const link = document.createElement("a");
    link.href = URL.createObjectURL(new Blob(captured, { type: "application/octet-stream" }));
    link.download = `stridecam-${new Date().toISOString().replace(/[:.]/g, "-")}.bin`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  }

  // ---- rendering ---------------------------------------------------------

  function joints(seg) {
    return {
      r_hip: seg[R_THIGH] + seg[TRUNK], l_hip: seg[L_THIGH] + seg[TRUNK],
      r_knee: seg[R_THIGH] - seg[R_SHANK], l_knee: seg[L_THIGH] - seg[L_SHANK],
      r_ankle: seg[R_FOOT] - seg[R_SHANK] - 90, l_ankle: seg[L_FOOT] - seg[L_SHANK] - 90,
    };
  }

  function queueRender() {
    if (renderQueued) return;
    renderQueued = true;
    requestAnimationFrame(() => { renderQueued = false; render(); });
  }

  function setText(id, text) { const el = $(id); if (el.textContent !== text) el.textContent = text; }
  const fixed = (v, digits) => (v === undefined || v === null ? "–" : v.toFixed(digits));

  // Index of the frame at the right edge of the trace window.
  function windowEnd() {
    const n = session.frames.length;
    if (!reviewing || n === 0) return n - 1;
    return Math.round(($("review-position").value / 1000) * (n - 1));
  }

  function drawTrace(canvas, frames, key) {
    const ctx = canvas.getContext("2d");
    const w = canvas.width, h = canvas.height;
    ctx.clearRect(0, 0, w, h);
    if (frames.length === 0) return;
    const tEnd = frames[frames.length - 1].t;
    let lo = Infinity, hi = -Infinity;
    for (const f of frames) {
      if (!f.valid) continue;
      const j = joints(f.seg);
      lo = Math.min(lo, j["r_" + key], j["l_" + key]);
      hi = Math.max(hi, j["r_" + key], j["l_" + key]);
    }
    if (!isFinite(lo)) return;
    const pad = Math.max(5, (hi - lo) * 0.1);
    lo -= pad; hi += pad;
    const y = (v) => h - ((v - lo) / (hi - lo)) * h;
    const x = (t) => w - ((tEnd - t) / TRACE_WINDOW_S) * w;
    ctx.strokeStyle = "#2a343e"; ctx.lineWidth = 1; ctx.fillStyle = "#8a98a6"; ctx.font = "20px sans-serif";
    const step = hi - lo > 100 ? 30 : 15;
    for (let v = Math.ceil(lo / step) * step; v < hi; v += step) {
      ctx.beginPath(); ctx.moveTo(0, y(v)); ctx.lineTo(w, y(v)); ctx.stroke();
      ctx.fillText(String(v), 4, y(v) - 3);
    }
    for (const [side, color] of [["r", "#ff7a59"], ["l", "#4fc3f7"]]) {
      ctx.strokeStyle = color; ctx.lineWidth = 3; ctx.beginPath();
      let pen = false;
      for (const f of frames) {
        if (!f.valid) { pen = false; continue; }
        const v = joints(f.seg)[side + "_" + key];
        if (pen) ctx.lineTo(x(f.t), y(v)); else ctx.moveTo(x(f.t), y(v));
        pen = true;
      }
      ctx.stroke();
    }
  }

  function render() {
    const c = decoder.counters;
    setText("packets", String(session.packets));
    setText("frames-received", String(session.frames.length));
    setText("crc-errors", String(c.crcErrors));
    setText("resyncs", String(c.resyncs));
    setText("missed", String(c.missed));

    const s = session.status;
    setText("device-rate", s ? String(s.link_bytes_per_s) : "–");
    setText("device-sent", s ? String(s.frames_sent) : "–");
    setText("device-decimated", s ? String(s.frames_decimated) : "–");
    setText("device-dropped", s ? String(s.frames_dropped + s.control_packets_dropped) : "–");
    // An optional field: protobuf.js leaves it out when the device has no sensor.
    const hasTemperature = s && s.soc_temperature_cdeg !== undefined && s.soc_temperature_cdeg !== null;
    setText("temperature", hasTemperature ? fixed(s.soc_temperature_cdeg / 100, 1) + " °C" : "–");

    const st = session.start;
    if (st) {
      setText("session-info", `${st.device_id} · firmware ${st.firmware_version} · ` +
              `${fixed(st.fps_milli / 1000, 1)} fps · ${st.link_baud} baud · ` +
              `${st.frame_mode.replace("FRAME_MODE_", "").toLowerCase().replace("_", " ")}` +
              (st.frame_decimation > 1 ? ` 1/${st.frame_decimation}` : ""));
    }

    const k = session.lastStride;
    setText("stride-count", session.strides ? `#${k.stride_index} (${session.strides} received)` : "–");
    setText("stride-cadence", k ? fixed(k.cadence_centi_spm / 100, 1) : "–");
    setText("stride-length", k && k.stride_length_mm ? fixed(k.stride_length_mm / 1000, 2) : "–");
    setText("stride-contact", k ? String(Math.round(k.contact_time_us / 1000)) : "–");
    setText("stride-flight", k ? String(Math.round(k.flight_time_us / 1000)) : "–");
    setText("stride-duty", k ? fixed(k.duty_factor_permille / 10, 1) : "–");
    setText("stride-side", k ? (k.side === "SIDE_RIGHT" ? "right" : "left") : "–");

    const end = windowEnd();
    const frames = [];
    if (end >= 0) {
      const tEnd = session.frames[end].t;
      for (let i = end; i >= 0 && session.frames[i].t > tEnd - TRACE_WINDOW_S; i--) frames.push(session.frames[i]);
      frames.reverse();
    }
    let current = null;
    for (let i = frames.length - 1; i >= 0 && current === null; i--) if (frames[i].valid) current = frames[i];
    const j = current ? joints(current.seg) : null;
    for (const key of ["hip", "knee", "ankle"]) {
      setText(`angle-r-${key}`, j ? fixed(j["r_" + key], 1) + "°" : "–");
      setText(`angle-l-${key}`, j ? fixed(j["l_" + key], 1) + "°" : "–");
      drawTrace($(`trace-${key}`), frames, key);
    }
    setText("trace-window", end >= 0
        ? `frame ${session.frames[end].frame} · ${fixed(session.frames[end].t, 2)} s` +
          (frames.length && !current ? " · runner not tracked" : "")
        : "");
  }

  // ---- sources -------------------------------------------------------------

  async function connectBluetooth() {
    if (!navigator.bluetooth) return showError("This browser has no Web Bluetooth (use Chrome on Android or desktop).");
    const device = await navigator.bluetooth.requestDevice({
      filters: [{ services: [NUS_SERVICE] }], optionalServices: [NUS_SERVICE],
    });
    const start = async () => {
      const server = await device.gatt.connect();
      const tx = await (await server.getPrimaryService(NUS_SERVICE)).getCharacteristic(NUS_TX);
      tx.addEventListener("characteristicvaluechanged", (e) => {
        const v = e.target.value;
        feed(new Uint8Array(v.buffer, v.byteOffset, v.byteLength));
      });
      await tx.startNotifications();
      setText("link-state", `connected: ${device.name || "Bluetooth"}`);
    };
    device.addEventListener("gattserverdisconnected", () => {
      setText("link-state", "Bluetooth lost, reconnecting…");
      setTimeout(() => start().catch(() => setText("link-state", "Bluetooth disconnected")), 1000);
    });
    reviewing = false;
    resetSession();
    await start();
  }

  async function connectSerial() {
    if (!navigator.serial) return showError("This browser has no Web Serial (use Chrome or Edge).");
    const port = await navigator.serial.requestPort();
    await port.open({ baudRate: Number($("serial-baud").value) });
    reviewing = false;
    resetSession();
    setText("link-state", `connected: serial ${$("serial-baud").value} baud`);
    while (port.readable) {
      const reader = port.readable.getReader();
      try {
        for (;;) {
          const { value, done } = await reader.read();
          if (done) break;
          feed(value);
        }
      } catch (e) {
        setText("link-state", `serial error: ${e.message}`);
      } finally {
        reader.releaseLock();
      }
    }
  }

  async function openCapture(file) {
    reviewing = true;
    resetSession();
    feed(new Uint8Array(await file.arrayBuffer()));
    $("review-position").hidden = false;
    $("review-position").value = 1000;
    setText("link-state", `review: ${file.name}`);
    render();
    document.body.dataset.loaded = "true";
  }

  window.addEventListener("load", async () => {
    resetSession();
    try {
      await loadProto();
    } catch (e) {
      showError(`Cannot load the protocol: ${e.message}. Serve this folder over http(s).`);
      return;
    }
    const guard = (fn) => () => fn().catch((e) => showError(e.message));
    $("connect-ble").addEventListener("click", guard(connectBluetooth));
    $("connect-serial").addEventListener("click", guard(connectSerial));
    $("capture-file").addEventListener("change", (e) => {
      if (e.target.files.length) openCapture(e.target.files[0]).catch((err) => showError(err.message));
    });
    $("review-position").addEventListener("input", render);
    $("save-capture").addEventListener("click", saveCapture);
    document.body.dataset.ready = "true";
    render();
  });
})();
