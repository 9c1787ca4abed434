#!/usr/bin/env bash
# The README's main job: builds stridecam, renders a sample side-view treadmill
# clip from real motion capture (Fukuchi et al. 2017, RBDS001 at 3.5 m/s), runs
# the whole offline pipeline on it, compares the result with the clip's truth,
# and shows the stream the phone would receive from the device (a replay
# through a pseudo-terminal pair, decoded live). Output lands in build/demo/.
# `demo.sh VIDEO` analyses your own clip instead.
set -euo pipefail
cd "$(dirname "$0")/.."

./toolchains/setup-debian12.sh
cmake --preset host >/dev/null
cmake --build --preset host -j "$(nproc)" --target stridecam stridecam-synth

bin=build/host/app/stridecam
synth=build/host/tests/synth/stridecam-synth
out=build/demo
rm -rf "$out" && mkdir -p "$out"

if [ -n "${1:-}" ]; then
  clip=$1
  echo "=== stridecam analyze $clip"
  "$bin" analyze "$clip" --out "$out/analysis"
  echo "=== results in $out/analysis (open report.html in a browser)"
  exit 0
fi

echo "=== 1. a 12 s clip: 2 s of empty treadmill, then a runner at 3.5 m/s, 120 fps, 640x360"
"$synth" --scenario nominal --seconds 12 --no-masks --out "$out/clip"

echo "=== 2. stridecam analyze (belt speed estimated from the video, scale from the 1.81 m subject)"
"$bin" analyze "$out/clip/video.mp4" --out "$out/analysis" --subject-height 1.81

echo "=== 3. what the device reports, beside the clip's truth (force plate, motion capture)"
python3 - "$out/analysis/summary.json" "$out/clip/summary.json" <<'PY'
import json, sys
got, truth = (json.load(open(p)) for p in sys.argv[1:3])
rows = [("stride frequency (Hz)", "stride_frequency_hz"), ("cadence (steps/min)", "cadence_spm"),
        ("stride length (m)", "stride_length_m"), ("contact time (s)", "contact_time_s"),
        ("flight time (s)", "flight_time_s"), ("duty factor", "duty_factor"),
        ("stride angle (deg)", "stride_angle_deg"), ("belt speed (m/s)", "belt_speed_mps")]
print(f"  {'':24s} {'stridecam':>10s} {'truth':>10s}")
for label, key in rows:
    g, t = got.get(key), truth.get(key)
    fmt = lambda v: "-" if v is None else f"{v:10.3f}"
    print(f"  {label:24s} {fmt(g)} {fmt(t)}")
print(f"  tracked frames: {got.get('valid_frames')} of {got.get('frames')}, strides: {got.get('strides')}")
PY

echo "=== 4. the stream the phone receives (replay through a pty pair, decoded live)"
socat pty,raw,echo=0,link="$out/device-tty" pty,raw,echo=0,link="$out/phone-tty" &
socat_pid=$!
trap 'kill $socat_pid 2>/dev/null || true' EXIT
for _ in $(seq 50); do [ -e "$out/phone-tty" ] && break; sleep 0.1; done
"$bin" decode "$out/phone-tty" --format csv --idle-exit 2 > "$out/phone-stream.csv" &
decode_pid=$!
"$bin" replay "$out/clip/video.mp4" --serial "$out/device-tty" --baud 115200
wait $decode_pid || true
grep '^frame,' "$out/phone-stream.csv" | awk -F, '$4 == 1' | sed -n '1~120p' | head -n 6 |
  sed 's/^/  /'
echo "  ... $(grep -c '^frame,' "$out/phone-stream.csv") frame packets decoded ($out/phone-stream.csv)"

echo "=== done: open $out/analysis/report.html in a browser (curves and the parameter table)"
