//! One direct shear test driven in its run folder: the step every driver takes (the batch
//! run, the workbench and the study runner), so they cannot disagree on when a checkpoint
//! is written, what a failure leaves behind or what the end writes.
//!
//! A driver calls [`ShearRun::advance`] in its own loop (the workbench between commands,
//! with chunks sized to the screen's refresh) or hands the loop to [`ShearRun::run`] with a
//! callback that reports progress and says when to stop (the batch run and the study).
//! What a run writes besides the results every folder has (history.csv, cracks.csv,
//! summary.json) is the driver's [`ShearOutputs`]: figures and VTK frames for a batch run,
//! nothing more for a study's.

use std::path::{Path, PathBuf};

use crate::labs::direct_shear::{CheckpointSchedule, DirectShear, Phase};
use crate::run_folder::{self, CHECKPOINT, FolderError};

/// What a driver writes and watches besides the folder's results.
pub trait ShearOutputs {
    /// After every block of steps: frames and VTK files the test passed.
    fn observe(&mut self, test: &DirectShear) -> Result<(), String>;
    /// The results at the end, on a failure or when a stopped run keeps what it measured:
    /// history.csv, cracks.csv and summary.json, then the driver's own files, whose names
    /// it returns.
    fn write_results(&mut self, test: &DirectShear, dir: &Path) -> Result<Vec<String>, String>;
}

/// The results every run folder has, and nothing else: a study's runs.
pub struct FolderResults {
    pub scene: String,
    pub quality: String,
}

impl ShearOutputs for FolderResults {
    fn observe(&mut self, _test: &DirectShear) -> Result<(), String> {
        Ok(())
    }

    fn write_results(&mut self, test: &DirectShear, dir: &Path) -> Result<Vec<String>, String> {
        run_folder::write_shear_results(dir, test, &self.scene, &self.quality)
            .map_err(|e| e.to_string())?;
        Ok(Vec::new())
    }
}

/// Where a block of steps left the run.
#[derive(Debug)]
pub enum Advance {
    /// Still going, in this phase; `entered` when the block crossed into it.
    Going { phase: Phase, entered: bool },
    /// It reached its last record: the results are written (the driver's files named).
    Finished(Result<Vec<String>, String>),
    /// A step failed (a NaN, a refused step) or an output could not be written: the
    /// results so far are written, or why not.
    Failed {
        why: String,
        written: Result<Vec<String>, String>,
    },
}

/// How [`ShearRun::run`] ended.
#[derive(Debug)]
pub enum RunEnd {
    Finished(Result<Vec<String>, String>),
    Failed {
        why: String,
        written: Result<Vec<String>, String>,
    },
    /// The callback asked to stop: the checkpoint and the results so far are written.
    Stopped(Result<PathBuf, String>),
}

/// A direct shear test, its folder and its driver's outputs.
pub struct ShearRun<O> {
    pub test: DirectShear,
    pub outputs: O,
    dir: PathBuf,
    schedule: CheckpointSchedule,
    every_mm: f64,
    /// Whether the finished run keeps a checkpoint of its last state (a scene that asks for
    /// checkpoints gets one at the end too) or leaves none behind (a study's).
    keep_last_checkpoint: bool,
    /// A failed run is not stepped again.
    failed: bool,
}

impl<O: ShearOutputs> ShearRun<O> {
    /// `test` (fresh or resumed) in `dir`, whose `scene.toml` is written: a checkpoint every
    /// `checkpoint_every_mm` of shear (0: none but those asked for and on a stop).
    pub fn new(
        test: DirectShear,
        outputs: O,
        dir: &Path,
        checkpoint_every_mm: f64,
        keep_last_checkpoint: bool,
    ) -> Self {
        ShearRun {
            schedule: CheckpointSchedule::new(&test, checkpoint_every_mm),
            test,
            outputs,
            dir: dir.to_path_buf(),
            every_mm: checkpoint_every_mm,
            keep_last_checkpoint,
            failed: false,
        }
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    pub fn failed(&self) -> bool {
        self.failed
    }

    /// At most `max_steps` steps, the outputs shown the new state, a checkpoint when one is
    /// due, the results at the end or on a failure. Only writing a periodic checkpoint
    /// can fail here: a run that cannot save its state should not go on as if it could.
    pub fn advance(&mut self, max_steps: u64) -> Result<Advance, FolderError> {
        let before = self.test.phase;
        if self.failed || before == Phase::Finished {
            return Ok(Advance::Going {
                phase: before,
                entered: false,
            });
        }
        let stepped = self
            .test
            .advance(max_steps)
            .map_err(|e| e.to_string())
            .and_then(|phase| self.outputs.observe(&self.test).map(|()| phase));
        let phase = match stepped {
            Ok(phase) => phase,
            Err(why) => {
                self.failed = true;
                let written = self.outputs.write_results(&self.test, &self.dir);
                return Ok(Advance::Failed { why, written });
            }
        };
        if phase == Phase::Finished {
            let written = self.outputs.write_results(&self.test, &self.dir);
            if written.is_ok() {
                self.settle_last_checkpoint()?;
            }
            return Ok(Advance::Finished(written));
        }
        if self.schedule.due(&self.test) {
            self.checkpoint()?;
        }
        Ok(Advance::Going {
            phase,
            entered: phase != before,
        })
    }

    /// Blocks of `chunk` steps to the end; after each, `go_on` sees the test and says
    /// whether to continue. Told to stop, the run writes its checkpoint and its results so
    /// far (a resume continues it bit-identical to a run that never stopped).
    pub fn run(
        &mut self,
        chunk: u64,
        go_on: &mut dyn FnMut(&DirectShear, &Advance) -> bool,
    ) -> Result<RunEnd, FolderError> {
        loop {
            let step = self.advance(chunk)?;
            let more = go_on(&self.test, &step);
            match step {
                Advance::Finished(written) => return Ok(RunEnd::Finished(written)),
                Advance::Failed { why, written } => return Ok(RunEnd::Failed { why, written }),
                Advance::Going { .. } if !more => {
                    return Ok(RunEnd::Stopped(self.save_unfinished()));
                }
                Advance::Going { .. } => {}
            }
        }
    }

    /// The test's state as the folder's checkpoint, now.
    pub fn checkpoint(&self) -> Result<PathBuf, FolderError> {
        run_folder::write_checkpoint(&self.dir, &self.test)
    }

    /// The checkpoint and the results so far of a run still under way (what quitting or a
    /// stop leaves): the checkpoint first, so the results never stand without the state
    /// that continues them.
    pub fn save_unfinished(&mut self) -> Result<PathBuf, String> {
        let path = self.checkpoint().map_err(|e| e.to_string())?;
        self.outputs.write_results(&self.test, &self.dir)?;
        Ok(path)
    }

    /// The checkpoint a finished run leaves: its last state when its scene asks for
    /// checkpoints, otherwise none (an earlier one would only be refused as older than the
    /// results).
    fn settle_last_checkpoint(&self) -> Result<(), FolderError> {
        if self.keep_last_checkpoint && self.every_mm > 0.0 {
            self.checkpoint()?;
            return Ok(());
        }
        let path = self.dir.join(CHECKPOINT);
        match std::fs::remove_file(&path) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(FolderError::Refused {
                path: path.display().to_string(),
                why: format!("cannot be removed: {e}"),
            }),
            _ => Ok(()),
        }
    }
}
