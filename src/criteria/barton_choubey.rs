//! Barton & Choubey (1977) peak strength and peak dilation (docs/model.md, "Shear
//! strength criteria"):
//!
//! τ = σn·tan(φr + JRC·log10(JCS/σn)),
//! d_n = (1/M)·JRC·log10(JCS/σn), M = JRC/(12·log10(JCS/σn)) + 0.70.
//!
//! Limits, as defined here:
//! - σn ≤ 0: an error (the log diverges).
//! - σn = JCS: the roughness term is 0, so τ = σn·tan φr and d_n = 0 (the limit of
//!   JRC·L/(JRC/(12L) + 0.7) as L → 0).
//! - σn > JCS: an error, [`CriterionError::AboveJcs`]: the log term turns negative and would
//!   make the rough joint weaker than a smooth one; the criterion is not meant for it.
//! - φr + JRC·log10(JCS/σn) ≥ 90° (very low σn on a rough joint): an error. Barton
//!   advises keeping this angle below about 70°; that advice is not enforced here.

use serde::{Deserialize, Serialize};

use super::{CriterionError, angle, finite, positive, tan_sum};

const NAME: &str = "Barton-Choubey";

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BartonChoubey {
    pub jrc: f64,
    /// Joint wall compressive strength (unweathered: σc).
    pub jcs_mpa: f64,
    /// Residual friction angle (unweathered: φb).
    pub phi_r_deg: f64,
}

impl BartonChoubey {
    /// log10(JCS/σn), checked: 0 < σn ≤ JCS.
    fn log_term(&self, sigma_n_mpa: f64) -> Result<f64, CriterionError> {
        finite(NAME, "jrc", self.jrc)?;
        if self.jrc < 0.0 {
            return Err(CriterionError::OutOfRange {
                criterion: NAME,
                field: "jrc",
                value: self.jrc,
                allowed: "JRC >= 0",
            });
        }
        positive(NAME, "jcs_mpa", self.jcs_mpa)?;
        angle(NAME, "phi_r_deg", self.phi_r_deg)?;
        finite(NAME, "sigma_n_mpa", sigma_n_mpa)?;
        if sigma_n_mpa <= 0.0 {
            return Err(CriterionError::NormalStress {
                criterion: NAME,
                sigma_n_mpa,
                allowed: "0 < sigma_n <= JCS",
            });
        }
        if sigma_n_mpa > self.jcs_mpa {
            return Err(CriterionError::AboveJcs {
                sigma_n_mpa,
                jcs_mpa: self.jcs_mpa,
            });
        }
        Ok((self.jcs_mpa / sigma_n_mpa).log10())
    }

    /// The roughness angle JRC·log10(JCS/σn), degrees.
    pub fn roughness_angle_deg(&self, sigma_n_mpa: f64) -> Result<f64, CriterionError> {
        Ok(self.jrc * self.log_term(sigma_n_mpa)?)
    }

    /// Peak friction angle φr + JRC·log10(JCS/σn), degrees, below 90°.
    pub fn peak_friction_angle_deg(&self, sigma_n_mpa: f64) -> Result<f64, CriterionError> {
        let total = self.phi_r_deg + self.roughness_angle_deg(sigma_n_mpa)?;
        tan_sum(NAME, "phi_r + JRC log10(JCS/sigma_n)", total)?;
        Ok(total)
    }

    /// Peak shear strength τ (MPa).
    pub fn shear_strength_mpa(&self, sigma_n_mpa: f64) -> Result<f64, CriterionError> {
        let total = self.peak_friction_angle_deg(sigma_n_mpa)?;
        Ok(sigma_n_mpa * total.to_radians().tan())
    }

    /// Damage coefficient M = JRC/(12·log10(JCS/σn)) + 0.70; +∞ at σn = JCS with JRC > 0.
    pub fn damage_coefficient(&self, sigma_n_mpa: f64) -> Result<f64, CriterionError> {
        let l = self.log_term(sigma_n_mpa)?;
        Ok(if self.jrc == 0.0 {
            0.70
        } else {
            self.jrc / (12.0 * l) + 0.70
        })
    }

    /// Peak dilation angle d_n = JRC·log10(JCS/σn)/M, degrees; 0 at σn = JCS or JRC = 0.
    pub fn peak_dilation_deg(&self, sigma_n_mpa: f64) -> Result<f64, CriterionError> {
        let l = self.log_term(sigma_n_mpa)?;
        if l == 0.0 || self.jrc == 0.0 {
            return Ok(0.0);
        }
        let m = self.jrc / (12.0 * l) + 0.70;
        Ok(self.jrc * l / m)
    }
}
