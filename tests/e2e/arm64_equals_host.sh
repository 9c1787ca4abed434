#!/usr/bin/env bash
# The board's build gives the host's answers: `stridecam analyze` of the same
# clips, host binary against the arm64 cross build under qemu-aarch64 -cpu
# cortex-a72, must write byte-identical files (angles.csv, events.csv,
# summary.json, body_model.txt, report.html). Two clips from the generator:
# the nominal scene at 640x360 (the NEON downsampler's path), and dev-09
# (a camera rolled by 4.8 degrees, a gym scene, long shorts, 480x270) as an
# uncompressed y4m, which every build reads.
# Usage: tests/e2e/arm64_equals_host.sh [HOST_BUILD] [ARM_BUILD]
#        (default build/host and build/aarch64; needs the host's offline tools
#        for the generator and ffmpeg, both installed by setup-debian12.sh)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
host_build=${1:-$root/build/host}
arm_build=${2:-$root/build/aarch64}
synth=$host_build/tests/synth/stridecam-synth
for binary in "$synth" "$host_build/app/stridecam" "$arm_build/app/stridecam"; do
  if [ ! -x "$binary" ]; then
    echo "arm64 = host: $binary is not built" >&2
    exit 1
  fi
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Runs a command quietly; on failure prints what it said and stops.
quiet() {
  if ! "$@" >"$work/log" 2>&1; then
    echo "arm64 = host: failed: $*" >&2
    cat "$work/log" >&2
    exit 1
  fi
}

quiet "$synth" --scenario nominal --seconds 7 --format y4m --no-masks --out "$work/nominal"
quiet "$synth" --set dev --only dev-09 --encoding raw --out "$work/set"
mkdir "$work/dev-09"
quiet ffmpeg -loglevel error -y -i "$work/set/dev-09/video.mkv" -pix_fmt yuv420p -f yuv4mpegpipe \
  "$work/dev-09/video.y4m"

status=0
for name in nominal dev-09; do
  clip=$work/$name/video.y4m
  quiet "$host_build/app/stridecam" analyze "$clip" --out "$work/$name-host"
  quiet qemu-aarch64 -cpu cortex-a72 -L / "$arm_build/app/stridecam" analyze "$clip" \
    --out "$work/$name-arm64"
  files=0
  for file in "$work/$name-host"/*; do
    files=$((files + 1))
    if ! cmp -s "$file" "$work/$name-arm64/$(basename "$file")"; then
      echo "arm64 = host: $name: $(basename "$file") differs" >&2
      diff <(head -c 200000 "$file") <(head -c 200000 "$work/$name-arm64/$(basename "$file")") |
        head -6 >&2 || true
      status=1
    fi
  done
  if [ "$(ls "$work/$name-arm64" | wc -l)" -ne "$files" ]; then
    echo "arm64 = host: $name: the builds wrote different files" >&2
    status=1
  fi
  frames=$(($(wc -l <"$work/$name-host/angles.csv") - 1))
  echo "arm64 = host: $name: $files files, $frames frames of angles"
done
exit $status
