#!/usr/bin/env bash
# report.html in headless Chromium: the page loads with no console message and every
# picture decodes. Usage: check-report.sh TAGMESH EXAMPLEDATA WORKDIR CHROMIUM
# Exit 77 (skipped) when Chromium is not installed.
set -euo pipefail
tagmesh=$1 data=$2 work=$3 chromium=${4:-}
if [ -z "$chromium" ] || ! command -v "$chromium" >/dev/null; then
  echo "skipped: Chromium is not installed (Debian package chromium)"; exit 77
fi
rm -rf "$work"; mkdir -p "$work"
"$tagmesh" -q fit --contours "$data/study/truth/contours.csv" --truth "$data/study/truth/surface_f00.vtp" \
  --no-fem -o "$work/fit"
"$chromium" --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir="$work/profile" \
  --enable-logging=stderr --v=0 --virtual-time-budget=5000 --dump-dom "file://$work/fit/report.html" \
  >"$work/dom.html" 2>"$work/chromium.log" || { cat "$work/chromium.log"; exit 1; }
if grep -q "CONSOLE" "$work/chromium.log"; then
  echo "console messages:"; grep "CONSOLE" "$work/chromium.log"; exit 1
fi
counts=$(grep -o 'data-images="[0-9]*/[0-9]*"' "$work/dom.html" | head -1 | tr -dc '0-9/')
loaded=${counts%/*} total=${counts#*/}
echo "pictures decoded: $loaded of $total"
[ -n "$total" ] && [ "$total" -ge 4 ] && [ "$loaded" = "$total" ]
