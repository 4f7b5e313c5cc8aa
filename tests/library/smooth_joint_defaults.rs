//! The smooth joint's default micro-properties by particle size (docs/model.md, "Smooth
//! joint defaults by particle size"): a scene that leaves them out takes the calibration
//! made nearest its joint's particle size, its run folder keeps the values it ran with,
//! values a scene sets hold at every size, and a run on a calibration made at another size
//! says so in its warnings.

use shearbox::laws::SmoothJointProps;
use shearbox::scene::{Quality, Scene, joint_defaults, presets};
use shearbox::study::{Plan, presets as studies};

fn scene(quality: Quality) -> Scene {
    let mut s = presets::preset("planar-genesis").unwrap();
    s.quality = quality;
    s
}

fn props(c: &joint_defaults::JointCalibration) -> SmoothJointProps {
    SmoothJointProps::from_mpa_per_mm(
        c.normal_stiffness_mpa_per_mm,
        c.shear_stiffness_mpa_per_mm,
        c.friction,
    )
}

#[test]
fn a_scene_without_values_takes_the_calibration_nearest_its_particle_size() {
    for q in [Quality::Draft, Quality::Standard, Quality::Paper] {
        let s = scene(q);
        let dmin = s.joint_dmin_mm();
        let c = joint_defaults::nearest(dmin);
        let spec = s.resolve("test").unwrap();
        assert_eq!(spec.specimen.smooth_joint, props(c), "{q:?}");
        // The run folder's scene names the values, and runs the same spec.
        let kept = Scene::parse(&s.run_toml().unwrap(), "scene.toml").unwrap();
        assert_eq!(
            kept.joint.sj_normal_stiffness_mpa_per_mm,
            Some(c.normal_stiffness_mpa_per_mm)
        );
        assert_eq!(kept.resolve("scene.toml").unwrap(), spec, "{q:?}");
        // Far from every calibration (by more than ×1.5) the run says so.
        let ratio = (c.dmin_mm / dmin).max(dmin / c.dmin_mm);
        assert_eq!(
            !spec.input_warnings.is_empty(),
            ratio > joint_defaults::NEAR_RATIO,
            "{q:?}: {:?}",
            spec.input_warnings
        );
    }
}

#[test]
fn values_a_scene_sets_hold_at_every_particle_size_without_a_warning() {
    for q in [Quality::Draft, Quality::Paper] {
        let mut s = scene(q);
        s.joint.sj_normal_stiffness_mpa_per_mm = Some(123.0);
        s.joint.sj_shear_stiffness_mpa_per_mm = Some(45.0);
        s.joint.sj_friction = Some(0.7);
        let spec = s.resolve("test").unwrap();
        assert_eq!(
            spec.specimen.smooth_joint,
            SmoothJointProps::from_mpa_per_mm(123.0, 45.0, 0.7)
        );
        assert!(spec.input_warnings.is_empty(), "{:?}", spec.input_warnings);
    }
    // A calibration's values copied to a size far from it are flagged all the same.
    let coarse = &joint_defaults::CALIBRATIONS[0];
    let mut s = scene(Quality::Draft);
    s.specimen.dmin_mm = Some(coarse.dmin_mm / 3.0);
    s.specimen.dmax_mm = Some(coarse.dmin_mm / 2.0);
    s.joint.sj_normal_stiffness_mpa_per_mm = Some(coarse.normal_stiffness_mpa_per_mm);
    s.joint.sj_shear_stiffness_mpa_per_mm = Some(coarse.shear_stiffness_mpa_per_mm);
    s.joint.sj_friction = Some(coarse.friction);
    let spec = s.resolve("test").unwrap();
    assert!(
        spec.input_warnings
            .iter()
            .any(|w| w.contains("calibrated with Dmin")),
        "{:?}",
        spec.input_warnings
    );
}

/// The committed draft studies of model revision 1 ran with the draft calibration written
/// into their scene.toml; planned again they must be the same scenes to the byte, or
/// every finished run would count as another run's and be run again.
#[test]
fn the_committed_draft_runs_are_the_scenes_a_study_plans_today() {
    let (mut spec, file) = studies::load("planar").unwrap();
    spec.quality = "draft".into();
    let plan = Plan::new(spec, &file).unwrap();
    let dir = std::path::Path::new("docs/studies/revision-1/planar-draft/runs");
    for run in &plan.runs {
        let path = dir.join(&run.name).join("scene.toml");
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(run.scene.run_toml().unwrap(), committed, "{}", run.name);
    }
}

/// The committed frontier runs at standard particles (the 0.5–0.75 mm and 1 m/s variants)
/// and the references keep their run ids through changes of draft's defaults: their
/// scene.toml, planned again today, is the same to the byte (draft's shorter servo
/// integral is written out; standard's 2 000 steps stays out, as it always was).
#[test]
fn the_committed_standard_frontier_runs_are_the_scenes_a_study_plans_today() {
    let mut compared = 0;
    for study in ["frontier", "reference"] {
        let (spec, file) = studies::load(study).unwrap();
        let plan = Plan::new(spec, &file).unwrap();
        let dir = std::path::Path::new("docs/studies/revision-1")
            .join(study)
            .join("runs");
        for run in plan
            .runs
            .iter()
            .filter(|r| r.scene.quality != Quality::Draft)
        {
            let path = dir.join(&run.name).join("scene.toml");
            if let Ok(committed) = std::fs::read_to_string(&path) {
                assert_eq!(run.scene.run_toml().unwrap(), committed, "{}", run.name);
                compared += 1;
            }
        }
    }
    // Six were committed when this test was written (0.5–0.75 mm on four cases, 1 m/s on
    // two); a folder renamed or lost should fail here rather than compare nothing.
    assert!(compared >= 6, "{compared} committed runs compared");
}
