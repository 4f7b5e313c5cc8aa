//! The engine thread: runs one test at a time for the interface, never waiting for the
//! screen. A direct shear test it steps itself, in chunks of about `CHUNK_TARGET` of work,
//! reading the interface's commands between chunks; a laboratory test runs on a thread of
//! its own (`lab`) that reports every record. Telemetry goes out at a fixed tick.
//!
//! The slow parts run beside it so it keeps answering: the specimen's genesis on a
//! preparation thread, PNG exports on an export thread (the frame is taken at once, the
//! drawing happens while the run goes on). A checkpoint is written in the engine thread, as
//! it needs the state as it is.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::thread::{self, JoinHandle};
use std::time::{Duration, Instant};

use rayon::ThreadPool;
use shearbox::figures::{FigureOptions, Snapshot, shear_label, write_frame};
use shearbox::labs::direct_shear::{DirectShear, Phase, ShearRecord};
use shearbox::scene::Scene;
use shearbox::snapshot::{FrameOptions, FrameView, shear_frame};
use shearbox_render::ModelFrame;
use shearbox_ui::{Command, RunStatus, Telemetry};

use super::estimate::Estimator;
use super::lab::{self, LabNews, LabRun};
use super::lab_form::{LabKind, LabLaunch, lab_request};
use super::past::{self, PastRun};
use super::saved;
use super::scene_form::scene_from_request;
use super::telemetry::Reporter;
use crate::app::run::write_checkpoint;
use crate::app::run_outputs::{Outputs, write_results};

/// Telemetry goes out at about 15 Hz while a run steps.
pub const ENGINE_TICK: Duration = Duration::from_millis(66);

/// Each `advance` call aims at this much wall time, so a command waits about this long
/// even on a 160 000-particle run (the chunk adapts to the measured cost of a step).
const CHUNK_TARGET: Duration = Duration::from_millis(30);
const FIRST_CHUNK: u64 = 16;
const MAX_CHUNK: u64 = 50_000;

/// While the specimen is made, the status line is refreshed this often.
const PREPARING_EVERY: Duration = Duration::from_secs(1);

/// Exported frames show the joint and this fraction of the specimen height either side
/// (10 mm for the study's 40 mm specimen), as the study's close-ups do.
const EXPORT_BAND_FRACTION: f64 = 0.25;

/// Names of the threads this module starts; the panic filter in `tui.rs` keeps their
/// panics off the screen (they become a Failed status instead).
pub const THREAD_PREFIX: &str = "shearbox-";

/// A scene to run, with where its results go.
#[derive(Debug, Clone)]
pub struct Launch {
    pub scene: Scene,
    /// The scene's file or preset name, for error messages.
    pub file: String,
    pub dir: PathBuf,
}

impl Launch {
    /// A scene as the interface runs it: with the energy ledger on, since the run screen
    /// shows the balance.
    pub fn new(mut scene: Scene, file: impl Into<String>, dir: PathBuf) -> Self {
        scene.output.energy = true;
        Launch {
            scene,
            file: file.into(),
            dir,
        }
    }

    /// The run screen's title: `planar-genesis · draft · CNL 1 MPa`.
    pub fn title(&self) -> String {
        let t = &self.scene.test;
        format!(
            "{} · {} · {} {} MPa",
            self.scene.name,
            self.scene.quality.name(),
            t.loading.label(),
            t.normal_stress_mpa
        )
    }
}

/// A live run of a built or restored test.
fn live(test: DirectShear, scene: Scene, dir: PathBuf) -> Live {
    let next_checkpoint_mm = shearbox::labs::direct_shear::next_checkpoint_mm(
        test.shear_disp_mm(),
        scene.output.checkpoint_every_mm,
    );
    Live {
        outputs: Outputs::new(&scene, &dir),
        reporter: Reporter::new(&test),
        chunk: FIRST_CHUNK,
        failed: None,
        next_checkpoint_mm,
        test,
        scene,
        dir,
    }
}

/// Figure titles: `planar, genesis, σ_{n} = 1 MPa` (render's markup).
fn figure_title(scene: &Scene) -> String {
    format!(
        "{}, {}, σ_{{n}} = {} MPa ({})",
        scene.joint.profile,
        scene.joint.method.name(),
        scene.test.normal_stress_mpa,
        scene.test.loading.label()
    )
}

pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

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
            let mut engine = match Engine::new(threads, out_root, telemetry, commands, tick) {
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
    test: DirectShear,
    scene: Scene,
    dir: PathBuf,
    outputs: Outputs,
    reporter: Reporter,
    chunk: u64,
    /// Why stepping stopped, if it did.
    failed: Option<String>,
    /// Shear displacement of the scene's next periodic checkpoint (infinite: none).
    next_checkpoint_mm: f64,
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

struct Engine {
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

impl Engine {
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
        Ok(Engine {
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
                    && l.test.phase != Phase::Finished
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
                    if self.paused && l.failed.is_none() && l.test.phase != Phase::Finished =>
                {
                    self.until = Some(StepTarget::Record(l.test.history.len() + 1));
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

    /// Starts a laboratory test on its own thread; the first record ends its preparation.
    fn launch_lab(&mut self, launch: LabLaunch) {
        self.paused = false;
        self.dirty = true;
        self.state = match LabRun::start(launch, self.pool.clone()) {
            Ok(run) => State::Lab(Box::new(run)),
            Err(why) => State::Failed(why),
        };
    }

    /// Takes in the lab thread's reports: the start of loading, frames to export, the end.
    fn poll_lab(&mut self) {
        let news = match &mut self.state {
            State::Lab(l) => l.poll(),
            _ => return,
        };
        for item in news {
            self.dirty = true;
            let State::Lab(l) = &self.state else {
                return;
            };
            match item {
                LabNews::Loading { particles, after_s } => {
                    self.notice = Some(format!(
                        "specimen ready in {after_s:.0} s: {particles} particles; loading at {} m/s",
                        l.launch.spec.platen_velocity_m_s()
                    ));
                }
                LabNews::Frame(frame, label) => {
                    let kind = l.launch.spec.kind();
                    let dir = l.launch.dir.clone();
                    let points = l.history().to_vec();
                    let title = l.launch.title.clone();
                    self.spawn_export(move || {
                        write_lab_exports(&dir, kind, &points, &frame, &label, title)
                    });
                }
                LabNews::Finished(Ok(outcome)) => {
                    let dir = &l.launch.dir;
                    let (t, s) = outcome.cracks();
                    self.notice = Some(match lab::write_outputs(dir, &l.launch.spec, &outcome) {
                        Ok(()) => format!(
                            "finished: {}; {t} T / {s} S cracks; results in {}",
                            outcome.headline(),
                            dir.display()
                        ),
                        Err(e) => format!("finished, but the results could not be written: {e}"),
                    });
                }
                // The status carries why.
                LabNews::Finished(Err(_)) => {}
            }
        }
    }

    /// Checks the scene, records it in its folder and starts the genesis beside us.
    fn launch(&mut self, launch: Launch) {
        self.paused = false;
        self.dirty = true;
        let spec = match launch.scene.resolve(&launch.file) {
            Ok(spec) => spec,
            Err(e) => {
                self.state = State::Failed(e.to_string());
                return;
            }
        };
        // The folder is the run's alone: one that holds another run's files gives way to
        // a numbered sibling, so a result is never written over or mixed with another.
        let claimed = toml::to_string(&launch.scene)
            .map_err(|e| e.to_string())
            .and_then(|text| {
                shearbox::run_folder::claim_fresh(&launch.dir, &text).map_err(|e| e.to_string())
            });
        let mut launch = launch;
        // One header whichever way the run was started (the form's own title lacks the
        // quality): the engine's, from the resolved scene, on every message.
        self.last.title = Some(launch.title());
        match claimed {
            Ok(dir) => launch.dir = dir,
            Err(e) => {
                self.state = State::Failed(e);
                return;
            }
        }
        let particles = shearbox::labs::cost::particles(&spec.specimen);
        let (tx, result) = mpsc::channel();
        let pool = self.pool.clone();
        let started = thread::Builder::new()
            .name(format!("{THREAD_PREFIX}prepare"))
            .spawn(move || {
                let r = catch_unwind(AssertUnwindSafe(|| {
                    pool.install(|| DirectShear::prepare(spec))
                }));
                let _ = tx.send(match r {
                    Ok(Ok(test)) => Ok(test),
                    Ok(Err(e)) => Err(format!("cannot prepare the specimen: {e}")),
                    Err(p) => Err(format!(
                        "the specimen's genesis panicked: {}",
                        panic_message(p.as_ref())
                    )),
                });
            });
        self.state = match started {
            Ok(_) => State::Preparing(Box::new(Preparing {
                launch,
                result,
                since: Instant::now(),
                particles,
            })),
            Err(e) => State::Failed(format!("cannot start the preparation thread: {e}")),
        };
    }

    fn poll_preparation(&mut self) {
        let State::Preparing(p) = &self.state else {
            return;
        };
        let prepared = match p.result.try_recv() {
            Ok(r) => r,
            Err(TryRecvError::Empty) => return,
            Err(TryRecvError::Disconnected) => Err("the preparation thread ended".to_string()),
        };
        let State::Preparing(p) = std::mem::replace(&mut self.state, State::Idle) else {
            unreachable!()
        };
        self.dirty = true;
        self.picture_now = true;
        self.state = match prepared {
            Ok(test) => {
                self.notice = Some(format!(
                    "specimen ready in {:.0} s: {} particles, Δt = {:.2e} s; consolidating to σn = {} MPa",
                    p.since.elapsed().as_secs_f64(),
                    test.sim.particles.len(),
                    test.sim.dt,
                    test.spec.normal_stress_mpa
                ));
                let Launch { scene, dir, .. } = p.launch;
                State::Live(Box::new(live(test, scene, dir)))
            }
            Err(why) => State::Failed(why),
        };
    }

    /// On quit, a shear test still under way is saved (checkpoint and results so far), so
    /// quitting never loses it: the home screen continues it.
    fn save_on_quit(&mut self) {
        if let State::Live(l) = &mut self.state
            && l.failed.is_none()
        {
            let _ = saved::save_unfinished(&l.test, &mut l.outputs, &l.dir);
        }
    }

    fn poll_exports(&mut self) {
        while let Ok(result) = self.exports_rx.try_recv() {
            self.notice = Some(match result {
                Ok(done) => done,
                Err(why) => format!("export failed: {why}"),
            });
        }
    }

    /// One chunk of steps, the chunk resized so the next takes about `CHUNK_TARGET`.
    fn advance_chunk(&mut self) {
        let State::Live(live) = &mut self.state else {
            return;
        };
        // Towards a record, small chunks: it stops just past the record, not a chunk later;
        // towards a step count, exactly the steps left.
        let chunk = match self.until {
            Some(StepTarget::Record(_)) => live.chunk.min(200),
            Some(StepTarget::Step(n)) => live.chunk.min(n.saturating_sub(live.test.sim.steps)),
            None => live.chunk,
        };
        let steps = self.step_live(chunk);
        let State::Live(live) = &mut self.state else {
            return;
        };
        let reached = match self.until {
            Some(StepTarget::Record(n)) => live.test.history.len() >= n,
            Some(StepTarget::Step(n)) => live.test.sim.steps >= n,
            None => false,
        };
        if self.until.is_some()
            && (reached || live.failed.is_some() || live.test.phase == Phase::Finished)
        {
            self.until = None;
            self.picture_now = true;
            self.dirty = true;
        }
        if let Some((done, spent)) = steps
            && done > 0
        {
            let per_step = spent.as_secs_f64() / done as f64;
            let want = (CHUNK_TARGET.as_secs_f64() / per_step.max(1e-9)) as u64;
            // Grow gently (the first steps pay for the neighbour grid), shrink at once.
            live.chunk = want.min(live.chunk.saturating_mul(4)).clamp(1, MAX_CHUNK);
        }
    }

    /// Advances the live test by at most `max_steps`, noting phase changes; returns the
    /// steps done and the time they took.
    fn step_live(&mut self, max_steps: u64) -> Option<(u64, Duration)> {
        let State::Live(live) = &mut self.state else {
            return None;
        };
        let (before, phase_before) = (live.test.sim.steps, live.test.phase);
        let t0 = Instant::now();
        let test = &mut live.test;
        let result = self.pool.install(|| test.advance(max_steps));
        let spent = t0.elapsed();
        let result = result.map_err(|e| e.to_string()).and_then(|phase| {
            live.outputs
                .observe(&live.test)
                .map(|()| phase)
                .map_err(|e| format!("{e:#}"))
        });
        match result {
            Err(why) => {
                let written = write_results(&live.test, &mut live.outputs, &live.dir);
                self.notice = Some(match written {
                    Ok(_) => format!("partial results written to {}", live.dir.display()),
                    Err(e) => format!("the partial results could not be written: {e:#}"),
                });
                live.failed = Some(why);
                self.dirty = true;
                self.picture_now = true;
            }
            Ok(Phase::Shearing) if phase_before == Phase::Consolidating => {
                let s = &live.test.spec;
                self.notice = Some(format!(
                    "consolidated at σn = {:.3} MPa (step {}); shearing at {} m/s to {} mm",
                    live.test.normal_stress_mpa(),
                    live.test.sim.steps,
                    s.shear_velocity_m_s,
                    s.max_shear_mm
                ));
                self.picture_now = true;
            }
            Ok(Phase::Finished) if phase_before != Phase::Finished => {
                let written = write_results(&live.test, &mut live.outputs, &live.dir);
                let s = live.test.summary();
                // A warning leads: it says what the numbers cannot be trusted for.
                let warned = match s.warnings.as_slice() {
                    [] => String::new(),
                    [w] => format!("warning: {w}; "),
                    [w, rest @ ..] => {
                        format!("warning: {w} (+{} more in summary.json); ", rest.len())
                    }
                };
                self.notice = Some(match written {
                    Ok(_) => format!(
                        "{warned}finished: peak τ {:.3} MPa at {:.3} mm, {} T / {} S cracks; results in {}",
                        s.peak_shear_stress_mpa,
                        s.shear_disp_at_peak_mm,
                        s.cracks_tensile,
                        s.cracks_shear,
                        live.dir.display()
                    ),
                    Err(e) => format!("finished, but the results could not be written: {e:#}"),
                });
                self.dirty = true;
                self.picture_now = true;
            }
            Ok(_) => {}
        }
        // The scene's periodic checkpoints, and one at the end, as a batch run writes them.
        let every = live.scene.output.checkpoint_every_mm;
        let u = live.test.shear_disp_mm();
        let just_finished = live.test.phase == Phase::Finished && phase_before != Phase::Finished;
        let due = live.test.phase != Phase::Consolidating && u >= live.next_checkpoint_mm;
        if every > 0.0 && live.failed.is_none() && (due || just_finished) {
            while live.next_checkpoint_mm <= u {
                live.next_checkpoint_mm += every;
            }
            if let Err(e) = write_checkpoint(&live.test, &live.dir) {
                self.notice = Some(format!("checkpoint failed: {e:#}"));
            }
        }
        Some((live.test.sim.steps - before, spent))
    }

    /// `n` steps of a paused shear test: one at once, more in chunks like a running test
    /// (commands and telemetry keep flowing), then paused again.
    fn step_paused(&mut self, n: u64) {
        match &self.state {
            State::Live(l) if l.failed.is_none() && l.test.phase != Phase::Finished => {
                if !self.paused {
                    self.notice = Some("single step works when paused (space)".into());
                } else if n <= 1 {
                    self.step_live(1);
                    self.picture_now = true;
                } else {
                    self.until = Some(StepTarget::Step(l.test.sim.steps + n));
                }
            }
            State::Preparing(_) => {
                self.notice = Some("the specimen is still being prepared: nothing to step".into())
            }
            State::Lab(_) => {
                self.notice =
                    Some("a laboratory test reports once per record: no single steps".into())
            }
            _ => self.notice = Some("no run in progress to step".into()),
        }
    }

    fn checkpoint(&mut self) {
        self.notice = Some(match &self.state {
            State::Live(l) => match write_checkpoint(&l.test, &l.dir) {
                Ok(path) => format!(
                    "checkpoint written: {} (continue with `shearbox resume {}`)",
                    path.display(),
                    l.dir.display()
                ),
                Err(e) => format!("checkpoint failed: {e:#}"),
            },
            State::Preparing(_) => {
                "the specimen is still being prepared: no state to save yet".into()
            }
            State::Lab(_) => "a laboratory test has no checkpoints: it runs in one go".into(),
            _ => "no run in progress to save".into(),
        });
    }

    /// The frame now and the plots of the history so far, drawn on an export thread.
    fn export(&mut self) {
        let (dir, history, frame, title) = match &self.state {
            State::Live(l) => (
                l.dir.clone(),
                l.test.history.clone(),
                Some(frame_of(&l.test)),
                figure_title(&l.scene),
            ),
            State::Past(p) => (
                p.dir.clone(),
                p.history.clone(),
                p.test.as_ref().map(frame_of),
                p.test.as_ref().map_or_else(
                    || p.dir.display().to_string(),
                    |t| format!("{}, {}", t.spec.specimen.profile.name, p.dir.display()),
                ),
            ),
            State::Preparing(_) => {
                self.notice = Some("the specimen is still being prepared: nothing to draw".into());
                return;
            }
            State::Lab(l) if l.preparing() => {
                self.notice = Some("the specimen is still being prepared: nothing to draw".into());
                return;
            }
            State::Lab(l) if l.finished() => {
                self.notice = Some(
                    "the test is over and its model gone: export while it runs (or paused)".into(),
                );
                return;
            }
            State::Lab(l) => {
                // The lab thread takes the frame at its next record (at once if paused);
                // it comes back through `poll_lab`.
                l.want_frame();
                return;
            }
            State::Idle | State::Failed(_) | State::PastLab => {
                self.notice = Some("no run to export".into());
                return;
            }
        };
        self.spawn_export(move || write_exports(&dir, &history, frame, title));
    }

    /// Draws PNGs on an export thread; the result comes back as a notice.
    fn spawn_export(&mut self, job: impl FnOnce() -> Result<String, String> + Send + 'static) {
        let tx = self.exports_tx.clone();
        let started = thread::Builder::new()
            .name(format!("{THREAD_PREFIX}export"))
            .spawn(move || {
                let result = catch_unwind(AssertUnwindSafe(job))
                    .unwrap_or_else(|p| Err(format!("panicked: {}", panic_message(p.as_ref()))));
                let _ = tx.send(result);
            });
        if let Err(e) = started {
            self.notice = Some(format!("cannot start the export thread: {e}"));
        }
    }

    fn open(&mut self, dir: &Path) {
        self.paused = false;
        // A laboratory test's folder holds its curve, a shear test's its history.
        if dir.join("curve.csv").exists() && !dir.join("history.csv").exists() {
            match lab::read_past(dir) {
                Ok(outcome) => {
                    self.state = State::PastLab;
                    if self.transmit(lab::past_telemetry(dir, &outcome)).is_err() {
                        self.state = State::Idle;
                    }
                    self.dirty = false;
                }
                Err(why) => self.state = State::Failed(why),
            }
            return;
        }
        // A run saved on quit (or interrupted in batch) continues, paused at its checkpoint.
        if let Some((test, scene)) = saved::interrupted(dir) {
            let launch = Launch::new(scene, "the run folder", dir.to_path_buf());
            self.last.title = Some(launch.title());
            self.last.layout = Some(shearbox_ui::RunLayout::direct_shear(
                launch.scene.test.max_shear_mm,
            ));
            self.notice = Some(format!(
                "{}: continues from its checkpoint at {:.3} mm of shear (step {}); space runs it",
                dir.display(),
                test.shear_disp_mm().max(0.0),
                test.sim.steps
            ));
            self.paused = true;
            self.picture_now = true;
            let Launch { scene, dir, .. } = launch;
            self.state = State::Live(Box::new(live(test, scene, dir)));
            return;
        }
        match PastRun::read(dir) {
            Ok(past) => {
                let t = past.telemetry();
                self.state = State::Past(Box::new(past));
                // Sent whole now; later messages only carry notices.
                if self.transmit(t).is_err() {
                    self.state = State::Idle;
                }
                self.dirty = false;
            }
            Err(why) => self.state = State::Failed(why),
        }
    }

    fn status(&self) -> RunStatus {
        let paused_or_running = if self.paused {
            RunStatus::Paused
        } else {
            RunStatus::Running
        };
        match &self.state {
            State::Idle => RunStatus::Running,
            State::Preparing(_) => RunStatus::Preparing {
                paused: self.paused,
            },
            State::Lab(l) => l.status(self.paused),
            State::PastLab => RunStatus::Finished,
            State::Live(l) => match (&l.failed, l.test.phase) {
                (Some(why), _) => RunStatus::Failed(why.clone()),
                (None, Phase::Finished) => RunStatus::Finished,
                _ => paused_or_running,
            },
            State::Past(_) => RunStatus::Finished,
            State::Failed(why) => RunStatus::Failed(why.clone()),
        }
    }

    /// The message for the present state, if there is anything to say.
    fn message(&mut self) -> Option<Telemetry> {
        let status = self.status();
        let picture_now = std::mem::take(&mut self.picture_now);
        let mut t = match &mut self.state {
            State::Idle => {
                self.notice = None;
                return None;
            }
            State::Preparing(p) => Telemetry {
                status,
                notice: Some(format!(
                    "preparing the specimen: genesis of about {} particles, {:.0} s so far{}",
                    p.particles,
                    p.since.elapsed().as_secs_f64(),
                    if self.paused {
                        " (paused: it waits once ready)"
                    } else {
                        ""
                    }
                )),
                ..Default::default()
            },
            State::Live(l) => l.reporter.report(&l.test, status, picture_now),
            State::Lab(l) => {
                let mut t = l.report(status);
                if l.preparing() {
                    t.notice = Some(format!(
                        "preparing the specimen: genesis of about {} particles, {:.0} s so far{}",
                        l.launch.spec.particle_estimate(),
                        l.since.elapsed().as_secs_f64(),
                        if self.paused {
                            " (paused: it waits once ready)"
                        } else {
                            ""
                        }
                    ));
                }
                t
            }
            State::Past(_) | State::PastLab | State::Failed(_) => Telemetry {
                status,
                history_start: self.last.history_start,
                ..self.last.clone()
            },
        };
        if let Some(n) = self.notice.take() {
            t.notice = Some(n);
        }
        Some(t)
    }

    fn send(&mut self) -> Result<(), ()> {
        self.dirty = false;
        match self.message() {
            Some(t) => self.transmit(t),
            None => Ok(()),
        }
    }

    /// Sends one message and keeps its numbers for later notices.
    fn transmit(&mut self, t: Telemetry) -> Result<(), ()> {
        self.last = Telemetry {
            history_start: t.history_start + t.history.len(),
            history: Vec::new(),
            particles: None,
            notice: None,
            recent_runs: None,
            estimate: None,
            ..t.clone()
        };
        self.last_sent = Instant::now();
        self.tx.send(t).map_err(|_| ())
    }
}

fn frame_of(test: &DirectShear) -> (f64, ModelFrame) {
    let opts = FrameOptions {
        view: FrameView::JointBand {
            half_height_mm: EXPORT_BAND_FRACTION * test.spec.specimen.height_mm,
        },
        ..FrameOptions::default()
    };
    (test.shear_disp_mm().max(0.0), shear_frame(test, &opts))
}

/// The PNGs of a laboratory test's export: the model now and its curve so far.
fn write_lab_exports(
    dir: &Path,
    kind: LabKind,
    points: &[shearbox_ui::HistoryPoint],
    frame: &ModelFrame,
    label: &str,
    title: String,
) -> Result<String, String> {
    let opts = FigureOptions {
        title: Some(title.clone()),
        ..FigureOptions::default()
    };
    let e = |e: shearbox::figures::FigureError| e.to_string();
    let mut written = vec![write_frame(dir, label, frame, &opts).map_err(e)?];
    if !points.is_empty() {
        let plot = lab::curve_plot(kind, points, &title);
        written.push(shearbox::figures::write_plot(dir, "curve.png", &plot, &opts).map_err(e)?);
    }
    Ok(exported(dir, &written))
}

/// The status line of an export: the folder and the files written.
fn exported(dir: &Path, written: &[PathBuf]) -> String {
    let names: Vec<String> = written
        .iter()
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    format!("exported to {}: {}", dir.display(), names.join(" "))
}

/// The PNGs of an export: the frame, the curves and Fig. 22 with the frame below it.
fn write_exports(
    dir: &Path,
    history: &[ShearRecord],
    frame: Option<(f64, ModelFrame)>,
    title: String,
) -> Result<String, String> {
    let opts = FigureOptions {
        title: Some(title),
        ..FigureOptions::default()
    };
    let mut written = Vec::new();
    if let Some((u, f)) = &frame {
        written.push(write_frame(dir, &shear_label(*u), f, &opts).map_err(|e| e.to_string())?);
    }
    if !history.is_empty() {
        // One label for the export's files: the frame's shear, else the last record's.
        let u = frame
            .as_ref()
            .map(|f| f.0)
            .or_else(|| history.last().map(|r| r.shear_disp_mm))
            .unwrap_or(0.0);
        let snapshots: Vec<Snapshot> = frame
            .into_iter()
            .map(|(shear_disp_mm, frame)| Snapshot {
                shear_disp_mm,
                frame,
            })
            .collect();
        written.extend(
            shearbox::figures::write_exported_curves(dir, history, &snapshots, u, &opts)
                .map_err(|e| e.to_string())?,
        );
    }
    if written.is_empty() {
        return Err("nothing to draw yet".into());
    }
    Ok(exported(dir, &written))
}

#[cfg(test)]
mod tests {
    use super::super::harness::{Harness, noticed, temp_dir};
    use super::*;
    use shearbox::scene::{Quality, presets};
    use shearbox_ui::{ParamValue, RunRequest};

    /// A 20 × 8 mm smooth-joint specimen of about 430 particles: genesis and 0.2 mm of
    /// shear take about a second.
    fn tiny_scene(max_shear_mm: f64) -> Scene {
        let mut s = presets::preset("planar-smooth-joint").unwrap();
        s.name = "tiny".into();
        s.quality = Quality::Draft;
        s.specimen.length_mm = 20.0;
        s.specimen.height_mm = 8.0;
        s.specimen.dmin_mm = Some(0.5);
        s.specimen.dmax_mm = Some(0.75);
        s.test.max_shear_mm = max_shear_mm;
        s
    }

    #[test]
    fn a_run_streams_its_whole_history_to_the_end_and_writes_results_and_exports() {
        let dir = temp_dir("full");
        let mut scene = tiny_scene(0.2);
        scene.output.checkpoint_every_mm = 0.15;
        let mut h = Harness::start(Some(Launch::new(scene, "tiny", dir.clone())));
        let first = h.until("the first message", |_| true);
        assert_eq!(first.status, RunStatus::Preparing { paused: false });
        assert!(first.notice.unwrap().contains("preparing the specimen"));
        let last = h.until("the end", |t| t.status == RunStatus::Finished);
        assert!(noticed(&h, "specimen ready"), "{:?}", h.notices);
        assert!(noticed(&h, "shearing at"), "{:?}", h.notices);
        assert!(last.notice.unwrap().contains("finished: peak τ"));
        assert_eq!(last.progress, 1.0);
        // Every record arrived once, in order, as the engine wrote it.
        let rows = csv::Reader::from_path(dir.join("history.csv"))
            .unwrap()
            .deserialize::<ShearRecord>()
            .collect::<Result<Vec<_>, _>>()
            .unwrap();
        assert!(rows.len() > 5, "{} records", rows.len());
        assert_eq!(h.view.dropped_messages, 0);
        assert_eq!(h.view.history.len(), rows.len());
        assert_eq!(
            h.view.history.last().unwrap().x,
            rows.last().unwrap().shear_disp_mm
        );
        assert_eq!(h.view.tensile_cracks, rows.last().unwrap().cracks_tensile);
        assert!(dir.join("summary.json").exists() && dir.join("scene.toml").exists());
        // The scene's periodic checkpoints end with one of the final state.
        let saved = crate::app::run::read_checkpoint(&dir.join("checkpoint.json")).unwrap();
        assert_eq!(saved.history.len(), rows.len());
        let picture = h.view.particles.as_ref().expect("a picture");
        assert!(picture.upper.len() > 20 && picture.lower.len() > 20);
        assert!(h.view.energy.is_some(), "the ledger is on in the interface");

        h.send(Command::ExportFrame);
        let done = h.until("the export", |t| {
            t.notice.as_ref().is_some_and(|n| n.contains("export"))
        });
        let notice = done.notice.unwrap();
        assert!(notice.starts_with("exported to"), "{notice}");
        // Named by the shear they show, never as the run's final figures.
        for f in [
            "shear_curves_u0.20mm.png",
            "fig22_u0.20mm.png",
            "frame_u0.20mm.png",
        ] {
            assert!(dir.join(f).exists(), "{f} missing: {notice}");
        }
        assert_eq!(
            done.status,
            RunStatus::Finished,
            "a notice keeps the status"
        );
        h.quit();
    }

    #[test]
    fn pause_steps_one_or_n_and_a_checkpoint_saves_that_state() {
        let dir = temp_dir("pause");
        let mut h = Harness::start(Some(Launch::new(tiny_scene(8.0), "tiny", dir.clone())));
        h.until("stepping", |t| t.step > 0 && t.status == RunStatus::Running);
        h.send(Command::Pause);
        let paused = h.until("the pause", |t| t.status == RunStatus::Paused);
        assert_eq!(paused.steps_per_second, 0.0);
        assert!(paused.particles.is_some(), "a pause refreshes the picture");
        // Nothing moves while paused.
        thread::sleep(Duration::from_millis(100));
        while let Ok(t) = h.telemetry.try_recv() {
            assert_eq!(t.step, paused.step);
        }
        h.send(Command::Steps(1));
        let one = h.until("one step", |_| true);
        assert_eq!(one.step, paused.step + 1);
        // N steps: exactly N, however the engine chunks them, then paused and still.
        h.send(Command::Steps(1234));
        let many = h.until("1234 steps", |t| t.step >= one.step + 1234);
        assert_eq!(many.step, one.step + 1234);
        assert_eq!(many.status, RunStatus::Paused);
        thread::sleep(Duration::from_millis(100));
        while let Ok(t) = h.telemetry.try_recv() {
            assert_eq!(t.step, many.step, "nothing moves after the count");
        }
        h.send(Command::Steps(1));
        let two = h.until("another step", |_| true);
        assert_eq!(two.step, many.step + 1);
        assert_eq!(two.status, RunStatus::Paused);

        h.send(Command::SaveCheckpoint);
        let saved = h.until("the checkpoint", |t| t.notice.is_some());
        assert!(saved.notice.unwrap().starts_with("checkpoint written"));
        let test = crate::app::run::read_checkpoint(&dir.join("checkpoint.json")).unwrap();
        assert_eq!(test.sim.steps, two.step);

        // r: on to the history's next record, then still paused, and still.
        let records = h.view.history.len();
        h.send(Command::StepRecord);
        let at = h.until("the next record", |t| {
            t.history_start + t.history.len() > records
        });
        // The message that brings the record is the last: the engine stopped there.
        assert_eq!(at.status, RunStatus::Paused);
        thread::sleep(Duration::from_millis(100));
        while let Ok(t) = h.telemetry.try_recv() {
            assert_eq!(t.step, at.step, "it stopped at the record");
        }
        // One record more (two at most: it stops within 200 steps of the record).
        let more = h.view.history.len() - records;
        assert!((1..=2).contains(&more), "{more} records more");

        h.send(Command::Resume);
        h.until("running again", |t| {
            t.status == RunStatus::Running && t.step > two.step
        });
        h.quit();
    }

    #[test]
    fn quitting_saves_an_unfinished_run_and_opening_its_folder_continues_it() {
        let root = temp_dir("save-on-quit");
        let dir = root.join("tiny");
        let mut h = Harness::start_in(
            Some(Launch::new(tiny_scene(0.6), "tiny", dir.clone())),
            root.clone(),
        );
        h.until("shearing", |t| {
            t.status == RunStatus::Running && t.history_start + t.history.len() > 2
        });
        // Paused first, so the run is surely unfinished when the quit arrives.
        h.send(Command::Pause);
        let paused = h.until("the pause", |t| t.status == RunStatus::Paused);
        h.quit();
        // Saved as batch saves on Ctrl-C: the checkpoint, the results so far.
        let saved = crate::app::run::read_checkpoint(&dir.join("checkpoint.json")).unwrap();
        assert_eq!(saved.sim.steps, paused.step);
        let summary = |d: &Path| -> serde_json::Value {
            serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap()
        };
        assert_eq!(summary(&dir)["finished"], false);
        // The home screen's list says it continues.
        let runs = past::recent_runs(&root);
        let listed = runs.iter().find(|r| r.out_dir == dir).expect("listed");
        assert!(
            listed.date.contains("interrupted: enter continues"),
            "{listed:?}"
        );

        // Opened again: paused at its checkpoint, with its whole history, then to the end.
        let mut h = Harness::start_in(None, root.clone());
        h.send(Command::OpenRun(dir.clone()));
        let t = h.until("the resumed run", |t| {
            t.status == RunStatus::Paused && t.history_start == 0 && !t.history.is_empty()
        });
        assert_eq!(t.history.len(), saved.history.len());
        assert_eq!(t.step, saved.sim.steps);
        assert!(
            noticed(&h, "continues from its checkpoint"),
            "{:?}",
            h.notices
        );
        h.send(Command::Resume);
        h.until("the end", |t| t.status == RunStatus::Finished);
        assert_eq!(summary(&dir)["finished"], true);
        h.quit();
        let _ = std::fs::remove_dir_all(&root);
    }

    #[test]
    fn bad_requests_fail_the_run_but_not_the_engine() {
        let mut h = Harness::start(None);
        let mut values = RunRequest {
            preset: None,
            values: super::super::scene_form::form_values(&tiny_scene(1.0)),
        };
        // In range for the form, refused by the scene: Dmax/Dmin above 3.
        values
            .values
            .insert("specimen.dmin_mm", ParamValue::Float(0.1));
        values
            .values
            .insert("specimen.dmax_mm", ParamValue::Float(2.0));
        h.send(Command::StartRun(values));
        let t = h.until("the refusal", |_| true);
        match t.status {
            RunStatus::Failed(why) => assert!(why.contains("specimen.dmax_mm"), "{why}"),
            other => panic!("{other:?}"),
        }
        h.send(Command::OpenRun(temp_dir("nothing-here")));
        let t = h.until("the missing run", |_| true);
        assert!(matches!(t.status, RunStatus::Failed(ref why) if why.contains("history.csv")));
        h.send(Command::SaveCheckpoint);
        let t = h.until("the refused checkpoint", |_| true);
        assert_eq!(t.notice.as_deref(), Some("no run in progress to save"));
        h.quit();
    }
}
