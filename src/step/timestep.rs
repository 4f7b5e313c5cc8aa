//! Critical time step of explicit central differences: Δt_crit = min over particles of
//! √(m/k_t) and √(I/k_r), the stiffnesses summed over every pair a particle may touch
//! (PFC's estimate, conservative by about a factor of two against 2/ω_max).

use crate::state::{BondSet, ContactSet, ParticleSet, WallContact, WallSet};

pub struct Stiffness {
    pub translational: Vec<f64>,
    pub rotational: Vec<f64>,
}

/// `joints`: smooth-joint properties any contact may take (a joint rule can turn any
/// new contact into one), counted where stiffer than the pair's own springs.
pub fn stiffness_sums(
    p: &ParticleSet,
    cs: &ContactSet,
    bs: &BondSet,
    wcs: &[WallContact],
    walls: &WallSet,
    joints: &[crate::laws::SmoothJointProps],
) -> Stiffness {
    let n = p.len();
    let mut kt = vec![0.0; n];
    let mut kr = vec![0.0; n];
    for c in &cs.contacts {
        let (i, j) = (c.i as usize, c.j as usize);
        let pp = cs.props(c);
        let mut k = pp.kn.max(pp.ks);
        for sj in joints {
            let a = sj.area(p.radius[i], p.radius[j]);
            k = k.max(sj.kn_per_area.max(sj.ks_per_area) * a);
        }
        kt[i] += k;
        kt[j] += k;
        kr[i] += pp.ks * p.radius[i] * p.radius[i];
        kr[j] += pp.ks * p.radius[j] * p.radius[j];
        if pp.rolling_friction > 0.0 {
            // The rolling spring on each disk's rotation (`laws::rolling`).
            let k_roll = crate::laws::rolling::stiffness(pp.ks, p.radius[i], p.radius[j]);
            kr[i] += k_roll;
            kr[j] += k_roll;
        }
    }
    for b in bs.bonds.iter().filter(|b| !b.broken) {
        let (i, j) = (b.i as usize, b.j as usize);
        let ka = b.kn.max(b.ks) * b.area();
        let krot = b.kn * b.second_moment();
        kt[i] += ka;
        kt[j] += ka;
        kr[i] += krot + b.ks * b.area() * p.radius[i] * p.radius[i];
        kr[j] += krot + b.ks * b.area() * p.radius[j] * p.radius[j];
    }
    for wc in wcs {
        let b = wc.ball as usize;
        let m = &p.materials[p.material[b] as usize];
        let w = &walls.walls[wc.wall as usize];
        let kn = crate::laws::linear::series(m.kn, w.kn);
        let ks = crate::laws::linear::series(m.ks, w.ks);
        kt[b] += kn.max(ks);
        kr[b] += ks * p.radius[b] * p.radius[b];
    }
    // A particle with no neighbour yet will meet one: assume at least its own stiffness.
    for k in 0..n {
        let m = &p.materials[p.material[k] as usize];
        kt[k] = kt[k].max(m.kn.max(m.ks));
        kr[k] = kr[k].max(m.ks * p.radius[k] * p.radius[k]);
    }
    Stiffness {
        translational: kt,
        rotational: kr,
    }
}

/// The critical step and the particle that sets it (None when nothing moves).
pub fn critical(p: &ParticleSet, s: &Stiffness, rotation: bool) -> Option<(f64, usize)> {
    let mut best: Option<(f64, usize)> = None;
    for k in 0..p.len() {
        if p.inv_mass[k] == 0.0 {
            continue;
        }
        let mut dt = (1.0 / (p.inv_mass[k] * s.translational[k])).sqrt();
        if rotation && p.inv_inertia[k] > 0.0 {
            dt = dt.min((1.0 / (p.inv_inertia[k] * s.rotational[k])).sqrt());
        }
        if best.is_none_or(|(b, _)| dt < b) {
            best = Some((dt, k));
        }
    }
    best
}

/// Raises inertial masses so each particle's critical step is at least `target`.
pub fn scale_densities(p: &mut ParticleSet, s: &Stiffness, target: f64, rotation: bool) {
    for k in 0..p.len() {
        if p.inv_mass[k] == 0.0 {
            continue;
        }
        let m_need = s.translational[k] * target * target;
        p.inv_mass[k] = 1.0 / p.mass[k].max(m_need);
        if rotation {
            let i_need = s.rotational[k] * target * target;
            p.inv_inertia[k] = 1.0 / p.inertia[k].max(i_need);
        }
    }
}
