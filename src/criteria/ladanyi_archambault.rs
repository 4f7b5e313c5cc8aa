//! Ladanyi & Archambault (1969) with Fairhurst's parabolic intact strength (docs/model.md,
//! "Shear strength criteria"):
//!
//! τ = [σn(1 − a_s)(v̇ + tan φμ) + a_s·S_R] / [1 − (1 − a_s)·v̇·tan φμ],
//! a_s = 1 − (1 − σn/σT)^k1 (sheared area ratio), v̇ = (1 − σn/σT)^k2·tan i (dilation rate),
//! S_R = σc·((√(1 + n) − 1)/n)·(1 + n·σn/σc)^½ with n = σc/σt.
//!
//! For σn ≥ σT the joint is as strong as intact rock: a_s = 1, v̇ = 0, τ = S_R.
//! At σn = 0, a_s = 0 and τ = 0. The initial slope is not Patton's tan(φμ + i): a_s grows
//! as k1·σn/σT, so dτ/dσn at 0 = tan(φμ + i) + k1·S_R(0)/(σT·(1 − tan i·tan φμ)); the
//! sheared-area term vanishes only when S_R/σT is small.

use serde::{Deserialize, Serialize};

use super::{CriterionError, angle, normal_stress, positive, tan_sum};

const NAME: &str = "Ladanyi-Archambault";

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LadanyiArchambault {
    pub phi_mu_deg: f64,
    pub i_deg: f64,
    /// Uniaxial compressive strength σc of the intact rock.
    pub sigma_c_mpa: f64,
    /// n = σc/σt, σt the tensile strength.
    pub n: f64,
    /// Brittle–ductile transition stress σT (Goodman's default: σT = σc).
    pub sigma_transition_mpa: f64,
    pub k1: f64,
    pub k2: f64,
}

/// The criterion's terms at one normal stress.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LadanyiArchambaultState {
    pub shear_strength_mpa: f64,
    /// a_s.
    pub sheared_area_ratio: f64,
    /// v̇ = dv/du at the peak.
    pub dilation_rate: f64,
    /// S_R, Fairhurst's intact shear strength.
    pub intact_strength_mpa: f64,
}

/// Fairhurst's S_R = σc·((√(1 + n) − 1)/n)·(1 + n·σn/σc)^½, defined for σn ≥ −σt
/// (= −σc/n), where it vanishes.
pub fn fairhurst_intact_strength_mpa(
    sigma_c_mpa: f64,
    n: f64,
    sigma_n_mpa: f64,
) -> Result<f64, CriterionError> {
    positive(NAME, "sigma_c_mpa", sigma_c_mpa)?;
    positive(NAME, "n", n)?;
    super::finite(NAME, "sigma_n_mpa", sigma_n_mpa)?;
    let radicand = 1.0 + n * sigma_n_mpa / sigma_c_mpa;
    // The allowance lets σn = −σt itself through despite rounding (1 + n·(−σc/n)/σc ≈ −1e-16).
    if radicand < -1e-12 {
        return Err(CriterionError::NormalStress {
            criterion: NAME,
            sigma_n_mpa,
            allowed: "sigma_n >= -sigma_t = -sigma_c/n for Fairhurst's S_R",
        });
    }
    Ok(sigma_c_mpa * ((1.0 + n).sqrt() - 1.0) / n * radicand.max(0.0).sqrt())
}

impl LadanyiArchambault {
    /// With the study's exponents k1 = 1.5, k2 = 4.
    pub fn new(
        phi_mu_deg: f64,
        i_deg: f64,
        sigma_c_mpa: f64,
        n: f64,
        sigma_transition_mpa: f64,
    ) -> LadanyiArchambault {
        LadanyiArchambault {
            phi_mu_deg,
            i_deg,
            sigma_c_mpa,
            n,
            sigma_transition_mpa,
            k1: 1.5,
            k2: 4.0,
        }
    }

    fn check(&self) -> Result<(), CriterionError> {
        angle(NAME, "phi_mu_deg", self.phi_mu_deg)?;
        angle(NAME, "i_deg", self.i_deg)?;
        // The denominator 1 − v̇·tan φμ at σn → 0 is 1 − tan i·tan φμ, which is ≤ 0 exactly
        // when φμ + i ≥ 90°.
        tan_sum(NAME, "phi_mu + i", self.phi_mu_deg + self.i_deg)?;
        positive(NAME, "sigma_c_mpa", self.sigma_c_mpa)?;
        positive(NAME, "n", self.n)?;
        positive(NAME, "sigma_transition_mpa", self.sigma_transition_mpa)?;
        positive(NAME, "k1", self.k1)?;
        positive(NAME, "k2", self.k2)?;
        Ok(())
    }

    pub fn evaluate(&self, sigma_n_mpa: f64) -> Result<LadanyiArchambaultState, CriterionError> {
        self.check()?;
        let s = normal_stress(NAME, sigma_n_mpa)?;
        let intact = fairhurst_intact_strength_mpa(self.sigma_c_mpa, self.n, s)?;
        if s >= self.sigma_transition_mpa {
            return Ok(LadanyiArchambaultState {
                shear_strength_mpa: intact,
                sheared_area_ratio: 1.0,
                dilation_rate: 0.0,
                intact_strength_mpa: intact,
            });
        }
        let r = 1.0 - s / self.sigma_transition_mpa;
        let a_s = 1.0 - r.powf(self.k1);
        let v_dot = r.powf(self.k2) * self.i_deg.to_radians().tan();
        let tan_mu = self.phi_mu_deg.to_radians().tan();
        let tau = (s * (1.0 - a_s) * (v_dot + tan_mu) + a_s * intact)
            / (1.0 - (1.0 - a_s) * v_dot * tan_mu);
        Ok(LadanyiArchambaultState {
            shear_strength_mpa: tau,
            sheared_area_ratio: a_s,
            dilation_rate: v_dot,
            intact_strength_mpa: intact,
        })
    }

    pub fn shear_strength_mpa(&self, sigma_n_mpa: f64) -> Result<f64, CriterionError> {
        Ok(self.evaluate(sigma_n_mpa)?.shear_strength_mpa)
    }
}
