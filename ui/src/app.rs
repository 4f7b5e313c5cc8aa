//! The application state: which screen is up, and each screen's data.
//!
//! Drawing only reads it (`screens`), key handling only writes it (`keys`), telemetry only
//! feeds the run view; so every part is testable without a terminal.

use std::path::PathBuf;

use crate::defaults::default_form_spec;
use crate::field::FormSpec;
use crate::form::Form;
use crate::params::ParamValues;
use crate::run_view::RunView;
use crate::telemetry::{RunStatus, Telemetry};

/// A named starting point for the form, supplied by the binary.
#[derive(Debug, Clone, PartialEq)]
pub struct Preset {
    pub name: String,
    /// One line, shown next to the name.
    pub description: String,
    /// Overrides of the form defaults; missing keys keep the default.
    pub values: ParamValues,
}

/// A finished or interrupted run found on disk by the binary.
#[derive(Debug, Clone, PartialEq)]
pub struct RecentRun {
    pub out_dir: PathBuf,
    /// Already formatted by the binary (this crate has no clock or calendar).
    pub date: String,
    pub peak_shear_stress_mpa: Option<f64>,
}

/// What the binary hands the interface at start-up.
#[derive(Debug, Clone, PartialEq)]
pub struct AppConfig {
    pub presets: Vec<Preset>,
    pub recent_runs: Vec<RecentRun>,
    pub form: FormSpec,
}

impl Default for AppConfig {
    fn default() -> Self {
        AppConfig {
            presets: Vec::new(),
            recent_runs: Vec::new(),
            form: default_form_spec(),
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
    Presets,
    Recent,
}

#[derive(Debug, Clone, PartialEq)]
pub struct HomeState {
    pub presets: Vec<Preset>,
    pub recent_runs: Vec<RecentRun>,
    pub focus: HomeFocus,
    pub preset_index: usize,
    pub recent_index: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ParamsState {
    pub form: Form,
    /// The preset the form was loaded from.
    pub preset: Option<String>,
    /// Why the last start was refused, cleared by the next edit.
    pub notice: Option<String>,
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
}

impl App {
    pub fn new(config: AppConfig) -> Self {
        let focus = if config.presets.is_empty() && !config.recent_runs.is_empty() {
            HomeFocus::Recent
        } else {
            HomeFocus::Presets
        };
        App {
            mode: Mode::Home,
            overlay: None,
            home: HomeState {
                presets: config.presets,
                recent_runs: config.recent_runs,
                focus,
                preset_index: 0,
                recent_index: 0,
            },
            params: ParamsState {
                form: Form::new(config.form),
                preset: None,
                notice: None,
            },
            run: RunView::new("", 0.0),
            notice: None,
            should_quit: false,
            engine_gone: false,
        }
    }

    /// Opens the form loaded with a preset's values.
    pub fn open_params(&mut self, preset: Option<&Preset>) {
        match preset {
            Some(p) => {
                self.params.form.load(&p.values);
                self.params.preset = Some(p.name.clone());
            }
            None => {
                self.params.form.load(&ParamValues::new());
                self.params.preset = None;
            }
        }
        self.params.notice = None;
        self.mode = Mode::Params;
    }

    /// Switches to a fresh run screen. The binary calls this itself when it starts a run
    /// without the form (a scene given on the command line).
    pub fn show_run(&mut self, title: impl Into<String>, max_shear_disp_mm: f64) {
        self.run = RunView::new(title, max_shear_disp_mm);
        self.mode = Mode::Run;
        self.overlay = None;
        self.notice = None;
    }

    /// Feeds one telemetry message to the run view.
    pub fn apply_telemetry(&mut self, mut telemetry: Telemetry) {
        if let Some(notice) = telemetry.notice.take() {
            self.notice = Some(notice);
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
