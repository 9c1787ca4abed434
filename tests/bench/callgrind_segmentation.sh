#!/bin/sh
# Instructions per frame of our segmenter and of OpenCV MOG2, counted by
# callgrind on the host build, then the full segmentation benchmark with
# those counts in its table.
#
#   tests/bench/callgrind_segmentation.sh [BUILD_DIR] [benchmark options...]
#
# Frames come from a generated y4m clip (valgrind 3.19 cannot follow OpenCV's
# video decoding); they are read before the measured region, and callgrind
# counts only between the benchmark's client requests (--instr-atstart=no):
# the steady-state frames with the runner in view, at the processing size.
set -eu

build=${1:-build/host}
[ $# -gt 0 ] && shift
bench="$build/tests/bench/stridecam-bench"
counter="$build/tests/bench/stridecam-bench-segmentation-cg"
synth="$build/tests/synth/stridecam-synth"
cache="$build/bench-clips"
clip="$cache/nominal-y4m"
frames=${FRAMES:-120}

for tool in "$bench" "$counter" "$synth"; do
  if [ ! -x "$tool" ]; then
    echo "callgrind_segmentation.sh: $tool is not built (cmake --build $build --target stridecam-bench stridecam-bench-segmentation-cg stridecam-synth)" >&2
    exit 1
  fi
done
command -v valgrind >/dev/null || { echo "callgrind_segmentation.sh: valgrind is not installed" >&2; exit 1; }

mkdir -p "$cache"
if [ ! -f "$clip/summary.json" ]; then
  "$synth" --scenario nominal --out "$clip" --seconds 4 --format y4m
fi

measure() {  # $1 = ours | mog2; prints instructions per frame
  out="$cache/callgrind.$1.out"
  log="$cache/callgrind.$1.log"
  valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$out" \
    "$counter" "$1" "$clip/video.y4m" --frames "$frames" >"$log" 2>&1 || {
    echo "callgrind_segmentation.sh: valgrind run for $1 failed, see $log" >&2
    exit 1
  }
  counted=$(sed -n 's/^callgrind_frames=\([0-9]*\).*/\1/p' "$log")
  size=$(sed -n 's/^callgrind_frames=[0-9]* size=\([0-9x]*\).*/\1/p' "$log")
  # "totals:" is the sum over the whole run; with --instr-atstart=no that is
  # exactly the instrumented region.
  total=$(sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$out" | head -n 1)
  echo "$((total / counted)) $size $counted"
}

set -- $(measure ours) "$@"
ours=$1 size=$2 counted=$3
shift 3
set -- $(measure mog2) "$@"
mog2=$1
shift 3
echo "ours_instr_per_frame=$ours mog2_instr_per_frame=$mog2 size=$size frames=$counted" \
  >"$cache/segmentation_instructions.txt"
echo "callgrind ($size, $counted frames): ours $ours, mog2 $mog2 instructions/frame" >&2
exec "$bench" segmentation --instructions "$cache/segmentation_instructions.txt" "$@"
