//! Critical time step of explicit central differences: Δt_crit = min over particles of
//! √(m/k_t) and √(I/k_r), the stiffnesses summed over every pair a particle may touch
//! (PFC's estimate, conservative by about a factor of two against 2/ω_max).

use super::pair_index::PairIndex;
use crate::state::{BondSet, Contact, ContactSet, ParallelBond, ParticleSet, WallContact, WallSet};

pub struct Stiffness {
    pub translational: Vec<f64>,
    pub rotational: Vec<f64>,
}

/// `joints`: smooth-joint properties any contact may take (a joint rule can turn any
/// new contact into one), counted where stiffer than the pair's own springs.
///
/// Each particle gathers its own sums through the pair indices (`PairIndex`), in parallel
/// chunks, in the order a pass over the lists would add them: its contacts in list order
/// (those where it is `j` come first, since a list sorted by (i, j) puts every (i, q) with
/// i < q before the (q, j)), then its bonds likewise, then its wall contacts. So the sums,
/// and the time step, have the same bits as that sequential pass's, at any thread count.
/// The pass ran at every neighbour rebuild on one thread, the rebuild 13% of a jiggling
/// dense packing's two-thread step (a rebuild every 20 steps; the README's "Speed").
#[allow(clippy::too_many_arguments)]
pub fn stiffness_sums(
    p: &ParticleSet,
    cs: &ContactSet,
    bs: &BondSet,
    wcs: &[WallContact],
    walls: &WallSet,
    joints: &[crate::laws::SmoothJointProps],
    contact_index: &PairIndex,
    bond_index: &PairIndex,
) -> Stiffness {
    let n = p.len();
    let mut kt = vec![0.0; n];
    let mut kr = vec![0.0; n];
    let chunk = super::parallel::chunk();
    let radius = &p.radius;
    // A contact's translational stiffness is the same for both its disks; the rotational
    // terms take each disk's own radius `r`.
    let add_contact = |c: &Contact, r: f64, t: &mut f64, rot: &mut f64| {
        let (i, j) = (c.i as usize, c.j as usize);
        let pp = cs.props(c);
        let mut k = pp.kn.max(pp.ks);
        for sj in joints {
            let a = sj.area(radius[i], radius[j]);
            k = k.max(sj.kn_per_area.max(sj.ks_per_area) * a);
        }
        *t += k;
        *rot += pp.ks * r * r;
        if pp.rolling_friction > 0.0 {
            // The rolling spring on each disk's rotation (`laws::rolling`).
            *rot += crate::laws::rolling::stiffness(pp.ks, radius[i], radius[j]);
        }
    };
    let add_bond = |b: &ParallelBond, r: f64, t: &mut f64, rot: &mut f64| {
        if b.broken {
            return;
        }
        let ka = b.kn.max(b.ks) * b.area();
        let krot = b.kn * b.second_moment();
        *t += ka;
        *rot += krot + b.ks * b.area() * r * r;
    };
    let work = |(ci, (kt, kr)): (usize, (&mut [f64], &mut [f64]))| {
        let base = ci * chunk;
        let len = kt.len();
        let contacts = contact_index.chunk(base, len);
        let bonds = bond_index.chunk(base, len);
        for k in 0..len {
            let r = radius[base + k];
            let (mut t, mut rot) = (0.0, 0.0);
            for &c in contacts.as_j(k) {
                add_contact(&cs.contacts[c as usize], r, &mut t, &mut rot);
            }
            for c in &cs.contacts[contacts.as_i(k)] {
                add_contact(c, r, &mut t, &mut rot);
            }
            for &b in bonds.as_j(k) {
                add_bond(&bs.bonds[b as usize], r, &mut t, &mut rot);
            }
            for b in &bs.bonds[bonds.as_i(k)] {
                add_bond(b, r, &mut t, &mut rot);
            }
            kt[k] = t;
            kr[k] = rot;
        }
    };
    super::parallel::map_pair_chunks(&mut kt, &mut kr, work);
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
    super::parallel::map_pair_chunks(&mut kt, &mut kr, |(ci, (kt, kr))| {
        for (k, (t, rot)) in kt.iter_mut().zip(kr.iter_mut()).enumerate() {
            let q = ci * chunk + k;
            let m = &p.materials[p.material[q] as usize];
            *t = t.max(m.kn.max(m.ks));
            *rot = rot.max(m.ks * radius[q] * radius[q]);
        }
    });
    Stiffness {
        translational: kt,
        rotational: kr,
    }
}

/// The critical step and the particle that sets it (None when nothing moves): the first
/// particle with the smallest step, as a pass in particle order finds it, whatever the
/// chunks (each chunk's first smallest, then the chunks in order, strictly smaller wins).
pub fn critical(p: &ParticleSet, s: &Stiffness, rotation: bool) -> Option<(f64, usize)> {
    let chunk = super::parallel::chunk();
    let n = p.len();
    let first_smallest = |c: usize| {
        let mut best: Option<(f64, usize)> = None;
        for k in c * chunk..((c + 1) * chunk).min(n) {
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
    };
    super::parallel::map_chunks(n, n.div_ceil(chunk), first_smallest)
        .into_iter()
        .flatten()
        .fold(None, |best, (dt, k)| {
            if best.is_none_or(|(b, _)| dt < b) {
                Some((dt, k))
            } else {
                best
            }
        })
}

/// Raises inertial masses so each particle's critical step is at least `target`.
pub fn scale_densities(p: &mut ParticleSet, s: &Stiffness, target: f64, rotation: bool) {
    let chunk = super::parallel::chunk();
    let (mass, inertia) = (&p.mass, &p.inertia);
    super::parallel::map_pair_chunks(&mut p.inv_mass, &mut p.inv_inertia, |(ci, (im, ii))| {
        for (k, (inv_mass, inv_inertia)) in im.iter_mut().zip(ii.iter_mut()).enumerate() {
            let q = ci * chunk + k;
            if *inv_mass == 0.0 {
                continue;
            }
            let m_need = s.translational[q] * target * target;
            *inv_mass = 1.0 / mass[q].max(m_need);
            if rotation {
                let i_need = s.rotational[q] * target * target;
                *inv_inertia = 1.0 / inertia[q].max(i_need);
            }
        }
    });
}
