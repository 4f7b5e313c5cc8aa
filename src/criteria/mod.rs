//! Shear strength criteria for rock joints (docs/model.md, "Shear strength criteria") and
//! the envelope fits the study needs. Pure functions in MPa and degrees; nothing of the
//! engine is imported.
//!
//! Conventions for the limits, shared by all criteria:
//! - σn < 0 (tension across the joint) is an error: none of the criteria covers it.
//! - σn = 0 gives τ = 0 for Patton and Ladanyi–Archambault (their limit); for
//!   Barton–Choubey it is an error, since log10(JCS/σn) diverges.
//! - A friction angle plus an inclination of 90° or more is an error (tan blows up).

pub mod barton_choubey;
pub mod fit;
pub mod ladanyi_archambault;
pub mod patton;

use thiserror::Error;

pub use barton_choubey::BartonChoubey;
pub use fit::{BilinearFit, LineFit, fit_bilinear, fit_line};
pub use ladanyi_archambault::LadanyiArchambault;
pub use patton::Patton;

#[derive(Clone, Debug, PartialEq, Error)]
pub enum CriterionError {
    #[error("{criterion}: {field} = {value} is not finite; allowed: a finite number")]
    NotFinite {
        criterion: &'static str,
        field: &'static str,
        value: f64,
    },

    #[error("{criterion}: {field} = {value} is out of range; allowed: {allowed}")]
    OutOfRange {
        criterion: &'static str,
        field: &'static str,
        value: f64,
        allowed: &'static str,
    },

    #[error(
        "{criterion}: normal stress {sigma_n_mpa} MPa is not accepted; allowed: {allowed} \
         (a joint carries no tension)"
    )]
    NormalStress {
        criterion: &'static str,
        sigma_n_mpa: f64,
        allowed: &'static str,
    },

    #[error(
        "{criterion}: the angle {what} = {angle_deg} deg reaches 90 deg, where tan blows up; \
         allowed: below 90 deg"
    )]
    AngleTooLarge {
        criterion: &'static str,
        what: &'static str,
        angle_deg: f64,
    },

    #[error(
        "Barton-Choubey: normal stress {sigma_n_mpa} MPa exceeds JCS = {jcs_mpa} MPa, where \
         log10(JCS/sigma_n) < 0 and the criterion does not apply; allowed: 0 < sigma_n <= JCS"
    )]
    AboveJcs { sigma_n_mpa: f64, jcs_mpa: f64 },

    #[error("{fit}: {message}")]
    Fit { fit: &'static str, message: String },
}

pub(crate) fn finite(
    criterion: &'static str,
    field: &'static str,
    value: f64,
) -> Result<f64, CriterionError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(CriterionError::NotFinite {
            criterion,
            field,
            value,
        })
    }
}

/// An angle in [0, 90) degrees.
pub(crate) fn angle(
    criterion: &'static str,
    field: &'static str,
    deg: f64,
) -> Result<f64, CriterionError> {
    finite(criterion, field, deg)?;
    if (0.0..90.0).contains(&deg) {
        Ok(deg)
    } else {
        Err(CriterionError::OutOfRange {
            criterion,
            field,
            value: deg,
            allowed: "0 <= angle < 90 degrees",
        })
    }
}

pub(crate) fn positive(
    criterion: &'static str,
    field: &'static str,
    value: f64,
) -> Result<f64, CriterionError> {
    finite(criterion, field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(CriterionError::OutOfRange {
            criterion,
            field,
            value,
            allowed: "a number > 0",
        })
    }
}

/// σn ≥ 0 and finite.
pub(crate) fn normal_stress(criterion: &'static str, sigma_n: f64) -> Result<f64, CriterionError> {
    finite(criterion, "sigma_n_mpa", sigma_n)?;
    if sigma_n < 0.0 {
        return Err(CriterionError::NormalStress {
            criterion,
            sigma_n_mpa: sigma_n,
            allowed: "sigma_n >= 0",
        });
    }
    Ok(sigma_n)
}

/// tan of a sum of angles, refusing 90° and beyond.
pub(crate) fn tan_sum(
    criterion: &'static str,
    what: &'static str,
    deg: f64,
) -> Result<f64, CriterionError> {
    if deg >= 90.0 {
        return Err(CriterionError::AngleTooLarge {
            criterion,
            what,
            angle_deg: deg,
        });
    }
    Ok(deg.to_radians().tan())
}
