#!/usr/bin/env bash
# tests/foxglove/check_run_mcap.sh CLI DATASETS — a `laserslam slam` run on a segment of the MIT
# CSAIL log, its run.mcap decoded by Foxglove's libraries (decode_run.mjs). Exit 77 (skipped)
# when the datasets or the npm packages (scripts/install-node-deps) are absent.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="$1"
log="$2/csail/mit-csail.clf.gz"
if [ ! -f "$log" ]; then echo "skipped: $log not found"; exit 77; fi
if [ ! -d "$here/node_modules/@mcap/core" ]; then
  echo "skipped: npm packages not installed (scripts/install-node-deps)"; exit 77
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# head closes the pipe early: zcat's SIGPIPE is expected, not a failure.
zcat "$log" | grep -v '^#' | head -300 > "$work/segment.log" || true
[ -s "$work/segment.log" ] || { echo "no scans read from $log"; exit 1; }
"$cli" slam --log "$work/segment.log" --config "$here/../../configs/slam.yaml" \
  --out "$work/out" --particles 4 --quiet
node "$here/decode_run.mjs" "$work/out/run.mcap" "$work/out/map.pgm"
