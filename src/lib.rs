//! Shearbox: a 2D bonded-particle DEM engine for numerical direct shear tests on rock joints.
//!
//! Layers, each importing only those above it in this list: `state` (plain data) →
//! `laws` (contact and bond laws) → `step` (the pipeline).

pub mod bench;
pub mod laws;
pub mod rng;
pub mod state;
pub mod step;

pub use step::{Simulation, StepConfig, StepError, TimeStep};
