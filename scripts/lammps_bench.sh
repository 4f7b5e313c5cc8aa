#!/usr/bin/env bash
# Side by side with LAMMPS (Debian package `lammps`) on the same dense 2D packing, one and
# two threads/ranks. Never run in CI. Usage: scripts/lammps_bench.sh [N] [STEPS] [ROUNDS]
#
# The rounds alternate LAMMPS and Shearbox, so a shared host's load falls on both alike;
# each line is one round, and the last lines give the two-core ratio of the best rates and
# the median of the rounds' own ratios (a round's two runs are seconds apart). On a host
# whose neighbours come and go, the same binary's rate moved by 1.5x within minutes
# (session 33), so quote the median of several rounds, not one.
# PAUSE_PIDS="PID ..." stops those processes (a background study) for the measurement and
# continues them at the end, however the script ends.
set -euo pipefail
if [ -n "${PAUSE_PIDS:-}" ]; then
  # shellcheck disable=SC2086
  trap 'kill -CONT $PAUSE_PIDS 2>/dev/null || true' EXIT
  # shellcheck disable=SC2086
  kill -STOP $PAUSE_PIDS
fi
n=${1:-80000}
steps=${2:-2000}
rounds=${3:-1}
here=$(cd "$(dirname "$0")" && pwd)
command -v lmp >/dev/null || { echo "lmp not found: apt-get install lammps"; exit 1; }
cargo build --release --quiet
shearbox="$here/../target/release/shearbox"
# The copy of the hot loops the binary runs by itself (src/step/simd.rs).
code=baseline
grep -q avx2 /proc/cpuinfo && grep -q fma /proc/cpuinfo && code=wide

# M pair updates per second of LAMMPS on $1 ranks.
lammps() {
  local out loop neigh
  out=$(mpirun --allow-run-as-root -np "$1" lmp -var N "$n" -var STEPS "$steps" -in "$here/lammps/in.dense2d" -log none -echo none 2>/dev/null || \
        OMP_NUM_THREADS=1 lmp -var N "$n" -var STEPS "$steps" -in "$here/lammps/in.dense2d" -log none -echo none)
  loop=$(echo "$out" | awk '/^Loop time/ {print $4}')
  neigh=$(echo "$out" | awk '/^Total # of neighbors/ {print $6}')
  python3 -c "print(f'{$neigh*$steps/$loop/1e6:.1f}')"
}

# M contact updates per second of Shearbox on $1 threads (the bench's fifth column).
shearbox_rate() {
  "$shearbox" bench --what engine --sizes "$n" --work $((n * steps / 2)) --thread-counts "$1" --code "$code" \
    | awk -v n="$n" -v t="$1" '$1 == n && $2 == t {r = $5} END {print r}'
}

ratios=()
best_l2=0
best_s2=0
for r in $(seq 1 "$rounds"); do
  l1=$(lammps 1)
  s1=$(shearbox_rate 1)
  l2=$(lammps 2)
  s2=$(shearbox_rate 2)
  ratio=$(python3 -c "print(f'{$s2/$l2:.2f}')")
  ratios+=("$ratio")
  best_l2=$(python3 -c "print(max($best_l2, $l2))")
  best_s2=$(python3 -c "print(max($best_s2, $s2))")
  echo "round $r: lammps 1 rank $l1, 2 ranks $l2 M pair updates/s; shearbox 1 thread $s1, 2 threads $s2 M/s; two cores ${ratio}x"
done
python3 - "$best_s2" "$best_l2" "${ratios[@]}" <<'EOF'
import statistics, sys
s2, l2, *ratios = map(float, sys.argv[1:])
print(f"two cores, best rates: shearbox {s2:.1f} / lammps {l2:.1f} M/s = {s2 / l2:.2f}x")
print(f"two cores, median of {len(ratios)} rounds' ratios: {statistics.median(ratios):.2f}x "
      f"(range {min(ratios):.2f}-{max(ratios):.2f}x)")
EOF
