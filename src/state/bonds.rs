//! Parallel bonds: cement patches between particle pairs, kept in their own persistent
//! list because they act in parallel with (not instead of) the contact law, and must live
//! on whether or not the two disks touch (docs/model.md, "Parallel bond").

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParallelBond {
    pub i: u32,
    pub j: u32,
    /// Normal and shear stiffness per unit area (Pa/m).
    pub kn: f64,
    pub ks: f64,
    /// Bond half-width R̄ = λ̄ min(R_A, R_B).
    pub radius: f64,
    /// Tensile and shear strengths (Pa).
    pub tensile_strength: f64,
    pub shear_strength: f64,
    /// Bond force (normal positive in compression), shear force along the contact
    /// tangent, and moment acting on particle j.
    pub fn_: f64,
    pub fs: f64,
    pub moment: f64,
    pub broken: bool,
}

impl ParallelBond {
    pub fn area(&self) -> f64 {
        2.0 * self.radius * super::THICKNESS_M
    }

    pub fn second_moment(&self) -> f64 {
        2.0 / 3.0 * self.radius.powi(3) * super::THICKNESS_M
    }

    /// Flips the pair orientation (i ↔ j) keeping the same physical state: the normal and
    /// shear scalars are symmetric under the swap, the moment on j becomes that on i.
    pub fn swap_ends(&mut self) {
        std::mem::swap(&mut self.i, &mut self.j);
        self.moment = -self.moment;
    }
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct BondSet {
    /// Sorted by (i, j); broken bonds stay until the next neighbour rebuild compacts them.
    pub bonds: Vec<ParallelBond>,
}

impl BondSet {
    pub fn len(&self) -> usize {
        self.bonds.len()
    }

    pub fn is_empty(&self) -> bool {
        self.bonds.is_empty()
    }

    pub fn intact(&self) -> usize {
        self.bonds.iter().filter(|b| !b.broken).count()
    }

    pub fn sort(&mut self) {
        for b in &mut self.bonds {
            if b.i > b.j {
                b.swap_ends();
            }
        }
        self.bonds
            .sort_unstable_by_key(|b| super::pair_key(b.i, b.j));
    }
}
