//! What the engine thread tells the interface, one message per tick.
//!
//! A message is cheap at 10–30 Hz even for a run that records ~10 000 history points: the
//! history travels as append-only increments (`history_start` says where they go), the
//! particle picture only when the binary chooses to refresh it, and everything else is a
//! handful of numbers that simply replace the previous ones.

use serde::{Deserialize, Serialize};

use crate::app::RecentRun;
use crate::layout::RunLayout;

/// One recorded state of a run, as the run screen plots it: `y1` (first chart) and `y2`
/// (second chart) against `x`, and `level`, the boundary value of the panel. What each
/// means, and its unit, is the [`RunLayout`]'s business; in a direct shear test (the
/// default layout) they are shear displacement (mm), shear stress (MPa), normal
/// displacement (mm) and normal stress (MPa).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct HistoryPoint {
    pub x: f64,
    pub y1: f64,
    pub y2: f64,
    pub level: f64,
}

/// One line of a run's result, already formatted by the binary: `UCS` / `27.4 MPa`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Readout {
    pub label: String,
    pub value: String,
}

impl Readout {
    pub fn new(label: impl Into<String>, value: impl Into<String>) -> Self {
        Readout {
            label: label.into(),
            value: value.into(),
        }
    }
}

/// Energy terms in J (per metre of out-of-plane thickness, the PFC2D convention).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct EnergyBalance {
    pub kinetic_j: f64,
    pub strain_j: f64,
    pub friction_j: f64,
    pub damping_j: f64,
    pub boundary_work_j: f64,
    /// Elastic energy released by broken bonds.
    #[serde(default)]
    pub fracture_j: f64,
    /// What the smooth joints' formation fade let in, less what joint contacts took with
    /// them when they ended still loaded: an input of the model, not of a boundary.
    #[serde(default)]
    pub joint_formation_j: f64,
    /// |held + dissipated − what came in| over what came in (the initial energy, the
    /// boundary work, the joint formation), as the engine computes it; shown as a
    /// percentage. Large while little has come in (the start of a run), a few tenths of a
    /// per cent in a settled run; growing means too large a time step or too fast a run.
    pub relative_error: f64,
}

/// How a particle is coloured in the live picture; cracks use the paper's colours (Fig. 5:
/// red tensile, blue shear).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ParticleClass {
    UpperBlock,
    LowerBlock,
    TensileCrack,
    ShearCrack,
}

/// One dot of the live picture: a particle centre, or a crack location, in mm.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ParticlePoint {
    pub x_mm: f64,
    pub y_mm: f64,
    pub class: ParticleClass,
}

/// A picture of the region near the joint. The binary chooses the window and may decimate:
/// a braille canvas at 80 columns shows at most a few thousand distinct dots anyway.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ParticlePicture {
    pub x_range_mm: [f64; 2],
    pub y_range_mm: [f64; 2],
    pub points: Vec<ParticlePoint>,
}

/// Where the run stands.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub enum RunStatus {
    /// The specimen is being built (a genesis takes seconds to minutes): nothing steps
    /// yet, so there is nothing to step once, save or draw. A pause asked for now takes
    /// effect once the run starts stepping.
    Preparing {
        paused: bool,
    },
    #[default]
    Running,
    Paused,
    Finished,
    Failed(String),
}

impl RunStatus {
    /// A run that would be lost by quitting: being prepared, running, or paused mid-way.
    pub fn in_progress(&self) -> bool {
        matches!(
            self,
            RunStatus::Preparing { .. } | RunStatus::Running | RunStatus::Paused
        )
    }

    /// Paused, or preparing with a pause waiting.
    pub fn is_paused(&self) -> bool {
        matches!(
            self,
            RunStatus::Paused | RunStatus::Preparing { paused: true }
        )
    }

    pub fn is_preparing(&self) -> bool {
        matches!(self, RunStatus::Preparing { .. })
    }

    /// The word the header shows.
    pub fn label(&self) -> &str {
        match self {
            RunStatus::Preparing { paused: false } => "preparing",
            RunStatus::Preparing { paused: true } => "preparing, paused",
            RunStatus::Running => "running",
            RunStatus::Paused => "paused",
            RunStatus::Finished => "finished",
            RunStatus::Failed(_) => "failed",
        }
    }
}

/// One message from the engine thread.
///
/// `history` holds the points recorded since the previous message, starting at index
/// `history_start` of the run's history. The interface appends them when `history_start`
/// equals its length, truncates first when it is smaller (a checkpoint was reloaded, or the
/// binary resends the full history with `history_start = 0`), and ignores a message whose
/// points would leave a gap. All other fields replace the previous values, except
/// `title`, `particles`, `energy`, `layout`, `result`, `recent_runs` and `notice`, which
/// keep the last value when `None`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Telemetry {
    pub history_start: usize,
    pub history: Vec<HistoryPoint>,
    pub tensile_cracks: u64,
    pub shear_cracks: u64,
    pub steps_per_second: f64,
    pub sim_time_s: f64,
    pub step: u64,
    /// Fraction of the run done, 0–1 (of the maximum shear displacement in a shear test).
    pub progress: f64,
    pub eta_s: Option<f64>,
    pub energy: Option<EnergyBalance>,
    pub particles: Option<ParticlePicture>,
    pub status: RunStatus,
    /// A one-off line for the status bar, e.g. where a frame or checkpoint was written.
    pub notice: Option<String>,
    /// A better title for the run screen than the interface could make up.
    #[serde(default)]
    pub title: Option<String>,
    /// What the run screen plots and offers, when the binary decides it only now (a past
    /// run opened from home turns out to be a laboratory test).
    #[serde(default)]
    pub layout: Option<RunLayout>,
    /// The run's result, shown in the panel (usually sent once, at the end).
    #[serde(default)]
    pub result: Option<Vec<Readout>>,
    /// A fresh list for the home screen, sent when the interface asks for it
    /// ([`Command::RefreshRecentRuns`](crate::Command::RefreshRecentRuns)).
    #[serde(default)]
    pub recent_runs: Option<Vec<RecentRun>>,
    /// The peak of `y1` and the `x` where it lies, (y1, x), by the binary's own definition
    /// (a shear test's filtered peak, the number its summary reports). When given it
    /// replaces the running maximum the view keeps of the points.
    #[serde(default)]
    pub peak: Option<(f64, f64)>,
    /// The cost of the run the form describes, one line ([`Command::Estimate`](crate::Command::Estimate)).
    #[serde(default)]
    pub estimate: Option<String>,
}
