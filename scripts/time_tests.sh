#!/bin/bash
# Times every test of the heaviest test binaries one by one (one test thread each), to see
# where the suite's time goes: `scripts/time_tests.sh [BINARY …]` after
# `cargo test --release --workspace --no-run`. Prints seconds, exit code and name.
cd "$(dirname "$0")/.."
bins=("$@")
[ ${#bins[@]} -eq 0 ] && bins=(direct_shear determinism bonded_rock study_specimens stability study_ci study_resume cli_batch joint_calibration_resume)
for t in "${bins[@]}"; do
  bin=$(ls -t target/release/deps/$t-* 2>/dev/null | grep -v '\.d$' | head -1)
  [ -z "$bin" ] && { echo "no binary for $t (build the tests first)"; continue; }
  for name in $($bin --list 2>/dev/null | grep ': test' | sed 's/: test//'); do
    s=$(date +%s.%N)
    $bin --exact "$name" --test-threads 1 >/dev/null 2>&1; rc=$?
    e=$(date +%s.%N)
    printf "%7.1f %s %s::%s\n" "$(echo "$e - $s" | bc)" $rc "$t" "$name"
  done
done
