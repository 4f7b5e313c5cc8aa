//! The key state machine, driven without a terminal.

mod common;

use std::path::PathBuf;

use common::{ctrl_c, feed, key, press, sample_app, shear_layout_over, type_text};
use crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use shearbox_ui::{
    App, Command, HomeFocus, Mode, Overlay, ParamValue, RunStatus, Telemetry, handle_key,
};

fn running_app() -> App {
    let mut app = sample_app();
    app.show_run("test", shear_layout_over(4.0));
    feed(&mut app, 3, 400);
    assert_eq!(app.run.status, RunStatus::Running);
    app
}

fn finished_app() -> App {
    let mut app = running_app();
    app.apply_telemetry(Telemetry {
        history_start: app.run.history.len(),
        status: RunStatus::Finished,
        ..Default::default()
    });
    app
}

#[test]
fn space_pauses_then_resumes() {
    let mut app = running_app();
    assert_eq!(press(&mut app, &[KeyCode::Char(' ')]), vec![Command::Pause]);
    assert_eq!(app.run.status, RunStatus::Paused);
    assert_eq!(
        press(&mut app, &[KeyCode::Char(' ')]),
        vec![Command::Resume]
    );
    assert_eq!(app.run.status, RunStatus::Running);
}

#[test]
fn single_step_only_while_paused() {
    let mut app = running_app();
    assert!(press(&mut app, &[KeyCode::Char('s')]).is_empty());
    assert!(app.notice.as_deref().unwrap().contains("when paused"));
    let commands = press(
        &mut app,
        &[KeyCode::Char(' '), KeyCode::Char('s'), KeyCode::Char('n')],
    );
    assert_eq!(
        commands,
        vec![Command::Pause, Command::Steps(1), Command::Steps(1)]
    );
}

#[test]
fn a_count_typed_while_paused_sets_how_many_steps_s_takes() {
    let mut app = running_app();
    // Digits mean nothing while running.
    assert!(press(&mut app, &[KeyCode::Char('5')]).is_empty());
    assert_eq!(app.run.step_count, None);
    let digits = |s: &str| s.chars().map(KeyCode::Char).collect::<Vec<_>>();
    press(&mut app, &[KeyCode::Char(' ')]);
    press(&mut app, &digits("2500"));
    assert!(app.notice.as_deref().unwrap().starts_with("2500 steps"));
    // ⌫ takes back a digit; s takes the count once, then it is one step again.
    press(&mut app, &[KeyCode::Backspace]);
    assert_eq!(
        press(&mut app, &[KeyCode::Char('s')]),
        vec![Command::Steps(250)]
    );
    assert_eq!(
        press(&mut app, &[KeyCode::Char('s')]),
        vec![Command::Steps(1)]
    );
    // esc forgets a count (and does not leave the run screen).
    press(&mut app, &digits("40"));
    press(&mut app, &[KeyCode::Esc]);
    assert_eq!(app.mode, Mode::Run);
    assert_eq!(
        press(&mut app, &[KeyCode::Char('n')]),
        vec![Command::Steps(1)]
    );
    // A count beyond the cap is refused with the cap named; the count so far stays.
    press(&mut app, &digits("1000000"));
    press(&mut app, &digits("0"));
    assert!(app.notice.as_deref().unwrap().contains("at most 1000000"));
    assert_eq!(
        press(&mut app, &[KeyCode::Char('s')]),
        vec![Command::Steps(1_000_000)]
    );
    // Resuming forgets a count.
    press(&mut app, &digits("7"));
    press(&mut app, &[KeyCode::Char(' ')]);
    press(&mut app, &[KeyCode::Char(' ')]);
    assert_eq!(
        press(&mut app, &[KeyCode::Char('s')]),
        vec![Command::Steps(1)]
    );
}

#[test]
fn export_and_checkpoint() {
    let mut app = running_app();
    let commands = press(&mut app, &[KeyCode::Char('e'), KeyCode::Char('c')]);
    assert_eq!(
        commands,
        vec![Command::ExportFrame, Command::SaveCheckpoint]
    );
    let mut done = finished_app();
    let commands = press(&mut done, &[KeyCode::Char('e'), KeyCode::Char('c')]);
    assert_eq!(
        commands,
        vec![Command::ExportFrame],
        "no checkpoint of a finished run"
    );
}

#[test]
fn quit_during_a_run_asks_and_n_keeps_running() {
    let mut app = running_app();
    assert!(press(&mut app, &[KeyCode::Char('q')]).is_empty());
    assert_eq!(app.overlay, Some(Overlay::ConfirmQuit));
    // Keys other than y/n are swallowed by the dialog.
    assert!(press(&mut app, &[KeyCode::Char(' ')]).is_empty());
    assert!(press(&mut app, &[KeyCode::Char('n')]).is_empty());
    assert_eq!(app.overlay, None);
    assert!(!app.should_quit);
    assert!(press(&mut app, &[KeyCode::Char('q'), KeyCode::Esc]).is_empty());
    assert_eq!(app.overlay, None);
}

#[test]
fn quit_confirmed_with_y() {
    let mut app = running_app();
    let commands = press(&mut app, &[KeyCode::Char('q'), KeyCode::Char('y')]);
    assert_eq!(commands, vec![Command::Quit]);
    assert!(app.should_quit);
}

#[test]
fn quit_a_paused_run_also_asks() {
    let mut app = running_app();
    press(&mut app, &[KeyCode::Char(' ')]);
    assert!(press(&mut app, &[KeyCode::Char('q')]).is_empty());
    assert_eq!(app.overlay, Some(Overlay::ConfirmQuit));
}

#[test]
fn quit_without_a_run_is_immediate() {
    let mut home = sample_app();
    assert_eq!(press(&mut home, &[KeyCode::Char('q')]), vec![Command::Quit]);
    let mut done = finished_app();
    assert_eq!(press(&mut done, &[KeyCode::Char('q')]), vec![Command::Quit]);
}

#[test]
fn ctrl_c_quits_from_anywhere_without_asking() {
    let mut run = running_app();
    assert_eq!(handle_key(&mut run, ctrl_c()), Some(Command::Quit));
    let mut dialog = running_app();
    press(&mut dialog, &[KeyCode::Char('q')]);
    assert_eq!(handle_key(&mut dialog, ctrl_c()), Some(Command::Quit));
    let mut form = sample_app();
    press(&mut form, &[KeyCode::Enter, KeyCode::Down, KeyCode::Down]);
    assert!(form.params.form.focused_is_text());
    assert_eq!(handle_key(&mut form, ctrl_c()), Some(Command::Quit));
    assert!(form.should_quit);
}

#[test]
fn help_opens_and_closes() {
    let mut app = sample_app();
    press(&mut app, &[KeyCode::Char('?')]);
    assert_eq!(app.overlay, Some(Overlay::Help));
    // While help is open, q closes it rather than quitting.
    assert!(press(&mut app, &[KeyCode::Char('q')]).is_empty());
    assert_eq!(app.overlay, None);
    press(&mut app, &[KeyCode::F(1), KeyCode::Esc]);
    assert_eq!(app.overlay, None);
    assert_eq!(app.mode, Mode::Home);
}

#[test]
fn releases_are_ignored() {
    let mut app = running_app();
    let mut release = key(KeyCode::Char(' '));
    release.kind = KeyEventKind::Release;
    assert_eq!(handle_key(&mut app, release), None);
    assert_eq!(app.run.status, RunStatus::Running);
}

#[test]
fn home_navigation_opens_a_preset_in_the_form() {
    let mut app = sample_app();
    press(
        &mut app,
        &[KeyCode::Down, KeyCode::Down, KeyCode::Down, KeyCode::Up],
    );
    assert_eq!(
        app.home.preset_index[0], 1,
        "clamped at the end of the list"
    );
    press(&mut app, &[KeyCode::Enter]);
    assert_eq!(app.mode, Mode::Params);
    assert_eq!(app.params.preset.as_deref(), Some("sawtooth-15-removal"));
    let form = &app.params.form;
    assert_eq!(form.text_of("profile"), Some("sawtooth15"));
    assert_eq!(form.text_of("joint_method"), Some("bond-removal"));
    assert_eq!(form.text_of("normal_stress_mpa"), Some("2"));
    assert_eq!(
        form.text_of("dmin_mm"),
        Some("0.28"),
        "unset keys keep defaults"
    );
    assert_eq!(
        press(&mut app, &[KeyCode::Esc]),
        vec![Command::RefreshRecentRuns]
    );
    assert_eq!(app.mode, Mode::Home);
}

#[test]
fn home_opens_a_recent_run() {
    let mut app = sample_app();
    let commands = press(
        &mut app,
        &[KeyCode::Tab, KeyCode::Tab, KeyCode::Down, KeyCode::Enter],
    );
    assert_eq!(
        commands,
        vec![Command::OpenRun(PathBuf::from("out/jrc-18-20-4mpa"))]
    );
    assert_eq!(app.mode, Mode::Run);
    assert!(!app.run_in_progress(), "a past run is not lost by quitting");
    assert_eq!(
        press(&mut app, &[KeyCode::Esc]),
        vec![Command::RefreshRecentRuns],
        "coming home asks for a fresh list"
    );
    assert_eq!(app.mode, Mode::Home);
}

#[test]
fn a_valid_form_starts_a_run_with_its_values() {
    let mut app = sample_app();
    press(&mut app, &[KeyCode::Enter]);
    // boundary: switch to CNS, which enables the CNS stiffness field.
    press(
        &mut app,
        &[KeyCode::Down, KeyCode::Down, KeyCode::Down, KeyCode::Right],
    );
    assert_eq!(app.params.form.text_of("boundary"), Some("CNS"));
    press(&mut app, &[KeyCode::Down, KeyCode::Delete]);
    type_text(&mut app, "2.5");
    // Tab to the start button: the remaining seven rows, then the button.
    let commands = press(&mut app, &[KeyCode::Tab; 7]);
    assert!(commands.is_empty());
    assert_eq!(app.params.form.focus, app.params.form.start_row());
    let commands = press(&mut app, &[KeyCode::Enter]);
    let [Command::StartRun(request)] = commands.as_slice() else {
        panic!("expected one StartRun, got {commands:?}");
    };
    assert_eq!(request.preset.as_deref(), Some("planar-genesis"));
    assert_eq!(request.values.float("cns_stiffness_mpa_per_mm"), Some(2.5));
    assert_eq!(request.values.choice("boundary"), Some("CNS"));
    assert_eq!(request.values.int("seed"), Some(1));
    assert_eq!(
        request.values.get("quality"),
        Some(&ParamValue::Choice("standard".into()))
    );
    assert_eq!(app.mode, Mode::Run);
    assert_eq!(app.run.layout, shear_layout_over(4.0));
    assert_eq!(app.run.status, RunStatus::Preparing { paused: false });
    assert!(app.run.title.contains("1 MPa · CNS"), "{}", app.run.title);
}

#[test]
fn letters_in_a_number_field_are_text_not_commands() {
    let mut app = sample_app();
    press(&mut app, &[KeyCode::Enter, KeyCode::Down, KeyCode::Down]);
    type_text(&mut app, "q?");
    assert!(!app.should_quit);
    assert_eq!(app.overlay, None);
    assert_eq!(app.params.form.text_of("normal_stress_mpa"), Some("1q?"));
    let error = app.params.form.error(2).unwrap().to_string();
    assert_eq!(
        error,
        "normal stress: \"1q?\" is not a number (allowed [0.05, 20] MPa)"
    );
    press(&mut app, &[KeyCode::Backspace, KeyCode::Backspace]);
    assert!(app.params.form.error(2).is_none());
}

#[test]
fn q_on_a_choice_field_quits() {
    let mut app = sample_app();
    press(&mut app, &[KeyCode::Enter]);
    assert!(!app.params.form.focused_is_text());
    assert_eq!(press(&mut app, &[KeyCode::Char('q')]), vec![Command::Quit]);
}

#[test]
fn esc_during_a_run_stays_and_explains() {
    let mut app = running_app();
    press(&mut app, &[KeyCode::Esc]);
    assert_eq!(app.mode, Mode::Run);
    assert!(app.notice.as_deref().unwrap().contains("run in progress"));
    let mut done = finished_app();
    press(&mut done, &[KeyCode::Esc]);
    assert_eq!(done.mode, Mode::Home);
}

#[test]
fn a_gone_engine_turns_a_live_run_into_a_failure_and_quits_freely() {
    let mut app = running_app();
    app.on_engine_gone();
    assert!(matches!(app.run.status, RunStatus::Failed(_)));
    assert!(press(&mut app, &[KeyCode::Char(' ')]).is_empty());
    assert_eq!(
        handle_key(
            &mut app,
            KeyEvent::new(KeyCode::Char('q'), KeyModifiers::NONE)
        ),
        Some(Command::Quit)
    );
}

fn preparing_app() -> App {
    let mut app = sample_app();
    // The first preset, straight to the start button (BackTab wraps to it), start.
    let commands = press(
        &mut app,
        &[KeyCode::Enter, KeyCode::BackTab, KeyCode::Enter],
    );
    // Opening the form asks for its cost first.
    assert!(
        matches!(
            commands.as_slice(),
            [Command::Estimate(_), Command::StartRun(_)]
        ),
        "{commands:?}"
    );
    assert_eq!(app.run.status, RunStatus::Preparing { paused: false });
    app
}

#[test]
fn while_preparing_only_pause_and_quit_do_anything() {
    let mut app = preparing_app();
    for (k, why) in [
        ('s', "nothing to step"),
        ('e', "nothing to export"),
        ('c', "no state to save"),
    ] {
        assert!(press(&mut app, &[KeyCode::Char(k)]).is_empty(), "{k}");
        assert!(app.notice.as_deref().unwrap().contains(why), "{k}");
    }
    // A pause is remembered and shown; it takes effect once the run steps.
    assert_eq!(press(&mut app, &[KeyCode::Char(' ')]), vec![Command::Pause]);
    assert_eq!(app.run.status, RunStatus::Preparing { paused: true });
    assert_eq!(
        press(&mut app, &[KeyCode::Char(' ')]),
        vec![Command::Resume]
    );
    assert_eq!(app.run.status, RunStatus::Preparing { paused: false });
    // Quitting now loses the run: it asks.
    assert!(press(&mut app, &[KeyCode::Char('q')]).is_empty());
    assert_eq!(app.overlay, Some(Overlay::ConfirmQuit));
    press(&mut app, &[KeyCode::Esc]);
    // Esc does not leave a run being prepared.
    press(&mut app, &[KeyCode::Esc]);
    assert_eq!(app.mode, Mode::Run);
}

#[test]
fn a_paused_preparation_becomes_a_paused_run() {
    let mut app = preparing_app();
    press(&mut app, &[KeyCode::Char(' ')]);
    // The engine: the specimen is ready, the run waits paused; a step now works.
    app.apply_telemetry(Telemetry {
        status: RunStatus::Paused,
        ..Default::default()
    });
    assert_eq!(
        press(&mut app, &[KeyCode::Char('s')]),
        vec![Command::Steps(1)]
    );
    assert_eq!(
        press(&mut app, &[KeyCode::Char(' ')]),
        vec![Command::Resume]
    );
    assert_eq!(app.run.status, RunStatus::Running);
}

#[test]
fn a_lab_preset_opens_its_own_form_and_run_screen() {
    let mut app = sample_app();
    press(&mut app, &[KeyCode::Tab]);
    assert_eq!(app.home.focus, HomeFocus::Presets(1));
    press(&mut app, &[KeyCode::Enter]);
    assert_eq!(app.mode, Mode::Params);
    assert_eq!(app.params.preset.as_deref(), Some("uniaxial compression"));
    assert_eq!(app.params.form.spec, common::compression_form());
    assert_eq!(app.params.form.text_of("width_mm"), Some("20"));
    assert_eq!(app.params.form.text_of("profile"), None);
    // width, height, then the start button.
    let commands = press(&mut app, &[KeyCode::Down, KeyCode::Down, KeyCode::Enter]);
    let [Command::StartRun(request)] = commands.as_slice() else {
        panic!("expected one StartRun, got {commands:?}");
    };
    assert_eq!(request.preset.as_deref(), Some("uniaxial compression"));
    assert_eq!(request.values.float("height_mm"), Some(40.0));
    assert_eq!(app.run.layout, common::compression_layout());
    assert_eq!(app.run.title, "uniaxial compression");

    // Its layout offers neither single steps, checkpoints nor exports.
    app.apply_telemetry(Telemetry::default());
    assert_eq!(app.run.status, RunStatus::Running);
    for k in ['s', 'n', 'c', 'e'] {
        assert!(press(&mut app, &[KeyCode::Char(k)]).is_empty(), "{k}");
    }
    assert_eq!(press(&mut app, &[KeyCode::Char(' ')]), vec![Command::Pause]);
    assert_eq!(app.notice.as_deref(), Some("paused: space resumes"));

    // Back home after the run, the direct shear presets get their own form again.
    app.apply_telemetry(Telemetry {
        status: RunStatus::Finished,
        ..Default::default()
    });
    assert_eq!(
        press(&mut app, &[KeyCode::Esc]),
        vec![Command::RefreshRecentRuns]
    );
    press(&mut app, &[KeyCode::BackTab, KeyCode::Enter]);
    assert_eq!(app.params.preset.as_deref(), Some("planar-genesis"));
    assert_eq!(app.params.form.text_of("profile"), Some("planar"));
    assert_eq!(app.params.layout, None);
}

#[test]
fn tab_cycles_the_home_lists_both_ways() {
    let mut app = sample_app();
    assert_eq!(app.home.focus, HomeFocus::Presets(0));
    press(&mut app, &[KeyCode::Tab]);
    assert_eq!(app.home.focus, HomeFocus::Presets(1));
    press(&mut app, &[KeyCode::Tab]);
    assert_eq!(app.home.focus, HomeFocus::Recent);
    press(&mut app, &[KeyCode::Tab]);
    assert_eq!(app.home.focus, HomeFocus::Presets(0));
    press(&mut app, &[KeyCode::BackTab]);
    assert_eq!(app.home.focus, HomeFocus::Recent);
    // Each group keeps its own selection.
    press(
        &mut app,
        &[KeyCode::Tab, KeyCode::Down, KeyCode::Tab, KeyCode::Down],
    );
    assert_eq!(app.home.preset_index, vec![1, 1]);
}

#[test]
fn a_refreshed_list_of_recent_runs_replaces_the_old_one() {
    let mut app = sample_app();
    press(&mut app, &[KeyCode::BackTab, KeyCode::Down]);
    assert_eq!(app.home.recent_index, 1);
    let mut runs = common::recent_runs();
    runs.insert(
        0,
        shearbox_ui::RecentRun {
            out_dir: PathBuf::from("out/uniaxial-20x40mm-seed1"),
            date: "2026-03-03 10:00".into(),
            result: Some("UCS 27.4 MPa".into()),
        },
    );
    app.apply_telemetry(Telemetry {
        recent_runs: Some(runs.clone()),
        ..Default::default()
    });
    assert_eq!(app.home.recent_runs, runs);
    assert_eq!(
        app.home.recent_index, 2,
        "the selection stays on the same run"
    );
    // An empty list moves the cursor back to the presets.
    app.apply_telemetry(Telemetry {
        recent_runs: Some(Vec::new()),
        ..Default::default()
    });
    assert_eq!(app.home.focus, HomeFocus::Presets(0));
    assert_eq!(app.home.recent_index, 0);
}
