//! The terminal workbench: `shearbox` opens its home screen, `shearbox run SCENE` (without
//! `--batch`) its run screen on that scene.
//!
//! The ui crate draws and handles keys; this module only sets it up, runs it and restores
//! the terminal. The controller runs the tests in its own worker thread (`controller`),
//! talking to the interface through two channels: telemetry at a fixed tick one way (built
//! from the engine's state by `engine_view`), commands the other. Past runs come from `out/` (`past`); the form maps onto a scene in `scene_form`,
//! and the laboratory tests' forms onto their specs in `lab_form` (run by `lab`).

mod controller;
mod engine_view;
mod estimate;
#[cfg(test)]
mod harness;
mod lab;
mod lab_form;
mod past;
mod saved;
mod scene_form;
mod threads;

use std::path::Path;
use std::sync::mpsc;
use std::sync::{Mutex, Once};
use std::thread;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use shearbox_ui::{
    App, AppConfig, DEFAULT_TICK, PresetGroup, RunStatus, TerminalGuard, restore_terminal, run_app,
};

use self::controller::{ENGINE_TICK, Launch};
use self::threads::{THREAD_PREFIX, panic_message};
use super::cli::RunArgs;
use super::run::{load_scene, out_dir};

/// Where runs are written by default (as `run::out_dir` does) and looked for by the home
/// screen.
const OUT_ROOT: &str = "out";

/// How long quitting waits for the engine thread to stop (it answers within one chunk;
/// a genesis in progress cannot be interrupted and is simply left behind).
const ENGINE_STOP_WAIT: Duration = Duration::from_secs(3);

/// `shearbox` with no command: the home screen.
pub fn home() -> Result<()> {
    open(None)
}

/// `shearbox run SCENE`: the run screen, straight away. The scene and the overrides are
/// checked before the terminal is touched, so a mistake prints as a plain error.
pub fn run(args: RunArgs) -> Result<()> {
    let (scene, _) = load_scene(&args)?;
    let dir = out_dir(&args, &scene);
    // A folder named on the command line is claimed as batch claims it, before the
    // terminal is touched: another run's folder is refused unless --replace.
    if args.out.is_some() {
        shearbox::run_folder::claim(&dir, &scene.run_toml()?, args.replace)?;
    }
    open(Some(Launch::new(scene, args.scene.clone(), dir)))
}

fn open(launch: Option<Launch>) -> Result<()> {
    let config = AppConfig {
        presets: vec![
            PresetGroup::new(
                "Direct shear presets: enter edits the parameters",
                scene_form::ui_presets(),
            ),
            PresetGroup::new(
                "Laboratory tests on intact rock: enter sets up the sample",
                lab_form::ui_presets(),
            ),
        ],
        recent_runs: past::recent_runs(Path::new(OUT_ROOT)),
        form: scene_form::form_spec(),
        layout: scene_form::run_layout(0.0),
    };
    let mut app = App::new(config);
    if let Some(l) = &launch {
        app.show_run(l.title(), scene_form::run_layout(l.scene.test.max_shear_mm));
        app.run.status = RunStatus::Preparing { paused: false };
    }
    // `app::main` runs us inside its pool; the engine gets a pool of the same size.
    let threads = rayon::current_num_threads();
    let (telemetry_tx, telemetry_rx) = mpsc::channel();
    let (command_tx, command_rx) = mpsc::channel();
    let (engine, ui_result) = {
        // Dropped at the end of this block, on `?` and on unwinding: the shell comes back
        // before anything else is printed.
        let mut guard = TerminalGuard::new().context(
            "cannot set up the terminal (`shearbox run SCENE --batch` runs without one)",
        )?;
        filter_engine_panics();
        restore_on_interrupt();
        let engine = controller::spawn(
            threads,
            launch,
            OUT_ROOT.into(),
            telemetry_tx,
            command_rx,
            ENGINE_TICK,
        )
        .context("cannot start the engine thread")?;
        let ui = run_app(
            guard.terminal(),
            &mut app,
            &telemetry_rx,
            &command_tx,
            DEFAULT_TICK,
        );
        (engine, ui)
    };
    drop(command_tx);
    let deadline = Instant::now() + ENGINE_STOP_WAIT;
    while !engine.is_finished() && Instant::now() < deadline {
        thread::sleep(Duration::from_millis(10));
    }
    let engine_panic = if engine.is_finished() {
        engine
            .join()
            .unwrap_or_else(|p| Some(panic_message(p.as_ref())))
    } else {
        None
    };
    ui_result.context("the terminal interface failed")?;
    let recorded = ENGINE_PANIC.lock().ok().and_then(|mut p| p.take());
    match (recorded, engine_panic) {
        (Some(report), _) => bail!("the engine thread {report}"),
        (None, Some(msg)) => bail!("the engine thread panicked: {msg}"),
        (None, None) => Ok(()),
    }
}

/// The first panic of an engine-side thread, as the panic hook reports it.
static ENGINE_PANIC: Mutex<Option<String>> = Mutex::new(None);

/// The ui's panic hook restores the terminal and prints, right for the interface's own
/// thread. A panic in the engine's threads is caught there and shown as a Failed status,
/// so the hook only records it (printing would scribble over the screen); it is printed
/// once the terminal is restored.
fn filter_engine_panics() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let engine_side = thread::current()
                .name()
                .is_some_and(|n| n.starts_with(THREAD_PREFIX));
            if !engine_side {
                previous(info);
                return;
            }
            if let Ok(mut slot) = ENGINE_PANIC.lock() {
                slot.get_or_insert_with(|| info.to_string());
            }
        }));
    });
}

/// In raw mode Ctrl-C is a key the interface handles; this covers a SIGINT sent from
/// outside (`kill -INT`), which would otherwise leave the terminal raw.
fn restore_on_interrupt() {
    let _ = ctrlc::set_handler(|| {
        let _ = restore_terminal();
        std::process::exit(130);
    });
}
