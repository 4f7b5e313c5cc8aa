//! Shearbox: a 2D bonded-particle DEM engine for numerical direct shear tests on rock joints.

pub mod criteria;
pub mod joints;
pub mod rng;
