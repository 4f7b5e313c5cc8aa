//! One run of a study, in its own folder: from its checkpoint when it has one of the same
//! lab spec, else from scratch; to the end (then its results) or to the stop flag (then a
//! checkpoint). A failure keeps the history measured so far.

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use super::plan::PlannedRun;
use super::run_files;
use super::specimens::SpecimenStore;
use super::{StudyError, io_error};
use crate::labs::direct_shear::{DirectShear, Phase, ShearSummary};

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
    let mut test = match run_files::read_checkpoint(dir, &run.spec) {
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
    let every = checkpoint_every_mm;
    let mut checkpoints = crate::labs::direct_shear::CheckpointSchedule::new(&test, every);
    loop {
        let phase = match test.advance(CHUNK_STEPS) {
            Ok(p) => p,
            Err(e) => {
                // Keep the curve up to the failure for a look; without a summary the run
                // stays pending and is tried again by the next call.
                crate::output::write_csv(&dir.join(run_files::HISTORY), &test.history)?;
                return Err(StudyError::Io {
                    path: dir.display().to_string(),
                    why: format!(
                        "{e} at {:.3} mm of shear (step {}); the history so far is in history.csv",
                        test.shear_disp_mm().max(0.0),
                        test.sim.steps
                    ),
                });
            }
        };
        report(Progress::Fraction(test.progress()));
        if phase == Phase::Finished {
            break;
        }
        if stop.load(Ordering::SeqCst) {
            run_files::write_checkpoint(dir, &test)?;
            return Ok(Outcome::Stopped(test.shear_disp_mm().max(0.0)));
        }
        if checkpoints.due(&test) {
            run_files::write_checkpoint(dir, &test)?;
        }
    }
    run_files::write_results(dir, &test, &run.scene)?;
    Ok(Outcome::Finished(Box::new(test.summary())))
}
