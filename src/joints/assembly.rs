//! The jointed specimen of a direct shear test, built by one of the study's three
//! methods (docs/model.md, "Joint methods"):
//! 1. bond removal: one bonded assembly, no bonds within a band along the joint trace,
//!    the band's particles nearly frictionless;
//! 2. smooth joint in one assembly: contacts whose centres straddle the trace when they
//!    form become smooth joints (and show the interlocking the study found past Dmin);
//! 3. shear box genesis: the two blocks generated in their own vessels whose joint side
//!    follows the profile, every contact between them a smooth joint along the lower
//!    block's profile segment.

use serde::{Deserialize, Serialize};

use super::{Datum, Profile};
use crate::genesis::{self, GenesisError, GenesisReport, GenesisSpec, bonding, polygon};
use crate::laws::smooth_joint::profile_height;
use crate::laws::{JointRule, SmoothJointProps};
use crate::material::RockMaterial;
use crate::rng::Rng;
use crate::state::{BallMaterial, Law, WallSet};
use crate::{Simulation, StepError};

pub const LOWER: u16 = 0;
pub const UPPER: u16 = 1;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum JointMethod {
    BondRemoval {
        /// Half-width of the unbonded band on either side of the trace, mm (the study:
        /// Dmax).
        band_width_mm: f64,
        /// Friction of the band's particles (the study: 0.005).
        joint_friction: f64,
    },
    SmoothJoint,
    Genesis,
}

impl JointMethod {
    pub fn name(&self) -> &'static str {
        match self {
            JointMethod::BondRemoval { .. } => "bond-removal",
            JointMethod::SmoothJoint => "smooth-joint",
            JointMethod::Genesis => "genesis",
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpecimenSpec {
    pub length_mm: f64,
    pub height_mm: f64,
    pub dmin_mm: f64,
    pub dmax_mm: f64,
    pub porosity: f64,
    pub material: RockMaterial,
    pub profile: Profile,
    pub method: JointMethod,
    pub smooth_joint: SmoothJointProps,
    /// Chord over which a smooth joint takes the profile's orientation (0: the segment
    /// under the contact; see `laws::smooth_joint::profile_orientation`).
    #[serde(default)]
    pub sj_orientation_window_mm: f64,
    pub isotropic_stress_pa: f64,
    pub seed: u64,
}

impl SpecimenSpec {
    /// The mean particle diameter of the uniform size distribution.
    pub fn mean_diameter_mm(&self) -> f64 {
        0.5 * (self.dmin_mm + self.dmax_mm)
    }
}

/// A jointed specimen, still in its genesis vessel(s).
#[derive(Clone, Serialize, Deserialize)]
pub struct Specimen {
    pub sim: Simulation,
    /// The joint trace in metres, x from 0 to the length, mean height at mid-height.
    pub trace: Vec<[f64; 2]>,
    pub genesis: Vec<GenesisReport>,
}

#[derive(Debug, thiserror::Error)]
pub enum SpecimenError {
    #[error("{0}")]
    Genesis(#[from] GenesisError),
    #[error("{0}")]
    Step(#[from] StepError),
    #[error("profile: {0}")]
    Profile(#[from] super::ProfileError),
    #[error("{field} = {value} is invalid: {why}")]
    Invalid {
        field: &'static str,
        value: String,
        why: String,
    },
}

fn invalid(field: &'static str, value: impl ToString, why: &str) -> SpecimenError {
    SpecimenError::Invalid {
        field,
        value: value.to_string(),
        why: why.to_string(),
    }
}

/// The profile as a trace in metres over [0, length]: mean height at mid-height,
/// cropped (interpolated) to the specimen.
pub fn trace(
    profile: &Profile,
    length_mm: f64,
    height_mm: f64,
) -> Result<Vec<[f64; 2]>, SpecimenError> {
    profile.validate_span(length_mm)?;
    let p = profile.normalised(Datum::MinZero);
    let mut pts: Vec<[f64; 2]> = vec![[0.0, p.height_at(0.0)]];
    pts.extend(
        p.points
            .iter()
            .filter(|q| q.0 > 0.0 && q.0 < length_mm)
            .map(|q| [q.0, q.1]),
    );
    pts.push([length_mm, p.height_at(length_mm)]);
    // Mean height over the specimen (trapezoids) at mid-height.
    let mean = pts
        .windows(2)
        .map(|w| 0.5 * (w[0][1] + w[1][1]) * (w[1][0] - w[0][0]))
        .sum::<f64>()
        / length_mm;
    let amplitude = pts.iter().map(|q| q[1]).fold(0.0, f64::max);
    if amplitude > 0.6 * height_mm {
        return Err(invalid(
            "profile",
            &profile.name,
            &format!(
                "its height range {amplitude:.2} mm leaves too little rock in a {height_mm} mm specimen"
            ),
        ));
    }
    Ok(pts
        .iter()
        .map(|q| [q[0] * 1e-3, (q[1] - mean + 0.5 * height_mm) * 1e-3])
        .collect())
}

pub fn build(spec: &SpecimenSpec) -> Result<Specimen, SpecimenError> {
    for (f, v) in [("length_mm", spec.length_mm), ("height_mm", spec.height_mm)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(invalid(f, v, "must be a positive length in mm"));
        }
    }
    if spec.height_mm < 10.0 * spec.dmax_mm {
        return Err(invalid(
            "dmax_mm",
            spec.dmax_mm,
            "the specimen must be at least ten particles high",
        ));
    }
    let tr = trace(&spec.profile, spec.length_mm, spec.height_mm)?;
    match &spec.method {
        JointMethod::Genesis => shear_box_genesis(spec, tr),
        JointMethod::SmoothJoint | JointMethod::BondRemoval { .. } => one_assembly(spec, tr),
    }
}

fn genesis_spec(
    spec: &SpecimenSpec,
    walls: Vec<Vec<[f64; 2]>>,
    seed: u64,
    group: u16,
    bonds: bool,
) -> GenesisSpec {
    let mut g = GenesisSpec::new(
        walls,
        spec.dmin_mm * 1e-3,
        spec.dmax_mm * 1e-3,
        spec.material.clone(),
        seed,
    );
    g.porosity = spec.porosity;
    g.isotropic_stress_pa = spec.isotropic_stress_pa;
    g.group = group;
    g.install_bonds = bonds;
    g
}

/// Method 3: two vessels sharing the profile as their joint side (one wall each, listed
/// in opposite directions so each pushes its own block), generated apart and merged.
fn shear_box_genesis(spec: &SpecimenSpec, tr: Vec<[f64; 2]>) -> Result<Specimen, SpecimenError> {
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
    let (lower, rl) = genesis::generate(&genesis_spec(spec, lower_walls, spec.seed, LOWER, true))?;
    let (upper, ru) = genesis::generate(&genesis_spec(
        spec,
        upper_walls,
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
    let c0 = cs.contacts.len() as u32;
    for c in &upper.contacts.contacts {
        let mut c = *c;
        c.i += offset;
        c.j += offset;
        match c.law {
            Law::SmoothJoint => c.slot += sj0,
            Law::ContactBond => c.slot += cb0,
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
    for e in cs.smooth_joints.iter_mut() {
        let c = &cs.contacts[e.contact as usize];
        e.key = c.key();
    }
    for e in cs.contact_bonds.iter_mut() {
        let c = &cs.contacts[e.contact as usize];
        e.key = c.key();
    }
    // Material indices of the upper block's contacts follow from the merged table at the
    // next rebuild, which also rebuilds the pair-property table.
    lower.walls = WallSet::default();
    lower.wall_contacts.clear();
    lower.steps += upper.steps;
    lower.invalidate();
    lower
}

/// Methods 1 and 2: one bonded assembly in a rectangular vessel, the joint made in it.
fn one_assembly(spec: &SpecimenSpec, tr: Vec<[f64; 2]>) -> Result<Specimen, SpecimenError> {
    let (l, h) = (spec.length_mm * 1e-3, spec.height_mm * 1e-3);
    let poly = polygon::rectangle(0.0, 0.0, l, h);
    let walls = (0..4).map(|k| vec![poly[k], poly[(k + 1) % 4]]).collect();
    let (mut sim, report) = genesis::generate(&genesis_spec(spec, walls, spec.seed, LOWER, false))?;
    // Blocks by the side of the trace each centre lies on.
    for k in 0..sim.particles.len() {
        let p = sim.particles.pos[k];
        sim.particles.group[k] = if p[1] >= profile_height(&tr, p[0]) {
            UPPER
        } else {
            LOWER
        };
    }
    let mut rng = Rng::stream(spec.seed, "bonds");
    match &spec.method {
        JointMethod::BondRemoval {
            band_width_mm,
            joint_friction,
        } => {
            if !(band_width_mm.is_finite() && *band_width_mm >= 0.0) {
                return Err(invalid("band_width_mm", band_width_mm, "must be ≥ 0 mm"));
            }
            if !(joint_friction.is_finite() && *joint_friction >= 0.0) {
                return Err(invalid("joint_friction", joint_friction, "must be ≥ 0"));
            }
            let band = band_width_mm * 1e-3;
            let near = |p: [f64; 2]| distance_to_trace(&tr, p) < band;
            let pos = sim.particles.pos.clone();
            let radius = sim.particles.radius.clone();
            bonding::install_where(&mut sim, &spec.material, &mut rng, |i, j| {
                let (pi, pj) = (pos[i], pos[j]);
                let d = ((pj[0] - pi[0]).powi(2) + (pj[1] - pi[1]).powi(2))
                    .sqrt()
                    .max(1e-300);
                let t = radius[i] / (radius[i] + radius[j]) * d;
                let c = [
                    pi[0] + (pj[0] - pi[0]) / d * t,
                    pi[1] + (pj[1] - pi[1]) / d * t,
                ];
                !near(c)
            })?;
            let base = sim.particles.materials[0];
            let slick = sim.particles.add_material(BallMaterial {
                friction: *joint_friction,
                ..base
            });
            for k in 0..sim.particles.len() {
                if near(sim.particles.pos[k]) {
                    sim.particles.material[k] = slick;
                }
            }
        }
        JointMethod::SmoothJoint => {
            let tr2 = tr.clone();
            let pos = sim.particles.pos.clone();
            let straddles = move |i: usize, j: usize| {
                let si = pos[i][1] >= profile_height(&tr2, pos[i][0]);
                let sj = pos[j][1] >= profile_height(&tr2, pos[j][0]);
                si == sj
            };
            bonding::install_where(&mut sim, &spec.material, &mut rng, straddles)?;
            sim.config.joints = vec![spec.smooth_joint];
            sim.config.joint_rules = vec![JointRule::Trace {
                profile: tr.clone(),
                joint: 0,
                window: spec.sj_orientation_window_mm * 1e-3,
            }];
            // Contacts that already straddle the trace reopen, so the rule makes them
            // smooth joints at the next step, exactly as new contacts will be judged.
            let p = &sim.particles;
            let side: Vec<bool> = p
                .pos
                .iter()
                .map(|q| q[1] >= profile_height(&tr, q[0]))
                .collect();
            let cs = sim.contacts_mut();
            for c in cs.contacts.iter_mut() {
                if c.law == Law::Linear && side[c.i as usize] != side[c.j as usize] {
                    c.law = Law::Open;
                    c.fs = 0.0;
                }
            }
        }
        // Shear box genesis builds two assemblies; `build` sends it elsewhere.
        JointMethod::Genesis => {}
    }
    sim.invalidate();
    Ok(Specimen {
        sim,
        trace: tr,
        genesis: vec![report],
    })
}

pub fn distance_to_trace(tr: &[[f64; 2]], p: [f64; 2]) -> f64 {
    tr.windows(2)
        .map(|w| crate::step::neighbours::point_segment_dist2(p, w[0], w[1]))
        .fold(f64::INFINITY, f64::min)
        .sqrt()
}
