//! The scene's vocabulary and its numbers' ranges, once: the typed choices (joint method,
//! normal loading) and, for every numeric field a user sets, its path in the TOML file,
//! what it is called, and the range `Scene::resolve` enforces. The workbench's form and the
//! command line's messages are built from this table, so they cannot disagree with the file.

use serde::{Deserialize, Serialize};

use crate::labs::limits::{self, number};

pub use crate::specimens::Method;

/// The normal boundary condition of the shear test.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Loading {
    /// Constant normal load.
    #[default]
    Cnl,
    /// Constant normal stiffness (`test.cns_stiffness_mpa_per_mm`).
    Cns,
}

impl Loading {
    pub const ALL: [Loading; 2] = [Loading::Cnl, Loading::Cns];

    pub fn name(self) -> &'static str {
        match self {
            Loading::Cnl => "cnl",
            Loading::Cns => "cns",
        }
    }

    /// As captions print it: `CNL`.
    pub fn label(self) -> &'static str {
        match self {
            Loading::Cnl => "CNL",
            Loading::Cns => "CNS",
        }
    }

    pub fn parse(s: &str) -> Option<Loading> {
        Loading::ALL.into_iter().find(|m| m.name() == s)
    }
}

pub use crate::labs::limits::NumberField;

/// Every numeric field of a scene, in file order.
pub const NUMBERS: &[NumberField] = &[
    number("specimen.length_mm", "length", limits::SPECIMEN_LENGTH_MM),
    number("specimen.height_mm", "height", limits::SPECIMEN_HEIGHT_MM),
    number("specimen.dmin_mm", "Dmin", limits::DMIN_MM),
    number("specimen.dmax_mm", "Dmax", limits::DMAX_MM),
    number("specimen.porosity", "porosity", limits::POROSITY),
    number(
        "specimen.isotropic_stress_mpa",
        "genesis isotropic stress",
        limits::ISOTROPIC_STRESS_MPA,
    ),
    number(
        "joint.band_width_mm",
        "unbonded band half-width",
        limits::BAND_WIDTH_MM,
    ),
    number("joint.joint_friction", "band friction", limits::FRICTION),
    number(
        "joint.sj_normal_stiffness_mpa_per_mm",
        "smooth-joint normal stiffness",
        limits::SJ_STIFFNESS_MPA_PER_MM,
    ),
    number(
        "joint.sj_shear_stiffness_mpa_per_mm",
        "smooth-joint shear stiffness",
        limits::SJ_STIFFNESS_MPA_PER_MM,
    ),
    number(
        "joint.sj_friction",
        "smooth-joint friction",
        limits::FRICTION,
    ),
    number(
        "joint.sj_orientation_mm",
        "smooth-joint orientation chord",
        limits::SJ_ORIENTATION_MM,
    ),
    number(
        "specimen.far_field_scale",
        "far field's particle scale",
        limits::FAR_FIELD_SCALE,
    ),
    number(
        "specimen.fine_band_mm",
        "fine band half-thickness",
        limits::FINE_BAND_MM,
    ),
    number(
        "specimen.grading_mm",
        "fine-to-coarse grading width",
        limits::GRADING_MM,
    ),
    number(
        "test.normal_stress_mpa",
        "normal stress",
        limits::NORMAL_STRESS_MPA,
    ),
    number(
        "test.cns_stiffness_mpa_per_mm",
        "CNS stiffness",
        limits::CNS_STIFFNESS_MPA_PER_MM,
    ),
    number(
        "test.shear_velocity_m_s",
        "shear velocity",
        limits::SHEAR_VELOCITY_M_S,
    ),
    number(
        "test.max_shear_mm",
        "max shear displacement",
        limits::MAX_SHEAR_MM,
    ),
    number(
        "test.record_every_mm",
        "record interval",
        limits::RECORD_EVERY_MM,
    ),
    number("test.box_gap_mm", "box gap", limits::BOX_GAP_MM),
    number("test.damping", "local damping", limits::DAMPING),
    number(
        "test.damping_frame_average_mm",
        "damping frame's averaging shear",
        limits::DAMPING_FRAME_AVERAGE_MM,
    ),
    number(
        "test.consolidation_max_steps",
        "consolidation step budget",
        limits::CONSOLIDATION_MAX_STEPS,
    ),
    number(
        "test.consolidation_tolerance",
        "consolidation tolerance on σn",
        limits::CONSOLIDATION_TOLERANCE,
    ),
    number(
        "test.servo_integral_steps",
        "platen servo's integral time",
        limits::SERVO_INTEGRAL_STEPS,
    ),
    number(
        "test.density_scale",
        "density scaling factor",
        limits::DENSITY_SCALE,
    ),
    number("test.timestep_s", "time step", limits::TIMESTEP_S),
    number(
        "test.timestep_safety",
        "time-step safety",
        limits::TIMESTEP_SAFETY,
    ),
    number(
        "output.frame_every_mm",
        "frame interval",
        limits::FRAME_EVERY_MM,
    ),
    number(
        "output.vtk_every_mm",
        "VTK interval",
        limits::FRAME_EVERY_MM,
    ),
    number(
        "output.checkpoint_every_mm",
        "checkpoint interval",
        limits::CHECKPOINT_EVERY_MM,
    ),
    number("output.frame_width_px", "frame width", limits::FRAME_PX),
    number("output.frame_height_px", "frame height", limits::FRAME_PX),
];

/// The numeric field at `path`.
pub fn number_field(path: &str) -> Option<&'static NumberField> {
    NUMBERS.iter().find(|f| f.path == path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_match_serde() {
        for m in Method::ALL {
            assert_eq!(Method::parse(m.name()), Some(m));
            let toml = toml::to_string(&std::collections::BTreeMap::from([("m", m)])).unwrap();
            assert_eq!(toml.trim(), format!("m = \"{}\"", m.name()));
        }
        for l in Loading::ALL {
            assert_eq!(Loading::parse(l.name()), Some(l));
        }
    }

    #[test]
    fn every_path_is_unique() {
        for (i, f) in NUMBERS.iter().enumerate() {
            assert!(
                NUMBERS[i + 1..].iter().all(|g| g.path != f.path),
                "{}",
                f.path
            );
        }
    }
}
