#!/bin/sh
# Opens report.html in headless Chromium, keeps the screenshot in the test
# output directory and checks that it shows the curves and the table.
# usage: report_screenshot_test.sh REPORT_HTML SCREENSHOT_PNG
# Exit 77 (skipped) without chromium, python3 or the sample report.
set -u
html=$1
png=$2
here=$(dirname "$0")
command -v chromium >/dev/null 2>&1 || { echo "chromium is not installed"; exit 77; }
command -v python3 >/dev/null 2>&1 || { echo "python3 is not installed"; exit 77; }
[ -f "$html" ] || { echo "no sample report at $html (gait_outputs_test writes it)"; exit 77; }
for needle in '<table id="parameters">' 'Contact time (s)' 'Stride angle (deg)' \
              '<polyline class="mean"' 'Knee angle' 'Published'; do
  grep -q "$needle" "$html" || { echo "report lacks: $needle"; exit 1; }
done
if grep -q '<script' "$html"; then echo "report has a script"; exit 1; fi
profile=$(mktemp -d)
rm -f "$png"
timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-background-networking \
  --disable-component-update --disable-sync --no-first-run --user-data-dir="$profile" \
  --screenshot="$png" --window-size=1200,1600 "file://$(realpath "$html")" >/dev/null 2>&1
status=$?
rm -rf "$profile"
[ -s "$png" ] || { echo "chromium wrote no screenshot (exit $status)"; exit 1; }
python3 "$here/check_screenshot.py" "$png"
