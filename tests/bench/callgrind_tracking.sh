#!/bin/sh
# Instructions per frame of the tracking pipeline (segmentation + registration)
# under callgrind, then the full tracking benchmark with that count in its
# final line:
#
#   tests/bench/callgrind_tracking.sh BUILD_DIR [--input seg|truth] [--frames N]
#                                     [--scenario NAME]
#
# The measured clip is the nominal one (120 fps) unless --scenario names
# another (60fps: the tracker's budget grows with the frame period).
# BUILD_DIR holds stridecam-bench (renders the clips, scores every scenario)
# and stridecam-bench-tracking-cg (the same benchmark without OpenCV:
# libhwy, pulled in by OpenCV's image codecs, runs rdtscp at start-up, which
# valgrind 3.19 cannot execute). Counting starts at the runner's first frame,
# so the one-off model generation is included in the average.
set -eu
build=${1:?usage: callgrind_tracking.sh BUILD_DIR [--input seg|truth] [--frames N] [--scenario NAME]}
shift
input=seg
frames=600
scenario=nominal
while [ $# -gt 0 ]; do
  case $1 in
    --input) input=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --scenario) scenario=$2; shift 2 ;;
    *) echo "callgrind_tracking.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
clips=$build/bench-clips/tracking
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Renders the clip if it is not there yet.
"$build/tests/bench/stridecam-bench" tracking --scenario "$scenario" --input "$input" \
  --clips "$clips" --frames 1 > /dev/null

valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$out/cg.out" \
  "$build/tests/bench/stridecam-bench-tracking-cg" --scenario "$scenario" --input "$input" \
  --clips "$clips" --frames "$frames" --callgrind > "$out/run.txt" 2> "$out/valgrind.txt"
measured=$(sed -n 's/^callgrind frames=//p' "$out/run.txt")
callgrind_annotate --inclusive=yes "$out/cg.out" > "$out/annotate.txt"
count() { grep "$1" "$out/annotate.txt" | head -1 | awk '{gsub(",", "", $1); print $1}'; }
seg=$(count 'tracking_segment_step')
reg=$(count 'tracking_register_step')
gen=$(count 'Tracker::generate_model')
total=$((seg + reg))
echo "callgrind: $scenario, $measured frames, segmentation $((seg / measured)), registration" \
     "$((reg / measured)) (of which one-off model generation $((${gen:-0} / measured))), frame" \
     "$((total / measured)) instructions per frame"
"$build/tests/bench/stridecam-bench" tracking --input "$input" --clips "$clips" \
  --instr-per-frame $((total / measured))
