//! How the load crosses a joint: the forces the lower block puts on the upper one, split by
//! the contact law that carries them. A smooth joint on a plane in one assembly (the
//! study's method 2) should carry all of it through smooth-joint contacts; ordinary
//! contacts between the blocks are the interlocking of the study's Fig. 10, and their
//! share says how far a run has left the joint's own law. Bonds between the blocks (none
//! in any joint method) are counted too, so a specimen that has them shows it.

use crate::state::Law;
use crate::step::{ForceKind, Simulation};

/// Sums over contacts between a particle of block `upper` and one of block `lower`, as
/// forces on the upper block (N per unit thickness as the engine has them).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LawShare {
    pub contacts: usize,
    /// Σ horizontal force on the upper block (resisting a shear to +x is negative).
    pub fx: f64,
    /// Σ vertical force on the upper block (carrying the normal load is positive).
    pub fy: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointLoad {
    pub smooth_joint: LawShare,
    /// Ordinary frictional contacts between the blocks.
    pub linear: LawShare,
    /// Contact bonds and parallel bonds between the blocks.
    pub bonded: LawShare,
}

impl JointLoad {
    /// The share of the normal load that does not pass through smooth-joint contacts.
    pub fn non_joint_normal_share(&self) -> f64 {
        let total = self.smooth_joint.fy + self.linear.fy + self.bonded.fy;
        if total.abs() > 0.0 {
            (self.linear.fy + self.bonded.fy) / total
        } else {
            0.0
        }
    }
}

/// The forces of the last step across the interface between blocks `upper` and `lower`.
pub fn joint_load(sim: &Simulation, upper: u16, lower: u16) -> JointLoad {
    let group = &sim.particles.group;
    let mut out = JointLoad::default();
    sim.for_each_force(|v| {
        let Some(from) = v.from else { return };
        let (gf, go) = (group[from as usize], group[v.on as usize]);
        // `force` acts on `on`; the upper block feels it when `on` is in it, its negative
        // when `from` is.
        let sign = if go == upper && gf == lower {
            1.0
        } else if gf == upper && go == lower {
            -1.0
        } else {
            return;
        };
        let share = match (v.kind, v.law) {
            (ForceKind::Contact, Some(Law::SmoothJoint)) => &mut out.smooth_joint,
            (ForceKind::Contact, Some(Law::Linear | Law::Rolling)) => &mut out.linear,
            _ => &mut out.bonded,
        };
        share.contacts += 1;
        share.fx += sign * v.force[0];
        share.fy += sign * v.force[1];
    });
    out
}
