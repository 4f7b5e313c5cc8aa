#!/usr/bin/env bash
# Soak test of checkpoint and resume (issue 8): one long run interrupted with Ctrl-C
# (SIGINT) several times and resumed each time, compared byte for byte with the same run
# uninterrupted. Usage: scripts/soak.sh [SCENE] [QUALITY] [INTERRUPTIONS] [SECONDS_BETWEEN]
# e.g. scripts/soak.sh sawtooth25-genesis standard 5 120
set -euo pipefail
scene=${1:-sawtooth25-genesis}
quality=${2:-draft}
cuts=${3:-4}
gap=${4:-15}
bin=${SHEARBOX:-target/release/shearbox}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cargo build --release --quiet

echo "uninterrupted run of $scene ($quality) …"
"$bin" run "$scene" --batch --quality "$quality" --checkpoint-every 0.5 --out "$work/whole" 2> "$work/whole.log"

echo "the same run, interrupted $cuts times every ${gap}s …"
"$bin" run "$scene" --batch --quality "$quality" --checkpoint-every 0.5 --out "$work/cut" 2> "$work/cut.log" &
pid=$!
for k in $(seq 1 "$cuts"); do
  sleep "$gap"
  if ! kill -0 "$pid" 2>/dev/null; then echo "  the run finished before interruption $k"; break; fi
  kill -INT "$pid"; wait "$pid" || true
  echo "  interruption $k: $(grep -c . "$work/cut/history.csv") rows so far; resuming"
  "$bin" resume "$work/cut" 2>> "$work/cut.log" &
  pid=$!
done
wait "$pid"

for f in history.csv cracks.csv; do
  if cmp -s "$work/whole/$f" "$work/cut/$f"; then
    echo "$f: identical ($(wc -l < "$work/whole/$f") lines)"
  else
    echo "$f: DIFFERENT"; exit 1
  fi
done
echo "soak test passed"
