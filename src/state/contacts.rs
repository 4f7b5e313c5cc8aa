//! Persistent contacts. The ball–ball list holds every pair closer than the Verlet skin,
//! sorted by pair key; a pair that does not touch is `Open` and costs one distance test.
//! The state a contact law needs (incremental shear force, smooth-joint frame, contact
//! bond) lives in `LawState`, so a new law is a new variant, not a new loop.

use serde::{Deserialize, Serialize};

/// Smooth-joint state: the joint normal oriented from particle i's side to j's side,
/// the accumulated normal displacement along it (positive = overlap) and the shear force.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SmoothJointState {
    pub joint: u16,
    pub normal: [f64; 2],
    pub un: f64,
    pub fs: f64,
}

/// Contact bond state: a bond at the contact point that carries tension and forbids
/// slip until its normal or shear strength (forces, N) is exceeded.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactBondState {
    pub fs: f64,
    pub tensile_strength_n: f64,
    pub shear_strength_n: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum LawState {
    /// Within the skin but not touching: no force, no memory.
    Open,
    /// Linear spring with Coulomb slip; `fs` is the shear force on j along the tangent.
    Linear {
        fs: f64,
    },
    SmoothJoint(SmoothJointState),
    ContactBond(ContactBondState),
}

impl LawState {
    /// Must this contact survive a neighbour rebuild even when the pair left the skin?
    pub fn is_persistent(&self) -> bool {
        matches!(self, LawState::ContactBond(_))
    }

    /// Physical state under i ↔ j: scalars along (n, t) are symmetric because both axes
    /// flip; the smooth joint's oriented normal flips.
    pub fn swapped(self) -> Self {
        match self {
            LawState::SmoothJoint(mut s) => {
                s.normal = [-s.normal[0], -s.normal[1]];
                LawState::SmoothJoint(s)
            }
            other => other,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    pub i: u32,
    pub j: u32,
    /// Pair stiffnesses (the two balls in series) and friction (the smaller of the two).
    pub kn: f64,
    pub ks: f64,
    pub friction: f64,
    pub law: LawState,
}

impl Contact {
    pub fn key(&self) -> u64 {
        super::pair_key(self.i, self.j)
    }
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct ContactSet {
    pub contacts: Vec<Contact>,
}

impl ContactSet {
    pub fn len(&self) -> usize {
        self.contacts.len()
    }

    pub fn is_empty(&self) -> bool {
        self.contacts.is_empty()
    }

    /// Number of pairs that touch (carry a law other than `Open`).
    pub fn touching(&self) -> usize {
        self.contacts
            .iter()
            .filter(|c| !matches!(c.law, LawState::Open))
            .count()
    }
}

/// A ball touching one segment of a wall; keyed by (ball, wall, segment).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WallContact {
    pub ball: u32,
    pub wall: u32,
    pub segment: u32,
    pub fs: f64,
    pub touching: bool,
}

impl WallContact {
    pub fn key(&self) -> (u32, u32, u32) {
        (self.ball, self.wall, self.segment)
    }
}
