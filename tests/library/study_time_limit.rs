//! A study with a time limit (`study --time-limit`, docs/studies/cluster.md): at the limit
//! the runs in flight write their checkpoints and stop; with `only_what_fits` a run that
//! the cost model says cannot finish in the time left is not started at all.

use std::sync::Mutex;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

use shearbox::study::time_limit::TimeLimit;
use shearbox::study::{Plan, RunnerOptions, StudyEvent, StudySpec, presets, run_files, run_plan};

use crate::common::scratch_dir as temp_dir;

/// The `ci` study cut to one run of 0.75 mm, checkpointing every 0.25 mm.
fn one_run_spec() -> StudySpec {
    let mut s = presets::preset("ci").unwrap().unwrap();
    s.normal_stresses_mpa = vec![1.0];
    s.max_shear_mm = 0.75;
    s.checkpoint_every_mm = 0.25;
    s
}

#[test]
fn a_run_that_cannot_fit_is_not_started_and_leaves_nothing_behind() {
    let plan = Plan::new(presets::preset("ci").unwrap().unwrap(), "ci").unwrap();
    let out = temp_dir("study-fit");
    let never = AtomicBool::new(false);
    // A draft run is some 4 000 disks over 100 000 steps and more: tens of seconds on
    // the fastest core (the cost model's genesis alone is 2.7·10⁸ particle-steps), times
    // the first margin of 1.5; five seconds leave room for the rate's measurement (0.1 s).
    // One run at a time (`runs_at_once`), on every thread: the plan says so.
    let opts = RunnerOptions {
        time_limit: Some(TimeLimit::after(Duration::from_secs(5), true)),
        runs_at_once: 1,
        ..RunnerOptions::default()
    };
    let workers = Mutex::new(Vec::new());
    let r = run_plan(&plan, &out, &opts, &never, &|ev| {
        if let StudyEvent::Planned { workers: w, .. } = ev {
            workers.lock().unwrap().push(*w);
        }
    })
    .unwrap();
    assert_eq!(*workers.lock().unwrap(), [1]);
    assert_eq!((r.ran, r.stopped), (0, 0), "{r:?}");
    assert_eq!(r.deferred.len(), plan.runs.len(), "{r:?}");
    for (name, predicted_s) in &r.deferred {
        assert!(*predicted_s > 5.0, "{name}: predicted {predicted_s} s");
    }
    for run in &plan.runs {
        let dir = plan.run_dir(&out, run);
        assert!(!dir.join(run_files::CHECKPOINT).exists());
        assert!(run_files::read_summary(&dir).is_none());
    }
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn at_the_limit_a_run_in_flight_checkpoints_and_the_next_call_continues_it() {
    let plan = Plan::new(one_run_spec(), "ci-one").unwrap();
    let run = &plan.runs[0];
    let out = temp_dir("study-limit");
    let never = AtomicBool::new(false);
    // Not `only_what_fits`: the run starts, and its genesis alone outlasts the second
    // (a genesis is not cut; the limit is seen at the test's first chunk of steps).
    let opts = RunnerOptions {
        time_limit: Some(TimeLimit::after(Duration::from_secs(1), false)),
        ..RunnerOptions::default()
    };
    let r = run_plan(&plan, &out, &opts, &never, &|_| {}).unwrap();
    assert!(r.timed_out, "{r:?}");
    assert_eq!((r.ran, r.stopped), (0, 1), "{r:?}");
    let dir = plan.run_dir(&out, run);
    assert!(dir.join(run_files::CHECKPOINT).exists());
    assert!(run_files::read_summary(&dir).is_none());

    // The next call continues from the checkpoint, not from scratch, and stops again at
    // its own limit; that a resumed run ends as an uninterrupted one does is
    // `study_resume`'s test. A run with a checkpoint starts even under `only_what_fits`:
    // its progress is kept wherever its checkpoint is.
    let opts = RunnerOptions {
        time_limit: Some(TimeLimit::after(Duration::from_secs(1), true)),
        ..RunnerOptions::default()
    };
    let r = run_plan(&plan, &out, &opts, &never, &|_| {}).unwrap();
    assert_eq!((r.resumed, r.stopped), (1, 1), "{r:?}");
    assert!(r.deferred.is_empty() && r.timed_out, "{r:?}");
    assert!(dir.join(run_files::CHECKPOINT).exists());
    std::fs::remove_dir_all(&out).unwrap();
}
