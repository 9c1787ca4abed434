#!/usr/bin/env bash
# Builds the libFuzzer target with clang (ASan + UBSan + coverage) in its own
# build directory and runs it for SECONDS (default 600) on one core.
# Usage: tests/fuzz/run_stream_decoder_fuzz.sh [SECONDS] [BUILD_DIR]
# Prints libFuzzer's log; the last "#N DONE" line holds the exec count.
set -euo pipefail
seconds=${1:-600}
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${2:-$root/build/proto-fuzz}
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DSTRIDECAM_FUZZ=ON -DSTRIDECAM_OFFLINE_TOOLS=OFF >/dev/null
cmake --build "$build" --target stream_decoder_fuzz protocol_capture_writer -j2

corpus="$build/fuzz-corpus"
mkdir -p "$corpus"
# Seeds: real link frames, so the fuzzer starts past COBS and the CRC.
"$build/tests/app/protocol/protocol_capture_writer" seeds "$corpus"
"$build/tests/fuzz/stream_decoder_fuzz" -max_total_time="$seconds" -print_final_stats=1 \
  -max_len=4096 -artifact_prefix="$build/fuzz-" "$corpus"
