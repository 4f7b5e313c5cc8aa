//! Crack records: one per broken bond, with where, when and under what load it broke.

use serde::{Deserialize, Serialize};

/// What a bond law reports when it breaks in a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Breakage {
    #[default]
    None,
    Tensile,
    Shear,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum CrackKind {
    Tensile,
    Shear,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum BondKind {
    Parallel,
    Contact,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Crack {
    pub kind: CrackKind,
    pub bond: BondKind,
    /// Centre of the crack (the bond's contact point), m.
    pub position: [f64; 2],
    /// Direction of the crack line (across the bond, along the contact tangent), radians
    /// from +x.
    pub angle: f64,
    /// Crack length: the bond's width 2R̄, m.
    pub length: f64,
    /// Stable ids of the two particles.
    pub particles: [u32; 2],
    pub step: u64,
    pub time: f64,
    /// The lab's load measure when it broke (shear displacement in a shear test, axial
    /// strain in a compression test), in the lab's own unit.
    pub load: f64,
}

impl Crack {
    pub fn kind_of(event: Breakage) -> Option<CrackKind> {
        match event {
            Breakage::None => None,
            Breakage::Tensile => Some(CrackKind::Tensile),
            Breakage::Shear => Some(CrackKind::Shear),
        }
    }
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct CrackLog {
    pub cracks: Vec<Crack>,
    pub tensile: u64,
    pub shear: u64,
}

impl CrackLog {
    pub fn push(&mut self, c: Crack) {
        match c.kind {
            CrackKind::Tensile => self.tensile += 1,
            CrackKind::Shear => self.shear += 1,
        }
        self.cracks.push(c);
    }

    pub fn total(&self) -> u64 {
        self.tensile + self.shear
    }
}
