#!/usr/bin/env bash
# The long draft studies of the current model revision, in turn, into the repository
# (docs/studies/revision-1/NAME-draft): a session's machine does not outlive it, so the
# finished run folders are committed as they land and the next session's same command
# skips them (docs/studies/long-runs.md). Usage: scripts/long_runs.sh [BINARY]
# Run it in the background, below everything else:
#   setsid nohup nice -n 19 scripts/long_runs.sh /path/to/shearbox > long_runs.out 2>&1 &
set -uo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/shearbox}
for name in sawtooth planar bond-removal smooth-joint; do
    "$bin" study "$name" --quality draft --out "docs/studies/revision-1/$name-draft" || exit $?
done
