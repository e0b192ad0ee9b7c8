#!/usr/bin/env bash
# tests/foxglove/check_record_mcap.sh CLI — `laserslam record --out FILE.mcap` against the LMS1xx
# emulator, ended by SIGINT, decoded by Foxglove's libraries (decode_record.mjs) and compared
# with a CARMEN recording of the same stream (the same scenario seed, the device's clock: the
# same scans). Exit 77 (skipped) when node or the npm packages (scripts/install-node-deps) are
# absent.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="$1"
if ! command -v node >/dev/null 2>&1; then echo "skipped: node not found"; exit 77; fi
if [ ! -d "$here/node_modules/@mcap/core" ]; then
  echo "skipped: npm packages not installed (scripts/install-node-deps)"; exit 77
fi
work="$(mktemp -d)"
emulator=""
cleanup() {
  if [ -n "$emulator" ]; then kill "$emulator" 2>/dev/null || true; wait "$emulator" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

# Serves the scenario in the background; sets $emulator (its pid) and $uri.
serve() {
  "$cli" sim --scenario wheelchair-outdoor --serve lms1xx --port 0 --seed 3 --time-scale 2 \
    > "$work/serve.out" 2> "$work/serve.err" &
  emulator=$!
  uri=""
  for _ in $(seq 100); do
    uri="$(grep -o 'lms1xx://[0-9.:]*' "$work/serve.out" || true)"
    [ -n "$uri" ] && return 0
    sleep 0.05
  done
  echo "the emulator gave no address:"; cat "$work/serve.err"; exit 1
}
stop_serving() {
  kill "$emulator"; wait "$emulator" 2>/dev/null || true; emulator=""
}

serve
"$cli" record --sensor "$uri?clock=device" --out "$work/run.clf" --max-scans 20 --quiet
stop_serving

serve
# SIGINT after 1 s: the file is closed as on a user's Ctrl-C, and record exits 0.
status=0
timeout --preserve-status -s INT 1 "$cli" record --sensor "$uri?clock=device" \
  --out "$work/run.mcap" --flush-interval 0.1 --quiet || status=$?
stop_serving
if [ "$status" -ne 0 ]; then echo "record exited $status after SIGINT"; exit 1; fi

node "$here/decode_record.mjs" "$work/run.mcap" "$work/run.clf"
