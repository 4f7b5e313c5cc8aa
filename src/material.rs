//! A rock as the bonded-particle model sees it: ball and bond micro-properties (the
//! study's Table 1), plain serde data so presets live in `assets/materials/*.toml`.

use serde::{Deserialize, Serialize};

use crate::state::BallMaterial;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RockMaterial {
    pub name: String,
    pub density_kg_m3: f64,
    /// Ball contact modulus E_c (ball normal stiffness k_n = 2 t E_c).
    pub ball_modulus_gpa: f64,
    pub ball_kn_over_ks: f64,
    pub ball_friction: f64,
    /// Rolling friction μ_r of the balls' rolling resistance (docs/model.md, "Rolling
    /// resistance"): 0, the study's model, leaves it out and out of the file.
    #[serde(default, skip_serializing_if = "crate::serde_util::is_zero")]
    pub ball_rolling_friction: f64,
    /// The UCS this material gave in its calibration's check (MPa), when it was checked:
    /// the direct shear test warns when σn approaches it. (Before `bond`: TOML writes
    /// plain values ahead of tables.)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ucs_mpa: Option<f64>,
    pub bond: BondModel,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "kebab-case", deny_unknown_fields)]
pub enum BondModel {
    /// Parallel bonds (Potyondy & Cundall 2004), the study's choice.
    Parallel {
        modulus_gpa: f64,
        kn_over_ks: f64,
        tensile_strength_mpa: Strength,
        shear_strength_mpa: Strength,
        #[serde(default = "crate::serde_util::one")]
        radius_multiplier: f64,
    },
    /// Contact bonds: strengths given as stresses over the width 2 min(R_A, R_B), turned
    /// into the forces PFC's contact bond uses.
    Contact {
        tensile_strength_mpa: Strength,
        shear_strength_mpa: Strength,
    },
    /// An unbonded granular material.
    None,
}

/// A strength drawn per bond from a normal distribution truncated at zero.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Strength {
    pub mean: f64,
    pub sd: f64,
}

impl RockMaterial {
    /// Hawkesbury sandstone, Table 1 of the study: the starting point of calibration.
    pub fn hawkesbury_table1() -> Self {
        RockMaterial {
            name: "hawkesbury-table1".into(),
            density_kg_m3: 2205.0,
            ball_modulus_gpa: 2.8,
            ball_kn_over_ks: 1.45,
            ball_friction: 0.6,
            ball_rolling_friction: 0.0,
            // Three 21 × 42 mm samples in the first iteration of its calibration
            // (README, "Calibration").
            ucs_mpa: Some(28.19),
            bond: BondModel::Parallel {
                modulus_gpa: 2.8,
                kn_over_ks: 1.45,
                tensile_strength_mpa: Strength {
                    mean: 20.0,
                    sd: 4.5,
                },
                shear_strength_mpa: Strength {
                    mean: 20.0,
                    sd: 4.5,
                },
                radius_multiplier: 1.0,
            },
        }
    }

    pub fn ball(&self) -> BallMaterial {
        BallMaterial {
            rolling_friction: self.ball_rolling_friction,
            ..BallMaterial::from_modulus(
                self.ball_modulus_gpa * 1e9,
                self.ball_kn_over_ks,
                self.ball_friction,
                self.density_kg_m3,
            )
        }
    }

    /// Checks every field against its physical range; the error names the field.
    pub fn validate(&self) -> Result<(), String> {
        let pos = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("{name} = {v} must be a positive number"))
            }
        };
        pos("density_kg_m3", self.density_kg_m3)?;
        pos("ball_modulus_gpa", self.ball_modulus_gpa)?;
        pos("ball_kn_over_ks", self.ball_kn_over_ks)?;
        if !(self.ball_friction.is_finite() && self.ball_friction >= 0.0) {
            return Err(format!(
                "ball_friction = {} must be ≥ 0",
                self.ball_friction
            ));
        }
        // PFC's rolling friction is of the order of 0.1; past 1 a disk could stand on a
        // neighbour on less than its own radius of contact, no longer rolling resistance.
        if !(self.ball_rolling_friction.is_finite()
            && (0.0..=1.0).contains(&self.ball_rolling_friction))
        {
            return Err(format!(
                "ball_rolling_friction = {} must lie in [0, 1]",
                self.ball_rolling_friction
            ));
        }
        let strength = |name: &str, s: &Strength| {
            if s.mean.is_finite() && s.mean > 0.0 && s.sd.is_finite() && s.sd >= 0.0 {
                Ok(())
            } else {
                Err(format!(
                    "{name} = {{ mean = {}, sd = {} }}: the mean must be positive and the sd ≥ 0",
                    s.mean, s.sd
                ))
            }
        };
        match &self.bond {
            BondModel::Parallel {
                modulus_gpa,
                kn_over_ks,
                tensile_strength_mpa,
                shear_strength_mpa,
                radius_multiplier,
            } => {
                pos("bond.modulus_gpa", *modulus_gpa)?;
                pos("bond.kn_over_ks", *kn_over_ks)?;
                pos("bond.radius_multiplier", *radius_multiplier)?;
                strength("bond.tensile_strength_mpa", tensile_strength_mpa)?;
                strength("bond.shear_strength_mpa", shear_strength_mpa)?;
            }
            BondModel::Contact {
                tensile_strength_mpa,
                shear_strength_mpa,
            } => {
                strength("bond.tensile_strength_mpa", tensile_strength_mpa)?;
                strength("bond.shear_strength_mpa", shear_strength_mpa)?;
            }
            BondModel::None => {}
        }
        Ok(())
    }
}
