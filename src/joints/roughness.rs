//! Roughness of a profile: Z2 and the JRC correlations (docs/model.md, "Joint profiles";
//! jrc-targets.md).
//!
//! Z2 = √(mean((dy/dx)²)) over the segments of the profile resampled at 0.5 mm, the
//! spacing at which Barton & Choubey's profiles were digitised and both correlations fitted.
//! - Tse & Cruden (1979): JRC = 32.2 + 32.47·log10 Z2.
//! - Jang et al. (2014):  JRC = 51.16·Z2^0.531 − 11.44.

use std::fmt;

use serde::{Deserialize, Serialize};

use super::error::ProfileError;
use super::profile::Profile;

/// Sampling at which Z2 is judged.
pub const Z2_SAMPLING_MM: f64 = 0.5;

/// Z2 of the profile resampled at 0.5 mm.
pub fn z2(profile: &Profile) -> Result<f64, ProfileError> {
    z2_at(profile, Z2_SAMPLING_MM)
}

/// Z2 of the profile resampled at `spacing_mm`.
pub fn z2_at(profile: &Profile, spacing_mm: f64) -> Result<f64, ProfileError> {
    Ok(z2_of_points(&profile.resample(spacing_mm)?.points))
}

/// Z2 of the points as they stand (no resampling); NaN with fewer than two points.
pub fn z2_of_points(points: &[(f64, f64)]) -> f64 {
    let segments = points.len().saturating_sub(1);
    if segments == 0 {
        return f64::NAN;
    }
    let sum: f64 = points
        .windows(2)
        .map(|w| {
            let s = (w[1].1 - w[0].1) / (w[1].0 - w[0].0);
            s * s
        })
        .sum();
    (sum / segments as f64).sqrt()
}

/// Tse & Cruden (1979). −∞ for Z2 = 0 (a planar profile lies outside the correlation);
/// NaN for a negative or NaN Z2.
pub fn jrc_tse_cruden(z2: f64) -> f64 {
    32.2 + 32.47 * z2.log10()
}

/// Jang et al. (2014). NaN for a negative Z2; −11.44 at Z2 = 0.
pub fn jrc_jang(z2: f64) -> f64 {
    if z2 < 0.0 {
        return f64::NAN;
    }
    51.16 * z2.powf(0.531) - 11.44
}

/// Inverse of Tse & Cruden: Z2 = 10^((JRC − 32.2)/32.47).
pub fn z2_from_jrc_tse_cruden(jrc: f64) -> f64 {
    10f64.powf((jrc - 32.2) / 32.47)
}

/// Inverse of Jang et al.: Z2 = ((JRC + 11.44)/51.16)^(1/0.531); NaN for JRC < −11.44.
pub fn z2_from_jrc_jang(jrc: f64) -> f64 {
    let base = (jrc + 11.44) / 51.16;
    if base < 0.0 {
        return f64::NAN;
    }
    base.powf(1.0 / 0.531)
}

/// The accepted Z2 band for a JRC (jrc-targets.md): between the two correlations' Z2,
/// inclusive, widened by 5% on each side. Returns (low, high).
pub fn z2_band(jrc: f64) -> (f64, f64) {
    let a = z2_from_jrc_tse_cruden(jrc);
    let b = z2_from_jrc_jang(jrc);
    (a.min(b) * 0.95, a.max(b) * 1.05)
}

/// The Z2 a generated profile aims at: the midpoint of the two correlations' Z2.
pub fn z2_target(jrc: f64) -> f64 {
    0.5 * (z2_from_jrc_tse_cruden(jrc) + z2_from_jrc_jang(jrc))
}

/// What the command line prints about a profile.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoughnessReport {
    pub name: String,
    pub points: usize,
    pub length_mm: f64,
    pub z2: f64,
    /// `None` where the correlation is undefined (Z2 = 0: a planar profile).
    pub jrc_tse_cruden: Option<f64>,
    pub jrc_jang: f64,
}

pub fn roughness_report(profile: &Profile) -> Result<RoughnessReport, ProfileError> {
    let z2 = z2(profile)?;
    let tc = jrc_tse_cruden(z2);
    Ok(RoughnessReport {
        name: profile.name.clone(),
        points: profile.points.len(),
        length_mm: profile.length_mm(),
        z2,
        jrc_tse_cruden: tc.is_finite().then_some(tc),
        jrc_jang: jrc_jang(z2),
    })
}

impl fmt::Display for RoughnessReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "profile          {}", self.name)?;
        writeln!(f, "points           {}", self.points)?;
        writeln!(f, "length           {:.3} mm", self.length_mm)?;
        writeln!(f, "Z2 (0.5 mm)      {:.4}", self.z2)?;
        match self.jrc_tse_cruden {
            Some(j) => writeln!(f, "JRC Tse & Cruden {j:.2}")?,
            None => writeln!(f, "JRC Tse & Cruden undefined (Z2 = 0)")?,
        }
        write!(f, "JRC Jang et al.  {:.2}", self.jrc_jang)
    }
}
