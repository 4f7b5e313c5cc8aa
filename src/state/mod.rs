//! Plain-data state of a DEM run: particles, walls, contacts, bonds. Everything here is
//! serde so a run can be checkpointed and resumed exactly; nothing here steps time.

pub mod bonds;
pub mod contacts;
pub mod cracks;
pub mod particles;
pub mod walls;

pub use bonds::{BondSet, ParallelBond};
pub use contacts::{Contact, ContactSet, Law, PairProps, WallContact};
pub use cracks::{Crack, CrackKind, CrackLog};
pub use particles::{BallMaterial, ParticleSet};
pub use walls::{Wall, WallSet};

/// Out-of-plane thickness of every 2D disk and bond (PFC2D convention, docs/model.md,
/// "Units").
pub const THICKNESS_M: f64 = 1.0;

/// The key of an unordered particle pair, `i < j`, as one sortable integer.
#[inline]
pub fn pair_key(i: u32, j: u32) -> u64 {
    debug_assert!(i < j);
    ((i as u64) << 32) | j as u64
}
