//! Contact and bond laws. Each law is a pure function of the pair kinematics, its
//! parameters and its own state. The step pipeline (`step::forces`) dispatches on each
//! contact's `state::Law` tag: `Linear` contacts in the parallel hot loop
//! (`forces::contacts`), smooth joints and contact bonds from their side tables in
//! `ContactSet` (`forces::side_laws`); parallel bonds come from their own list
//! (`forces::bonds`) and ball–wall contacts use the linear law (`forces::walls`). A new
//! law therefore needs a `Law` variant (or a list of its own) and a branch in
//! `step::forces`. Sign conventions for every law in this module:
//! - `n` is the unit normal from particle i's centre to j's, `t = (-n_y, n_x)`;
//! - `du` is the displacement of j relative to i at the contact point during the step;
//! - a law returns the force on j (the force on i is its negative) and the moments on
//!   both particles.

pub mod contact_bond;
pub mod linear;
pub mod parallel_bond;
pub mod rolling;
pub mod smooth_joint;

pub use crate::state::cracks::Breakage;
pub use smooth_joint::{JointRule, SmoothJointProps};

/// What the step knows of a pair at the start of a step.
#[derive(Clone, Copy, Debug)]
pub struct PairKinematics {
    pub n: [f64; 2],
    pub t: [f64; 2],
    pub dist: f64,
    /// R_i + R_j − distance: positive when the disks overlap.
    pub overlap: f64,
    /// Distances from the two centres to the contact point (mid-overlap, or mid-gap).
    pub arm_i: f64,
    pub arm_j: f64,
    /// Relative displacement increment of j with respect to i at the contact point.
    pub du: [f64; 2],
    /// Relative rotation increment θ_j − θ_i.
    pub dtheta: f64,
}

impl PairKinematics {
    /// Geometry and relative motion of two disks over one time step `dt`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn new(
        pi: [f64; 2],
        pj: [f64; 2],
        ri: f64,
        rj: f64,
        vi: [f64; 2],
        vj: [f64; 2],
        wi: f64,
        wj: f64,
        dt: f64,
    ) -> Self {
        let d = [pj[0] - pi[0], pj[1] - pi[1]];
        let dist = (d[0] * d[0] + d[1] * d[1]).sqrt();
        // Coincident centres have no defined normal; any unit vector keeps the arithmetic
        // finite and the overlap (full) pushes them apart along it.
        let n = if dist > 0.0 {
            [d[0] / dist, d[1] / dist]
        } else {
            [1.0, 0.0]
        };
        let t = [-n[1], n[0]];
        let overlap = ri + rj - dist;
        let arm_i = ri - 0.5 * overlap;
        let arm_j = rj - 0.5 * overlap;
        // v_rel = v_j + ω_j × (c − x_j) − v_i − ω_i × (c − x_i), with c − x_i = arm_i n and
        // c − x_j = −arm_j n, and ω × (a n) = ω a t in 2D.
        let spin = wi * arm_i + wj * arm_j;
        let du = [
            (vj[0] - vi[0] - spin * t[0]) * dt,
            (vj[1] - vi[1] - spin * t[1]) * dt,
        ];
        PairKinematics {
            n,
            t,
            dist,
            overlap,
            arm_i,
            arm_j,
            du,
            dtheta: (wj - wi) * dt,
        }
    }

    /// The geometry alone (no relative motion), for what reads a state without stepping
    /// it: pictures and exported files.
    pub fn at_rest(pi: [f64; 2], pj: [f64; 2], ri: f64, rj: f64) -> Self {
        Self::new(pi, pj, ri, rj, [0.0; 2], [0.0; 2], 0.0, 0.0, 0.0)
    }

    /// The contact point, mid-overlap on the centre line, from i's centre `pi`.
    pub fn contact_point(&self, pi: [f64; 2]) -> [f64; 2] {
        [
            pi[0] + self.n[0] * self.arm_i,
            pi[1] + self.n[1] * self.arm_i,
        ]
    }

    #[inline]
    pub fn du_normal(&self) -> f64 {
        self.du[0] * self.n[0] + self.du[1] * self.n[1]
    }

    #[inline]
    pub fn du_tangent(&self) -> f64 {
        self.du[0] * self.t[0] + self.du[1] * self.t[1]
    }
}

/// Force on j (on i: −f) and the moments on both, plus the energy friction dissipated
/// in this step and a breakage event.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairForce {
    pub f: [f64; 2],
    pub mi: f64,
    pub mj: f64,
    pub dissipated: f64,
    pub event: Breakage,
}

impl PairForce {
    /// A force acting at the contact point: its moments about the two centres follow
    /// from the arms (both are −arm × (f·t), see the module conventions).
    #[inline]
    pub fn at_contact(k: &PairKinematics, f: [f64; 2]) -> Self {
        let ft = f[0] * k.t[0] + f[1] * k.t[1];
        PairForce {
            f,
            mi: -k.arm_i * ft,
            mj: -k.arm_j * ft,
            dissipated: 0.0,
            event: Breakage::None,
        }
    }
}

/// Coulomb cap on an incremental shear force. Returns the capped force and the energy
/// dissipated by the slip part of the tangential displacement `du_t`.
#[inline]
pub fn coulomb_slip(fs_old: f64, fs_trial: f64, limit: f64, ks: f64, du_t: f64) -> (f64, f64) {
    if fs_trial.abs() <= limit {
        return (fs_trial, 0.0);
    }
    let fs_new = limit.copysign(fs_trial);
    // The elastic part of du_t changed the force from fs_old to fs_new (fs = −k_s u_e);
    // the rest slid, against the mean force.
    let du_slip = du_t + (fs_new - fs_old) / ks;
    let dissipated = -0.5 * (fs_old + fs_new) * du_slip;
    (fs_new, dissipated.max(0.0))
}
