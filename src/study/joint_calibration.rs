//! A smooth-joint calibration (`labs::joint_calibration`) that survives a stop and the end
//! of a session. At the study's particle size one iteration is five tests of about 34 000
//! disks, longer than a session on two cores when anything else runs, so none of it may be
//! lost:
//!
//! - every planar test of every iteration is a run folder in the study's layout
//!   (`DIR/runs/it2-sn3/`), checkpointed as it shears and continued from there;
//! - the normal deformability test has no resumable state yet; it is kept once finished
//!   (`DIR/runs/it2-normal/result.json` and its `curve.csv`);
//! - the genesis is stored once (`DIR/specimens/`): the joint's properties do not enter
//!   it (`SpecimenStore::joint_blind`).
//!
//! The same command again replays the finished iterations from their files. Histories and
//! results round-trip f64 exactly, so the update rule gives the same next properties and
//! the calibration goes on where it stopped; a changed argument changes the scenes, and a
//! run folder of another scene is refused (`StudyError::Stale`) rather than reused.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::plan::PlannedRun;
use super::run_files::{self, RunStatus};
use super::run_one::{Outcome, Progress, execute};
use super::specimens::SpecimenStore;
use super::{StudyError, io_error};
use crate::labs::direct_shear::ShearRecord;
use crate::labs::joint_calibration::{JointMeasurement, measurement};
use crate::labs::normal_deformability::{self, NormalDeformabilitySpec, NormalRecord};
use crate::laws::SmoothJointProps;
use crate::output;
use crate::scene::Scene;

/// What one test of an iteration is doing, for the caller to show.
#[derive(Clone, Debug, PartialEq)]
pub enum TestEvent {
    /// Finished in an earlier call: its files are used.
    Reused(String),
    /// Continues from its checkpoint at this shear displacement (mm).
    Resumed(String, f64),
    Started(String),
    /// A checkpoint or result that could not be used, and why (the test starts again).
    Discarded(String, String),
    Finished(String),
}

/// The normal deformability test's result as kept: the spec it ran (the joint's
/// properties included), so a result is reused only for the very test asked for.
#[derive(Serialize, Deserialize)]
struct NormalResult {
    spec: NormalDeformabilitySpec,
    system_normal_stiffness_mpa_per_mm: f64,
}

pub struct CalibrationRuns {
    dir: PathBuf,
    /// The planar test's scene (quality, shear distance, profile, seed); each run takes
    /// the iteration's joint properties and its normal stress.
    scene: Scene,
    normal: NormalDeformabilitySpec,
    normal_stresses: Vec<f64>,
    checkpoint_every_mm: f64,
    specimens: SpecimenStore,
    /// The planar tests checkpoint and return when it is set (the process's own flag
    /// unless `with_stop` gives another).
    stop: &'static AtomicBool,
}

impl CalibrationRuns {
    pub fn new(
        dir: &Path,
        scene: Scene,
        normal: NormalDeformabilitySpec,
        normal_stresses: &[f64],
        checkpoint_every_mm: f64,
    ) -> Self {
        CalibrationRuns {
            dir: dir.to_path_buf(),
            scene,
            normal,
            normal_stresses: normal_stresses.to_vec(),
            checkpoint_every_mm,
            specimens: SpecimenStore::joint_blind(dir),
            stop: crate::stop::flag(),
        }
    }

    pub fn with_stop(self, stop: &'static AtomicBool) -> Self {
        CalibrationRuns { stop, ..self }
    }

    /// The planar test of iteration `number` at `sn` MPa.
    pub fn planar_run(
        &self,
        number: usize,
        props: SmoothJointProps,
        sn: f64,
    ) -> Result<PlannedRun, StudyError> {
        let name = format!("it{number}-sn{sn}");
        let mut scene = self.scene.clone();
        scene.name = format!("joint-calibration-{name}");
        scene.description =
            format!("smooth-joint calibration, iteration {number}: planar test at {sn} MPa");
        scene.joint.sj_normal_stiffness_mpa_per_mm = Some(props.kn_per_area / 1e9);
        scene.joint.sj_shear_stiffness_mpa_per_mm = Some(props.ks_per_area / 1e9);
        scene.joint.sj_friction = Some(props.friction);
        scene.test.normal_stress_mpa = sn;
        let mut spec = scene.resolve(&scene.name)?;
        // The iteration's own values, not their MPa/mm round trip through the scene.
        spec.specimen.smooth_joint = props;
        Ok(PlannedRun {
            name,
            profile: scene.joint.profile.clone(),
            method: scene.joint.method.name().to_string(),
            normal_stress_mpa: sn,
            seed: scene.seed,
            variant: String::new(),
            scene,
            spec,
        })
    }

    /// One iteration's tests, side by side (they share nothing but the specimen they copy,
    /// and one DEM run scales poorly over two cores at these sizes; each is deterministic
    /// alone, so the result does not depend on the thread count).
    pub fn measure(
        &self,
        number: usize,
        props: SmoothJointProps,
        on_event: &(dyn Fn(TestEvent) + Sync),
    ) -> Result<JointMeasurement, StudyError> {
        let runs = self
            .normal_stresses
            .iter()
            .map(|&sn| self.planar_run(number, props, sn))
            .collect::<Result<Vec<_>, _>>()?;
        let (normal, histories) = rayon::join(
            || self.normal_test(number, props, on_event),
            || {
                runs.par_iter()
                    .map(|r| self.planar_test(r, on_event))
                    .collect::<Result<Vec<_>, _>>()
            },
        );
        let histories = histories?;
        Ok(measurement(normal?, &self.normal_stresses, &histories))
    }

    fn planar_test(
        &self,
        run: &PlannedRun,
        on_event: &(dyn Fn(TestEvent) + Sync),
    ) -> Result<Vec<ShearRecord>, StudyError> {
        let dir = self.dir.join("runs").join(&run.name);
        let name = || run.name.clone();
        match run_files::status(&dir, &run.scene)? {
            RunStatus::Finished(_) => {
                on_event(TestEvent::Reused(name()));
                return run_files::read_history(&dir);
            }
            RunStatus::Rerun(why) => on_event(TestEvent::Discarded(name(), why)),
            RunStatus::Pending => {}
        }
        let outcome = execute(
            run,
            &dir,
            self.checkpoint_every_mm,
            &self.specimens,
            self.stop,
            &mut |p| match p {
                Progress::Resumed(at) => on_event(TestEvent::Resumed(name(), at)),
                Progress::Fresh => on_event(TestEvent::Started(name())),
                Progress::Discarded(why) => on_event(TestEvent::Discarded(name(), why)),
                Progress::Fraction(_) => {}
            },
        )?;
        match outcome {
            Outcome::Finished(_) => {
                on_event(TestEvent::Finished(name()));
                run_files::read_history(&dir)
            }
            Outcome::Stopped(at) => Err(StudyError::Stopped(format!(
                "{} at {at:.3} mm of shear (checkpoint in {})",
                run.name,
                dir.display()
            ))),
        }
    }

    fn normal_test(
        &self,
        number: usize,
        props: SmoothJointProps,
        on_event: &(dyn Fn(TestEvent) + Sync),
    ) -> Result<f64, StudyError> {
        let name = format!("it{number}-normal");
        let dir = self.dir.join("runs").join(&name);
        let path = dir.join("result.json");
        let mut spec = self.normal.clone();
        spec.specimen.smooth_joint = props;
        if let Ok(text) = std::fs::read_to_string(&path) {
            match serde_json::from_str::<NormalResult>(&text) {
                Ok(r) if r.spec == spec => {
                    on_event(TestEvent::Reused(name));
                    return Ok(r.system_normal_stiffness_mpa_per_mm);
                }
                Ok(_) => {
                    return Err(StudyError::Stale {
                        dir: dir.display().to_string(),
                    });
                }
                Err(e) => on_event(TestEvent::Discarded(
                    name.clone(),
                    format!("result.json is damaged or cut short ({e})"),
                )),
            }
        }
        on_event(TestEvent::Started(name.clone()));
        let specimen = self
            .specimens
            .get(&spec.specimen)
            .map_err(|why| StudyError::Io {
                path: dir.display().to_string(),
                why,
            })?;
        let result = normal_deformability::run_on(&spec, specimen).map_err(|e| {
            if crate::stop::requested() {
                StudyError::Stopped(format!(
                    "{name} (the normal deformability test keeps nothing until it finishes)"
                ))
            } else {
                io_error(&dir, e)
            }
        })?;
        std::fs::create_dir_all(&dir).map_err(|e| io_error(&dir, e))?;
        output::write_csv::<NormalRecord>(&dir.join("curve.csv"), &result.records)?;
        // Written last: its presence marks the test done.
        output::write_json(
            &path,
            &NormalResult {
                spec,
                system_normal_stiffness_mpa_per_mm: result.system_normal_stiffness_mpa_per_mm,
            },
        )?;
        on_event(TestEvent::Finished(name));
        Ok(result.system_normal_stiffness_mpa_per_mm)
    }

    /// Deletes the stored genesis once the calibration is over (the run folders stay: they
    /// are what the calibrated values rest on).
    pub fn clear_specimens(&self) -> std::io::Result<()> {
        self.specimens.clear()
    }
}
