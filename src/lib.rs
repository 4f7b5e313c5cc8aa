//! Shearbox: a 2D bonded-particle DEM engine for numerical direct shear tests on rock joints.
//!
//! Layers, each importing only those above it in this list: `state` (plain data) →
//! `laws` (contact and bond laws) → `step` (the pipeline). `criteria` and `joints`
//! (profiles, roughness) are pure functions that import nothing of the engine.

pub mod assets;
pub mod bench;
pub mod criteria;
#[cfg(feature = "figures")]
pub mod figures;
pub mod genesis;
pub mod joints;
pub mod labs;
pub mod laws;
pub mod material;
pub mod measure;
pub mod output;
pub mod rng;
pub mod run_folder;
pub mod scene;
#[cfg(feature = "figures")]
pub mod snapshot;
pub mod state;
pub mod step;
pub mod study;

pub use step::{Simulation, StepConfig, StepError, TimeStep};
