//! A laboratory test run for the interface, on a thread of its own that owns the test
//! (`labs::lab::LabTest`): it makes the sample (or continues the folder's checkpoint of
//! the same spec), then advances it record by record, sending each record to the engine
//! thread and reading the interface's wishes between records: a pause holds the test
//! there, a frame or a checkpoint is taken from it as it stands, a stop (quit, another
//! run) writes its checkpoint first, as `shearbox lab` does on Ctrl-C, and so does every
//! five minutes of work. The engine thread gathers the records into telemetry at its
//! tick, writes the results when the lab returns, and reads finished labs back from disk.

use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, Receiver, Sender, TryRecvError};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread;
use std::time::{Duration, Instant};

use rayon::ThreadPool;
use shearbox::Simulation;
use shearbox::labs::biaxial::BiaxialRecord;
use shearbox::labs::brazilian::BrazilianRecord;
use shearbox::labs::common::Progress;
use shearbox::labs::lab::{Lab, LabKind, LabOutcome, LabSpec, LabTest};
use shearbox::labs::uniaxial::UniaxialRecord;
use shearbox::snapshot::{FrameOptions, model_frame};
use shearbox::state::Crack;
use shearbox_render::ModelFrame;
use shearbox_ui::{HistoryPoint, ParticlePicture, Readout, RunLayout, RunStatus, Telemetry};

use super::engine_view::{PICTURE_CELLS, PICTURE_EVERY, PictureSource, Window, picture};
use super::lab_form::{LabLaunch, LabPreset};
use super::threads::{THREAD_PREFIX, panic_message};
use crate::app::lab_folder::{FolderRunEnd, LabHooks, run_in_folder};
use crate::app::progress::Pace;

const PERCENT: f64 = 100.0;

/// What the workbench shows of a finished lab.
pub trait LabView {
    fn points(&self) -> Vec<HistoryPoint>;
    fn cracks(&self) -> (u64, u64);
    fn sim_time_s(&self) -> f64;
    fn counts(&self) -> (u64, u64, u64);
    fn readouts(&self) -> Vec<Readout>;
    fn headline(&self) -> String;
}

impl LabView for LabOutcome {
    /// The curve as the run screen plots it (strain in %).
    fn points(&self) -> Vec<HistoryPoint> {
        match self {
            LabOutcome::Uniaxial(r) => r.records.iter().map(uniaxial_point).collect(),
            LabOutcome::Brazilian(r) => r.records.iter().map(brazilian_point).collect(),
            LabOutcome::Biaxial(r) => r.records.iter().map(biaxial_point).collect(),
        }
    }

    /// (tensile, shear) cracks of the loading.
    fn cracks(&self) -> (u64, u64) {
        let (t, s, _) = self.counts();
        (t, s)
    }

    /// Simulated time at the end (s).
    fn sim_time_s(&self) -> f64 {
        match self {
            LabOutcome::Uniaxial(r) => r.sim_time_s,
            LabOutcome::Brazilian(r) => r.sim_time_s,
            LabOutcome::Biaxial(r) => r.sim_time_s,
        }
    }

    /// (tensile, shear) cracks of the loading, and the steps.
    fn counts(&self) -> (u64, u64, u64) {
        match self {
            LabOutcome::Uniaxial(r) => (r.cracks_tensile, r.cracks_shear, r.steps),
            LabOutcome::Brazilian(r) => (r.cracks_tensile, r.cracks_shear, r.steps),
            LabOutcome::Biaxial(r) => (r.cracks_tensile, r.cracks_shear, r.steps),
        }
    }

    /// The result panel: what the test measures.
    fn readouts(&self) -> Vec<Readout> {
        match self {
            LabOutcome::Uniaxial(r) => vec![
                Readout::new("UCS", format!("{:.2} MPa", r.ucs_mpa)),
                Readout::new(
                    "E",
                    format!("{:.3} GPa (secant, 50%)", r.youngs_modulus_gpa),
                ),
                Readout::new("ν", format!("{:.3}", r.poisson_ratio)),
            ],
            LabOutcome::Brazilian(r) => vec![
                Readout::new("σt", format!("{:.3} MPa", r.tensile_strength_mpa)),
                Readout::new("peak F", format!("{:.2} kN/m", r.peak_load_kn_per_m)),
            ],
            LabOutcome::Biaxial(r) => vec![
                Readout::new("peak σ1", format!("{:.2} MPa", r.peak_axial_stress_mpa)),
                Readout::new("σ3", format!("{} MPa", r.confining_stress_mpa)),
            ],
        }
    }

    /// One line for the status bar and the recent-runs list.
    fn headline(&self) -> String {
        match self {
            LabOutcome::Uniaxial(r) => format!(
                "UCS {:.2} MPa, E {:.3} GPa, ν {:.3}",
                r.ucs_mpa, r.youngs_modulus_gpa, r.poisson_ratio
            ),
            LabOutcome::Brazilian(r) => format!(
                "σt {:.3} MPa (peak {:.2} kN/m)",
                r.tensile_strength_mpa, r.peak_load_kn_per_m
            ),
            LabOutcome::Biaxial(r) => format!(
                "peak σ1 {:.2} MPa at σ3 {} MPa",
                r.peak_axial_stress_mpa, r.confining_stress_mpa
            ),
        }
    }
}

fn uniaxial_point(r: &UniaxialRecord) -> HistoryPoint {
    HistoryPoint {
        x: PERCENT * r.axial_strain,
        y1: r.axial_stress_mpa,
        y2: PERCENT * r.lateral_strain,
        level: 0.0,
    }
}

fn biaxial_point(r: &BiaxialRecord) -> HistoryPoint {
    HistoryPoint {
        x: PERCENT * r.axial_strain,
        y1: r.axial_stress_mpa,
        y2: 0.0,
        level: r.confining_stress_mpa,
    }
}

fn brazilian_point(r: &BrazilianRecord) -> HistoryPoint {
    HistoryPoint {
        x: r.platen_displacement_mm,
        y1: r.load_kn_per_m,
        y2: 0.0,
        level: 0.0,
    }
}

/// What the interface wants of the lab thread.
#[derive(Debug, Default)]
struct Wishes {
    paused: bool,
    stop: bool,
    frame: bool,
    checkpoint: bool,
}

#[derive(Debug, Default)]
struct Control {
    wishes: Mutex<Wishes>,
    wake: Condvar,
}

impl Control {
    fn lock(&self) -> MutexGuard<'_, Wishes> {
        self.wishes.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn set(&self, f: impl FnOnce(&mut Wishes)) {
        f(&mut self.lock());
        self.wake.notify_all();
    }
}

/// One record as the observer saw it.
#[derive(Debug, Clone)]
struct Record {
    point: HistoryPoint,
    fraction: f64,
    step: u64,
    time_s: f64,
    cracks_tensile: u64,
    cracks_shear: u64,
    particles: usize,
}

enum LabEvent {
    /// The records of a test continued from its checkpoint, before its first new one, and
    /// where it continued from.
    Earlier(Vec<HistoryPoint>, String),
    Notice(String),
    Record(Box<Record>, Option<ParticlePicture>),
    Picture(ParticlePicture),
    Frame(Box<ModelFrame>, String),
    Done(Result<LabOutcome, String>),
}

/// The cracks of the loading: the last ones of the log, as many as the lab counts (it
/// counts from the start of loading, so the genesis's are left out).
fn loading_cracks<'a>(sim: &'a Simulation, p: &Progress) -> &'a [Crack] {
    let log = &sim.cracks.cracks;
    let n = (p.cracks_tensile + p.cracks_shear) as usize;
    &log[log.len().saturating_sub(n)..]
}

/// The whole specimen, cracks where their particles are now.
fn specimen_picture(sim: &Simulation, p: &Progress) -> ParticlePicture {
    let ps = &sim.particles;
    let (mut x, mut y) = (
        [f64::INFINITY, f64::NEG_INFINITY],
        [f64::INFINITY, f64::NEG_INFINITY],
    );
    for q in &ps.pos {
        x = [x[0].min(q[0]), x[1].max(q[0])];
        y = [y[0].min(q[1]), y[1].max(q[1])];
    }
    let pad = ps.radius.iter().copied().fold(0.0, f64::max);
    let window = Window {
        x: [x[0] - pad, x[1] + pad],
        y: [y[0] - pad, y[1] + pad],
    };
    let src = PictureSource {
        pos: &ps.pos,
        group: &ps.group,
        id: &ps.id,
        cracks: loading_cracks(sim, p),
        cracks_from_step: 0,
    };
    picture(&src, window, PICTURE_CELLS)
}

/// The model now, as exported frames draw it, with the loading's cracks.
fn specimen_frame(sim: &Simulation, p: &Progress, title: &str) -> ModelFrame {
    let opts = FrameOptions {
        cracks_from_step: loading_cracks(sim, p).first().map_or(u64::MAX, |c| c.step),
        title: Some(title.to_string()),
        ..FrameOptions::default()
    };
    model_frame(sim, &[], &opts)
}

struct LabObserver {
    kind: LabKind,
    /// σ3 of a biaxial test, the panel's level.
    level: f64,
    title: String,
    events: Sender<LabEvent>,
    control: Arc<Control>,
    last_picture: Option<Instant>,
    /// The test's folder: its checkpoint and results.
    dir: PathBuf,
}

impl LabObserver {
    fn point(&self, p: &Progress) -> HistoryPoint {
        let [a, b] = p.curve;
        match self.kind {
            LabKind::Uniaxial | LabKind::Biaxial => HistoryPoint {
                x: PERCENT * a,
                y1: b,
                y2: 0.0,
                level: self.level,
            },
            LabKind::Brazilian => HistoryPoint {
                x: a,
                y1: b,
                y2: 0.0,
                level: 0.0,
            },
        }
    }

    /// `eps0.520pct` or `u0.120mm`: the frame's file label.
    fn label(&self, p: &Progress) -> String {
        match self.kind {
            LabKind::Brazilian => format!("u{:.3}mm", p.curve[0].max(0.0)),
            _ => format!("eps{:.3}pct", PERCENT * p.curve[0].max(0.0)),
        }
    }
}

impl LabObserver {
    /// Sends the record the test stands at; then, while the interface holds it paused,
    /// serves its frames and checkpoints. False: stop.
    fn report(&mut self, test: &LabTest) -> bool {
        let progress = test.progress();
        let (sim, p) = (test.simulation(), &progress);
        let picture_due = self
            .last_picture
            .is_none_or(|t| t.elapsed() >= PICTURE_EVERY);
        let picture = picture_due.then(|| {
            self.last_picture = Some(Instant::now());
            specimen_picture(sim, p)
        });
        let record = Record {
            point: self.point(p),
            fraction: p.fraction,
            step: p.step,
            time_s: p.time_s,
            cracks_tensile: p.cracks_tensile,
            cracks_shear: p.cracks_shear,
            particles: sim.particles.len(),
        };
        if self
            .events
            .send(LabEvent::Record(Box::new(record), picture))
            .is_err()
        {
            // Nobody listens any more: stop.
            return false;
        }
        let mut pictured_pause = false;
        let mut wishes = self.control.lock();
        loop {
            if wishes.stop {
                return false;
            }
            if wishes.checkpoint {
                wishes.checkpoint = false;
                drop(wishes);
                let written = crate::app::lab_folder::write_checkpoint(&self.dir, test);
                self.saved(test, &written);
                wishes = self.control.lock();
                continue;
            }
            if wishes.frame {
                wishes.frame = false;
                drop(wishes);
                let frame = specimen_frame(sim, p, &self.title);
                let _ = self
                    .events
                    .send(LabEvent::Frame(Box::new(frame), self.label(p)));
                wishes = self.control.lock();
                continue;
            }
            if !wishes.paused {
                return true;
            }
            if !pictured_pause {
                // A pause shows the model as it stopped.
                pictured_pause = true;
                drop(wishes);
                let _ = self
                    .events
                    .send(LabEvent::Picture(specimen_picture(sim, p)));
                wishes = self.control.lock();
                continue;
            }
            wishes = self
                .control
                .wake
                .wait(wishes)
                .unwrap_or_else(|e| e.into_inner());
        }
    }
}

impl LabHooks for LabObserver {
    fn resumed(&mut self, test: &LabTest, from: &Path) {
        let earlier = test.result().points();
        let from = format!(
            "continuing from {} at {} ({} records)",
            from.display(),
            test.progress().phase,
            earlier.len()
        );
        let _ = self.events.send(LabEvent::Earlier(earlier, from));
    }

    fn record(&mut self, test: &LabTest) -> bool {
        self.report(test)
    }

    fn saved(&mut self, test: &LabTest, written: &Result<PathBuf, String>) {
        let notice = match written {
            Ok(path) => format!(
                "checkpoint written: {} at {} (starting the same test continues it)",
                path.display(),
                test.progress().phase
            ),
            Err(e) => format!("checkpoint failed: {e}"),
        };
        let _ = self.events.send(LabEvent::Notice(notice));
    }
}

/// The lab thread: the test run in its folder (`lab_folder::run_in_folder`, as `shearbox
/// lab` runs it), a stop leaving its checkpoint.
fn run_lab(spec: &LabSpec, obs: &mut LabObserver) -> Result<LabOutcome, String> {
    let dir = obs.dir.clone();
    match run_in_folder(spec, &dir, obs)? {
        FolderRunEnd::Finished(outcome) => Ok(outcome),
        FolderRunEnd::Stopped {
            phase,
            checkpoint: Ok(path),
        } => Err(format!(
            "stopped at {phase}: checkpoint {} written; start the same test to continue",
            path.display()
        )),
        FolderRunEnd::Stopped {
            phase,
            checkpoint: Err(why),
        } => Err(format!(
            "stopped at {phase}; its checkpoint was not written: {why}"
        )),
    }
}

/// What the engine thread should know of after a poll.
pub enum LabNews {
    /// The first record: the sample is made and loading.
    Loading {
        particles: usize,
        after_s: f64,
        /// Where a test continued from its checkpoint took its sample from.
        resumed: Option<String>,
    },
    Frame(Box<ModelFrame>, String),
    Notice(String),
    Finished(Result<Box<LabOutcome>, String>),
}

/// A lab in progress (or just finished), seen from the engine thread.
pub struct LabRun {
    pub launch: LabLaunch,
    control: Arc<Control>,
    events: Receiver<LabEvent>,
    pub since: Instant,
    history: Vec<HistoryPoint>,
    sent: usize,
    last: Option<Record>,
    picture: Option<ParticlePicture>,
    outcome: Option<Result<LabOutcome, String>>,
    pace: Pace,
    /// The title and layout go out with the first message; the result once it exists.
    announce: bool,
    result: Option<Vec<Readout>>,
    /// Set when the test continued from its folder's checkpoint.
    resumed: Option<String>,
}

impl LabRun {
    /// Starts the lab on its own thread, running inside `pool`.
    pub fn start(launch: LabLaunch, pool: Arc<ThreadPool>) -> Result<LabRun, String> {
        let (tx, events) = mpsc::channel();
        let control = Arc::new(Control::default());
        let mut obs = LabObserver {
            kind: launch.spec.kind(),
            level: match &launch.spec {
                LabSpec::Biaxial(s) => s.confining_stress_mpa,
                _ => 0.0,
            },
            title: launch.title.clone(),
            events: tx.clone(),
            control: control.clone(),
            last_picture: None,
            dir: launch.dir.clone(),
        };
        let spec = launch.spec.clone();
        thread::Builder::new()
            .name(format!("{THREAD_PREFIX}lab"))
            .spawn(move || {
                let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    pool.install(|| run_lab(&spec, &mut obs))
                }))
                .unwrap_or_else(|p| {
                    Err(format!("the lab panicked: {}", panic_message(p.as_ref())))
                });
                let _ = tx.send(LabEvent::Done(result));
            })
            .map_err(|e| format!("cannot start the lab thread: {e}"))?;
        Ok(LabRun {
            launch,
            control,
            events,
            since: Instant::now(),
            history: Vec::new(),
            sent: 0,
            last: None,
            picture: None,
            outcome: None,
            pace: Pace::new(0),
            announce: true,
            result: None,
            resumed: None,
        })
    }

    pub fn set_paused(&self, paused: bool) {
        self.control.set(|w| w.paused = paused);
    }

    /// Asks for the model's frame at the next record (or at once, when paused).
    pub fn want_frame(&self) {
        self.control.set(|w| w.frame = true);
    }

    /// Asks for a checkpoint at the next record (or at once, when paused).
    pub fn want_checkpoint(&self) {
        self.control.set(|w| w.checkpoint = true);
    }

    /// Stops the test and waits (at most `patience`) for the thread to leave its
    /// checkpoint: the test stops at its next record, at once when paused. False if it did
    /// not end in time (a record of a very large sample, or a genesis still under way).
    pub fn stop_and_wait(&mut self, patience: Duration) -> bool {
        self.control.set(|w| w.stop = true);
        let until = Instant::now() + patience;
        while self.outcome.is_none() && Instant::now() < until {
            self.poll();
            if self.outcome.is_none() {
                thread::sleep(Duration::from_millis(20));
            }
        }
        self.outcome.is_some()
    }

    pub fn preparing(&self) -> bool {
        self.last.is_none() && self.outcome.is_none()
    }

    pub fn finished(&self) -> bool {
        self.outcome.is_some()
    }

    /// True when a message has something new to show.
    pub fn has_news(&self) -> bool {
        self.history.len() > self.sent || self.picture.is_some()
    }

    /// The curve so far, in the run screen's units.
    pub fn history(&self) -> &[HistoryPoint] {
        &self.history
    }

    /// Takes in what the lab thread sent.
    pub fn poll(&mut self) -> Vec<LabNews> {
        let mut news = Vec::new();
        loop {
            let event = match self.events.try_recv() {
                Ok(e) => e,
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => {
                    if self.outcome.is_none() {
                        let why = "the lab thread ended without a result".to_string();
                        self.outcome = Some(Err(why.clone()));
                        news.push(LabNews::Finished(Err(why)));
                    }
                    break;
                }
            };
            match event {
                LabEvent::Earlier(points, from) => {
                    self.history.extend(points);
                    self.resumed = Some(from);
                }
                LabEvent::Notice(text) => news.push(LabNews::Notice(text)),
                LabEvent::Record(record, picture) => {
                    if self.last.is_none() {
                        self.pace = Pace::new(record.step);
                        news.push(LabNews::Loading {
                            particles: record.particles,
                            after_s: self.since.elapsed().as_secs_f64(),
                            resumed: self.resumed.clone(),
                        });
                    }
                    self.history.push(record.point);
                    self.last = Some(*record);
                    if picture.is_some() {
                        self.picture = picture;
                    }
                }
                LabEvent::Picture(p) => self.picture = Some(p),
                LabEvent::Frame(frame, label) => news.push(LabNews::Frame(frame, label)),
                LabEvent::Done(result) => {
                    if let Ok(outcome) = &result {
                        self.result = Some(outcome.readouts());
                    }
                    self.outcome = Some(result.clone());
                    news.push(LabNews::Finished(result.map(Box::new)));
                }
            }
        }
        news
    }

    pub fn status(&self, paused: bool) -> RunStatus {
        match &self.outcome {
            Some(Ok(_)) => RunStatus::Finished,
            Some(Err(why)) => RunStatus::Failed(why.clone()),
            None if self.preparing() => RunStatus::Preparing { paused },
            None if paused => RunStatus::Paused,
            None => RunStatus::Running,
        }
    }

    /// One message: the new records, counters, a picture when there is a new one.
    pub fn report(&mut self, status: RunStatus) -> Telemetry {
        let history_start = self.sent;
        let history = self.history[self.sent..].to_vec();
        self.sent = self.history.len();
        let (mut tensile, mut shear, mut step, mut time) =
            self.last.as_ref().map_or((0, 0, 0, 0.0), |r| {
                (r.cracks_tensile, r.cracks_shear, r.step, r.time_s)
            });
        let finished = matches!(self.outcome, Some(Ok(_)));
        if let Some(Ok(outcome)) = &self.outcome {
            (tensile, shear, step) = outcome.counts();
            time = outcome.sim_time_s();
        }
        let announce = std::mem::take(&mut self.announce);
        Telemetry {
            history_start,
            history,
            tensile_cracks: tensile,
            shear_cracks: shear,
            steps_per_second: self.pace.rate(step, status == RunStatus::Running),
            sim_time_s: time,
            step,
            progress: if finished {
                1.0
            } else {
                self.last.as_ref().map_or(0.0, |r| r.fraction)
            },
            // The labs stop soon after the peak, well short of the strain their progress
            // counts towards, so the time to that strain would mislead.
            eta_s: finished.then_some(0.0),
            energy: None,
            particles: self.picture.take(),
            status,
            notice: None,
            title: announce.then(|| self.launch.title.clone()),
            layout: announce.then(|| self.launch.spec.kind().layout()),
            result: self.result.take(),
            recent_runs: None,
            estimate: None,
            // A lab's peak is its largest sample (the strength of a specimen that fails).
            peak: None,
        }
    }
}

impl Drop for LabRun {
    /// A lab nobody watches stops at its next record (a genesis runs to its end first).
    fn drop(&mut self) {
        self.control.set(|w| w.stop = true);
    }
}

/// One message holding a finished lab whole.
pub fn past_telemetry(dir: &Path, outcome: &LabOutcome) -> Telemetry {
    let (tensile, shear, steps) = outcome.counts();
    let history = outcome.points();
    let kind = outcome.kind();
    Telemetry {
        history_start: 0,
        notice: Some(format!(
            "{}: {} test, {} records; {}",
            dir.display(),
            kind.slug(),
            history.len(),
            outcome.headline()
        )),
        history,
        tensile_cracks: tensile,
        shear_cracks: shear,
        step: steps,
        sim_time_s: outcome.sim_time_s(),
        progress: 1.0,
        status: RunStatus::Finished,
        layout: Some(RunLayout {
            // Nothing to draw a frame from: the folder keeps no model state.
            export: false,
            ..kind.layout()
        }),
        result: Some(outcome.readouts()),
        ..Default::default()
    }
}

/// The curve's plot for an export: `curve.png` and `curve.svg`.
pub fn curve_plot(kind: LabKind, points: &[HistoryPoint], title: &str) -> shearbox_render::Plot {
    let (x, y, name) = match kind {
        LabKind::Uniaxial => ("Axial strain ε (%)", "Axial stress σ (MPa)", "uniaxial"),
        LabKind::Biaxial => ("Axial strain ε (%)", "Axial stress σ_{1} (MPa)", "biaxial"),
        LabKind::Brazilian => ("Platen displacement (mm)", "Load F (kN/m)", "Brazilian"),
    };
    let data = points
        .iter()
        .filter(|p| p.x.is_finite() && p.y1.is_finite())
        .map(|p| [p.x, p.y1])
        .collect();
    shearbox_render::Plot::new(x, y)
        .title(title.to_string())
        .with_series(shearbox_render::Series::line(name, data))
}

#[cfg(test)]
mod tests {
    use std::time::Duration;

    use super::super::harness::{Harness, noticed, temp_dir};
    use super::super::lab_form::form_spec;
    use super::*;
    use crate::app::lab_folder::read_records;
    use shearbox::labs::lab::CHECKPOINT as CHECKPOINT_FILE;
    use shearbox_ui::{Command, Form, ParamValue, RunRequest};

    /// A tiny sample (6 × 12 mm, a 6 mm disc, Dmin 0.4 mm: 100–300 particles): made and
    /// broken in a second or two.
    fn tiny(kind: LabKind) -> Command {
        let mut values = Form::new(form_spec(kind)).values().unwrap();
        for (k, v) in [
            ("width_mm", 6.0),
            ("height_mm", 12.0),
            ("diameter_mm", 6.0),
            ("dmin_mm", 0.4),
            ("dmax_mm", 0.6),
        ] {
            if values.get(k).is_some() {
                values.insert(k, ParamValue::Float(v));
            }
        }
        Command::StartRun(RunRequest {
            preset: Some(kind.preset_name().into()),
            values,
        })
    }

    #[test]
    fn a_uniaxial_test_streams_its_curve_writes_its_result_and_reads_back() {
        let root = temp_dir("lab-uniaxial");
        let mut h = Harness::start_in(None, root.clone());
        h.send(tiny(LabKind::Uniaxial));
        let first = h.until("the first message", |_| true);
        assert_eq!(first.status, RunStatus::Preparing { paused: false });
        assert!(first.notice.unwrap().contains("preparing the specimen"));
        assert_eq!(first.layout, Some(LabKind::Uniaxial.layout()));
        assert!(
            first
                .title
                .unwrap()
                .starts_with("uniaxial compression · 6 × 12 mm")
        );
        let last = h.until("the end", |t| t.status == RunStatus::Finished);
        assert!(noticed(&h, "specimen ready"), "{:?}", h.notices);
        let notice = last.notice.clone().unwrap();
        assert!(notice.starts_with("finished: UCS"), "{notice}");
        let result = last.result.expect("the result at the end");
        assert_eq!(result[0].label, "UCS");
        assert_eq!(last.progress, 1.0);

        // Every record arrived once, in order, as the lab wrote it (strain in %).
        let dir = root.join("uniaxial-6x12mm-d0.4-seed1");
        let rows: Vec<UniaxialRecord> = read_records(&dir.join("curve.csv")).unwrap();
        assert!(rows.len() > 20, "{} records", rows.len());
        assert_eq!(h.view.dropped_messages, 0);
        assert_eq!(h.view.history.len(), rows.len());
        let (shown, written) = (h.view.history.last().unwrap(), rows.last().unwrap());
        assert!((shown.x - 100.0 * written.axial_strain).abs() < 1e-12);
        assert_eq!(shown.y1, written.axial_stress_mpa);
        let (peak, _) = h.view.peak.unwrap();
        assert!(
            result[0].value.starts_with(&format!("{peak:.2}")),
            "{result:?}"
        );
        assert!(
            h.view
                .particles
                .as_ref()
                .is_some_and(|p| p.lower.len() > 50)
        );
        assert!(dir.join("summary.json").exists() && dir.join("spec.json").exists());

        // Back home: the list names it with its strength.
        h.send(Command::RefreshRecentRuns);
        let t = h.until("the recent runs", |t| t.recent_runs.is_some());
        let runs = t.recent_runs.unwrap();
        let run = runs.iter().find(|r| r.out_dir == dir).expect("listed");
        assert!(
            run.result.as_deref().unwrap().starts_with("UCS "),
            "{run:?}"
        );
        assert!(!run.date.contains("partial"), "{run:?}");

        // Opened again from the list: the same curve and result, on the lab's layout.
        h.send(Command::OpenRun(dir.clone()));
        let t = h.until("the past run", |t| {
            t.history_start == 0 && !t.history.is_empty()
        });
        assert_eq!(t.history.len(), rows.len());
        assert_eq!(t.layout.as_ref().unwrap().chart.x_title, "axial strain (%)");
        assert_eq!(t.result.unwrap()[0].value, result[0].value);
        assert_eq!(t.status, RunStatus::Finished);
        // The simulated time it ended at, not 0.
        assert!(
            t.sim_time_s > 0.0 && t.sim_time_s == last.sim_time_s,
            "{} against {}",
            t.sim_time_s,
            last.sim_time_s
        );
        h.quit();
    }

    #[test]
    fn pause_holds_the_lab_at_a_record_export_draws_it_and_quit_stops_it() {
        let root = temp_dir("lab-pause");
        let mut h = Harness::start_in(None, root.clone());
        // Paused while the sample is made: the pause waits for loading to start.
        h.send(tiny(LabKind::Biaxial));
        h.until("preparing", |t| {
            matches!(t.status, RunStatus::Preparing { .. })
        });
        h.send(Command::Pause);
        h.until("a paused preparation", |t| {
            t.status == RunStatus::Preparing { paused: true }
        });
        let paused = h.until("the first record, paused", |t| {
            t.status == RunStatus::Paused
        });
        thread::sleep(Duration::from_millis(300));
        while let Ok(t) = h.telemetry.try_recv() {
            assert_eq!(t.step, paused.step, "nothing moves while paused");
            h.view.apply(t);
        }
        assert_eq!(h.view.history.len(), 1, "held at its first record");

        h.send(Command::ExportFrame);
        let done = h.until("the export", |t| {
            t.notice.as_ref().is_some_and(|n| n.contains("export"))
        });
        let notice = done.notice.unwrap();
        assert!(notice.starts_with("exported to"), "{notice}");
        let dir = root.join("biaxial-5MPa-6x12mm-d0.4-seed1");
        assert!(dir.join("curve.png").exists(), "{notice}");
        assert!(dir.join("curve.svg").exists(), "{notice}");
        assert!(
            std::fs::read_dir(&dir).unwrap().any(|e| e
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with("frame_eps")),
            "{notice}"
        );

        h.send(Command::Resume);
        let t = h.until("loading again", |t| {
            t.status == RunStatus::Running && t.step > paused.step
        });
        assert!(
            h.view.level().is_some_and(|s3| s3 == 5.0),
            "σ3 is the level"
        );
        assert!(t.steps_per_second >= 0.0);
        // Quitting mid-test ends the engine at once; the lab stops at its next record.
        h.quit();
    }

    /// `tiny(kind)` with the platen at `v` m/s: another spec, the same folder name.
    fn tiny_at(kind: LabKind, v: f64) -> Command {
        let Command::StartRun(mut request) = tiny(kind) else {
            unreachable!()
        };
        request
            .values
            .insert("platen_velocity_m_s", ParamValue::Float(v));
        Command::StartRun(request)
    }

    #[test]
    fn a_stopped_lab_leaves_its_checkpoint_and_the_same_test_continues_it_to_the_same_end() {
        let name = "uniaxial-6x12mm-d0.4-seed1";
        let straight = temp_dir("lab-straight");
        let mut h = Harness::start_in(None, straight.clone());
        h.send(tiny(LabKind::Uniaxial));
        h.until("the straight run's end", |t| {
            t.status == RunStatus::Finished
        });
        h.quit();
        let reference = std::fs::read(straight.join(name).join("curve.csv")).unwrap();

        // Paused while the sample is made, so it holds at its first record (the pause
        // cannot race the test), checkpointed by hand, then quit: the quit leaves the
        // checkpoint of the same record.
        let root = temp_dir("lab-resume");
        let dir = root.join(name);
        let mut h = Harness::start_in(None, root.clone());
        h.send(tiny(LabKind::Uniaxial));
        h.until("preparing", |t| {
            matches!(t.status, RunStatus::Preparing { .. })
        });
        h.send(Command::Pause);
        h.until("the first record, paused", |t| {
            t.status == RunStatus::Paused
        });
        h.send(Command::SaveCheckpoint);
        h.until("the checkpoint", |t| {
            t.notice
                .as_ref()
                .is_some_and(|n| n.starts_with("checkpoint written"))
        });
        let held = h.view.history.len();
        let by_hand = std::fs::read(dir.join(CHECKPOINT_FILE)).unwrap();
        h.quit();
        assert!(
            std::fs::read(dir.join(CHECKPOINT_FILE)).unwrap() == by_hand,
            "quitting while paused saves the same record"
        );
        assert!(
            !dir.join("curve.csv").exists(),
            "no results of an unfinished test"
        );

        // The same test again: it continues from there, its earlier records shown, and ends
        // as the straight run did, to the byte.
        let mut h = Harness::start_in(None, root.clone());
        h.send(tiny(LabKind::Uniaxial));
        h.until("the resumed run's end", |t| t.status == RunStatus::Finished);
        assert!(noticed(&h, "continuing from"), "{:?}", h.notices);
        assert!(noticed(&h, &format!("({held} records)")), "{:?}", h.notices);
        let curve = std::fs::read(dir.join("curve.csv")).unwrap();
        assert!(
            curve == reference,
            "the resumed curve differs from the straight one"
        );
        let rows: Vec<UniaxialRecord> = read_records(&dir.join("curve.csv")).unwrap();
        assert_eq!(h.view.history.len(), rows.len());
        assert!(
            !dir.join(CHECKPOINT_FILE).exists(),
            "a finished test drops it"
        );

        // A checkpoint of other values in that folder is refused, never continued.
        std::fs::write(dir.join(CHECKPOINT_FILE), &by_hand).unwrap();
        h.send(tiny_at(LabKind::Uniaxial, 0.1));
        let t = h.until("the refusal", |t| !t.status.in_progress());
        let RunStatus::Failed(why) = t.status else {
            panic!("{:?}", t.status)
        };
        assert!(why.contains("checkpoint of another lab test"), "{why}");
        assert!(std::fs::read(dir.join(CHECKPOINT_FILE)).unwrap() == by_hand);
        h.quit();
    }

    #[test]
    fn a_brazilian_disc_finishes_and_a_bad_sample_fails_with_the_field_named() {
        let mut h = Harness::start_in(None, temp_dir("lab-brazilian"));
        h.send(tiny(LabKind::Brazilian));
        let last = h.until("the end", |t| !t.status.in_progress());
        assert_eq!(last.status, RunStatus::Finished, "{:?}", h.notices);
        let result = last.result.unwrap();
        assert_eq!(result[0].label, "σt");
        assert!(
            h.view.history.iter().all(|p| p.x >= -1e-9),
            "displacement in mm from 0"
        );

        // Five particles across a 2 mm sample of 0.6 mm particles do not fit.
        let Command::StartRun(mut req) = tiny(LabKind::Uniaxial) else {
            unreachable!()
        };
        req.values.insert("width_mm", ParamValue::Float(2.0));
        h.send(Command::StartRun(req));
        let t = h.until("the refusal", |t| matches!(t.status, RunStatus::Failed(_)));
        let RunStatus::Failed(why) = t.status else {
            unreachable!()
        };
        assert!(why.contains("dmax_mm"), "{why}");
        h.quit();
    }
}
