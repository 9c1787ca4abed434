#!/usr/bin/env bash
# The project's whole test run (README: "run the tests"; CI calls it):
# host build + tests, sanitizer build + tests, arm64 cross build + tests under
# qemu-aarch64 -cpu cortex-a72 (each replays the fuzz corpus), the arm64
# build's analyze output against the host's (tests/e2e/arm64_equals_host.sh), every fuzz
# target under libFuzzer for STRIDECAM_FUZZ_SECONDS each (default 45; 6
# targets, two at a time: about 2.5 minutes with the clang build; 0 skips), and the
# clang-format check.
set -euo pipefail
cd "$(dirname "$0")/.."

./toolchains/setup-debian12.sh
jobs=$(nproc)

# Compiler cache outside the clone, so a second CI run on the same machine is quick.
if command -v ccache >/dev/null; then
  export CCACHE_DIR=${CCACHE_DIR:-/var/cache/stridecam/ccache}
  # Paths below the checkout hash relative to it: a fresh clone elsewhere hits the same cache.
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(pwd)}
  mkdir -p "$CCACHE_DIR"
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
else
  launcher=()
fi

presets=(${STRIDECAM_PRESETS:-host host-asan aarch64})
for preset in "${presets[@]}"; do
  echo "=== $preset: configure, build, test"
  start=$SECONDS
  cmake --preset "$preset" "${launcher[@]}" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset" -j "$jobs"
  echo "=== $preset: done in $((SECONDS - start)) s"
done

# The arm64 build's analyze output byte for byte the host's (both just built).
if [[ " ${presets[*]} " == *" host "* && " ${presets[*]} " == *" aarch64 "* ]]; then
  echo "=== arm64 = host: analyze under qemu-aarch64 against the host"
  start=$SECONDS
  ./tests/e2e/arm64_equals_host.sh build/host build/aarch64
  echo "=== arm64 = host: done in $((SECONDS - start)) s"
fi

fuzz_seconds=${STRIDECAM_FUZZ_SECONDS:-45}
if [ "$fuzz_seconds" -gt 0 ]; then
  echo "=== fuzz: every target for $fuzz_seconds s (clang, libFuzzer, ASan + UBSan)"
  start=$SECONDS
  STRIDECAM_FUZZ_JOBS=$jobs ./tests/fuzz/run_fuzzers.sh "$fuzz_seconds"
  echo "=== fuzz: done in $((SECONDS - start)) s"
fi

echo "=== clang-format"
files=$(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if ! clang-format --dry-run -Werror $files; then
  echo "clang-format: the files above are not formatted (run: clang-format -i <file>)" >&2
  exit 1
fi
echo "=== all checks passed"
