//! One test driven in its folder: the loop every driver of every test goes through (the
//! batch run, `shearbox lab`, the workbench and the study runner; direct shear and the
//! laboratory tests alike), so they cannot disagree on when a checkpoint is written, what a
//! stop or a failure leaves behind or what the end writes.
//!
//! A driver calls [`FolderRun::advance`] in its own loop (the workbench's shear test between
//! commands, in blocks sized to the screen's refresh) or hands the loop to
//! [`FolderRun::run`] with a callback that shows progress and says when to stop. What a
//! test's folder holds is its [`FolderTest`] impl (the checkpoint) and the driver's
//! [`FolderOutputs`] (the results: history, cracks and summary of a shear run, with figures
//! for a batch run; curve and summary of a laboratory test).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::labs::direct_shear::{CheckpointSchedule, DirectShear, Phase};
use crate::run_folder::{self, CHECKPOINT};

/// A test that lives in a folder: stepped by blocks, saved as a checkpoint.
pub trait FolderTest {
    /// The checkpoint's file name in the folder.
    const CHECKPOINT: &'static str;
    /// What a driver tells the user about: a transition into a new phase is reported.
    type Phase: Clone + PartialEq + std::fmt::Debug;
    fn phase(&self) -> Self::Phase;
    fn finished(&self) -> bool;
    /// At most `max_steps` steps (a laboratory test: whole records, at least one). A stop
    /// request seen inside is not an error: the driver's callback hears of it next.
    fn advance_block(&mut self, max_steps: u64) -> Result<(), String>;
    /// Where the test stands on a distance a checkpoint schedule can follow (a shear
    /// test's shear displacement while it shears); `None` while there is none.
    fn checkpoint_mark(&self) -> Option<f64> {
        None
    }
    fn write_checkpoint(&self, dir: &Path) -> Result<PathBuf, String>;
}

/// What a driver writes and watches besides the test's checkpoint.
pub trait FolderOutputs<T> {
    /// After every block of steps: frames and VTK files the test passed.
    fn observe(&mut self, _test: &T) -> Result<(), String> {
        Ok(())
    }
    /// The results of a finished test; returns the names of the extra files written.
    fn write_results(&mut self, test: &T, dir: &Path) -> Result<Vec<String>, String>;
    /// What a stopped or failed test keeps of what it measured (by default the results
    /// as they stand, which a shear run's summary marks unfinished).
    fn write_partial(&mut self, test: &T, dir: &Path) -> Result<Vec<String>, String> {
        self.write_results(test, dir)
    }
}

/// When a test under way is checkpointed, besides on a stop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Checkpoints {
    /// Each time the test's mark passes a multiple of this (0: never).
    pub every_mark: f64,
    /// After this much wall time since the last one (a long laboratory test).
    pub every_wall: Option<Duration>,
    /// Whether a finished test leaves its last state as the checkpoint (a shear scene that
    /// asks for checkpoints) or leaves none (an older one would only be refused later).
    pub keep_last: bool,
}

impl Checkpoints {
    /// A shear run's: every `every_mm` of shear, the last state kept if `keep_last` and
    /// `every_mm` > 0.
    pub fn by_shear(every_mm: f64, keep_last: bool) -> Self {
        Checkpoints {
            every_mark: every_mm,
            every_wall: None,
            keep_last: keep_last && every_mm > 0.0,
        }
    }

    /// A laboratory test's: every `every` of work.
    pub fn by_wall_time(every: Duration) -> Self {
        Checkpoints {
            every_mark: 0.0,
            every_wall: Some(every),
            keep_last: false,
        }
    }
}

/// Where a block of steps left the test.
#[derive(Debug)]
pub enum Advance<P> {
    /// Still going, in this phase; `entered` when the block crossed into it; `saved` when
    /// a periodic checkpoint fell due (written, or why not).
    Going {
        phase: P,
        entered: bool,
        saved: Option<Result<PathBuf, String>>,
    },
    /// It ended: the results are written (the driver's files named), or why not.
    Finished(Result<Vec<String>, String>),
    /// A step failed (a NaN, a refused step) or an output could not be written: what was
    /// measured so far is kept, or why not.
    Failed {
        why: String,
        written: Result<Vec<String>, String>,
    },
}

/// How [`FolderRun::run`] ended.
#[derive(Debug)]
pub enum RunEnd {
    Finished(Result<Vec<String>, String>),
    Failed {
        why: String,
        written: Result<Vec<String>, String>,
    },
    /// The callback asked to stop: the checkpoint, then what was measured so far.
    Stopped(Result<PathBuf, String>),
}

/// A test, its folder and its driver's outputs.
pub struct FolderRun<T, O> {
    pub test: T,
    pub outputs: O,
    dir: PathBuf,
    checkpoints: Checkpoints,
    schedule: CheckpointSchedule,
    saved_at: Instant,
    /// A failed test is not stepped again.
    failed: bool,
}

/// A direct shear test in its run folder.
pub type ShearRun<O> = FolderRun<DirectShear, O>;

impl<T: FolderTest, O: FolderOutputs<T>> FolderRun<T, O> {
    /// `test` (fresh or continued from its checkpoint) in `dir`.
    pub fn new(test: T, outputs: O, dir: &Path, checkpoints: Checkpoints) -> Self {
        let mark = test.checkpoint_mark().unwrap_or(0.0);
        FolderRun {
            schedule: CheckpointSchedule::from_mark(mark, checkpoints.every_mark),
            test,
            outputs,
            dir: dir.to_path_buf(),
            checkpoints,
            saved_at: Instant::now(),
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
    /// due, the results at the end or what was measured on a failure.
    pub fn advance(&mut self, max_steps: u64) -> Advance<T::Phase> {
        let before = self.test.phase();
        if self.failed || self.test.finished() {
            return Advance::Going {
                phase: before,
                entered: false,
                saved: None,
            };
        }
        let stepped = self
            .test
            .advance_block(max_steps)
            .and_then(|()| self.outputs.observe(&self.test));
        if let Err(why) = stepped {
            self.failed = true;
            let written = self.outputs.write_partial(&self.test, &self.dir);
            return Advance::Failed { why, written };
        }
        if self.test.finished() {
            let written = self.outputs.write_results(&self.test, &self.dir);
            let written = written.and_then(|files| self.settle_last_checkpoint().map(|()| files));
            return Advance::Finished(written);
        }
        let by_mark = self
            .test
            .checkpoint_mark()
            .is_some_and(|m| self.schedule.due_at(true, m));
        let by_clock = self
            .checkpoints
            .every_wall
            .is_some_and(|every| self.saved_at.elapsed() >= every);
        let saved = (by_mark || by_clock).then(|| self.checkpoint());
        let phase = self.test.phase();
        Advance::Going {
            entered: phase != before,
            phase,
            saved,
        }
    }

    /// Blocks of `chunk` steps to the end; after each, `go_on` sees the test and the block
    /// and says whether to continue. Told to stop, the test writes its checkpoint and what
    /// it measured so far (continued, it ends bit-identical to a test that never stopped).
    pub fn run(
        &mut self,
        chunk: u64,
        go_on: &mut dyn FnMut(&T, &Advance<T::Phase>) -> bool,
    ) -> RunEnd {
        loop {
            let step = self.advance(chunk);
            let more = go_on(&self.test, &step);
            match step {
                Advance::Finished(written) => return RunEnd::Finished(written),
                Advance::Failed { why, written } => return RunEnd::Failed { why, written },
                Advance::Going { .. } if !more => return RunEnd::Stopped(self.save_unfinished()),
                Advance::Going { .. } => {}
            }
        }
    }

    /// The test's state as the folder's checkpoint, now.
    pub fn checkpoint(&mut self) -> Result<PathBuf, String> {
        self.saved_at = Instant::now();
        self.test.write_checkpoint(&self.dir)
    }

    /// The checkpoint and what was measured so far of a test still under way (what quitting
    /// or a stop leaves): the checkpoint first, so the results never stand without the
    /// state that continues them.
    pub fn save_unfinished(&mut self) -> Result<PathBuf, String> {
        let path = self.checkpoint()?;
        self.outputs.write_partial(&self.test, &self.dir)?;
        Ok(path)
    }

    fn settle_last_checkpoint(&mut self) -> Result<(), String> {
        if self.checkpoints.keep_last {
            return self.checkpoint().map(|_| ());
        }
        let path = self.dir.join(T::CHECKPOINT);
        match std::fs::remove_file(&path) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                Err(format!("{} cannot be removed: {e}", path.display()))
            }
            _ => Ok(()),
        }
    }
}

impl FolderTest for DirectShear {
    const CHECKPOINT: &'static str = CHECKPOINT;
    type Phase = Phase;

    fn phase(&self) -> Phase {
        self.phase
    }

    fn finished(&self) -> bool {
        self.phase == Phase::Finished
    }

    fn advance_block(&mut self, max_steps: u64) -> Result<(), String> {
        self.advance(max_steps)
            .map(|_| ())
            .map_err(|e| e.to_string())
    }

    /// Checkpoints fall due only while the box shears, never in consolidation.
    fn checkpoint_mark(&self) -> Option<f64> {
        (self.phase == Phase::Shearing).then(|| self.shear_disp_mm())
    }

    /// The checkpoint of the run whose `scene.toml` is in `dir`.
    fn write_checkpoint(&self, dir: &Path) -> Result<PathBuf, String> {
        run_folder::write_checkpoint(dir, self).map_err(|e| e.to_string())
    }
}

/// The results every shear run folder has, and nothing else: a study's runs.
pub struct FolderResults {
    pub scene: String,
    pub quality: String,
}

impl FolderOutputs<DirectShear> for FolderResults {
    fn write_results(&mut self, test: &DirectShear, dir: &Path) -> Result<Vec<String>, String> {
        run_folder::write_shear_results(dir, test, &self.scene, &self.quality)
            .map_err(|e| e.to_string())?;
        Ok(Vec::new())
    }
}
