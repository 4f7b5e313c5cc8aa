//! A study stopped mid-run (the stop flag Ctrl-C sets) leaves a checkpoint in the run's
//! folder; the next call continues from it, not from scratch, and ends where an
//! uninterrupted run ends.

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use shearbox::study::{Plan, RunnerOptions, StudySpec, presets, run_files, run_plan};

use crate::common::scratch_dir as temp_dir;

/// The `ci` study cut to one run of 0.75 mm, checkpointing every 0.25 mm.
fn one_run_spec() -> StudySpec {
    let mut s = presets::preset("ci").unwrap().unwrap();
    s.normal_stresses_mpa = vec![1.0];
    s.max_shear_mm = 0.75;
    s.checkpoint_every_mm = 0.25;
    s
}

fn summary(dir: &Path) -> shearbox::labs::direct_shear::ShearSummary {
    run_files::read_summary(dir).expect("a finished summary")
}

#[test]
fn a_stopped_study_resumes_from_its_checkpoints_to_the_same_result() {
    let plan = Plan::new(one_run_spec(), "ci-one").unwrap();
    let run = &plan.runs[0];
    let opts = RunnerOptions::default();

    let whole = temp_dir("study-whole");
    let never = AtomicBool::new(false);
    let r = run_plan(&plan, &whole, &opts, &never, &|_| {}).unwrap();
    assert_eq!(r.ran, 1);
    let reference = summary(&plan.run_dir(&whole, run));

    // Stop as soon as the first checkpoint is on disk.
    let cut = temp_dir("study-cut");
    let stop = AtomicBool::new(false);
    let ckpt = plan.run_dir(&cut, run).join(run_files::CHECKPOINT);
    let stopped = std::thread::scope(|s| {
        s.spawn(|| {
            while !ckpt.exists() {
                std::thread::sleep(Duration::from_millis(20));
            }
            stop.store(true, Ordering::SeqCst);
        });
        run_plan(&plan, &cut, &opts, &stop, &|_| {}).unwrap()
    });
    assert_eq!((stopped.ran, stopped.stopped), (0, 1), "{stopped:?}");
    assert!(ckpt.exists());
    assert!(run_files::read_summary(&plan.run_dir(&cut, run)).is_none());

    let resumed = run_plan(&plan, &cut, &opts, &never, &|_| {}).unwrap();
    assert_eq!((resumed.ran, resumed.resumed), (1, 1), "{resumed:?}");
    assert!(!ckpt.exists(), "a finished run drops its checkpoint");
    let s = summary(&plan.run_dir(&cut, run));
    // The engine resumes exactly and does not depend on the thread count.
    assert_eq!(s.peak_shear_stress_mpa, reference.peak_shear_stress_mpa);
    assert_eq!(s.shear_disp_at_peak_mm, reference.shear_disp_at_peak_mm);
    assert_eq!(
        s.residual_shear_stress_mpa,
        reference.residual_shear_stress_mpa
    );
    assert_eq!(s.steps, reference.steps);
    std::fs::remove_dir_all(&whole).unwrap();
    std::fs::remove_dir_all(&cut).unwrap();
}
