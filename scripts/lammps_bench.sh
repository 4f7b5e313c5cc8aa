#!/usr/bin/env bash
# Side by side with LAMMPS (Debian package `lammps`) on the same dense 2D packing, one and
# two threads/ranks. Never run in CI. Usage: scripts/lammps_bench.sh [N] [STEPS]
set -euo pipefail
n=${1:-80000}
steps=${2:-2000}
here=$(cd "$(dirname "$0")" && pwd)
command -v lmp >/dev/null || { echo "lmp not found: apt-get install lammps"; exit 1; }
for ranks in 1 2; do
  out=$(mpirun --allow-run-as-root -np "$ranks" lmp -var N "$n" -var STEPS "$steps" -in "$here/lammps/in.dense2d" -log none -echo none 2>/dev/null || \
        OMP_NUM_THREADS=1 lmp -var N "$n" -var STEPS "$steps" -in "$here/lammps/in.dense2d" -log none -echo none)
  loop=$(echo "$out" | awk '/^Loop time/ {print $4}')
  atoms=$(echo "$out" | awk '/^Loop time/ {print $12}')
  neigh=$(echo "$out" | awk '/^Total # of neighbors/ {print $6}')
  echo "lammps ranks=$ranks atoms=$atoms neighbour pairs=$neigh loop=${loop}s → $(python3 -c "print(f'{$neigh*$steps/$loop/1e6:.1f}')") M pair updates/s"
done
cargo build --release --quiet
"$here/../target/release/shearbox" bench --what engine --sizes "$n" --work $((n * steps / 2))
