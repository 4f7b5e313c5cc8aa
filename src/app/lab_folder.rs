//! A laboratory test run in its folder for `shearbox lab` and the workbench: the library's
//! folder (`shearbox::lab_folder`: spec.json, curve.csv, summary.json, checkpoint.json)
//! driven by the one loop every test goes through (`shearbox::folder_run`).

use std::path::{Path, PathBuf};

use shearbox::folder_run::{Advance, Checkpoints, FolderRun, RunEnd};
pub use shearbox::lab_folder::*;
use shearbox::labs::lab::{CHECKPOINT, Lab, LabOutcome, LabSpec, LabTest};

/// What a lab run in its folder tells its caller, and asks of it (`run_in_folder`).
pub trait LabHooks {
    /// The test continues from the folder's checkpoint at `from`.
    fn resumed(&mut self, _test: &LabTest, _from: &Path) {}
    /// The test stands at a record: show it. False stops it; its checkpoint is written.
    fn record(&mut self, test: &LabTest) -> bool;
    /// A checkpoint was written, or failed to be.
    fn saved(&mut self, _test: &LabTest, _written: &Result<PathBuf, String>) {}
}

/// How a lab run in its folder ended.
pub enum FolderRunEnd {
    /// Finished, its folder written.
    Finished(LabOutcome),
    /// Stopped at `phase`, its checkpoint written (or not, and why).
    Stopped {
        phase: String,
        checkpoint: Result<PathBuf, String>,
    },
}

/// Runs a lab test in its folder: continued from the folder's checkpoint of the same spec
/// (one of another spec is refused), or prepared afresh; then record by record to the end,
/// every record reported, a checkpoint every `CHECKPOINT_EVERY` of work and on a stop, the
/// results written and the checkpoint dropped at the end. A continued test ends
/// bit-identical to one that never stopped.
pub fn run_in_folder(
    spec: &LabSpec,
    dir: &Path,
    hooks: &mut dyn LabHooks,
) -> Result<FolderRunEnd, String> {
    let test = match read_checkpoint(dir, Some(spec))? {
        Some(test) => {
            hooks.resumed(&test, &dir.join(CHECKPOINT));
            test
        }
        None => LabTest::prepare(spec).map_err(|e| e.to_string())?,
    };
    let outputs = LabResults { spec: spec.clone() };
    let every = Checkpoints::by_wall_time(CHECKPOINT_EVERY);
    let mut run = FolderRun::new(test, outputs, dir, every);
    // One record a block: `advance(0)` takes exactly one.
    let end = run.run(0, &mut |test, step| {
        if let Advance::Going {
            saved: Some(written),
            ..
        } = step
        {
            hooks.saved(test, written);
        }
        hooks.record(test)
    });
    match end {
        RunEnd::Finished(written) => {
            written?;
            Ok(FolderRunEnd::Finished(run.test.result()))
        }
        RunEnd::Failed { why, .. } => Err(why),
        RunEnd::Stopped(checkpoint) => {
            hooks.saved(&run.test, &checkpoint);
            Ok(FolderRunEnd::Stopped {
                phase: run.test.progress().phase,
                checkpoint,
            })
        }
    }
}
