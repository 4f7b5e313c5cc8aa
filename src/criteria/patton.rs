//! Patton's (1966) bilinear criterion (docs/model.md, "Shear strength criteria"):
//! τ = σn·tan(φμ + i) for σn < σT (sliding over the asperities),
//! τ = c_j + σn·tan φr for σn ≥ σT (shearing through them).

use serde::{Deserialize, Serialize};

use super::{CriterionError, angle, finite, normal_stress, tan_sum};

const NAME: &str = "Patton";

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Patton {
    /// Basic (planar) friction angle φμ.
    pub phi_mu_deg: f64,
    /// Asperity inclination i.
    pub i_deg: f64,
    /// Apparent cohesion of the high-stress branch.
    pub cj_mpa: f64,
    /// Friction angle of the high-stress branch.
    pub phi_r_deg: f64,
    /// Transition stress σT between the branches (may be +∞: sliding only).
    pub sigma_transition_mpa: f64,
}

/// Which branch of the envelope holds at a normal stress.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PattonBranch {
    /// σn < σT: τ = σn·tan(φμ + i).
    Sliding,
    /// σn ≥ σT: τ = c_j + σn·tan φr.
    Shearing,
}

/// σT where the two lines meet: σT·tan(φμ + i) = c_j + σT·tan φr, so
/// σT = c_j / (tan(φμ + i) − tan φr). An error when the sliding line is not the steeper
/// (the lines would meet at σT ≤ 0 or never).
pub fn transition_stress_mpa(
    phi_mu_deg: f64,
    i_deg: f64,
    cj_mpa: f64,
    phi_r_deg: f64,
) -> Result<f64, CriterionError> {
    let (t_slide, t_shear) = check_lines(phi_mu_deg, i_deg, cj_mpa, phi_r_deg)?;
    if t_slide <= t_shear {
        return Err(CriterionError::OutOfRange {
            criterion: NAME,
            field: "phi_r_deg",
            value: phi_r_deg,
            allowed: "phi_r < phi_mu + i, so that the two lines meet at sigma_n >= 0",
        });
    }
    Ok(cj_mpa / (t_slide - t_shear))
}

fn check_lines(
    phi_mu_deg: f64,
    i_deg: f64,
    cj_mpa: f64,
    phi_r_deg: f64,
) -> Result<(f64, f64), CriterionError> {
    angle(NAME, "phi_mu_deg", phi_mu_deg)?;
    angle(NAME, "i_deg", i_deg)?;
    angle(NAME, "phi_r_deg", phi_r_deg)?;
    finite(NAME, "cj_mpa", cj_mpa)?;
    if cj_mpa < 0.0 {
        return Err(CriterionError::OutOfRange {
            criterion: NAME,
            field: "cj_mpa",
            value: cj_mpa,
            allowed: "c_j >= 0",
        });
    }
    let t_slide = tan_sum(NAME, "phi_mu + i", phi_mu_deg + i_deg)?;
    Ok((t_slide, phi_r_deg.to_radians().tan()))
}

impl Patton {
    /// The envelope with σT at the intersection of its two lines (so it is continuous).
    pub fn with_intersection(
        phi_mu_deg: f64,
        i_deg: f64,
        cj_mpa: f64,
        phi_r_deg: f64,
    ) -> Result<Patton, CriterionError> {
        Ok(Patton {
            phi_mu_deg,
            i_deg,
            cj_mpa,
            phi_r_deg,
            sigma_transition_mpa: transition_stress_mpa(phi_mu_deg, i_deg, cj_mpa, phi_r_deg)?,
        })
    }

    fn check(&self) -> Result<(f64, f64), CriterionError> {
        let tans = check_lines(self.phi_mu_deg, self.i_deg, self.cj_mpa, self.phi_r_deg)?;
        if self.sigma_transition_mpa.is_nan() || self.sigma_transition_mpa < 0.0 {
            return Err(CriterionError::OutOfRange {
                criterion: NAME,
                field: "sigma_transition_mpa",
                value: self.sigma_transition_mpa,
                allowed: "sigma_T >= 0 (+infinity for sliding only)",
            });
        }
        Ok(tans)
    }

    pub fn branch(&self, sigma_n_mpa: f64) -> Result<PattonBranch, CriterionError> {
        self.check()?;
        let s = normal_stress(NAME, sigma_n_mpa)?;
        Ok(if s < self.sigma_transition_mpa {
            PattonBranch::Sliding
        } else {
            PattonBranch::Shearing
        })
    }

    /// Peak shear strength τ (MPa) at σn (MPa); σn = 0 on the sliding branch gives 0.
    pub fn shear_strength_mpa(&self, sigma_n_mpa: f64) -> Result<f64, CriterionError> {
        let (t_slide, t_shear) = self.check()?;
        Ok(match self.branch(sigma_n_mpa)? {
            PattonBranch::Sliding => sigma_n_mpa * t_slide,
            PattonBranch::Shearing => self.cj_mpa + sigma_n_mpa * t_shear,
        })
    }
}
