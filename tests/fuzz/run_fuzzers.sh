#!/usr/bin/env bash
# Builds every fuzz target (tests/fuzz/CMakeLists.txt) with clang, libFuzzer,
# ASan and UBSan in its own build folder and runs each for SECONDS,
# STRIDECAM_FUZZ_JOBS of them at a time (default 2, one core each), starting
# from the committed corpus
# tests/fuzz/corpus/<target>/ (copied: new inputs stay in the build folder).
# Prints per target the executions, coverage (cov: edges, ft: features) and
# crashes; exits 1 when a target crashed, naming the input that did it (fix
# the bug, then commit that input into the target's corpus folder).
# Usage: tests/fuzz/run_fuzzers.sh [SECONDS] [BUILD_DIR]   (default 45 s each;
# STRIDECAM_FUZZ_TARGETS="a b" runs only those targets)
set -euo pipefail
seconds=${1:-45}
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${2:-$root/build/fuzz}
targets=(${STRIDECAM_FUZZ_TARGETS:-stream_decoder y4m_reader calibration_file body_model_text device_config option_parser})
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
start=$SECONDS
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DSTRIDECAM_FUZZ=ON -DSTRIDECAM_OFFLINE_TOOLS=OFF >/dev/null
cmake --build "$build" --target "${targets[@]/%/_fuzz}" -j "${STRIDECAM_FUZZ_JOBS:-2}" >/dev/null
echo "fuzz: built ${#targets[@]} targets in $((SECONDS - start)) s; ${seconds} s each"

export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# One target's fuzzer; its exit status goes to its work folder's `status`.
run_target() {
  local target=$1 work="$build/fuzz-run/$1" status=0
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp "$root/tests/fuzz/corpus/$target/"* "$work/corpus/"
  "$build/tests/fuzz/${target}_fuzz" -max_total_time="$seconds" -print_final_stats=1 \
    -max_len=65536 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$work/artifacts/" \
    "$work/corpus" >"$work/fuzz.log" 2>&1 || status=$?
  echo "$status" >"$work/status"
}
running=0
for target in "${targets[@]}"; do
  run_target "$target" &
  running=$((running + 1))
  if [ "$running" -ge "${STRIDECAM_FUZZ_JOBS:-2}" ]; then
    wait -n || true  # a target's own failure is read from its status file below
    running=$((running - 1))
  fi
done
wait
crashed=()
for target in "${targets[@]}"; do
  work="$build/fuzz-run/$target"
  log="$work/fuzz.log"
  status=$(cat "$work/status" 2>/dev/null || echo 1)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  artifacts=$(find "$work/artifacts" -type f | wc -l)
  line=$(printf "%-17s %10s execs  cov: %-6s ft: %-6s crashes: %s" "$target" "${execs:-?}" \
         "${cov:-?}" "${ft:-?}" "$artifacts")
  echo "fuzz: $line"
  if [ "$status" -ne 0 ] || [ "$artifacts" -gt 0 ]; then
    crashed+=("$target")
    grep -E "ERROR|SUMMARY|runtime error|Test unit written" "$log" | head -20 || true
  fi
done
echo "fuzz: done in $((SECONDS - start)) s"
if [ "${#crashed[@]}" -gt 0 ]; then
  echo "fuzz: crashes in ${crashed[*]}: inputs in $build/fuzz-run/<target>/artifacts/" >&2
  exit 1
fi
