//! Bond installation (Potyondy & Cundall 2004, §3.1 step 5): a bond at every pair whose
//! gap is below 10⁻⁶ of the pair's mean radius, strengths drawn per bond from the
//! material's normal distributions truncated at zero.

use crate::laws::parallel_bond::stiffness_per_area;
use crate::material::{BondModel, RockMaterial};
use crate::rng::Rng;
use crate::state::contacts::{ContactBondState, SideEntry};
use crate::state::{Contact, Law, ParallelBond, THICKNESS_M};
use crate::{Simulation, StepError};

/// Relative gap below which two disks are bonded.
pub const BOND_GAP: f64 = 1e-6;

/// Pairs of particle indices (i < j) whose gap is below 10⁻⁶ × their mean radius, in
/// contact-list order; `keep` filters them (bond removal leaves a band unbonded).
pub fn bondable_pairs(
    sim: &mut Simulation,
    keep: impl Fn(usize, usize) -> bool,
) -> Result<Vec<(u32, u32)>, StepError> {
    sim.rebuild()?;
    let p = &sim.particles;
    Ok(sim
        .contacts
        .contacts
        .iter()
        .filter(|c| {
            let (i, j) = (c.i as usize, c.j as usize);
            let d =
                ((p.pos[j][0] - p.pos[i][0]).powi(2) + (p.pos[j][1] - p.pos[i][1]).powi(2)).sqrt();
            let mean_r = 0.5 * (p.radius[i] + p.radius[j]);
            d - p.radius[i] - p.radius[j] < BOND_GAP * mean_r && keep(i, j)
        })
        .map(|c| (c.i, c.j))
        .collect())
}

/// Installs the material's bonds everywhere they may go. Returns (parallel, contact)
/// bond counts.
pub fn install(
    sim: &mut Simulation,
    material: &RockMaterial,
    rng: &mut Rng,
) -> Result<(usize, usize), StepError> {
    install_where(sim, material, rng, |_, _| true)
}

pub fn install_where(
    sim: &mut Simulation,
    material: &RockMaterial,
    rng: &mut Rng,
    keep: impl Fn(usize, usize) -> bool,
) -> Result<(usize, usize), StepError> {
    let pairs = bondable_pairs(sim, keep)?;
    match &material.bond {
        BondModel::None => Ok((0, 0)),
        BondModel::Parallel {
            modulus_gpa,
            kn_over_ks,
            tensile_strength_mpa,
            shear_strength_mpa,
            radius_multiplier,
        } => {
            let p = &sim.particles;
            let mut bonds = Vec::with_capacity(pairs.len());
            for &(i, j) in &pairs {
                let (ri, rj) = (p.radius[i as usize], p.radius[j as usize]);
                let (kn, ks) = stiffness_per_area(modulus_gpa * 1e9, *kn_over_ks, ri, rj);
                bonds.push(ParallelBond {
                    i,
                    j,
                    kn,
                    ks,
                    radius: radius_multiplier * ri.min(rj),
                    tensile_strength: 1e6
                        * rng.normal_truncated_at_zero(
                            tensile_strength_mpa.mean,
                            tensile_strength_mpa.sd,
                        ),
                    shear_strength: 1e6
                        * rng.normal_truncated_at_zero(
                            shear_strength_mpa.mean,
                            shear_strength_mpa.sd,
                        ),
                    fn_: 0.0,
                    fs: 0.0,
                    moment: 0.0,
                    broken: false,
                });
            }
            let n = bonds.len();
            let set = sim.bonds_mut();
            set.bonds.extend(bonds);
            set.sort();
            Ok((n, 0))
        }
        BondModel::Contact {
            tensile_strength_mpa,
            shear_strength_mpa,
        } => {
            let wanted: std::collections::BTreeSet<u64> = pairs
                .iter()
                .map(|&(i, j)| crate::state::pair_key(i, j))
                .collect();
            let radius: Vec<f64> = sim.particles.radius.clone();
            let cs = sim.contacts_mut();
            let mut n = 0;
            for idx in 0..cs.contacts.len() {
                let c = cs.contacts[idx];
                if !wanted.contains(&c.key())
                    || c.law == Law::ContactBond
                    || c.law == Law::SmoothJoint
                {
                    continue;
                }
                let width = 2.0 * radius[c.i as usize].min(radius[c.j as usize]) * THICKNESS_M;
                let state = ContactBondState {
                    fs: c.fs,
                    tensile_strength_n: width
                        * 1e6
                        * rng.normal_truncated_at_zero(
                            tensile_strength_mpa.mean,
                            tensile_strength_mpa.sd,
                        ),
                    shear_strength_n: width
                        * 1e6
                        * rng.normal_truncated_at_zero(
                            shear_strength_mpa.mean,
                            shear_strength_mpa.sd,
                        ),
                };
                cs.contact_bonds.push(SideEntry {
                    key: c.key(),
                    contact: idx as u32,
                    alive: true,
                    state,
                });
                let slot = (cs.contact_bonds.len() - 1) as u32;
                let ct = &mut cs.contacts[idx];
                if ct.law == Law::Rolling {
                    cs.rolling[ct.slot as usize].alive = false;
                }
                ct.law = Law::ContactBond;
                ct.slot = slot;
                n += 1;
            }
            Ok((0, n))
        }
    }
}

/// Deletes particles (and every contact, bond and wall contact that referred to them).
pub fn remove_particles(sim: &mut Simulation, remove: impl Fn(usize) -> bool) {
    let map = sim.particles.retain(|k| !remove(k));
    let alive = |k: u32| map[k as usize] != u32::MAX;
    sim.bonds.bonds.retain(|b| alive(b.i) && alive(b.j));
    for b in &mut sim.bonds.bonds {
        b.i = map[b.i as usize];
        b.j = map[b.j as usize];
    }
    let cs = &mut sim.contacts;
    cs.contacts.retain(|c| alive(c.i) && alive(c.j));
    for c in &mut cs.contacts {
        c.i = map[c.i as usize];
        c.j = map[c.j as usize];
    }
    // Relink the side tables to the surviving contacts (keys changed with the indices).
    let mut sj = Vec::new();
    let mut cb = Vec::new();
    let mut rr = Vec::new();
    for (idx, c) in cs.contacts.iter_mut().enumerate() {
        match c.law {
            Law::SmoothJoint => moved(&cs.smooth_joints, &mut sj, c, idx),
            Law::ContactBond => moved(&cs.contact_bonds, &mut cb, c, idx),
            Law::Rolling => moved(&cs.rolling, &mut rr, c, idx),
            Law::Open | Law::Linear => {}
        }
    }
    cs.smooth_joints = sj;
    cs.contact_bonds = cb;
    cs.rolling = rr;
    // Moved in contact order.
    cs.rolling_sorted = cs.rolling.len() as u32;
    sim.wall_contacts.retain(|w| alive(w.ball));
    for w in &mut sim.wall_contacts {
        w.ball = map[w.ball as usize];
    }
    sim.invalidate();
}

/// Moves contact `c`'s side-table entry to the new table `new`, re-keyed as contact `idx`.
fn moved<S: Copy>(old: &[SideEntry<S>], new: &mut Vec<SideEntry<S>>, c: &mut Contact, idx: usize) {
    let mut e = old[c.slot as usize];
    e.key = c.key();
    e.contact = idx as u32;
    new.push(e);
    c.slot = (new.len() - 1) as u32;
}
