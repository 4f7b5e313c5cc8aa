//! Method 3, shear box genesis: the study's own (docs/model.md, "Joint methods").

use super::{LOWER, Specimen, SpecimenError, SpecimenSpec, UPPER, genesis_spec};
use crate::Simulation;
use crate::genesis;
use crate::laws::JointRule;
use crate::state::{Law, WallSet};

/// Method 3: two vessels sharing the profile as their joint side (one wall each, listed
/// in opposite directions so each pushes its own block), generated apart and merged.
pub(super) fn build(spec: &SpecimenSpec, tr: Vec<[f64; 2]>) -> Result<Specimen, SpecimenError> {
    let (l, h) = (spec.length_mm * 1e-3, spec.height_mm * 1e-3);
    let (first, last) = (tr[0], *tr.last().unwrap());
    let mut reversed = tr.clone();
    reversed.reverse();
    let lower_walls = vec![
        vec![[0.0, 0.0], [l, 0.0]],
        vec![[l, 0.0], last],
        reversed,
        vec![first, [0.0, 0.0]],
    ];
    let upper_walls = vec![
        tr.clone(),
        vec![last, [l, h]],
        vec![[l, h], [0.0, h]],
        vec![[0.0, h], first],
    ];
    let (lower, rl) = genesis::generate(&genesis_spec(
        spec,
        lower_walls,
        &tr,
        spec.seed,
        LOWER,
        true,
    ))?;
    let (upper, ru) = genesis::generate(&genesis_spec(
        spec,
        upper_walls,
        &tr,
        spec.seed.wrapping_add(0x5eed),
        UPPER,
        true,
    ))?;
    let mut sim = merge(lower, upper);
    sim.config.joints = vec![spec.smooth_joint];
    sim.config.joint_rules = vec![JointRule::BlockInterface {
        upper: UPPER,
        lower: LOWER,
        profile: tr.clone(),
        joint: 0,
        window: spec.sj_orientation_window_mm * 1e-3,
    }];
    Ok(Specimen {
        sim,
        trace: tr,
        genesis: vec![rl, ru],
        genesis_seconds: 0.0,
    })
}

/// Puts the upper block's particles, bonds and contacts after the lower block's.
fn merge(mut lower: Simulation, upper: Simulation) -> Simulation {
    let offset = lower.particles.append(&upper.particles) as u32;
    for b in &upper.bonds.bonds {
        let mut b = *b;
        b.i += offset;
        b.j += offset;
        lower.bonds.bonds.push(b);
    }
    let cs = &mut lower.contacts;
    let (sj0, cb0) = (cs.smooth_joints.len() as u32, cs.contact_bonds.len() as u32);
    let rr0 = cs.rolling.len() as u32;
    let c0 = cs.contacts.len() as u32;
    for c in &upper.contacts.contacts {
        let mut c = *c;
        c.i += offset;
        c.j += offset;
        match c.law {
            Law::SmoothJoint => c.slot += sj0,
            Law::ContactBond => c.slot += cb0,
            Law::Rolling => c.slot += rr0,
            Law::Open | Law::Linear => {}
        }
        cs.contacts.push(c);
    }
    for e in &upper.contacts.smooth_joints {
        let mut e = *e;
        e.contact += c0;
        cs.smooth_joints.push(e);
    }
    for e in &upper.contacts.contact_bonds {
        let mut e = *e;
        e.contact += c0;
        cs.contact_bonds.push(e);
    }
    for e in &upper.contacts.rolling {
        let mut e = *e;
        e.contact += c0;
        cs.rolling.push(e);
    }
    for e in cs.smooth_joints.iter_mut() {
        let c = &cs.contacts[e.contact as usize];
        e.key = c.key();
    }
    for e in cs.contact_bonds.iter_mut() {
        let c = &cs.contacts[e.contact as usize];
        e.key = c.key();
    }
    for e in cs.rolling.iter_mut() {
        let c = &cs.contacts[e.contact as usize];
        e.key = c.key();
    }
    // The next rebuild lays the merged table out in contact order again.
    cs.rolling_sorted = 0;
    // Material indices of the upper block's contacts follow from the merged table at the
    // next rebuild, which also rebuilds the pair-property table.
    lower.walls = WallSet::default();
    lower.wall_contacts.clear();
    lower.steps += upper.steps;
    lower.invalidate();
    lower
}
