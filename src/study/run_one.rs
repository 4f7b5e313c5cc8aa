//! One run of a study, in its own folder: from its checkpoint when it has one of the same
//! lab spec, else from scratch; to the end (then its results) or to the stop flag (then a
//! checkpoint). A failure keeps the history measured so far.

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use super::plan::PlannedRun;
use super::run_files;
use super::specimens::SpecimenStore;
use super::{StudyError, io_error};
use crate::folder_run::{Advance, Checkpoints, FolderResults, FolderRun, RunEnd};
use crate::labs::direct_shear::{DirectShear, ShearSummary};

/// Steps between checks of the stop flag, the checkpoint distance and the progress.
const CHUNK_STEPS: u64 = 500;

/// How a run ended.
pub(super) enum Outcome {
    Finished(Box<ShearSummary>),
    Stopped(f64),
}

/// What a run tells the scheduler as it goes.
pub(super) enum Progress {
    /// Continues from its checkpoint at this shear displacement (mm).
    Resumed(f64),
    /// Starts from scratch (the genesis comes first).
    Fresh,
    /// Its checkpoint could not be used, and why: it starts from scratch.
    Discarded(String),
    /// `DirectShear::progress` after a chunk of steps.
    Fraction(f64),
}

/// One run, from its checkpoint or from scratch, to the end or to the stop flag.
pub(super) fn execute(
    run: &PlannedRun,
    dir: &Path,
    checkpoint_every_mm: f64,
    specimens: &SpecimenStore,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Progress),
) -> Result<Outcome, StudyError> {
    std::fs::create_dir_all(dir).map_err(|e| io_error(dir, e))?;
    run_files::write_scene(dir, &run.scene)?;
    let test = match run_files::read_checkpoint(dir, &run.spec) {
        Ok(t) => {
            report(Progress::Resumed(t.shear_disp_mm()));
            t
        }
        Err(why) => {
            if !why.is_empty() {
                report(Progress::Discarded(why));
            }
            report(Progress::Fresh);
            let failed = |why: String| StudyError::Io {
                path: dir.display().to_string(),
                why,
            };
            run.spec.validate().map_err(|e| failed(e.to_string()))?;
            let specimen = specimens.get(&run.spec.specimen).map_err(failed)?;
            DirectShear::mount(run.spec.clone(), specimen).map_err(|e| failed(e.to_string()))?
        }
    };
    let outputs = FolderResults {
        scene: run.scene.name.clone(),
        quality: run.scene.quality.name().to_string(),
    };
    let every = Checkpoints::by_shear(checkpoint_every_mm, false);
    let mut shear = FolderRun::new(test, outputs, dir, every);
    let mut unsaved = None;
    let end = shear.run(CHUNK_STEPS, &mut |test, step| {
        report(Progress::Fraction(test.progress()));
        if let Advance::Going {
            saved: Some(Err(why)),
            ..
        } = step
        {
            unsaved = Some(why.clone());
            return false;
        }
        !stop.load(Ordering::SeqCst)
    });
    let failed = |why: String| StudyError::Io {
        path: dir.display().to_string(),
        why,
    };
    match end {
        RunEnd::Finished(written) => {
            written.map_err(failed)?;
            Ok(Outcome::Finished(Box::new(shear.test.summary())))
        }
        RunEnd::Stopped(saved) => {
            if let Some(why) = unsaved {
                return Err(failed(format!(
                    "the periodic checkpoint could not be written: {why}"
                )));
            }
            saved.map_err(failed)?;
            Ok(Outcome::Stopped(shear.test.shear_disp_mm().max(0.0)))
        }
        // Without a finished summary the run stays pending and is tried again by the next
        // call; the curve up to the failure is kept for a look.
        RunEnd::Failed { why, written } => Err(failed(format!(
            "{why} at {:.3} mm of shear (step {}); {}",
            shear.test.shear_disp_mm().max(0.0),
            shear.test.sim.steps,
            match written {
                Ok(_) => "the history so far is in history.csv".to_string(),
                Err(e) => format!("the history so far could not be written: {e}"),
            }
        ))),
    }
}
