#!/usr/bin/env bash
# Starts the long runs (scripts/long_runs.sh) in the background, below everything else, on
# a copy of the release binary, so the foreground can rebuild target/ meanwhile without
# changing what the runs execute. What a new session on a fresh machine does first:
#   scripts/background.sh [COPY_DIR]        (default /tmp/shearbox-bin; log in COPY_DIR)
# The studies among them end with the session: by default 160 minutes from now (a session
# here is three hours and this is its first step; the rest is for committing what
# finished), or LONG_RUNS_MINUTES from now, or at LONG_RUNS_UNTIL (seconds since the
# epoch); LONG_RUNS_MINUTES=0 sets no end.
# Stop it with: pkill -f long_runs.sh; pkill -f "COPY_DIR/shearbox"
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-/tmp/shearbox-bin}
if pgrep -f "scripts/long_runs.sh" >/dev/null; then
    echo "long_runs.sh is already running (pgrep -af long_runs.sh)"
    exit 1
fi
start=$(date +%s)
cargo build --release --quiet
cargo build --release --quiet --example joint_load_share
mkdir -p "$dir"
minutes=${LONG_RUNS_MINUTES:-160}
if [ -z "${LONG_RUNS_UNTIL:-}" ] && [ "$minutes" -gt 0 ]; then
    # Counted from the start of this script: the build above takes minutes of the session.
    LONG_RUNS_UNTIL=$((start + 60 * minutes))
fi
export LONG_RUNS_UNTIL=${LONG_RUNS_UNTIL:-}
cp target/release/shearbox "$dir/shearbox"
cp target/release/examples/joint_load_share "$dir/joint_load_share"
setsid nohup nice -n 19 scripts/long_runs.sh "$dir/shearbox" >"$dir/long_runs.out" 2>&1 &
sleep 2
# The kernel groups a setsid job in its own autogroup and `nice` orders processes only
# within a group (docs/studies/long-runs.md): lower the group too, so a foreground build
# or test still gets the cores it asks for.
for p in $(pgrep -f "long_runs.sh|$dir/shearbox"); do
    echo 19 >"/proc/$p/autogroup" 2>/dev/null || true
done
echo "long runs started in the background: log $dir/long_runs.out${LONG_RUNS_UNTIL:+; studies end by $(date -d @"$LONG_RUNS_UNTIL" +%H:%M)}"
