#!/usr/bin/env bash
# The stream decoder's fuzz target alone, for SECONDS (default 600): see
# run_fuzzers.sh, which runs every target.
# Usage: tests/fuzz/run_stream_decoder_fuzz.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
STRIDECAM_FUZZ_TARGETS=stream_decoder exec "$(dirname "$0")/run_fuzzers.sh" "${1:-600}" ${2:+"$2"}
