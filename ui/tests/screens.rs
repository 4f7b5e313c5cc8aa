//! Screens drawn to `TestBackend` and compared with snapshot files, plus assertions on the
//! specific content each screen must show.

mod common;

use common::{assert_snapshot, feed, press, render, sample_app, synthetic, text, type_text};
use crossterm::event::KeyCode;
use ratatui::buffer::Buffer;
use ratatui::style::Color;
use shearbox_ui::{App, Mode, Overlay};

const RUN_POINTS: usize = 400;

/// A run 60% through the synthetic stream (12 of 20 messages).
fn app_mid_run() -> App {
    let mut app = sample_app();
    app.show_run("planar-genesis · CNL 1 MPa", synthetic::MAX_SHEAR_DISP_MM);
    feed(&mut app, 12, RUN_POINTS);
    app
}

fn count_fg(buffer: &Buffer, color: Color) -> usize {
    buffer
        .content()
        .iter()
        .filter(|c| {
            c.fg == color
                && ('\u{2800}'..='\u{28ff}').contains(&c.symbol().chars().next().unwrap_or(' '))
        })
        .count()
}

#[test]
fn home_lists_presets_and_recent_runs() {
    let app = sample_app();
    let screen = text(&render(&app, 100, 30));
    assert!(screen.contains("▶ planar-genesis  Planar joint, shear box genesis"));
    assert!(screen.contains("sawtooth-15-removal"));
    assert!(screen.contains("out/planar-genesis-1mpa  2026-03-02 14:21  peak τ 2.31 MPa"));
    assert!(screen.contains("out/jrc-18-20-4mpa  2026-03-01 09:05  peak τ unknown"));
    assert_snapshot("home_100x30", &screen);
}

#[test]
fn home_side_by_side_on_a_wide_terminal() {
    let app = sample_app();
    let screen = text(&render(&app, 160, 30));
    let line = screen
        .lines()
        .find(|l| l.contains("Presets"))
        .expect("presets title");
    assert!(
        line.contains("Recent runs"),
        "both lists on one row: {line}"
    );
}

#[test]
fn params_invalid_value_shows_error_and_refuses_start() {
    let mut app = sample_app();
    press(&mut app, &[KeyCode::Enter]);
    assert_eq!(app.mode, Mode::Params);
    // Down twice to normal stress, clear it, type an out-of-range value.
    press(&mut app, &[KeyCode::Down, KeyCode::Down, KeyCode::Delete]);
    type_text(&mut app, "25");
    let screen = text(&render(&app, 100, 30));
    assert!(
        screen.contains("✗ normal stress: 25 MPa is outside the allowed range 0.05–20 MPa"),
        "{screen}"
    );
    assert!(screen.contains("1 field invalid: fix it to start"));

    // Up three times from field 2 wraps to the start button; enter is refused.
    let commands = press(
        &mut app,
        &[KeyCode::Up, KeyCode::Up, KeyCode::Up, KeyCode::Enter],
    );
    assert!(
        commands.is_empty(),
        "no StartRun while invalid: {commands:?}"
    );
    assert_eq!(app.mode, Mode::Params);
    let focused = app.params.form.focused_field().map(|f| f.key.as_str());
    assert_eq!(
        focused,
        Some("normal_stress_mpa"),
        "focus jumps to the error"
    );
    let screen = text(&render(&app, 100, 30));
    assert!(screen.contains("Cannot start: normal stress: 25 MPa is outside"));
    assert_snapshot("params_invalid_100x30", &screen);
}

#[test]
fn params_fit_in_80x24() {
    let mut app = sample_app();
    press(&mut app, &[KeyCode::Down, KeyCode::Enter]);
    let screen = text(&render(&app, 80, 24));
    assert!(screen.contains("Parameters: preset sawtooth-15-removal"));
    assert!(screen.contains("▶ profile"));
    assert!(screen.contains("◀ sawtooth-15 ▶"));
    assert!(screen.contains("only when boundary is CNS"));
    assert!(screen.contains("[ Start run ]  enter starts the run"));
    assert_snapshot("params_80x24", &screen);
}

#[test]
fn run_in_progress_from_scripted_telemetry() {
    let app = app_mid_run();
    let buffer = render(&app, 120, 40);
    let screen = text(&buffer);
    let (tensile, shear) = (app.run.tensile_cracks, app.run.shear_cracks);
    assert!(tensile > 0 && shear > 0);
    assert!(screen.contains(&format!("tensile {tensile}  shear {shear}")));
    assert!(screen.contains("peak τ   2.40 MPa at 0.79 mm"), "{screen}");
    assert!(screen.contains("running"));
    assert!(screen.contains(&format!("{:.0}%  ETA", app.run.progress * 100.0)));
    assert!(screen.contains("shear stress (MPa)"));
    assert!(screen.contains("normal displacement (mm)"));
    assert!(screen.contains("balance error  0.40%"));
    assert!(
        count_fg(&buffer, Color::Red) > 0,
        "tensile cracks drawn in red"
    );
    assert!(
        count_fg(&buffer, Color::LightBlue) > 0,
        "shear cracks drawn in blue"
    );
    assert!(
        count_fg(&buffer, Color::Yellow) > 0,
        "the curve and upper block drawn"
    );
    assert_snapshot("run_in_progress_120x40", &screen);
}

#[test]
fn run_screen_compact_at_80x24() {
    let app = app_mid_run();
    let buffer = render(&app, 80, 24);
    let screen = text(&buffer);
    assert!(screen.contains(&format!("tensile {}", app.run.tensile_cracks)));
    assert!(screen.contains("steps"));
    assert!(screen.contains("(12500/s)"));
    assert!(screen.contains("error 0.40%"));
    assert!(screen.contains("ETA 36s"), "{screen}");
    assert!(count_fg(&buffer, Color::Red) > 0);
    assert_snapshot("run_80x24", &screen);
}

#[test]
fn finished_run_says_done() {
    let mut app = sample_app();
    app.show_run("t", synthetic::MAX_SHEAR_DISP_MM);
    feed(&mut app, 20, RUN_POINTS);
    assert_eq!(app.run.history.len(), RUN_POINTS);
    let screen = text(&render(&app, 80, 24));
    assert!(screen.contains("100%  done"));
    assert!(screen.contains("finished"));
    assert!(screen.contains("e export  esc home"));
}

#[test]
fn help_overlay_lists_the_keys() {
    let mut app = app_mid_run();
    press(&mut app, &[KeyCode::Char('?')]);
    assert_eq!(app.overlay, Some(Overlay::Help));
    let screen = text(&render(&app, 80, 24));
    for needle in [
        "pause / resume",
        "one step (when paused)",
        "export PNG frame and plots now",
        "save a checkpoint",
        "quit at once",
    ] {
        assert!(screen.contains(needle), "missing {needle:?}:\n{screen}");
    }
    // The run section comes first on the run screen.
    let run = screen.find("│Run").expect("run section");
    let home = screen.find("│Home").expect("home section");
    assert!(run < home);
    assert_snapshot("help_overlay_80x24", &screen);
}

#[test]
fn quit_asks_for_confirmation_during_a_run() {
    let mut app = app_mid_run();
    let commands = press(&mut app, &[KeyCode::Char('q')]);
    assert!(commands.is_empty());
    let screen = text(&render(&app, 80, 24));
    assert!(screen.contains("Quit?"));
    let step = app.run.step;
    assert!(
        screen.contains(&format!("The run is at 60% (step {step}).")),
        "{screen}"
    );
    assert!(screen.contains("y quit   n / esc keep running"));
    assert_snapshot("quit_confirm_80x24", &screen);
}

#[test]
fn a_terminal_smaller_than_80x24_says_so() {
    let app = sample_app();
    let screen = text(&render(&app, 60, 12));
    assert!(screen.contains("Terminal too small: 60×12."));
    assert!(screen.contains("at least 80×24"));
}
