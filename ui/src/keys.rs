//! Keys to state changes and commands: a pure state machine, no terminal involved.
//!
//! Ctrl-C arrives as a key in raw mode and quits at once from anywhere, since it is the
//! key a user presses when everything else failed. `q` asks first when a run would be lost.

use crossterm::event::{Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

use crate::app::{App, HomeFocus, Mode, Overlay};
use crate::command::{Command, RunRequest};
use crate::layout::RunLayout;
use crate::telemetry::RunStatus;

/// Handles any terminal event. Resizes need no state change (the next draw adapts); mouse
/// events are not used.
pub fn handle_event(app: &mut App, event: &Event) -> Option<Command> {
    match event {
        Event::Key(key) => handle_key(app, *key),
        _ => None,
    }
}

/// Handles one key press; releases and repeats-as-release (Windows) are ignored.
pub fn handle_key(app: &mut App, key: KeyEvent) -> Option<Command> {
    if key.kind == KeyEventKind::Release {
        return None;
    }
    if key.modifiers.contains(KeyModifiers::CONTROL) && key.code == KeyCode::Char('c') {
        return quit(app);
    }
    if app.too_small {
        app.notice = Some("the terminal is too small: enlarge it, or Ctrl-C quits".into());
        return None;
    }
    match app.overlay {
        Some(Overlay::Help) => {
            if matches!(
                key.code,
                KeyCode::Esc | KeyCode::Char('?') | KeyCode::Char('q') | KeyCode::F(1)
            ) {
                app.overlay = None;
            }
            None
        }
        Some(Overlay::ConfirmQuit) => match key.code {
            KeyCode::Char('y') | KeyCode::Char('Y') | KeyCode::Enter => quit(app),
            KeyCode::Char('n') | KeyCode::Char('N') | KeyCode::Esc | KeyCode::Char('q') => {
                app.overlay = None;
                None
            }
            _ => None,
        },
        None => match app.mode {
            Mode::Home => home_key(app, key),
            Mode::Params => params_key(app, key),
            Mode::Run => run_key(app, key),
        },
    }
}

fn quit(app: &mut App) -> Option<Command> {
    app.overlay = None;
    app.should_quit = true;
    Some(Command::Quit)
}

/// `q` outside the form: confirm first when a run would be lost.
fn request_quit(app: &mut App) -> Option<Command> {
    if app.run_in_progress() {
        app.overlay = Some(Overlay::ConfirmQuit);
        None
    } else {
        quit(app)
    }
}

fn home_key(app: &mut App, key: KeyEvent) -> Option<Command> {
    let home = &mut app.home;
    match key.code {
        KeyCode::Char('q') => return request_quit(app),
        KeyCode::Char('?') | KeyCode::F(1) => app.overlay = Some(Overlay::Help),
        KeyCode::Tab | KeyCode::Right => cycle_focus(app, 1),
        KeyCode::BackTab | KeyCode::Left => cycle_focus(app, -1),
        KeyCode::Up | KeyCode::Char('k') => match home.focus {
            HomeFocus::Presets(g) => {
                if let Some(i) = home.preset_index.get_mut(g) {
                    *i = i.saturating_sub(1);
                }
            }
            HomeFocus::Recent => home.recent_index = home.recent_index.saturating_sub(1),
        },
        KeyCode::Down | KeyCode::Char('j') => match home.focus {
            HomeFocus::Presets(g) => {
                let len = home.groups.get(g).map_or(0, |group| group.presets.len());
                if let Some(i) = home.preset_index.get_mut(g) {
                    *i = (*i + 1).min(len.saturating_sub(1));
                }
            }
            HomeFocus::Recent => {
                home.recent_index =
                    (home.recent_index + 1).min(home.recent_runs.len().saturating_sub(1))
            }
        },
        KeyCode::Enter => match home.focus {
            HomeFocus::Presets(_) => {
                let preset = home.selected_preset().cloned();
                if preset.is_some() {
                    app.open_params(preset.as_ref());
                    return app.estimate_request();
                }
            }
            HomeFocus::Recent => {
                let run = home.recent_runs.get(home.recent_index)?;
                let path = run.out_dir.clone();
                // The binary sends the layout with the run once it knows what kind it is.
                app.show_run(path.display().to_string(), RunLayout::default());
                app.run.status = RunStatus::Finished;
                return Some(Command::OpenRun(path));
            }
        },
        _ => {}
    }
    None
}

/// Tab and ←/→ move between the home screen's lists (the preset groups, then the recent
/// runs), skipping empty ones and wrapping around.
fn cycle_focus(app: &mut App, step: isize) {
    let order = app.home.focus_order();
    if order.is_empty() {
        return;
    }
    let n = order.len() as isize;
    let next = match order.iter().position(|f| *f == app.home.focus) {
        Some(i) => (i as isize + step).rem_euclid(n),
        None => 0,
    };
    app.home.focus = order[next as usize];
}

/// In the form, printable keys type into the focused number field, so `q` and `?` act only
/// on a choice field or the start button; F1 opens help everywhere.
fn params_key(app: &mut App, key: KeyEvent) -> Option<Command> {
    let form = &mut app.params.form;
    let text_focused = form.focused_is_text();
    match key.code {
        KeyCode::Esc => return Some(app.go_home()),
        KeyCode::F(1) => app.overlay = Some(Overlay::Help),
        KeyCode::Char(c) if text_focused => {
            form.type_char(c);
            app.params.notice = None;
            return app.estimate_request();
        }
        KeyCode::Backspace => {
            form.backspace();
            app.params.notice = None;
            return app.estimate_request();
        }
        KeyCode::Delete => {
            form.clear_focused();
            app.params.notice = None;
            return app.estimate_request();
        }
        KeyCode::Char('q') => return request_quit(app),
        KeyCode::Char('?') => app.overlay = Some(Overlay::Help),
        KeyCode::Up | KeyCode::BackTab => form.focus_prev(),
        KeyCode::Down | KeyCode::Tab => form.focus_next(),
        KeyCode::Left => {
            form.cycle_choice(-1);
            return app.estimate_request();
        }
        KeyCode::Right | KeyCode::Char(' ') => {
            form.cycle_choice(1);
            return app.estimate_request();
        }
        KeyCode::Enter if form.focus == form.start_row() => return start_run(app),
        KeyCode::Enter => form.focus_next(),
        _ => {}
    }
    None
}

/// Starts the run if every field is valid; otherwise says why and focuses the first error.
fn start_run(app: &mut App) -> Option<Command> {
    match app.params.form.values() {
        Ok(values) => {
            let form = &app.params.form;
            let title = run_title(app.params.preset.as_deref(), form);
            let extent = form
                .spec
                .extent_key
                .as_deref()
                .and_then(|k| values.float(k));
            let layout = app.params.layout.clone().unwrap_or_else(|| RunLayout {
                x_min_span: extent.unwrap_or(0.0),
                ..app.main_layout.clone()
            });
            app.show_run(title, layout);
            // Until the engine says otherwise, a run just asked for is being prepared.
            app.run.status = RunStatus::Preparing { paused: false };
            Some(Command::StartRun(RunRequest {
                preset: app.params.preset.clone(),
                values,
            }))
        }
        Err(errors) => {
            let n = errors.len();
            let first = &errors[0].1;
            app.params.notice = Some(if n == 1 {
                format!("Cannot start: {first}")
            } else {
                format!("Cannot start: {n} fields invalid; first: {first}")
            });
            app.params.form.focus_first_error();
            None
        }
    }
}

/// `preset · planar · genesis · 1 MPa · CNL`: the preset and the fields the binary marks
/// `in_title`, in form order.
fn run_title(preset: Option<&str>, form: &crate::form::Form) -> String {
    let mut parts = vec![preset.unwrap_or("custom").to_string()];
    for (i, f) in form.spec.fields.iter().enumerate() {
        if f.in_title && form.is_enabled(i) {
            parts.push(crate::field::with_unit(form.texts[i].trim(), &f.unit));
        }
    }
    parts.join(" · ")
}

/// The largest count `s` takes at once: at draft quality about a tenth of a millimetre of
/// shear; beyond it `r` (to the next record) or resuming is the way on.
pub const MAX_STEP_COUNT: u64 = 1_000_000;

fn count_notice(n: u64) -> String {
    format!("{n} steps: s takes them, esc forgets the count")
}

fn run_key(app: &mut App, key: KeyEvent) -> Option<Command> {
    let status = app.run.status.clone();
    let live = status.in_progress() && !app.engine_gone;
    let preparing = live && status.is_preparing();
    let layout = &app.run.layout;
    let (single_step, checkpoints, export) =
        (layout.single_step, layout.checkpoints, layout.export);
    let paused_shear = live && single_step && status == RunStatus::Paused;
    match key.code {
        KeyCode::Char('q') => return request_quit(app),
        KeyCode::Char('?') | KeyCode::F(1) => app.overlay = Some(Overlay::Help),
        // A count typed while paused: `1000 s` takes a thousand steps.
        KeyCode::Char(d) if paused_shear && d.is_ascii_digit() => {
            let digit = u64::from(d as u8 - b'0');
            let n = app.run.step_count.unwrap_or(0) * 10 + digit;
            if n > MAX_STEP_COUNT {
                app.notice = Some(format!(
                    "at most {MAX_STEP_COUNT} steps at a time (r steps to the next record)"
                ));
            } else if n > 0 {
                app.run.step_count = Some(n);
                app.notice = Some(count_notice(n));
            }
        }
        KeyCode::Backspace if app.run.step_count.is_some() => {
            app.run.step_count = app.run.step_count.map(|n| n / 10).filter(|&n| n > 0);
            app.notice = app.run.step_count.map(count_notice);
        }
        KeyCode::Esc if app.run.step_count.is_some() => {
            app.run.step_count = None;
            app.notice = None;
        }
        KeyCode::Esc => {
            if live {
                app.notice = Some("run in progress: space pauses, q quits".into());
            } else {
                return Some(app.go_home());
            }
        }
        // The status flips at once so a second space resumes even before the engine's
        // next message confirms the pause.
        KeyCode::Char(' ') if live => {
            app.run.step_count = None;
            if status.is_paused() {
                app.run.status = if preparing {
                    RunStatus::Preparing { paused: false }
                } else {
                    RunStatus::Running
                };
                app.notice = None;
                return Some(Command::Resume);
            }
            if preparing {
                app.run.status = RunStatus::Preparing { paused: true };
                app.notice = Some("paused: the run waits once the specimen is ready".into());
            } else {
                app.run.status = RunStatus::Paused;
                app.notice = Some(if single_step {
                    "paused: [N] s takes N steps (one), r to the next record, space resumes".into()
                } else {
                    "paused: space resumes".into()
                });
            }
            return Some(Command::Pause);
        }
        KeyCode::Char('s') | KeyCode::Char('n') if live && single_step => {
            if preparing {
                app.notice = Some("the specimen is being prepared: nothing to step yet".into());
            } else if status == RunStatus::Paused {
                let n = app.run.step_count.take().unwrap_or(1);
                app.notice = (n > 1).then(|| format!("taking {n} steps"));
                return Some(Command::Steps(n));
            } else {
                app.notice = Some("single step works when paused (space)".into());
            }
        }
        KeyCode::Char('r') if live && single_step => {
            if preparing {
                app.notice = Some("the specimen is being prepared: nothing to step yet".into());
            } else if status == RunStatus::Paused {
                return Some(Command::StepRecord);
            } else {
                app.notice = Some("stepping to the next record works when paused (space)".into());
            }
        }
        KeyCode::Char('e') if export => {
            if preparing {
                app.notice = Some("the specimen is being prepared: nothing to export yet".into());
            } else {
                app.notice = Some("exporting frame and plots".into());
                return Some(Command::ExportFrame);
            }
        }
        KeyCode::Char('c') if live && checkpoints => {
            if preparing {
                app.notice = Some("the specimen is being prepared: no state to save yet".into());
            } else {
                app.notice = Some("saving checkpoint".into());
                return Some(Command::SaveCheckpoint);
            }
        }
        _ => {}
    }
    None
}
