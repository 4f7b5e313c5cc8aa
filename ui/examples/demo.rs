//! Try the interface without the engine: a fake engine thread streams a synthetic shear
//! curve (peak, softening, dilation, cracks) and obeys pause, step, start and open.
//!
//! `cargo run -p shearbox-ui --example demo`

#[path = "../tests/common/shear_form.rs"]
mod shear_form;
#[path = "../tests/common/synthetic.rs"]
#[allow(dead_code)]
mod synthetic;

use std::error::Error;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, channel};
use std::thread;

use shearbox_ui::{
    App, AppConfig, Command, DEFAULT_TICK, ParamValue, ParamValues, Preset, PresetGroup, RecentRun,
    RunStatus, Telemetry, TerminalGuard, run_app,
};

/// 2 000 points, 5 per message at 30 Hz: a run takes about 13 s.
const TOTAL_POINTS: usize = 2000;
const POINTS_PER_MESSAGE: usize = 5;

fn config() -> AppConfig {
    AppConfig {
        presets: vec![PresetGroup::new(
            "Direct shear presets: enter edits the parameters",
            vec![
                Preset {
                    name: "planar-genesis".into(),
                    description: "Planar joint, shear box genesis, CNL 1 MPa".into(),
                    values: ParamValues::new()
                        .with("profile", ParamValue::Choice("planar".into()))
                        .with("joint_method", ParamValue::Choice("genesis".into())),
                    ..Default::default()
                },
                Preset {
                    name: "sawtooth-25-sj".into(),
                    description: "Saw-tooth 25°, smooth joint on a plane: shows interlocking"
                        .into(),
                    values: ParamValues::new()
                        .with("profile", ParamValue::Choice("sawtooth25".into()))
                        .with("joint_method", ParamValue::Choice("smooth-joint".into()))
                        .with("normal_stress_mpa", ParamValue::Float(2.0)),
                    ..Default::default()
                },
            ],
        )],
        recent_runs: vec![RecentRun {
            out_dir: PathBuf::from("out/demo-previous"),
            date: "synthetic".into(),
            result: Some(format!("peak τ {:.2} MPa", synthetic::PEAK_MPA)),
        }],
        form: shear_form::default_form_spec(),
        layout: shear_form::run_layout(synthetic::MAX_SHEAR_DISP_MM),
    }
}

/// The synthetic curve ends at its own maximum; stretch it to the requested one (the
/// picture stays as drawn: it is only a picture).
fn scaled(mut t: Telemetry, scale: f64) -> Telemetry {
    for p in &mut t.history {
        p.x *= scale;
    }
    t
}

struct FakeRun {
    next_message: usize,
    paused: bool,
    scale: f64,
    last: Telemetry,
}

impl FakeRun {
    fn messages() -> usize {
        TOTAL_POINTS.div_ceil(POINTS_PER_MESSAGE)
    }

    fn done(&self) -> bool {
        self.next_message >= Self::messages()
    }

    /// The next slice of the curve.
    fn advance(&mut self) -> Telemetry {
        let mut t = synthetic::message(self.next_message, TOTAL_POINTS, POINTS_PER_MESSAGE);
        self.next_message += 1;
        if self.paused && !self.done() {
            t.status = RunStatus::Paused;
        }
        t = scaled(t, self.scale);
        self.last = Telemetry {
            history_start: t.history_start + t.history.len(),
            history: Vec::new(),
            particles: None,
            notice: None,
            ..t.clone()
        };
        t
    }

    /// Nothing new, only the status (sent while paused so the screen stays current).
    fn idle(&self) -> Telemetry {
        let mut t = self.last.clone();
        if !self.done() {
            t.status = if self.paused {
                RunStatus::Paused
            } else {
                RunStatus::Running
            };
        }
        t
    }
}

fn fake_engine(commands: Receiver<Command>, telemetry: Sender<Telemetry>) {
    let mut run: Option<FakeRun> = None;
    loop {
        let mut notice = None;
        match commands.recv_timeout(DEFAULT_TICK) {
            Ok(Command::Quit) | Err(RecvTimeoutError::Disconnected) => return,
            Ok(Command::StartRun(request)) => {
                let max = request.values.float("max_shear_disp_mm").unwrap_or(4.0);
                run = Some(FakeRun {
                    next_message: 0,
                    paused: false,
                    scale: max / synthetic::MAX_SHEAR_DISP_MM,
                    last: Telemetry::default(),
                });
            }
            Ok(Command::OpenRun(path)) => {
                let history = (0..TOTAL_POINTS)
                    .map(|i| {
                        let x = synthetic::MAX_SHEAR_DISP_MM * i as f64 / (TOTAL_POINTS - 1) as f64;
                        synthetic::history_point(x)
                    })
                    .collect();
                let mut t =
                    synthetic::message(FakeRun::messages() - 1, TOTAL_POINTS, POINTS_PER_MESSAGE);
                t.history_start = 0;
                t.history = history;
                t.particles = Some(synthetic::picture(synthetic::MAX_SHEAR_DISP_MM));
                t.notice = Some(format!(
                    "demo: replayed a synthetic run for {}",
                    path.display()
                ));
                run = None;
                if telemetry.send(t).is_err() {
                    return;
                }
                continue;
            }
            Ok(Command::Estimate(_)) => {
                let t = Telemetry {
                    estimate: Some("demo: no engine, no estimate".into()),
                    ..Telemetry::default()
                };
                if telemetry.send(t).is_err() {
                    return;
                }
                continue;
            }
            Ok(Command::Pause) => run.iter_mut().for_each(|r| r.paused = true),
            Ok(Command::Resume) => run.iter_mut().for_each(|r| r.paused = false),
            Ok(Command::Steps(_)) | Ok(Command::StepRecord) => {
                if let Some(r) = run.as_mut().filter(|r| r.paused && !r.done()) {
                    if telemetry.send(r.advance()).is_err() {
                        return;
                    }
                    continue;
                }
            }
            Ok(Command::ExportFrame) => {
                notice = Some("demo: no engine here, so no PNG was written".to_string())
            }
            Ok(Command::SaveCheckpoint) => {
                notice = Some("demo: a synthetic run has no checkpoint to save".to_string())
            }
            // The demo's list of recent runs never changes.
            Ok(Command::RefreshRecentRuns) => {}
            Err(RecvTimeoutError::Timeout) => {}
        }
        let Some(r) = run.as_mut() else {
            continue;
        };
        let mut t = if r.paused || r.done() {
            r.idle()
        } else {
            r.advance()
        };
        t.notice = notice;
        if telemetry.send(t).is_err() {
            return;
        }
    }
}

fn main() -> Result<(), Box<dyn Error>> {
    let (telemetry_tx, telemetry_rx) = channel();
    let (command_tx, command_rx) = channel();
    let engine = thread::spawn(move || fake_engine(command_rx, telemetry_tx));
    let mut app = App::new(config());
    {
        // Dropped before the engine is joined, so the shell is back even if joining hangs.
        let mut guard = TerminalGuard::new()?;
        run_app(
            guard.terminal(),
            &mut app,
            &telemetry_rx,
            &command_tx,
            DEFAULT_TICK,
        )?;
    }
    drop(command_tx);
    engine
        .join()
        .map_err(|_| "the fake engine thread panicked")?;
    Ok(())
}
