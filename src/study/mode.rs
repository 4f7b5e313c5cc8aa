//! The shear mode of a run (docs/model.md, "Study findings and figures": sliding, asperity
//! wear, shearing off), judged from two numbers:
//!
//! - the crack density ρ: broken bonds per particle diameter of joint length, i.e. cracks
//!   per mm of joint × the mean particle diameter (mm). Counting per diameter makes the
//!   thresholds independent of the quality: cutting a line of intact rock along the whole
//!   joint breaks about one bond per diameter, ρ ≈ 1, whatever the particle size.
//! - the post-peak drop δ = (τ_peak − τ_residual)/τ_peak, both by the run summary's
//!   definitions (docs/measurements.md: τ_residual the mean over the final 1 mm).
//!
//! Thresholds: ρ < 0.1 is **sliding** (fewer broken bonds than half the base of one tooth
//! of a 100 mm, five-tooth saw-tooth joint: the asperities ride over each other); ρ ≥ 0.1
//! with δ ≥ 0.2 is **shearing off** (the asperities break and the strength falls to a
//! residual); ρ ≥ 0.1 with δ < 0.2 is **asperity wear** (damage, but the strength holds).
//! A drop without cracks (the ripple of a smooth joint) is still sliding. A run whose peak
//! comes at the very end of its shear has δ ≈ 0 and cannot show shearing off: give such a
//! sweep a longer `max_shear_mm`.

use serde::{Deserialize, Serialize};

/// ρ at and above which bonds are broken enough to call it damage.
pub const DAMAGE_CRACKS_PER_DIAMETER: f64 = 0.1;
/// δ at and above which a damaged joint has sheared its asperities off.
pub const SHEAR_OFF_DROP: f64 = 0.2;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Mode {
    #[default]
    Sliding,
    AsperityWear,
    ShearingOff,
}

impl Mode {
    pub fn name(self) -> &'static str {
        match self {
            Mode::Sliding => "sliding",
            Mode::AsperityWear => "asperity wear",
            Mode::ShearingOff => "shearing off",
        }
    }
}

/// δ, 0 when the peak is not positive.
pub fn post_peak_drop(peak_mpa: f64, residual_mpa: f64) -> f64 {
    if peak_mpa > 0.0 {
        ((peak_mpa - residual_mpa) / peak_mpa).max(0.0)
    } else {
        0.0
    }
}

/// ρ from a crack count, the joint length and the mean particle diameter.
pub fn cracks_per_diameter(cracks: u64, joint_length_mm: f64, mean_diameter_mm: f64) -> f64 {
    cracks as f64 / joint_length_mm * mean_diameter_mm
}

pub fn classify(cracks_per_diameter: f64, drop: f64) -> Mode {
    if cracks_per_diameter < DAMAGE_CRACKS_PER_DIAMETER {
        Mode::Sliding
    } else if drop >= SHEAR_OFF_DROP {
        Mode::ShearingOff
    } else {
        Mode::AsperityWear
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thresholds_split_the_three_modes() {
        // 3 cracks on a 100 mm joint of 1 mm disks: ρ = 0.03, a sliding saw-tooth.
        assert_eq!(
            classify(cracks_per_diameter(3, 100.0, 1.0), 0.1),
            Mode::Sliding
        );
        assert_eq!(classify(0.05, 0.6), Mode::Sliding);
        assert_eq!(classify(1.05, 0.09), Mode::AsperityWear);
        assert_eq!(classify(10.8, 0.52), Mode::ShearingOff);
        assert_eq!(post_peak_drop(2.0, 1.5), 0.25);
        assert_eq!(post_peak_drop(0.0, 1.0), 0.0);
        assert_eq!(post_peak_drop(2.0, 2.5), 0.0);
    }
}
