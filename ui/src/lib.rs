//! The terminal workbench: view structs in, commands out. It knows nothing of the engine.
//!
//! The binary owns the engine thread. It sends [`Telemetry`] at a fixed rate over an
//! `mpsc` channel, and executes the [`Command`]s it gets back. Wiring:
//!
//! ```no_run
//! use std::sync::mpsc;
//! use shearbox_ui::{App, AppConfig, TerminalGuard, run_app, DEFAULT_TICK};
//!
//! let (telemetry_tx, telemetry_rx) = mpsc::channel();
//! let (command_tx, command_rx) = mpsc::channel();
//! # drop((telemetry_tx, command_rx));
//! let mut app = App::new(AppConfig::default());
//! let mut guard = TerminalGuard::new()?;
//! run_app(guard.terminal(), &mut app, &telemetry_rx, &command_tx, DEFAULT_TICK)?;
//! # Ok::<(), shearbox_ui::UiError>(())
//! ```

pub mod app;
// The test fixture shared with the integration tests names this crate as they do.
#[cfg(test)]
extern crate self as shearbox_ui;

pub mod command;
pub mod error;
pub mod event_loop;
pub mod field;
pub mod form;
pub mod keys;
pub mod layout;
pub mod params;
pub mod run_view;
pub mod screens;
pub mod telemetry;
pub mod terminal;
pub mod widgets;

pub use app::{App, AppConfig, HomeFocus, Mode, Overlay, Preset, PresetGroup, RecentRun};
pub use command::{Command, RunRequest};
pub use error::UiError;
pub use event_loop::{
    CrosstermEvents, DEFAULT_TICK, EventSource, drain_telemetry, run_app, run_app_with,
};
pub use field::{EnabledWhen, FieldError, FieldKind, FieldSpec, Follows, FormSpec, OrderRule};
pub use form::Form;
pub use keys::{handle_event, handle_key};
pub use layout::{ChartLabels, RunLayout};
pub use params::{ParamValue, ParamValues};
pub use run_view::RunView;
pub use screens::{MIN_HEIGHT, MIN_WIDTH, draw};
pub use telemetry::{
    EnergyBalance, HistoryPoint, ParticleClass, ParticlePicture, ParticlePoint, Readout, RunStatus,
    Telemetry,
};
pub use terminal::{TerminalGuard, install_panic_hook, restore_terminal};
