//! The event loop on `TestBackend` with scripted input: telemetry is drained between
//! ticks, commands come out in order, resizes redraw, and a silent engine never blocks it.

mod common;

use std::collections::VecDeque;
use std::io;
use std::sync::mpsc;
use std::time::Duration;

use common::{ctrl_c, key, sample_app, synthetic, text};
use crossterm::event::{Event, KeyCode};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use shearbox_ui::{Command, EventSource, Mode, RunStatus, run_app_with};

const TICK: Duration = Duration::from_millis(5);

/// One scripted poll: nothing happens for a whole timeout, or an event is ready.
enum Step {
    Idle,
    Input(Event),
}

struct Script(VecDeque<Step>);

impl Script {
    fn new(steps: Vec<Step>) -> Self {
        Script(steps.into())
    }
}

impl EventSource for Script {
    fn poll(&mut self, timeout: Duration) -> io::Result<bool> {
        match self.0.front() {
            Some(Step::Input(_)) => Ok(true),
            Some(Step::Idle) => {
                self.0.pop_front();
                std::thread::sleep(timeout);
                Ok(false)
            }
            // A script that runs dry means the loop did not stop when it should have.
            None => Err(io::Error::other("script exhausted before Quit")),
        }
    }

    fn read(&mut self) -> io::Result<Event> {
        match self.0.pop_front() {
            Some(Step::Input(e)) => Ok(e),
            _ => Err(io::Error::other("read without a ready event")),
        }
    }
}

fn press(code: KeyCode) -> Step {
    Step::Input(Event::Key(key(code)))
}

#[test]
fn telemetry_is_drained_and_keys_become_commands() {
    let (telemetry_tx, telemetry_rx) = mpsc::channel();
    let (command_tx, command_rx) = mpsc::channel();
    for m in 0..12 {
        telemetry_tx.send(synthetic::message(m, 400, 20)).unwrap();
    }
    let mut app = sample_app();
    app.show_run("scripted", common::shear_layout());
    let mut terminal = Terminal::new(TestBackend::new(80, 24)).unwrap();
    let mut script = Script::new(vec![
        Step::Idle,
        Step::Idle,
        press(KeyCode::Char(' ')),
        press(KeyCode::Char('q')),
        press(KeyCode::Char('y')),
    ]);
    run_app_with(
        &mut terminal,
        &mut app,
        &telemetry_rx,
        &command_tx,
        TICK,
        &mut script,
    )
    .unwrap();
    assert_eq!(app.run.history.len(), 240, "all twelve messages applied");
    let commands: Vec<Command> = command_rx.try_iter().collect();
    assert_eq!(commands, vec![Command::Pause, Command::Quit]);
    // The last frame drawn is the confirmation over the paused run.
    let screen = text(terminal.backend().buffer());
    assert!(screen.contains("Quit?"), "{screen}");
    assert!(screen.contains("paused"));
    drop(telemetry_tx);
}

/// Runs `steps` on a terminal of `size` with an engine that stays alive and sends nothing;
/// returns the commands the interface sent.
fn run_silent(app: &mut shearbox_ui::App, size: (u16, u16), steps: Vec<Step>) -> Vec<Command> {
    let (_telemetry_tx, telemetry_rx) = mpsc::channel();
    let (command_tx, command_rx) = mpsc::channel();
    let mut terminal = Terminal::new(TestBackend::new(size.0, size.1)).unwrap();
    run_app_with(
        &mut terminal,
        app,
        &telemetry_rx,
        &command_tx,
        TICK,
        &mut Script::new(steps),
    )
    .unwrap();
    command_rx.try_iter().collect()
}

#[test]
fn a_silent_engine_does_not_block_input() {
    // The sender stays alive and sends nothing: a blocking receive would hang here.
    let mut app = sample_app();
    let commands = run_silent(
        &mut app,
        (80, 24),
        vec![Step::Idle, Step::Idle, press(KeyCode::Char('q'))],
    );
    assert_eq!(commands, vec![Command::Quit]);
}

#[test]
fn resize_redraws_at_the_new_size() {
    let (_telemetry_tx, telemetry_rx) = mpsc::channel();
    let (command_tx, _command_rx) = mpsc::channel();
    let mut app = sample_app();
    let mut terminal = Terminal::new(TestBackend::new(80, 24)).unwrap();
    terminal.backend_mut().resize(120, 40);
    let mut script = Script::new(vec![
        Step::Input(Event::Resize(120, 40)),
        Step::Idle,
        Step::Input(Event::Key(ctrl_c())),
    ]);
    run_app_with(
        &mut terminal,
        &mut app,
        &telemetry_rx,
        &command_tx,
        TICK,
        &mut script,
    )
    .unwrap();
    let buffer = terminal.backend().buffer();
    assert_eq!((buffer.area.width, buffer.area.height), (120, 40));
    let screen = text(buffer);
    assert!(screen.contains("Recent runs"));
    // Wide enough for the two lists side by side.
    let row = screen
        .lines()
        .find(|l| l.contains("Direct shear presets"))
        .unwrap();
    assert!(row.contains("Recent runs"));
}

#[test]
fn a_closed_telemetry_channel_marks_the_run_failed() {
    let (telemetry_tx, telemetry_rx) = mpsc::channel();
    let (command_tx, _command_rx) = mpsc::channel();
    telemetry_tx.send(synthetic::message(0, 400, 20)).unwrap();
    drop(telemetry_tx);
    let mut app = sample_app();
    app.show_run("crashing", common::shear_layout());
    let mut terminal = Terminal::new(TestBackend::new(80, 24)).unwrap();
    let mut script = Script::new(vec![Step::Idle, Step::Idle, press(KeyCode::Char('q'))]);
    run_app_with(
        &mut terminal,
        &mut app,
        &telemetry_rx,
        &command_tx,
        TICK,
        &mut script,
    )
    .unwrap();
    assert_eq!(app.run.history.len(), 20);
    assert!(matches!(app.run.status, RunStatus::Failed(_)));
    assert!(app.should_quit, "q quits at once: nothing left to lose");
    let screen = text(terminal.backend().buffer());
    assert!(
        screen.contains("failed: the engine thread ended"),
        "{screen}"
    );
}

#[test]
fn a_closed_command_channel_is_reported_not_fatal() {
    let (_telemetry_tx, telemetry_rx) = mpsc::channel();
    let (command_tx, command_rx) = mpsc::channel();
    drop(command_rx);
    let mut app = sample_app();
    let mut terminal = Terminal::new(TestBackend::new(80, 24)).unwrap();
    let mut script = Script::new(vec![
        press(KeyCode::Enter),
        press(KeyCode::Up),
        press(KeyCode::Enter),
        Step::Idle,
        Step::Input(Event::Key(ctrl_c())),
    ]);
    run_app_with(
        &mut terminal,
        &mut app,
        &telemetry_rx,
        &command_tx,
        TICK,
        &mut script,
    )
    .unwrap();
    assert_eq!(app.mode, Mode::Run, "StartRun was produced");
    let screen = text(terminal.backend().buffer());
    assert!(screen.contains("the engine is not listening"), "{screen}");
}

#[test]
fn keys_do_nothing_behind_the_too_small_screen_but_ctrl_c_quits() {
    // At 60 × 12 only the "too small" message is drawn: a space must not pause the run
    // unseen, nor `q` open a confirmation no one can read.
    let mut app = sample_app();
    app.show_run("scripted", common::shear_layout());
    app.run.status = RunStatus::Running;
    let commands = run_silent(
        &mut app,
        (60, 12),
        vec![
            Step::Idle,
            press(KeyCode::Char(' ')),
            press(KeyCode::Char('q')),
            press(KeyCode::Char('e')),
            Step::Input(Event::Key(ctrl_c())),
        ],
    );
    assert_eq!(commands, vec![Command::Quit]);
    assert_eq!(app.overlay, None);
}
