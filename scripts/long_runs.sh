#!/usr/bin/env bash
# The long runs of the current model revision, in turn, into the repository
# (docs/studies/revision-1/): a session's machine does not outlive it, so the finished
# run folders are committed as they land and the next session's same command skips them
# (docs/studies/long-runs.md). Usage: scripts/long_runs.sh [BINARY]
# With LONG_RUNS_UNTIL (seconds since the epoch) set, as scripts/background.sh sets it to
# the session's end, the studies stop there and start only the runs that fit before it
# (`study --time-limit --only-what-fits`): a run cut at the end of a session whose
# machine goes away is lost, so the end of the session goes to cheaper runs instead.
# Run it in the background, below everything else:
#   setsid nohup nice -n 19 scripts/long_runs.sh /path/to/shearbox > long_runs.out 2>&1 &
# then lower its autogroup too: for p in $(pgrep -f shearbox); do echo 19 > /proc/$p/autogroup; done
set -uo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/shearbox}
out=docs/studies/revision-1
until=${LONG_RUNS_UNTIL:-}
# A study in the time left: status 75 (runs left for a later call) lets the next study
# fill the rest of the session; past the end, stop.
study_in_time() {
    if [ -z "$until" ]; then
        "$bin" study "$@"
        return $?
    fi
    local left=$((until - $(date +%s)))
    if [ "$left" -le 60 ]; then
        echo "the session ends: stop before $*"
        exit 0
    fi
    # One run at a time on both cores: each finishes in about half the time two side by
    # side would take, so an hour's run fits where two-hour ones would not.
    "$bin" study "$@" --time-limit "${left}s" --only-what-fits --runs-at-once 1
    local rc=$?
    if [ "$rc" -eq 75 ]; then
        runs_left=yes
        return 0
    fi
    return "$rc"
}
runs_left=
# A single command whose run in flight a session's end would lose: start it only with
# about MINUTES left (a later session runs it instead).
fits() {
    [ -z "$until" ] && return 0
    local left=$(((until - $(date +%s)) / 60))
    if [ "$left" -lt "$1" ]; then
        echo "not starting $2: $left min left, it needs about $1"
        return 1
    fi
}
# The draft studies behind the README's tables come after the references (below): since
# session 27 draft's servo integral is 100 steps, so their runs of the 2 000 steps before
# are other scenes and run again, and the references are what issue 16 waits on.
draft_studies() {
    for name in smooth-joint planar jrc sawtooth bond-removal; do
        study_in_time "$name" --quality draft --out "$out/$name-draft" || exit $?
    done
}
# The smooth joint calibrated at the study's particle size (issue 12), from the draft
# calibration's values; each planar test is a run folder under the work folder, its
# finished ones kept in the repository.
cal=$out/calibration-standard
"$bin" calibrate-joint --quality standard --normal-velocity 0.05 \
    --start-normal-stiffness 79.157 --start-shear-stiffness 40.6277 --start-friction 0.8063 \
    --work "$cal/work" --out "$cal/smooth-joint-standard.toml" || exit $?
# What the study's own micro-values (k̄n 200, k̄s 50 MPa/mm, μj 0.78) give at its
# particle size (issue 12): the calibration's measurements, one iteration of them.
own=$out/study-values-standard
"$bin" calibrate-joint --quality standard --normal-velocity 0.05 --max-iterations 1 \
    --start-normal-stiffness 200 --start-shear-stiffness 50 --start-friction 0.78 \
    --work "$own/work" --out "$own/smooth-joint-study-values.toml" || exit $?
# The servo's hold of σn while shearing at paper resolution (issue 16, item 4): the
# README's main job at 137 000 disks, 0.2 mm of shear, the record every 0.005 mm.
# A checkpoint every 0.02 mm: a session that ends mid-shear leaves one, and the next
# continues from it instead of repeating the genesis.
paper=$out/servo-paper/run
if [ -e "$paper/summary.json" ]; then
    :
elif [ -e "$paper/checkpoint.json" ]; then
    "$bin" resume "$paper" --threads 2 || exit $?
elif fits 50 "the paper servo run (genesis 21 min, then 0.2 mm of shear)"; then
    "$bin" run default --batch --quality paper --threads 2 --set test.max_shear_mm=0.2 \
        --set output.figures=false --checkpoint-every 0.02 --out "$paper" --replace || exit $?
fi
# Everything below runs shear box genesis at the study's particle size with the smooth
# joint's default values, the calibration nearest that size: until the standard
# calibration is listed (src/scene/joint_defaults.rs, CALIBRATIONS) that is draft's, and
# the runs would be stale once it is. A session that has listed it says so with this file.
if [ ! -e "$cal/presets-updated" ]; then
    echo "stop: list $cal/smooth-joint-standard.toml in src/scene/joint_defaults.rs (CALIBRATIONS), then touch $cal/presets-updated and rerun"
    exit 0
fi
# The converged references of the speed–accuracy frontier (issue 16): 12 runs at the
# study's rock particle size and shear velocity, about an hour each, then the frontier
# against them (docs/frontier.md): 68 runs, cheapest first, whose cheap ones fill the end
# of a session the next reference run would not fit in.
study_in_time reference --out "$out/reference" || exit $?
draft_studies
study_in_time frontier --out "$out/frontier" || exit $?
[ -z "$runs_left" ] || exit 0
# Fig. 9 on the study's whole specimen at its particle size, with the standard smooth-joint
# defaults (issue 12, item 3; docs/studies/fig9.md had a quarter of it, 50 × 20 mm): seeds
# 1–3, each resumable from its folder's checkpoint (`examples/joint_load_share.rs`), once
# the references and the frontier are done.
load_share=$(dirname "$bin")/joint_load_share
if [ -x "$load_share" ]; then
    for seed in 3 1 2; do
        d=$out/fig9-std-full/seed$seed
        if ! grep -q "^# finished" "$d/joint_load.txt" 2>/dev/null; then
            "$load_share" planar-smooth-joint standard "$seed" 1.6 0.05 "$d" - || exit $?
        fi
    done
fi

