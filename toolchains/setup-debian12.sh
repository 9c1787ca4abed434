#!/usr/bin/env bash
# Installs everything stridecam needs on a fresh Debian 12 machine: host build
# and test tools, the aarch64 cross toolchain, qemu-user and the arm64 multiarch
# libraries. Idempotent: re-running it only installs what is missing.
set -euo pipefail

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

HOST_PACKAGES=(
  build-essential cmake ninja-build pkg-config git file ca-certificates
  clang-format clang-tidy cppcheck valgrind ccache
  libopencv-dev libpng-dev libcamera-dev libcamera-tools libeigen3-dev libgpiod-dev gpiod
  nanopb libnanopb-dev libsimde-dev libgtest-dev libgmock-dev libbenchmark-dev
  protobuf-compiler python3 python3-protobuf ffmpeg
  clang libclang-rt-14-dev chromium nodejs socat
)
CROSS_PACKAGES=(
  g++-aarch64-linux-gnu qemu-user
)
ARM64_PACKAGES=(
  libc6-dev:arm64 libstdc++-12-dev:arm64
  libopencv-core-dev:arm64 libopencv-imgproc-dev:arm64 libopencv-video-dev:arm64
  libcamera-dev:arm64 libgpiod-dev:arm64 libnanopb-dev:arm64
  libgtest-dev:arm64 libgmock-dev:arm64 libbenchmark-dev:arm64
)

missing() {
  local out=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || out+=("$p")
  done
  echo "${out[@]:-}"
}

if [ "$(dpkg --print-architecture)" = arm64 ]; then
  # Building natively on the board: the host packages are the arm64 ones.
  todo=$(missing "${HOST_PACKAGES[@]}")
else
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    $SUDO dpkg --add-architecture arm64
  fi
  todo=$(missing "${HOST_PACKAGES[@]}" "${CROSS_PACKAGES[@]}" "${ARM64_PACKAGES[@]}")
fi
# npm comes inside NodeSource's nodejs; Debian's own nodejs needs the npm package.
if ! command -v npm >/dev/null 2>&1 && ! dpkg-query -W -f='${Version}' nodejs 2>/dev/null | grep -q nodesource; then
  todo="$todo npm"
fi
todo=$(echo $todo)

if [ -z "$todo" ]; then
  echo "setup: all dependencies already installed"
  exit 0
fi

echo "setup: installing: $todo"
$SUDO apt-get update -qq
# shellcheck disable=SC2086
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $todo
echo "setup: done"
