// Loads capture files into the viewer in headless Chromium and checks what it
// renders against the C++ decoder's reading of the same files
// (`stridecam decode --format json`): stride numbers, current joint angles,
// frame and packet counts, link counters, drawn traces, and the CRC errors of
// a damaged capture. Saves screenshots to OUT_DIR.
"use strict";
const { chromium } = require("playwright-core");
const { execFileSync, spawnSync } = require("child_process");
const fs = require("fs");
const http = require("http");
const path = require("path");

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].slice(2)] = process.argv[i + 1];

const TYPES = { ".html": "text/html", ".js": "text/javascript", ".css": "text/css", ".proto": "text/plain" };

function serve(root) {
  const server = http.createServer((req, res) => {
    const file = path.join(root, decodeURIComponent(new URL(req.url, "http://x").pathname));
    if (!file.startsWith(root) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { "content-type": TYPES[path.extname(file)] || "application/octet-stream" });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve(server)));
}

// What the C++ decoder reads from a capture.
function expectations(capture) {
  const out = execFileSync(args.decoder, ["decode", capture, "--format", "json"],
                           { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
  const e = { packets: 0, frames: 0, lastStride: null, lastFrame: null, strides: 0, status: null };
  for (const line of out.split("\n")) {
    if (!line) continue;
    const { type, packet } = JSON.parse(line);
    e.packets++;
    const body = packet[type];
    if (type === "frame") {
      e.frames++;
      if (body.valid) e.lastFrame = body.segment_cdeg.map((v) => v / 100);
    } else if (type === "frame_batch") {
      e.frames += body.entry_count;
      const valid = Math.floor(body.segment_cdeg.length / 8);
      if (valid > 0) e.lastFrame = body.segment_cdeg.slice((valid - 1) * 8).map((v) => v / 100);
    } else if (type === "stride") {
      e.strides++;
      e.lastStride = body;
    } else if (type === "status") {
      e.status = body;
    } else if (type === "summary") {
      e.status = body.link;
    }
  }
  return e;
}

const failures = [];
function expectEqual(label, got, want) {
  if (got !== want) failures.push(`${label}: viewer shows ${JSON.stringify(got)}, expected ${JSON.stringify(want)}`);
  else console.log(`ok  ${label} = ${got}`);
}

async function loadCapture(page, url, capture) {
  await page.goto(url);
  await page.waitForSelector("body[data-ready=true]", { timeout: 10000 });
  await page.setInputFiles("#capture-file", capture);
  await page.waitForSelector("body[data-loaded=true]", { timeout: 20000 });
  const text = async (id) => (await page.textContent(`#${id}`)).trim();
  return text;
}

async function main() {
  const root = fs.realpathSync(args.viewer);
  const server = await serve(root);
  const url = `http://127.0.0.1:${server.address().port}/index.html`;
  const browser = await chromium.launch({
    executablePath: "/usr/bin/chromium",
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run"],
  });
  try {
    // A phone-sized screen.
    const page = await browser.newPage({ viewport: { width: 412, height: 915 } });
    const consoleErrors = [];
    page.on("pageerror", (e) => consoleErrors.push(e.message));
    page.on("console", (m) => { if (m.type() === "error") consoleErrors.push(m.text()); });

    const want = expectations(args.capture);
    const text = await loadCapture(page, url, args.capture);
    expectEqual("packets", await text("packets"), String(want.packets));
    expectEqual("frames", await text("frames-received"), String(want.frames));
    expectEqual("CRC errors", await text("crc-errors"), "0");
    expectEqual("stride cadence", await text("stride-cadence"), (want.lastStride.cadence_centi_spm / 100).toFixed(1));
    expectEqual("stride contact", await text("stride-contact"), String(Math.round(want.lastStride.contact_time_us / 1000)));
    expectEqual("stride flight", await text("stride-flight"), String(Math.round(want.lastStride.flight_time_us / 1000)));
    expectEqual("stride length", await text("stride-length"), (want.lastStride.stride_length_mm / 1000).toFixed(2));
    expectEqual("stride side", await text("stride-side"), want.lastStride.side === "SIDE_RIGHT" ? "right" : "left");
    const seg = want.lastFrame;
    expectEqual("right knee", await text("angle-r-knee"), (seg[2] - seg[4]).toFixed(1) + "°");
    expectEqual("left hip", await text("angle-l-hip"), (seg[3] + seg[0]).toFixed(1) + "°");
    expectEqual("right ankle", await text("angle-r-ankle"), (seg[6] - seg[4] - 90).toFixed(1) + "°");
    expectEqual("device frames sent", await text("device-sent"), String(want.status.frames_sent));
    // Both traces are drawn: count pixels in each side's colour.
    const drawn = await page.evaluate(() => {
      const ctx = document.getElementById("trace-knee").getContext("2d");
      const { data } = ctx.getImageData(0, 0, 720, 150);
      let r = 0, l = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (data[i] > 200 && data[i + 1] > 90 && data[i + 1] < 150 && data[i + 2] < 120) r++;
        if (data[i] < 120 && data[i + 1] > 150 && data[i + 2] > 200) l++;
      }
      return { r, l };
    });
    if (drawn.r < 700 || drawn.l < 700) failures.push(`knee traces not drawn: ${JSON.stringify(drawn)}`);
    else console.log(`ok  knee traces drawn (${drawn.r} right, ${drawn.l} left pixels)`);
    await page.screenshot({ path: path.join(args.out, "viewer.png"), fullPage: true });

    // A 9600-baud session (decimated batches) with one byte damaged.
    const damaged = Buffer.from(fs.readFileSync(args["slow-capture"]));
    damaged[Math.floor(damaged.length / 2)] ^= 0x10;
    const damagedPath = path.join(args.out, "session-9600-damaged.bin");
    fs.writeFileSync(damagedPath, damaged);
    const wantDamaged = expectations(damagedPath);
    const text2 = await loadCapture(page, url, damagedPath);
    expectEqual("damaged: resyncs", await text2("resyncs"), "1");
    expectEqual("damaged: packets", await text2("packets"), String(wantDamaged.packets));
    expectEqual("damaged: frames", await text2("frames-received"), String(wantDamaged.frames));
    expectEqual("damaged: device decimated", await text2("device-decimated"),
                String(wantDamaged.status.frames_decimated));
    await page.screenshot({ path: path.join(args.out, "viewer-9600-damaged.png"), fullPage: true });

    // 351 frames cut out (more than the header byte's 256) and one repeated:
    // the viewer counts what the C++ decoder counts.
    const frames = [];
    const whole = fs.readFileSync(args.capture);
    for (let start = 1, end; (end = whole.indexOf(0, start)) >= 0; start = end + 1)
      frames.push(whole.subarray(start, end + 1));
    const gapped = Buffer.concat([Buffer.from([0]), ...frames.slice(0, 100), ...frames.slice(451, 500),
                                  frames[499], ...frames.slice(500)]);
    const gappedPath = path.join(args.out, "session-115200-gapped.bin");
    fs.writeFileSync(gappedPath, gapped);
    const report = spawnSync(args.decoder, ["decode", gappedPath], { encoding: "utf8" }).stderr;
    const missed = /(\d+) packets missed/.exec(report);
    expectEqual("gapped: decoder's missed", missed && missed[1], "351");
    expectEqual("gapped: decoder's duplicates", (/(\d+) duplicates/.exec(report) || [])[1], "1");
    const text3 = await loadCapture(page, url, gappedPath);
    expectEqual("gapped: missed", await text3("missed"), "351");
    expectEqual("gapped: packets", await text3("packets"), String(frames.length - 351));

    if (consoleErrors.length) failures.push(`page errors: ${consoleErrors.join("; ")}`);
  } finally {
    await browser.close();
    server.close();
  }
  if (failures.length) {
    console.log(failures.join("\n"));
    process.exit(1);
  }
  console.log(`viewer test passed; screenshots in ${args.out}`);
}

main().catch((e) => { console.error(e); process.exit(1); });
