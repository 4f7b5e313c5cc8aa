//! Persistent contacts. The ball–ball list holds every pair closer than the Verlet skin,
//! sorted by pair key; a pair that does not touch is `Open` and costs one distance test.
//! Each record is 24 bytes because the force stage streams the whole list every step:
//! the common law (linear) keeps its one scalar inline, the rarer laws (smooth joints at
//! a joint, contact bonds) keep their state in side tables reached through `slot`.

use serde::{Deserialize, Serialize};

/// Smooth-joint state: the joint normal oriented from particle i's side to j's side,
/// the accumulated normal displacement along it (positive = overlap) and the shear force.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SmoothJointState {
    pub joint: u16,
    pub normal: [f64; 2],
    pub un: f64,
    pub fs: f64,
    /// U_n read from the surfaces' geometry (blocks whose joint faces were shaped on the
    /// profile) rather than accumulated from zero when the contact formed (a joint cut
    /// through one assembly). See `laws::smooth_joint`.
    #[serde(default)]
    pub geometric: bool,
    /// How far the joint's start-up fade has gone, 0 → 1 (`laws::smooth_joint::FORMATION_PERIODS`):
    /// the normal stiffness is k̄n·A times this while a new contact forms, k̄n·A exactly
    /// once it has formed.
    #[serde(default = "formed")]
    pub formation: f64,
    /// U_n when the contact formed (shaped faces meet already interpenetrating), the part
    /// of U_n that the formation fade lets in gradually; negative until the first step
    /// measures it.
    #[serde(default)]
    pub preload: f64,
}

fn formed() -> f64 {
    1.0
}

/// Contact bond state: a bond at the contact point that carries tension and forbids
/// slip until its normal or shear strength (forces, N) is exceeded.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactBondState {
    pub fs: f64,
    pub tensile_strength_n: f64,
    pub shear_strength_n: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[repr(u8)]
pub enum Law {
    /// Within the skin but not touching: no force, no memory.
    Open,
    /// Linear spring with Coulomb slip; `Contact::fs` is the shear force on j along t.
    Linear,
    /// State in `ContactSet::smooth_joints[slot]`.
    SmoothJoint,
    /// State in `ContactSet::contact_bonds[slot]`; survives leaving the skin.
    ContactBond,
    /// Linear with Coulomb friction plus a rolling resistance (`laws::rolling`), for pairs
    /// whose materials have a rolling friction; `Contact::fs` as for `Linear`, the rolling
    /// moment in `ContactSet::rolling[slot]`.
    Rolling,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    pub i: u32,
    pub j: u32,
    pub fs: f64,
    pub law: Law,
    /// Index into `ContactSet::pair_props` (the two balls' materials).
    pub class: u16,
    pub slot: u32,
}

impl Contact {
    pub fn key(&self) -> u64 {
        super::pair_key(self.i, self.j)
    }

    pub fn is_persistent(&self) -> bool {
        self.law == Law::ContactBond
    }
}

/// Stiffnesses of a pair of balls in series and the smaller of their frictions.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PairProps {
    pub kn: f64,
    pub ks: f64,
    pub friction: f64,
    /// The smaller of the two rolling frictions; 0: no rolling resistance.
    #[serde(default)]
    pub rolling_friction: f64,
}

/// A rolling contact's state beyond the linear law's (whose shear force stays in
/// `Contact::fs`): the rolling moment on j (on i: its opposite).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RollingState {
    pub moment: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SideEntry<S> {
    pub key: u64,
    pub contact: u32,
    pub alive: bool,
    pub state: S,
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct ContactSet {
    pub contacts: Vec<Contact>,
    /// Material-pair table: entry `a * materials + b`.
    pub pair_props: Vec<PairProps>,
    pub smooth_joints: Vec<SideEntry<SmoothJointState>>,
    pub contact_bonds: Vec<SideEntry<ContactBondState>>,
    /// Contacts under rolling resistance; empty unless a material has a rolling friction.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rolling: Vec<SideEntry<RollingState>>,
    /// How many of `rolling`'s first entries are in strictly increasing contact order: all
    /// of them after a neighbour rebuild, which lays the table out in contact order, and
    /// none where a table was put together otherwise (0 is always safe). The force stage
    /// evaluates these inside the parallel contact loop, each chunk of contacts with its
    /// own run of entries, and those after them (contacts that began to touch since the
    /// rebuild) in a sequential pass (`step::forces`).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub rolling_sorted: u32,
}

fn is_zero(v: &u32) -> bool {
    *v == 0
}

impl ContactSet {
    pub fn len(&self) -> usize {
        self.contacts.len()
    }

    pub fn is_empty(&self) -> bool {
        self.contacts.is_empty()
    }

    /// Number of pairs that touch (or are held by a contact bond).
    pub fn touching(&self) -> usize {
        self.contacts.iter().filter(|c| c.law != Law::Open).count()
    }

    pub fn count(&self, law: Law) -> usize {
        self.contacts.iter().filter(|c| c.law == law).count()
    }

    pub fn props(&self, c: &Contact) -> PairProps {
        self.pair_props[c.class as usize]
    }

    /// Smooth-joint state of a contact, if it is one.
    pub fn smooth_joint(&self, c: &Contact) -> Option<&SmoothJointState> {
        (c.law == Law::SmoothJoint).then(|| &self.smooth_joints[c.slot as usize].state)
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
