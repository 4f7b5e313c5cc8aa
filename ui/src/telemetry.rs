//! What the engine thread tells the interface, one message per tick.
//!
//! A message is cheap at 10–30 Hz even for a run that records ~10 000 history points: the
//! history travels as append-only increments (`history_start` says where they go), the
//! particle picture only when the binary chooses to refresh it, and everything else is a
//! handful of numbers that simply replace the previous ones.

use serde::{Deserialize, Serialize};

/// One recorded state of the direct shear test (paper.md §5: shear stress is the reaction on
/// wall 3 over the joint length, normal displacement that of the top platen).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct HistoryPoint {
    pub shear_disp_mm: f64,
    pub shear_stress_mpa: f64,
    pub normal_disp_mm: f64,
    pub normal_stress_mpa: f64,
}

/// Energy terms in J (per metre of out-of-plane thickness, the PFC2D convention).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct EnergyBalance {
    pub kinetic_j: f64,
    pub strain_j: f64,
    pub friction_j: f64,
    pub damping_j: f64,
    pub boundary_work_j: f64,
    /// (work − stored − dissipated) / work, as the engine computes it; shown as a percentage.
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
    #[default]
    Running,
    Paused,
    Finished,
    Failed(String),
}

impl RunStatus {
    /// A run that would be lost by quitting: still running, or paused mid-way.
    pub fn in_progress(&self) -> bool {
        matches!(self, RunStatus::Running | RunStatus::Paused)
    }

    /// The word the header shows.
    pub fn label(&self) -> &str {
        match self {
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
/// `particles`, `energy` and `notice`, which keep the last value when `None`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Telemetry {
    pub history_start: usize,
    pub history: Vec<HistoryPoint>,
    pub tensile_cracks: u64,
    pub shear_cracks: u64,
    pub steps_per_second: f64,
    pub sim_time_s: f64,
    pub step: u64,
    /// Fraction of the maximum shear displacement reached, 0–1.
    pub progress: f64,
    pub eta_s: Option<f64>,
    pub energy: Option<EnergyBalance>,
    pub particles: Option<ParticlePicture>,
    pub status: RunStatus,
    /// A one-off line for the status bar, e.g. where a frame or checkpoint was written.
    pub notice: Option<String>,
}
