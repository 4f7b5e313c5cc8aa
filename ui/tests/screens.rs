//! Screens drawn to `TestBackend` and compared with snapshot files, plus assertions on the
//! specific content each screen must show.

mod common;

use common::{
    assert_snapshot, compression_layout, feed, feed_compression, press, render, sample_app, text,
    type_text,
};
use crossterm::event::KeyCode;
use ratatui::buffer::Buffer;
use ratatui::style::Color;
use shearbox_ui::{App, HistoryPoint, Mode, Overlay, RunStatus, Telemetry};

const RUN_POINTS: usize = 400;

/// A run 60% through the synthetic stream (12 of 20 messages).
fn app_mid_run() -> App {
    let mut app = sample_app();
    app.show_run("planar-genesis · CNL 1 MPa", common::shear_layout());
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
    assert!(screen.contains("out/jrc-18-20-4mpa  2026-03-01 09:05  no result"));
    assert!(screen.contains("Laboratory tests"));
    assert!(screen.contains("uniaxial compression  UCS, E and ν"));
    assert_snapshot("home_100x30", &screen);
}

#[test]
fn home_side_by_side_on_a_wide_terminal() {
    let app = sample_app();
    let screen = text(&render(&app, 160, 30));
    let line = screen
        .lines()
        .find(|l| l.contains("Direct shear presets"))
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
        screen.contains("✗ normal stress: 25 MPa is outside the allowed range [0.05, 20] MPa"),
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
    assert!(screen.contains("◀ sawtooth15 ▶"));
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
    app.show_run("t", common::shear_layout());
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
        "N steps, one without N (when paused)",
        "to the next record (when paused)",
        "export PNG frame and plots now",
        "save a checkpoint",
        "quit at once",
        // The energy panel's error is explained where the keys are.
        "|held + lost − came in| / came in",
        "while little has come in",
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
    // A shear test is saved before the quit, and the dialog says so.
    assert!(screen.contains("Quitting saves it first"), "{screen}");
    assert!(
        screen.contains("y save and quit   n / esc keep running"),
        "{screen}"
    );
    assert_snapshot("quit_confirm_80x24", &screen);
}

#[test]
fn a_terminal_smaller_than_80x24_says_so() {
    let app = sample_app();
    let screen = text(&render(&app, 60, 12));
    assert!(screen.contains("Terminal too small: 60×12."));
    assert!(screen.contains("at least 80×24"));
}

const COMPRESSION_POINTS: usize = 200;

/// A compression test past half-way (6 of 10 messages, the sixth with a picture), on its
/// own layout.
fn app_mid_compression() -> App {
    let mut app = sample_app();
    app.show_run("uniaxial compression · 20 × 40 mm", compression_layout());
    feed_compression(&mut app, 6, COMPRESSION_POINTS);
    app
}

#[test]
fn home_at_80x24_shows_both_preset_groups_and_the_runs() {
    let app = sample_app();
    let screen = text(&render(&app, 80, 24));
    assert!(screen.contains("Direct shear presets"), "{screen}");
    assert!(screen.contains("Laboratory tests"), "{screen}");
    assert!(screen.contains("uniaxial compression"), "{screen}");
    assert!(screen.contains("Brazilian disc"), "{screen}");
    assert!(screen.contains("out/planar-genesis-1mpa"), "{screen}");
    assert_snapshot("home_80x24", &screen);
}

#[test]
fn a_compression_test_has_its_own_chart_and_no_shear_panels() {
    let app = app_mid_compression();
    let buffer = render(&app, 80, 24);
    let screen = text(&buffer);
    assert!(screen.contains("axial stress (MPa)"), "{screen}");
    assert!(screen.contains("axial strain (%)"), "{screen}");
    assert!(!screen.contains("shear stress"), "{screen}");
    assert!(!screen.contains("normal displacement"), "{screen}");
    assert!(!screen.contains("σn"), "no normal stress line: {screen}");
    assert!(!screen.contains("Ek "), "no energy balance: {screen}");
    assert!(screen.contains("peak σ"), "{screen}");
    assert!(screen.contains(&format!("tensile {}", app.run.tensile_cracks)));
    // The footer offers what a compression test has: no step, export or checkpoint.
    assert!(
        screen.contains("space pause/resume  ? help  q quit"),
        "{screen}"
    );
    assert!(
        count_fg(&buffer, Color::Red) > 0,
        "cracks in the picture:\n{screen}"
    );
    assert_snapshot("compression_80x24", &screen);
}

#[test]
fn a_finished_compression_test_shows_its_result() {
    let mut app = sample_app();
    app.show_run("uniaxial compression · 20 × 40 mm", compression_layout());
    feed_compression(&mut app, 10, COMPRESSION_POINTS);
    assert_eq!(app.run.status, RunStatus::Finished);
    let screen = text(&render(&app, 120, 40));
    assert!(screen.contains(" result "), "{screen}");
    assert!(screen.contains("UCS      27.40 MPa"), "{screen}");
    assert!(screen.contains("E        4.20 GPa"), "{screen}");
    assert!(screen.contains("ν        0.200"), "{screen}");
    assert!(screen.contains("100%  done"), "{screen}");
    assert!(screen.contains("esc home  ? help  q quit"), "{screen}");
    assert!(!screen.contains("e export"), "{screen}");
    assert_snapshot("compression_finished_120x40", &screen);
    let compact = text(&render(&app, 80, 24));
    assert!(compact.contains("UCS      27.40 MPa"), "{compact}");
}

#[test]
fn a_run_being_prepared_says_so_and_offers_no_step_or_checkpoint() {
    let mut app = sample_app();
    press(
        &mut app,
        &[KeyCode::Enter, KeyCode::BackTab, KeyCode::Enter],
    );
    assert_eq!(app.run.status, RunStatus::Preparing { paused: false });
    app.apply_telemetry(Telemetry {
        status: RunStatus::Preparing { paused: false },
        notice: Some("preparing the specimen: genesis of about 4000 particles, 3 s so far".into()),
        ..Default::default()
    });
    let screen = text(&render(&app, 80, 24));
    let header = screen.lines().next().unwrap();
    assert!(header.ends_with("· preparing"), "{header}");
    assert!(screen.contains("0%  preparing the specimen"), "{screen}");
    assert!(
        screen.contains("genesis of about 4000 particles"),
        "{screen}"
    );
    assert_snapshot("preparing_80x24", &screen);
    // The notice gone, the footer lists the keys: pause, but no step, export or checkpoint.
    app.notice = None;
    let screen = text(&render(&app, 80, 24));
    let footer = screen.lines().last().unwrap();
    assert_eq!(footer.trim(), "space pause/resume  ? help  q quit");
    press(&mut app, &[KeyCode::Char(' ')]);
    let header = text(&render(&app, 80, 24))
        .lines()
        .next()
        .unwrap()
        .to_string();
    assert!(header.ends_with("· preparing, paused"), "{header}");
}

#[test]
fn axis_labels_of_tiny_values_have_no_negative_zero() {
    let mut app = sample_app();
    app.show_run("tiny dilation", common::shear_layout());
    // Normal displacement of a few µm (in mm) around zero, as a stiff joint gives.
    let history: Vec<HistoryPoint> = (0..100)
        .map(|i| {
            let x = 0.04 * i as f64;
            HistoryPoint {
                x,
                y1: 0.5 * x,
                y2: -0.0003 + 0.0004 * x,
                level: 1.0,
            }
        })
        .collect();
    app.apply_telemetry(Telemetry {
        history,
        ..Default::default()
    });
    for (w, h) in [(80, 24), (160, 48)] {
        let screen = text(&render(&app, w, h));
        assert!(!screen.contains("-0.000"), "{w}×{h}:\n{screen}");
        assert!(!screen.contains("-0 "), "{w}×{h}:\n{screen}");
        assert!(screen.contains("×10⁻³"), "{w}×{h}:\n{screen}");
    }
}

#[test]
fn a_long_title_gives_way_to_the_status() {
    let mut app = sample_app();
    app.show_run(
        "uniaxial compression · 20 × 40 mm · Dmin 0.28 mm · seed 1 · material hawkesbury",
        compression_layout(),
    );
    app.run.status = RunStatus::Preparing { paused: true };
    let screen = text(&render(&app, 80, 24));
    let header = screen.lines().next().unwrap();
    assert!(header.ends_with("… · preparing, paused"), "{header}");
    assert!(header.chars().count() <= 80, "{header}");
}

#[test]
fn the_form_asks_what_its_run_costs_and_shows_it_before_start() {
    let mut app = sample_app();
    // Opening a preset's form asks for its cost at once.
    let asked = press(&mut app, &[KeyCode::Enter]);
    assert!(
        matches!(asked.as_slice(), [shearbox_ui::Command::Estimate(_)]),
        "{asked:?}"
    );
    app.apply_telemetry(Telemetry {
        estimate: Some("about 4 000 particles, Δt 1.27e-7 s, 166 k steps".into()),
        ..Telemetry::default()
    });
    // An edit that leaves the form invalid drops the line (no stale cost beside an error)
    // and asks nothing; the next valid value asks again, with that value.
    let asked = press(&mut app, &[KeyCode::Down, KeyCode::Down, KeyCode::Delete]);
    assert!(asked.is_empty(), "{asked:?}");
    assert_eq!(app.params.estimate, None);
    let asked = press(&mut app, &[KeyCode::Char('2')]);
    let [shearbox_ui::Command::Estimate(req)] = asked.as_slice() else {
        panic!("{asked:?}")
    };
    assert_eq!(req.values.float("normal_stress_mpa"), Some(2.0));
    app.apply_telemetry(Telemetry {
        estimate: Some(
            "about 34 000 particles, Δt 4.44e-8 s, 380 k steps; estimated 1 h 10 min on this machine"
                .into(),
        ),
        ..Telemetry::default()
    });
    let screen = text(&render(&app, 100, 30));
    assert!(
        screen.contains("Cost about 34 000 particles, Δt 4.44e-8 s, 380 k steps"),
        "{screen}"
    );
    assert_snapshot("params_cost_100x30", &screen);
}

/// A run saved on quit is listed first with what enter does to it (the binary formats
/// "(interrupted: enter continues)" after its date, `src/app/tui/past.rs`), and enter
/// opens it, for the binary to resume paused at its checkpoint.
#[test]
fn home_lists_an_interrupted_run_that_enter_continues() {
    let mut app = sample_app();
    app.home.recent_runs.insert(
        0,
        shearbox_ui::RecentRun {
            out_dir: std::path::PathBuf::from("out/default"),
            date: "2026-12-17 10:02 (interrupted: enter continues)".into(),
            result: Some("peak τ 1.21 MPa so far".into()),
        },
    );
    let screen = text(&render(&app, 100, 30));
    assert!(
        screen.contains("out/default  2026-12-17 10:02 (interrupted: enter continues)"),
        "{screen}"
    );
    assert_snapshot("home_interrupted_100x30", &screen);
    let commands = press(&mut app, &[KeyCode::Tab, KeyCode::Tab, KeyCode::Enter]);
    assert_eq!(
        commands,
        vec![shearbox_ui::Command::OpenRun("out/default".into())]
    );
}

/// A notice wider than the screen (here a checkpoint's path and the command that resumes
/// it) wraps onto the lines above the bottom instead of being cut at 80 columns.
#[test]
fn a_long_notice_wraps_instead_of_being_cut() {
    let mut app = app_mid_run();
    let notice = "checkpoint written: out/sawtooth35-genesis-2mpa/checkpoint.json (continue with `shearbox resume out/sawtooth35-genesis-2mpa`)";
    app.notice = Some(notice.into());
    let screen = text(&render(&app, 80, 24));
    let bottom: Vec<&str> = screen.lines().rev().take(2).collect();
    // Wrapped at a word: the line break stands for the space.
    let joined = format!("{} {}", bottom[1].trim(), bottom[0].trim());
    assert_eq!(joined.trim_end(), notice, "{screen}");
}

/// A choice's note (the binary gives each quality what the frontier measured for it) is
/// shown under the form while that option is chosen, and follows the choice.
#[test]
fn the_chosen_quality_s_note_stands_under_the_form() {
    let mut spec = common::shear_form::default_form_spec();
    let q = spec.fields.iter().position(|f| f.key == "quality").unwrap();
    let spec_len = |a: &App| a.params.form.spec.fields.len();
    spec.fields[q].notes = vec![
        (
            "draft".into(),
            "about 0.9 min a test, peak strength +25.7%".into(),
        ),
        ("standard".into(), "not measured yet".into()),
    ];
    let mut app = App::new(shearbox_ui::AppConfig {
        presets: Vec::new(),
        recent_runs: Vec::new(),
        form: spec,
        layout: common::shear_layout(),
    });
    app.open_params(None);
    let screen = text(&render(&app, 100, 30));
    assert!(
        screen.contains("quality standard not measured yet"),
        "{screen}"
    );
    assert!(!screen.contains("+25.7%"), "{screen}");
    // Focus the quality row (disabled rows are skipped) and step its choice back to draft.
    for _ in 0..spec_len(&app) {
        if text(&render(&app, 100, 30)).contains("▶ quality") {
            break;
        }
        press(&mut app, &[KeyCode::Down]);
    }
    press(&mut app, &[KeyCode::Left]);
    let screen = text(&render(&app, 100, 30));
    assert!(
        screen.contains("quality draft about 0.9 min a test, peak strength +25.7%"),
        "{screen}"
    );
    // Paper has no note: nothing stands there for it.
    press(&mut app, &[KeyCode::Right, KeyCode::Right]);
    let screen = text(&render(&app, 100, 30));
    assert!(!screen.contains("quality paper"), "{screen}");
    assert!(!screen.contains("not measured yet"), "{screen}");
}
