//! A smooth-joint calibration keeps every test of every iteration: asked again, a finished
//! iteration is read back and measures the same to the last bit; a planar test stopped
//! mid-shear continues from its checkpoint and ends where an uninterrupted one ends.
//! (At the study's particle size one iteration outlasts a session, so this is what lets
//! `shearbox calibrate-joint --quality standard` finish at all.)

use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use shearbox::labs::normal_deformability::NormalDeformabilitySpec;
use shearbox::laws::SmoothJointProps;
use shearbox::scene::{Quality, presets};
use shearbox::study::StudyError;
use shearbox::study::joint_calibration::{CalibrationRuns, TestEvent};

use crate::common::scratch_dir as temp_dir;

/// A small planar genesis specimen (draft particles, 40 × 16 mm, about 500 disks), short
/// tests: the machinery, not the calibrated values, is under test.
fn runs(dir: &Path, stop: &'static AtomicBool) -> CalibrationRuns {
    let mut scene = presets::preset("planar-genesis").unwrap();
    scene.quality = Quality::Draft;
    scene.specimen.length_mm = 40.0;
    scene.specimen.height_mm = 16.0;
    scene.test.max_shear_mm = 0.5;
    let spec = scene.resolve("test").unwrap();
    let normal = NormalDeformabilitySpec {
        specimen: spec.specimen.clone(),
        velocity_m_s: 0.05,
        max_stress_mpa: 2.0,
        secant_from_mpa: 0.5,
        secant_to_mpa: 1.5,
    };
    CalibrationRuns::new(dir, scene, normal, &[1.0, 2.0], 0.05).with_stop(stop)
}

fn collect(events: &Mutex<Vec<TestEvent>>) -> impl Fn(TestEvent) + Sync + '_ {
    move |e| events.lock().unwrap().push(e)
}

#[test]
fn a_calibration_reuses_finished_tests_and_resumes_a_stopped_one_exactly() {
    let never: &'static AtomicBool = Box::leak(Box::new(AtomicBool::new(false)));
    let stop: &'static AtomicBool = Box::leak(Box::new(AtomicBool::new(false)));
    let p1 = SmoothJointProps::from_mpa_per_mm(79.157, 40.6277, 0.8063);
    let p2 = SmoothJointProps::from_mpa_per_mm(60.0, 30.0, 0.75);

    // The reference: iteration 2 measured in one go, in its own folder.
    let whole = temp_dir("jcal-whole");
    let reference = runs(&whole, never).measure(2, p2, &|_| {}).unwrap();

    let cut = temp_dir("jcal-cut");
    let events = Mutex::new(Vec::new());
    let first = runs(&cut, never).measure(1, p1, &collect(&events)).unwrap();
    // Asked again, iteration 1 is read back: no test runs, the same numbers to the bit.
    events.lock().unwrap().clear();
    let again = runs(&cut, never).measure(1, p1, &collect(&events)).unwrap();
    assert_eq!(again, first);
    let ev = events.lock().unwrap().clone();
    assert_eq!(ev.len(), 3, "{ev:?}");
    assert!(
        ev.iter().all(|e| matches!(e, TestEvent::Reused(_))),
        "{ev:?}"
    );

    // Iteration 2 stopped once a planar test has a checkpoint on disk.
    let ckpt = cut.join("runs/it2-sn1/checkpoint.json");
    let c = runs(&cut, stop);
    let stopped = std::thread::scope(|s| {
        s.spawn(|| {
            while !ckpt.exists() {
                std::thread::sleep(Duration::from_millis(10));
            }
            stop.store(true, Ordering::SeqCst);
        });
        c.measure(2, p2, &|_| {})
    });
    assert!(
        matches!(stopped, Err(StudyError::Stopped(_))),
        "{stopped:?}"
    );
    assert!(ckpt.exists());

    // Continued: the stopped test resumes from its checkpoint, and the iteration measures
    // what the uninterrupted one did (the engine resumes exactly).
    events.lock().unwrap().clear();
    let resumed = runs(&cut, never).measure(2, p2, &collect(&events)).unwrap();
    let ev = events.lock().unwrap().clone();
    assert!(
        ev.iter()
            .any(|e| matches!(e, TestEvent::Resumed(n, mm) if n == "it2-sn1" && *mm > 0.0)),
        "{ev:?}"
    );
    assert_eq!(resumed, reference);
    assert!(!ckpt.exists(), "a finished test drops its checkpoint");
    // One genesis served both iterations: the joint's properties do not enter it.
    let stored = std::fs::read_dir(cut.join("specimens")).unwrap().count();
    assert_eq!(stored, 1);
    std::fs::remove_dir_all(&whole).unwrap();
    std::fs::remove_dir_all(&cut).unwrap();
}
