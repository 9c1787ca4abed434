#!/usr/bin/env bash
# The README's main job: builds stridecam for this machine, makes a sample
# side-view treadmill clip and runs the whole offline pipeline on it, showing
# what the device shows. Output lands in build/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."

./toolchains/setup-debian12.sh
cmake --preset host >/dev/null
cmake --build --preset host -j "$(nproc)" --target stridecam

out=build/demo
rm -rf "$out" && mkdir -p "$out"
clip=../shared/data/video/running-side-outdoor.mp4
if [ -n "${1:-}" ]; then clip=$1; fi
if [ ! -f "$clip" ]; then
  echo "demo: no sample clip at $clip (pass a video as the first argument)" >&2
  exit 1
fi

echo "=== stridecam analyze $clip"
build/host/app/stridecam analyze "$clip" --out "$out/analysis"
echo "=== $out/analysis/angles.csv (first rows)"
head -n 5 "$out/analysis/angles.csv"
