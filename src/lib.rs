//! Shearbox: a 2D bonded-particle DEM engine for numerical direct shear tests on rock joints.
//!
//! Layers, each importing only those above it in this list: `state` (plain data) and
//! `polyline` (the one y(x) curve of profiles and joint traces) → `laws` (contact and bond
//! laws) → `step` (the pipeline). `criteria` is pure functions that import nothing else of
//! the crate. `joints` (profiles, file format, roughness, generators, the JRC classes, the
//! shipped profiles) imports nothing of the engine either (`joints::generate` uses only
//! `rng`, `joints::profile` only `polyline`); `specimens`, which builds the jointed
//! specimen by each of the three joint methods, uses `genesis`, `joints`, `laws`,
//! `material`, `state` and `step`, and the labs build on it.

pub mod assets;
pub mod bench;
pub mod checkpoint;
pub mod criteria;
#[cfg(feature = "figures")]
pub mod figures;
pub mod folder_run;
pub mod genesis;
pub mod joints;
pub mod lab_folder;
pub mod labs;
pub mod laws;
pub mod material;
pub mod measure;
pub mod output;
pub mod polyline;
pub mod rng;
pub mod run_folder;
pub mod scene;
mod serde_util;
#[cfg(feature = "figures")]
pub mod snapshot;
pub mod specimens;
pub mod state;
pub mod step;
pub mod stop;
pub mod study;
pub mod vtk;

pub use step::{Simulation, StepConfig, StepError, TimeStep};
