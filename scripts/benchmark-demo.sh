#!/usr/bin/env bash
# Wall time of `tagmesh demo` and the share of each stage: three runs, the one with the median
# total reported (stage seconds from its summary.json). Usage: bash scripts/benchmark-demo.sh
set -euo pipefail
cd "$(dirname "$0")/.."
run() { if [ -n "${DISPLAY:-}" ] || ! command -v xvfb-run >/dev/null; then "$@"; else xvfb-run -a "$@"; fi; }
work=$(mktemp -d)
for i in 1 2 3; do
  run build/Apps/tagmesh -q demo -o "$work/run$i"
  awk '/"seconds": \{/{s=1; next} s&&/\}/{s=0} s{gsub(/[",]/,""); print $1, $2}' "$work/run$i/summary.json" \
    > "$work/run$i.txt"
  echo "run $i: $(awk '$1=="total:"{print $2}' "$work/run$i.txt") s"
done
median=$(for i in 1 2 3; do echo "$(awk '$1=="total:"{print $2}' "$work/run$i.txt") $i"; done | sort -g | sed -n 2p | cut -d' ' -f2)
total=$(awk '$1=="total:"{print $2}' "$work/run$median.txt")
echo "tagmesh demo: median of 3 runs ${total} s; share of each stage:"
awk -v t="$total" '$1!="total:"{printf "  %-14s %8.3f s %5.1f %%\n", $1, $2, 100*$2/t}' "$work/run$median.txt" | sort -k2 -gr
rm -rf "$work"
