//! What a direct shear result cannot be trusted for, said in the summary (and so in the
//! log, the workbench and the studies) instead of passed on as numbers: a consolidation
//! that never reached its normal stress, a normal stress that crushed the rock, a constant
//! normal load that did not stay constant. The quasi-static and peak-at-the-end warnings
//! are `direct_shear::summarise`'s.

use serde::{Deserialize, Serialize};

use super::direct_shear::{NormalLoading, ShearRecord, ShearSpec};

/// How the consolidation ended: at the normal stress, or by its step budget.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ConsolidationEnd {
    pub steps: u64,
    pub normal_stress_mpa: f64,
    /// Reached σn within 1% with the assembly in balance.
    pub settled: bool,
    /// Bonds broken before shearing started (genesis and consolidation).
    pub bonds_broken: u64,
    pub bonds: u64,
}

/// A constant normal load is constant to this share of its target: a servo holds a
/// planar joint within about 1% (tests/library/stability.rs), so 5% is a rig that lost the load.
pub const CNL_DRIFT: f64 = 0.05;

/// Above this share of the rock's UCS the sample near the joint yields in compression:
/// the "joint strength" then measures crushing. The study's tests go to 5 MPa, 0.18 of
/// its rock's 27.4 MPa; Barton's criterion is stated for σn below the joint's wall
/// strength.
pub const UCS_SHARE: f64 = 0.5;

/// More than this share of the bonds broken before any shear is damage to the rock, not a
/// property of the joint.
pub const PRE_SHEAR_DAMAGE: f64 = 0.01;

pub fn warnings(
    h: &[ShearRecord],
    spec: &ShearSpec,
    consolidation: Option<&ConsolidationEnd>,
) -> Vec<String> {
    let mut w = spec.input_warnings.clone();
    let target = spec.normal_stress_mpa;
    if let Some(c) = consolidation {
        if !c.settled {
            w.push(format!(
                "consolidation ended by its step budget ({} steps) at σn {:.3} MPa for a target of {target} MPa ({:+.1}%): the shear started before the load was reached — raise test.consolidation_max_steps",
                c.steps,
                c.normal_stress_mpa,
                100.0 * (c.normal_stress_mpa / target - 1.0)
            ));
        }
        if c.bonds > 0 && c.bonds_broken as f64 > PRE_SHEAR_DAMAGE * c.bonds as f64 {
            w.push(format!(
                "{} of {} bonds ({:.0}%) broke before shearing: the normal stress damaged the rock, and the crack counts of the shear leave that damage out",
                c.bonds_broken,
                c.bonds,
                100.0 * c.bonds_broken as f64 / c.bonds as f64
            ));
        }
    }
    if let Some(ucs) = spec.specimen.material.ucs_mpa
        && target > UCS_SHARE * ucs
    {
        w.push(format!(
            "σn {target} MPa is {:.2} of the rock's UCS ({ucs} MPa), above {UCS_SHARE}: the rock beside the joint yields in compression, so the result measures crushing as much as the joint",
            target / ucs
        ));
    }
    if spec.loading == NormalLoading::Cnl
        && let Some((at, mean)) = worst_drift(h, target)
        && (mean / target - 1.0).abs() > CNL_DRIFT
    {
        w.push(format!(
            "the constant normal load drifted: σn averaged {mean:.3} MPa around {at:.2} mm of shear, {:+.0}% off its {target} MPa — the servo lost the platen (e.g. the upper block tilted or escaped)",
            100.0 * (mean / target - 1.0)
        ));
    }
    w
}

/// The mean σn over a sliding tenth of the record (a servo's ripple averages out over a
/// tenth): the window furthest from the target, and the shear at its middle.
fn worst_drift(h: &[ShearRecord], target: f64) -> Option<(f64, f64)> {
    let w = h.len() / 10;
    if w == 0 {
        return None;
    }
    let mut sum: f64 = h[..w].iter().map(|r| r.normal_stress_mpa).sum();
    let mut worst = (h[w / 2].shear_disp_mm, sum / w as f64);
    for k in w..h.len() {
        sum += h[k].normal_stress_mpa - h[k - w].normal_stress_mpa;
        let mean = sum / w as f64;
        if (mean - target).abs() > (worst.1 - target).abs() {
            worst = (h[k + 1 - w + w / 2].shear_disp_mm, mean);
        }
    }
    Some(worst)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(u: f64, sn: f64) -> ShearRecord {
        ShearRecord {
            shear_disp_mm: u,
            normal_stress_mpa: sn,
            ..ShearRecord::default()
        }
    }

    #[test]
    fn a_load_that_drifts_in_one_tenth_is_caught_and_ripple_is_not() {
        let ripple: Vec<_> = (0..100)
            .map(|k| record(k as f64 * 0.01, 1.0 + 0.04 * (k as f64).sin()))
            .collect();
        let (_, mean) = worst_drift(&ripple, 1.0).unwrap();
        assert!((mean - 1.0).abs() < CNL_DRIFT, "{mean}");
        let mut lost = ripple.clone();
        for r in &mut lost[85..95] {
            r.normal_stress_mpa = 0.78;
        }
        let (at, mean) = worst_drift(&lost, 1.0).unwrap();
        assert!(
            (mean - 0.78).abs() < 0.01 && (0.85..0.95).contains(&at),
            "{at} {mean}"
        );
    }
}
