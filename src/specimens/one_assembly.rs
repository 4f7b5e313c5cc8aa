//! Methods 1 and 2, bond removal and the smooth joint in one assembly (docs/model.md,
//! "Joint methods").

use super::{
    JointMethod, LOWER, Specimen, SpecimenError, SpecimenSpec, UPPER, genesis_spec, invalid,
};
use crate::genesis::{self, bonding, polygon};
use crate::laws::JointRule;
use crate::laws::smooth_joint::profile_height;
use crate::rng::Rng;
use crate::state::{BallMaterial, Law};

/// Methods 1 and 2: one bonded assembly in a rectangular vessel, the joint made in it.
pub(super) fn build(spec: &SpecimenSpec, tr: Vec<[f64; 2]>) -> Result<Specimen, SpecimenError> {
    let (l, h) = (spec.length_mm * 1e-3, spec.height_mm * 1e-3);
    let poly = polygon::rectangle(0.0, 0.0, l, h);
    let walls = (0..4).map(|k| vec![poly[k], poly[(k + 1) % 4]]).collect();
    let (mut sim, report) =
        genesis::generate(&genesis_spec(spec, walls, &tr, spec.seed, LOWER, false))?;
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
                let ordinary = matches!(c.law, Law::Linear | Law::Rolling);
                if ordinary && side[c.i as usize] != side[c.j as usize] {
                    if c.law == Law::Rolling {
                        cs.rolling[c.slot as usize].alive = false;
                    }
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
        genesis_seconds: 0.0,
    })
}

pub fn distance_to_trace(tr: &[[f64; 2]], p: [f64; 2]) -> f64 {
    crate::polyline::distance(tr, p)
}
