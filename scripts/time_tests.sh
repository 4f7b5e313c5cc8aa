#!/bin/bash
# Times every test of the heaviest test modules one by one (one test thread each), to see
# where the suite's time goes: `scripts/time_tests.sh [MODULE …]` after
# `cargo test --release --workspace --no-run` (`all` times every test of the three
# binaries). The modules are files of the three test binaries (tests/library, tests/cli,
# tests/figures). Prints CPU seconds (user + system: what another load on the machine
# barely changes), wall seconds, exit code and name.
cd "$(dirname "$0")/.."
mods=("$@")
[ ${#mods[@]} -eq 0 ] && mods=(direct_shear determinism bonded_rock study_specimens stability study_ci study_resume study_frontier cli_batch joint_calibration_resume lab_interface)
t=$(mktemp)
for b in library cli figures; do
  bin=$(ls -t target/release/deps/$b-* 2>/dev/null | grep -v '\.d$' | head -1)
  [ -z "$bin" ] && { echo "no binary for $b (build the tests first)"; continue; }
  for name in $($bin --list 2>/dev/null | grep ': test' | sed 's/: test//'); do
    m=${name%%::*}
    if [ "${mods[0]}" != all ] && [[ ! " ${mods[*]} " == *" $m "* ]]; then continue; fi
    /usr/bin/time -f "%U %S %e" -o "$t" "$bin" --exact "$name" --test-threads 1 >/dev/null 2>&1; rc=$?
    read -r u s e < "$t"
    printf "%7.1f %7.1f %s %s::%s\n" "$(echo "$u + $s" | bc)" "$e" $rc "$b" "$name"
  done
done
rm -f "$t"
