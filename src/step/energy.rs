//! The energy ledger (PFC's energy tracing): what the system holds (kinetic, strain),
//! what left it (friction, damping) and what was put in (boundary work, gravity).

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnergyLedger {
    pub kinetic: f64,
    pub strain: f64,
    /// Cumulative energy dissipated by frictional slip.
    pub friction: f64,
    /// Cumulative energy removed by local damping (positive).
    pub damping: f64,
    /// Cumulative elastic energy released by broken bonds.
    #[serde(default)]
    pub fracture: f64,
    /// Cumulative work done on the particles by the walls.
    pub boundary: f64,
    /// Cumulative work done by gravity.
    pub gravity: f64,
    /// Net elastic energy the smooth joints' formation fade let in (a shaped face's
    /// preload, `laws::smooth_joint::FORMATION_PERIODS`) less what joint contacts took with
    /// them when they ended still loaded at their hold gap: an input of the model, not of
    /// a boundary, zero for joints cut through one assembly.
    #[serde(default)]
    pub joint_formation: f64,
    /// Kinetic + strain energy when the ledger was started.
    pub initial: f64,
    pub started: bool,
}

impl EnergyLedger {
    /// Held + dissipated − (initial + supplied): zero for an exact scheme.
    pub fn balance_error(&self) -> f64 {
        (self.kinetic + self.strain + self.friction + self.damping + self.fracture)
            - (self.initial + self.boundary + self.gravity + self.joint_formation)
    }

    /// The error relative to the energy that flowed through the system.
    pub fn relative_error(&self) -> f64 {
        let scale = self.initial.abs()
            + self.boundary.abs()
            + self.gravity.abs()
            + self.joint_formation.abs();
        if scale > 0.0 {
            self.balance_error().abs() / scale
        } else {
            0.0
        }
    }

    pub fn total_held(&self) -> f64 {
        self.kinetic + self.strain
    }
}
