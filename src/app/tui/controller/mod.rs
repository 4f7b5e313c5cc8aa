//! The workbench's controller: the worker thread that runs one test at a time for the
//! interface, never waiting for the screen. A direct shear test it steps itself, in chunks
//! of about `CHUNK_TARGET` of work, reading the interface's commands between chunks; a
//! laboratory test runs on a thread of its own (`super::lab`) that reports every record.
//! Telemetry goes out at a fixed tick.
//!
//! The slow parts run beside it so it keeps answering: the specimen's genesis on a
//! preparation thread, PNG exports on an export thread (the frame is taken at once, the
//! drawing happens while the run goes on). A checkpoint is written in the worker thread,
//! as it needs the state as it is.
//!
//! One job a file: this one the state and the command loop; `launch` starts runs and lab
//! tests and follows their preparation, `stepping` advances a shear test (chunks, single
//! steps, checkpoints), `exports` draws PNGs, `open` shows past runs from their folders,
//! `report` turns the state into telemetry.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::thread::{self, JoinHandle};
use std::time::{Duration, Instant};

use rayon::ThreadPool;
use shearbox::figures::{FigureOptions, Snapshot, shear_label, write_frame};
use shearbox::folder_run::{Advance, Checkpoints, ShearRun};
use shearbox::labs::direct_shear::{DirectShear, Phase, ShearRecord};
use shearbox::scene::Scene;
use shearbox::snapshot::{FrameOptions, FrameView, shear_frame};
use shearbox_render::ModelFrame;
use shearbox_ui::{Command, RunStatus, Telemetry};

use super::engine_view::Reporter;
use super::estimate::Estimator;
use super::lab::LabView;
use super::lab::{self, LabNews, LabRun};
use super::lab_form::{LabLaunch, LabSpecEstimate, lab_request};
use super::past::{self, PastRun};
use super::saved;
use super::scene_form::scene_from_request;
use super::threads::{THREAD_PREFIX, panic_message};
use crate::app::run_outputs::Outputs;
use shearbox::labs::lab::LabKind;

mod exports;
mod launch;
mod open;
mod report;
mod stepping;
#[cfg(test)]
mod tests;

use exports::*;
pub use launch::Launch;
use launch::live;

/// Telemetry goes out at about 15 Hz while a run steps.
pub const ENGINE_TICK: Duration = Duration::from_millis(66);

/// Each `advance` call aims at this much wall time, so a command waits about this long
/// even on a 160 000-particle run (the chunk adapts to the measured cost of a step).
const CHUNK_TARGET: Duration = Duration::from_millis(30);
const FIRST_CHUNK: u64 = 16;
const MAX_CHUNK: u64 = 50_000;

/// While the specimen is made, the status line is refreshed this often.
const PREPARING_EVERY: Duration = Duration::from_secs(1);

/// Starts the engine thread, optionally straight into a run; runs started from the form
/// go to `out_root/<name>`, where the recent runs are looked for too. It returns when the
/// interface sends `Quit` or drops its sender; its result is the panic message if it
/// panicked (the interface has then been told with a Failed status).
pub fn spawn(
    threads: usize,
    first: Option<Launch>,
    out_root: PathBuf,
    telemetry: Sender<Telemetry>,
    commands: Receiver<Command>,
    tick: Duration,
) -> std::io::Result<JoinHandle<Option<String>>> {
    thread::Builder::new()
        .name(format!("{THREAD_PREFIX}engine"))
        .spawn(move || {
            let tx = telemetry.clone();
            let mut engine = match Controller::new(threads, out_root, telemetry, commands, tick) {
                Ok(e) => e,
                Err(why) => {
                    let _ = tx.send(failed(why));
                    return None;
                }
            };
            let outcome = catch_unwind(AssertUnwindSafe(|| {
                if let Some(launch) = first {
                    engine.launch(launch);
                }
                engine.run();
            }));
            match outcome {
                Ok(()) => None,
                Err(payload) => {
                    let msg = panic_message(payload.as_ref());
                    let mut t = engine.last.clone();
                    t.status = RunStatus::Failed(format!("the engine panicked: {msg}"));
                    let _ = tx.send(t);
                    Some(msg)
                }
            }
        })
}

fn failed(why: impl Into<String>) -> Telemetry {
    Telemetry {
        status: RunStatus::Failed(why.into()),
        ..Default::default()
    }
}

type Prepared = Result<DirectShear, String>;

struct Preparing {
    launch: Launch,
    result: Receiver<Prepared>,
    since: Instant,
    particles: usize,
}

struct Live {
    /// The test in its folder, stepped as a batch run steps it (`shearbox::folder_run`).
    run: ShearRun<Outputs>,
    scene: Scene,
    reporter: Reporter,
    chunk: u64,
    /// Why stepping stopped, if it did.
    failed: Option<String>,
}

enum State {
    /// Nothing to show: the interface is on its home screen.
    Idle,
    Preparing(Box<Preparing>),
    Live(Box<Live>),
    Past(Box<PastRun>),
    /// A laboratory test, preparing, loading or done.
    Lab(Box<LabRun>),
    /// A finished laboratory test read back from its folder.
    PastLab,
    /// A run that could not start (bad scene, failed genesis).
    Failed(String),
}

struct Controller {
    out_root: PathBuf,
    tx: Sender<Telemetry>,
    rx: Receiver<Command>,
    pool: Arc<ThreadPool>,
    tick: Duration,
    paused: bool,
    state: State,
    /// A line for the next message's status bar.
    notice: Option<String>,
    exports_tx: Sender<Result<String, String>>,
    exports_rx: Receiver<Result<String, String>>,
    last_sent: Instant,
    /// Send at the next chance (a command was handled, the state changed).
    dirty: bool,
    picture_now: bool,
    /// The numbers of the last message, resent when only a notice is new.
    last: Telemetry,
    estimator: Estimator,
    /// Paused, stepping on to a target (`Steps`, `StepRecord`).
    until: Option<StepTarget>,
}

/// Where a paused shear test steps to.
#[derive(Clone, Copy, Debug, PartialEq)]
enum StepTarget {
    /// Until the simulation has taken this many steps in all.
    Step(u64),
    /// Until the history holds this many records.
    Record(usize),
}

enum Flow {
    Continue,
    Quit,
}

impl Controller {
    fn new(
        threads: usize,
        out_root: PathBuf,
        tx: Sender<Telemetry>,
        rx: Receiver<Command>,
        tick: Duration,
    ) -> Result<Self, String> {
        // Parallel stages start from a worker of a pool of the requested size (see
        // `app::main`); `install` per call, so genesis and stepping can share it.
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("{THREAD_PREFIX}worker-{i}"))
            .build()
            .map_err(|e| format!("cannot start the engine's threads: {e}"))?;
        let (exports_tx, exports_rx) = mpsc::channel();
        Ok(Controller {
            out_root,
            tx,
            rx,
            pool: Arc::new(pool),
            tick,
            paused: false,
            state: State::Idle,
            notice: None,
            exports_tx,
            exports_rx,
            last_sent: Instant::now(),
            dirty: false,
            picture_now: false,
            last: Telemetry::default(),
            estimator: Estimator::new(),
            until: None,
        })
    }

    /// True while there is work to do between commands.
    fn stepping(&self) -> bool {
        match &self.state {
            State::Live(l) => {
                (!self.paused || self.until.is_some())
                    && l.failed.is_none()
                    && l.run.test.phase != Phase::Finished
            }
            _ => false,
        }
    }

    fn run(&mut self) {
        loop {
            // Wait for a command only when there is nothing to step.
            let first = if self.stepping() {
                match self.rx.try_recv() {
                    Ok(c) => Some(c),
                    Err(TryRecvError::Empty) => None,
                    Err(TryRecvError::Disconnected) => return,
                }
            } else {
                match self.rx.recv_timeout(self.tick) {
                    Ok(c) => Some(c),
                    Err(RecvTimeoutError::Timeout) => None,
                    Err(RecvTimeoutError::Disconnected) => return,
                }
            };
            let mut next = first;
            while let Some(command) = next {
                if let Flow::Quit = self.handle(command) {
                    return;
                }
                next = self.rx.try_recv().ok();
            }
            self.poll_preparation();
            self.poll_lab();
            self.poll_exports();
            if self.stepping() {
                self.advance_chunk();
            }
            let due = match &self.state {
                State::Live(_) if self.stepping() => self.last_sent.elapsed() >= self.tick,
                State::Preparing(_) => self.last_sent.elapsed() >= PREPARING_EVERY,
                State::Lab(l) if l.preparing() => self.last_sent.elapsed() >= PREPARING_EVERY,
                State::Lab(l) => l.has_news() && self.last_sent.elapsed() >= self.tick,
                _ => false,
            };
            if (due || self.dirty || self.notice.is_some()) && self.send().is_err() {
                return;
            }
        }
    }

    fn handle(&mut self, command: Command) -> Flow {
        self.dirty = true;
        if matches!(command, Command::StartRun(_) | Command::OpenRun(_)) {
            // A new run screen: nothing of the previous run's numbers carries over.
            self.last = Telemetry::default();
        }
        match command {
            Command::Quit => {
                self.save_on_quit();
                return Flow::Quit;
            }
            Command::Pause => {
                self.paused = true;
                self.until = None;
                self.picture_now = true;
                if let State::Lab(l) = &self.state {
                    l.set_paused(true);
                }
            }
            Command::Resume => {
                self.paused = false;
                self.until = None;
                if let State::Lab(l) = &self.state {
                    l.set_paused(false);
                }
            }
            Command::Steps(n) => self.step_paused(n),
            Command::StepRecord => match &self.state {
                State::Live(l)
                    if self.paused && l.failed.is_none() && l.run.test.phase != Phase::Finished =>
                {
                    self.until = Some(StepTarget::Record(l.run.test.history.len() + 1));
                }
                State::Live(_) => {
                    self.notice =
                        Some("stepping to the next record works when paused (space)".into())
                }
                _ => self.notice = Some("no shear test in progress to step".into()),
            },
            Command::ExportFrame => self.export(),
            Command::SaveCheckpoint => self.checkpoint(),
            Command::StartRun(request) => {
                let out_root = self.out_root.clone();
                match lab_request(&request, &out_root) {
                    Some(Ok(launch)) => self.launch_lab(launch),
                    Some(Err(why)) => self.state = State::Failed(why),
                    None => match scene_from_request(&request) {
                        Ok(scene) => {
                            let dir = out_root.join(&scene.name);
                            self.launch(Launch::new(scene, "the form", dir));
                        }
                        Err(why) => self.state = State::Failed(why),
                    },
                }
            }
            Command::OpenRun(dir) => self.open(&dir),
            Command::Estimate(request) => {
                self.dirty = false;
                let busy = matches!(
                    self.state,
                    State::Live(_) | State::Preparing(_) | State::Lab(_)
                );
                let t = Telemetry {
                    estimate: Some(self.estimator.line(&request, &self.pool, busy)),
                    ..self.last.clone()
                };
                if self.transmit(t).is_err() {
                    return Flow::Quit;
                }
            }
            Command::RefreshRecentRuns => {
                self.dirty = false;
                let t = Telemetry {
                    recent_runs: Some(past::recent_runs(&self.out_root)),
                    ..self.last.clone()
                };
                if self.transmit(t).is_err() {
                    return Flow::Quit;
                }
            }
        }
        Flow::Continue
    }
}
