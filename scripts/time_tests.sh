#!/bin/bash
# Times every test of the heaviest test modules one by one (one test thread each), to see
# where the suite's time goes: `scripts/time_tests.sh [MODULE …]` after
# `cargo test --release --workspace --no-run`. The modules are files of the three test
# binaries (tests/library, tests/cli, tests/figures). Prints seconds, exit code and name.
cd "$(dirname "$0")/.."
mods=("$@")
[ ${#mods[@]} -eq 0 ] && mods=(direct_shear determinism bonded_rock study_specimens stability study_ci study_resume cli_batch joint_calibration_resume lab_interface)
for b in library cli figures; do
  bin=$(ls -t target/release/deps/$b-* 2>/dev/null | grep -v '\.d$' | head -1)
  [ -z "$bin" ] && { echo "no binary for $b (build the tests first)"; continue; }
  for m in "${mods[@]}"; do
    for name in $($bin --list 2>/dev/null | grep ': test' | sed 's/: test//' | grep "^$m::"); do
      s=$(date +%s.%N)
      $bin --exact "$name" --test-threads 1 >/dev/null 2>&1; rc=$?
      e=$(date +%s.%N)
      printf "%7.1f %s %s::%s\n" "$(echo "$e - $s" | bc)" $rc "$b" "$name"
    done
  done
done
