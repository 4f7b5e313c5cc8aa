//! What a run models. Everything a scene does not ask for is switched off and costs
//! nothing in the step (no gravity, damping, energy ledger or rotation unless asked).

use serde::{Deserialize, Serialize};

use crate::laws::{JointRule, SmoothJointProps};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum TimeStep {
    /// A fixed step (s); refused if it exceeds the critical step of the current contacts.
    Fixed(f64),
    /// `safety` × the critical step, re-estimated at every neighbour rebuild.
    Auto { safety: f64 },
    /// This step (s), reduced to 0.8 × the critical step whenever that is smaller.
    AtMost(f64),
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StepConfig {
    pub timestep: TimeStep,
    /// Local non-viscous damping coefficient α (PFC's default is 0.7; 0 switches it off).
    pub damping: f64,
    pub gravity: Option<[f64; 2]>,
    pub rotation: bool,
    pub energy: bool,
    /// Verlet skin (m): pairs closer than R_i + R_j + skin are tracked; the list is rebuilt
    /// once some particle has moved half of it.
    pub skin: f64,
    /// Re-sort particles spatially every this many rebuilds (0: never).
    pub resort_every: u32,
    /// Density scaling: inertial masses raised so that every particle's critical step is
    /// at least this step divided by the safety factor (s). Weight keeps the true mass.
    pub density_scaling: Option<f64>,
    pub joints: Vec<SmoothJointProps>,
    pub joint_rules: Vec<JointRule>,
    /// Reference velocity of local damping per particle group (missing groups: at rest),
    /// each component taken from a wall's velocity at every step. Local damping opposes
    /// a particle's velocity; measured from a motion the rig imposes on its block it
    /// removes vibration without dragging the block (PFC measures from rest, which makes
    /// a sheared block pay a drag of α|F| per particle). Never from a servo-controlled
    /// wall: damping measured from a servo's output becomes part of its loop and pumps the
    /// motion it should remove (docs/model.md, "Local damping"). Older checkpoints stored a
    /// per-step `damping_frames` velocity instead; it is ignored and the lab sets these.
    #[serde(default)]
    pub damping_frame_walls: Vec<DampingFrame>,
}

/// Where a particle group's damping frame takes its velocity from: each component from
/// a wall's velocity (by index in the wall set), or zero.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DampingFrame {
    pub x_from_wall: Option<usize>,
    pub y_from_wall: Option<usize>,
    /// The vertical component is the wall's velocity averaged exponentially over this
    /// time (s); 0: the wall's velocity of the step. An average slow against a servo's
    /// response follows a block's steady rise without joining the servo's loop.
    #[serde(default)]
    pub y_averaged_over_s: f64,
}

impl Default for StepConfig {
    fn default() -> Self {
        StepConfig {
            timestep: TimeStep::Auto { safety: 0.8 },
            damping: 0.0,
            gravity: None,
            rotation: true,
            energy: false,
            skin: 0.0,
            resort_every: 20,
            density_scaling: None,
            joints: Vec::new(),
            joint_rules: Vec::new(),
            damping_frame_walls: Vec::new(),
        }
    }
}
