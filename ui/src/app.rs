//! The application state: which screen is up, and each screen's data.
//!
//! Drawing only reads it (`screens`), key handling only writes it (`keys`), telemetry only
//! feeds the run view; so every part is testable without a terminal.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::field::FormSpec;
use crate::form::Form;
use crate::layout::RunLayout;
use crate::params::ParamValues;
use crate::run_view::RunView;
use crate::telemetry::{RunStatus, Telemetry};

/// A named starting point for the form, supplied by the binary.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Preset {
    pub name: String,
    /// One line, shown next to the name.
    pub description: String,
    /// Overrides of the form defaults; missing keys keep the default.
    pub values: ParamValues,
    /// A form of its own (a different kind of test); `None` edits the config's form.
    pub form: Option<FormSpec>,
    /// The run screen of its runs; `None`: the config's `layout`.
    pub layout: Option<RunLayout>,
}

/// A titled list of presets on the home screen, each drawn in its own box.
#[derive(Debug, Clone, PartialEq)]
pub struct PresetGroup {
    /// `Direct shear presets: enter edits the parameters`.
    pub title: String,
    pub presets: Vec<Preset>,
}

impl PresetGroup {
    pub fn new(title: impl Into<String>, presets: Vec<Preset>) -> Self {
        PresetGroup {
            title: title.into(),
            presets,
        }
    }
}

/// A finished or interrupted run found on disk by the binary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RecentRun {
    pub out_dir: PathBuf,
    /// Already formatted by the binary (this crate has no clock or calendar).
    pub date: String,
    /// The run's headline result, formatted by the binary: `peak τ 2.31 MPa`.
    pub result: Option<String>,
}

/// What the binary hands the interface at start-up.
#[derive(Debug, Clone, PartialEq)]
pub struct AppConfig {
    /// The home screen's lists of presets, in order; the first is the largest.
    pub presets: Vec<PresetGroup>,
    pub recent_runs: Vec<RecentRun>,
    /// The form of presets without one of their own (the binary's; empty by default:
    /// the interface knows no domain).
    pub form: FormSpec,
    /// The run screen of that form's runs (the binary's); its x axis spans at least the
    /// form's `extent_key` value.
    pub layout: RunLayout,
}

impl Default for AppConfig {
    fn default() -> Self {
        AppConfig {
            presets: Vec::new(),
            recent_runs: Vec::new(),
            form: FormSpec {
                fields: Vec::new(),
                order_rules: Vec::new(),
                extent_key: None,
            },
            layout: RunLayout::default(),
        }
    }
}

/// The screen under any overlay.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Home,
    Params,
    Run,
}

/// A box drawn over the screen that takes the keys while it is open.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Overlay {
    Help,
    ConfirmQuit,
}

/// Which list of the home screen has the cursor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HomeFocus {
    /// A preset group, by index.
    Presets(usize),
    Recent,
}

#[derive(Debug, Clone, PartialEq)]
pub struct HomeState {
    pub groups: Vec<PresetGroup>,
    pub recent_runs: Vec<RecentRun>,
    pub focus: HomeFocus,
    /// The selected preset of each group.
    pub preset_index: Vec<usize>,
    pub recent_index: usize,
}

impl HomeState {
    /// The lists that can take the cursor, in tab order: non-empty groups, then the
    /// recent runs if there are any.
    pub fn focus_order(&self) -> Vec<HomeFocus> {
        let mut order: Vec<HomeFocus> = (0..self.groups.len())
            .filter(|&g| !self.groups[g].presets.is_empty())
            .map(HomeFocus::Presets)
            .collect();
        if !self.recent_runs.is_empty() {
            order.push(HomeFocus::Recent);
        }
        order
    }

    /// The preset under the cursor, if a preset list has it.
    pub fn selected_preset(&self) -> Option<&Preset> {
        match self.focus {
            HomeFocus::Presets(g) => self.groups.get(g)?.presets.get(self.preset_index[g]),
            HomeFocus::Recent => None,
        }
    }

    /// Replaces the recent runs, keeping the selection on the same folder when it is
    /// still listed.
    pub fn set_recent_runs(&mut self, runs: Vec<RecentRun>) {
        let selected = self
            .recent_runs
            .get(self.recent_index)
            .map(|r| r.out_dir.clone());
        self.recent_runs = runs;
        self.recent_index = selected
            .and_then(|d| self.recent_runs.iter().position(|r| r.out_dir == d))
            .unwrap_or(0);
        if self.focus == HomeFocus::Recent && self.recent_runs.is_empty() {
            self.focus = self
                .focus_order()
                .first()
                .copied()
                .unwrap_or(HomeFocus::Recent);
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ParamsState {
    pub form: Form,
    /// The preset the form was loaded from.
    pub preset: Option<String>,
    /// The run screen of what this form starts (`None`: the main form's).
    pub layout: Option<RunLayout>,
    /// Why the last start was refused, cleared by the next edit.
    pub notice: Option<String>,
    /// What the run would cost, as the binary estimated it for the current values.
    pub estimate: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct App {
    pub mode: Mode,
    pub overlay: Option<Overlay>,
    pub home: HomeState,
    pub params: ParamsState,
    pub run: RunView,
    /// One-line message on the status bar (a refused key, a sent command).
    pub notice: Option<String>,
    /// Set once `Quit` is produced; the event loop returns after it.
    pub should_quit: bool,
    /// The telemetry channel closed: the engine thread is gone.
    pub engine_gone: bool,
    /// The terminal is below the smallest size the screens are laid out for: nothing is
    /// drawn but that message, so no key but Ctrl-C may act (a space would pause the run
    /// unseen). The event loop keeps it up to date.
    pub too_small: bool,
    /// The config's form, for presets without one of their own.
    main_form: FormSpec,
    /// The run screen of the main form's runs.
    pub main_layout: RunLayout,
}

impl App {
    pub fn new(config: AppConfig) -> Self {
        let mut home = HomeState {
            preset_index: vec![0; config.presets.len()],
            groups: config.presets,
            recent_runs: config.recent_runs,
            focus: HomeFocus::Recent,
            recent_index: 0,
        };
        home.focus = home
            .focus_order()
            .first()
            .copied()
            .unwrap_or(HomeFocus::Presets(0));
        App {
            mode: Mode::Home,
            overlay: None,
            home,
            params: ParamsState {
                form: Form::new(config.form.clone()),
                preset: None,
                layout: None,
                notice: None,
                estimate: None,
            },
            run: RunView::new("", RunLayout::default()),
            notice: None,
            should_quit: false,
            engine_gone: false,
            too_small: false,
            main_form: config.form,
            main_layout: config.layout,
        }
    }

    /// Opens the form loaded with a preset's values (in the preset's own form if it has
    /// one).
    pub fn open_params(&mut self, preset: Option<&Preset>) {
        let spec = preset
            .and_then(|p| p.form.clone())
            .unwrap_or_else(|| self.main_form.clone());
        if self.params.form.spec != spec {
            self.params.form = Form::new(spec);
        }
        match preset {
            Some(p) => {
                self.params.form.load(&p.values);
                self.params.preset = Some(p.name.clone());
                self.params.layout = p.layout.clone();
            }
            None => {
                self.params.form.load(&ParamValues::new());
                self.params.preset = None;
                self.params.layout = None;
            }
        }
        self.params.notice = None;
        self.params.estimate = None;
        self.mode = Mode::Params;
    }

    /// The estimate request for the form as it stands: the main form only (a preset with a
    /// run screen of its own, a laboratory test, is not estimated), and only when every value is valid
    /// (an invalid form shows its errors, not a stale cost).
    pub fn estimate_request(&mut self) -> Option<crate::command::Command> {
        if self.params.layout.is_some() {
            return None;
        }
        match self.params.form.values() {
            Ok(values) => Some(crate::command::Command::Estimate(
                crate::command::RunRequest {
                    preset: self.params.preset.clone(),
                    values,
                },
            )),
            Err(_) => {
                self.params.estimate = None;
                None
            }
        }
    }

    /// Switches to a fresh run screen. The binary calls this itself when it starts a run
    /// without the form (a scene given on the command line).
    pub fn show_run(&mut self, title: impl Into<String>, layout: RunLayout) {
        self.run = RunView::new(title, layout);
        self.mode = Mode::Run;
        self.overlay = None;
        self.notice = None;
    }

    /// Back to the home screen. Returns the command that asks the binary for a fresh list
    /// of recent runs, so a run finished meanwhile shows up.
    pub fn go_home(&mut self) -> crate::command::Command {
        self.mode = Mode::Home;
        self.overlay = None;
        self.notice = None;
        crate::command::Command::RefreshRecentRuns
    }

    /// Feeds one telemetry message to the run view (and a recent-runs list to home).
    pub fn apply_telemetry(&mut self, mut telemetry: Telemetry) {
        if let Some(notice) = telemetry.notice.take() {
            self.notice = Some(notice);
        }
        if let Some(runs) = telemetry.recent_runs.take() {
            self.home.set_recent_runs(runs);
        }
        if let Some(e) = telemetry.estimate.take() {
            self.params.estimate = Some(e);
        }
        self.run.apply(telemetry);
    }

    /// The engine's sender was dropped; a run that was still going can no longer finish.
    pub fn on_engine_gone(&mut self) {
        if self.engine_gone {
            return;
        }
        self.engine_gone = true;
        if self.mode == Mode::Run && self.run.status.in_progress() {
            self.run.status = RunStatus::Failed("the engine thread ended".into());
        }
    }

    /// True when quitting now would lose a run.
    pub fn run_in_progress(&self) -> bool {
        self.mode == Mode::Run && !self.engine_gone && self.run.status.in_progress()
    }
}
