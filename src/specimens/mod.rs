//! The jointed specimen of a direct shear test, built by one of the study's three
//! methods (docs/model.md, "Joint methods"), each in its own file:
//! 1. bond removal (`one_assembly`): one bonded assembly, no bonds within a band along
//!    the joint trace, the band's particles nearly frictionless;
//! 2. smooth joint in one assembly (`one_assembly`): contacts whose centres straddle the
//!    trace when they form become smooth joints (and show the interlocking the study
//!    found past Dmin);
//! 3. shear box genesis (`shear_box_genesis`): the two blocks generated in their own
//!    vessels whose joint side follows the profile, every contact between them a smooth
//!    joint along the lower block's profile segment.

mod one_assembly;
mod shear_box_genesis;

use serde::{Deserialize, Serialize};

pub use one_assembly::distance_to_trace;

use crate::genesis::{GenesisError, GenesisReport, GenesisSpec};
use crate::joints::{Datum, Profile, ProfileError};
use crate::laws::SmoothJointProps;
use crate::material::RockMaterial;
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
    /// The method without its parameters.
    pub fn method(&self) -> Method {
        match self {
            JointMethod::BondRemoval { .. } => Method::BondRemoval,
            JointMethod::SmoothJoint => Method::SmoothJoint,
            JointMethod::Genesis => Method::Genesis,
        }
    }

    pub fn name(&self) -> &'static str {
        self.method().name()
    }
}

/// How the joint is made (the study's three methods).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// One bonded assembly; the bonds in a band along the profile removed.
    BondRemoval,
    /// One bonded assembly; the contacts across the profile made smooth joints.
    SmoothJoint,
    /// Two blocks generated apart, each on its own side of the profile (shear box genesis).
    Genesis,
}

impl Method {
    pub const ALL: [Method; 3] = [Method::BondRemoval, Method::SmoothJoint, Method::Genesis];

    pub fn name(self) -> &'static str {
        match self {
            Method::BondRemoval => "bond-removal",
            Method::SmoothJoint => "smooth-joint",
            Method::Genesis => "genesis",
        }
    }

    pub fn parse(s: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == s)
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
    /// Graded resolution: fine disks [dmin, dmax] in a band along the joint, coarser ones
    /// beyond (none: uniform).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grading: Option<Grading>,
}

/// Graded resolution of a specimen (docs/model.md, "Graded resolution").
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grading {
    /// Half-thickness of the fine band from the joint trace (mm).
    pub fine_band_mm: f64,
    /// Width over which the diameters grade from fine to coarse (mm).
    pub grading_mm: f64,
    /// The far field's diameters over the fine ones.
    pub far_field_scale: f64,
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
    /// Wall time of the genesis on the machine that built it (s): what the specimen cost,
    /// for the speed–accuracy frontier. Not part of the state, which is a pure function
    /// of the spec (a stored specimen keeps it beside, `study::specimens`).
    #[serde(skip)]
    pub genesis_seconds: f64,
}

#[derive(Debug, thiserror::Error)]
pub enum SpecimenError {
    #[error("{0}")]
    Genesis(#[from] GenesisError),
    #[error("{0}")]
    Step(#[from] StepError),
    #[error("profile: {0}")]
    Profile(#[from] ProfileError),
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
        value: crate::labs::limits::tidy(value.to_string()),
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
    let started = std::time::Instant::now();
    let mut specimen = match &spec.method {
        JointMethod::Genesis => shear_box_genesis::build(spec, tr),
        JointMethod::SmoothJoint | JointMethod::BondRemoval { .. } => one_assembly::build(spec, tr),
    }?;
    specimen.genesis_seconds = started.elapsed().as_secs_f64();
    Ok(specimen)
}

/// The genesis of one block (or of the one assembly) in `walls`.
/// `trace` (m) is what a graded specimen's fine band follows.
fn genesis_spec(
    spec: &SpecimenSpec,
    walls: Vec<Vec<[f64; 2]>>,
    trace: &[[f64; 2]],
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
    g.size_field = spec.grading.map(|gr| crate::genesis::grading::SizeField {
        trace: trace.to_vec(),
        fine_half_width_m: gr.fine_band_mm * 1e-3,
        transition_m: gr.grading_mm * 1e-3,
        coarse_factor: gr.far_field_scale,
    });
    g
}
