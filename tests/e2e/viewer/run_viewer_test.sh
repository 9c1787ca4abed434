#!/usr/bin/env bash
# The phone viewer in headless Chromium (Debian's), driven by playwright-core
# (from the npm registry, installed into a cache outside the repository).
# Usage: run_viewer_test.sh CAPTURE_WRITER COMMANDS_TOOL OUT_DIR
# Exit 77 (skipped) when chromium, node or the npm package cannot be had.
set -euo pipefail
capture_writer=$1
commands_tool=$2
out=$3
here=$(cd "$(dirname "$0")" && pwd)
playwright_version=1.66.0
cache=${STRIDECAM_NODE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/stridecam-node}

for tool in chromium node npm; do
  if ! command -v "$tool" >/dev/null; then echo "skipped: $tool is not installed"; exit 77; fi
done
if [ ! -f "$cache/node_modules/playwright-core/package.json" ] ||
   ! grep -q "\"version\": \"$playwright_version\"" "$cache/node_modules/playwright-core/package.json"; then
  mkdir -p "$cache"
  if ! npm install --prefix "$cache" --no-save --no-audit --no-fund --ignore-scripts \
         "playwright-core@$playwright_version" >/dev/null; then
    echo "skipped: cannot install playwright-core from the npm registry"; exit 77
  fi
fi

mkdir -p "$out"
"$capture_writer" session "$out/session-115200.bin" 10 115200
"$capture_writer" session "$out/session-9600.bin" 10 9600
NODE_PATH="$cache/node_modules" exec node "$here/viewer_test.js" \
  --viewer "$here/../../../app/viewer" --decoder "$commands_tool" --out "$out" \
  --capture "$out/session-115200.bin" --slow-capture "$out/session-9600.bin"
