#!/usr/bin/env bash
# The shear-velocity sweep behind the quasi-static threshold (docs/measurements.md,
# README "Speed against accuracy"): planar and 25° saw-tooth joints by shear box genesis,
# draft particles, CNL 1 MPa, 2 mm of shear, at 0.05–2 m/s, two runs at a time.
# Usage: scripts/velocity_sweep.sh [OUT_DIR] [SHEARBOX]   (defaults: out/velocity, target/release/shearbox)
set -euo pipefail
out=${1:-out/velocity}
bin=${2:-target/release/shearbox}
mkdir -p "$out/scenes"
for profile in planar sawtooth25; do
  for v in 0.05 0.1 0.2 0.5 1 2; do
    name="$profile-v$v"
    cat > "$out/scenes/$name.toml" <<TOML
name = "$name"
description = "$profile joint by shear box genesis, draft particles, CNL 1 MPa, $v m/s"
seed = 1
quality = "draft"

[joint]
profile = "$profile"
method = "genesis"

[test]
normal_stress_mpa = 1.0
shear_velocity_m_s = $v
max_shear_mm = 2.0
TOML
  done
done
ls "$out"/scenes/*.toml | xargs -P2 -I{} sh -c \
  'n=$(basename {} .toml); [ -f "'"$out"'/$n/summary.json" ] || "'"$bin"'" run {} --batch --threads 1 --out "'"$out"'/$n" > "'"$out"'/$n.log" 2>&1'
for f in "$out"/*/summary.json; do
  python3 - "$f" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print(sys.argv[1].split('/')[-2], f"I={d['inertial_number']:.2e} peak={d['peak_shear_stress_mpa']:.4f} raw={d['peak_shear_stress_raw_mpa']:.4f} at={d['shear_disp_at_peak_mm']:.2f} residual={d['residual_shear_stress_mpa']:.4f} dil={d['peak_dilation_deg']:.2f} wall={d['wall_seconds']:.0f}s")
PY
done
