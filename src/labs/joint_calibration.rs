//! Smooth-joint calibration against a sawn planar joint (docs/model.md, "Smooth-joint
//! calibration"; Table 3): the SJ normal stiffness from the system normal stiffness of the
//! normal deformability test, the SJ shear stiffness from the system shear stiffness of a
//! planar direct shear test, and the SJ friction from the friction angle of planar tests at
//! several normal stresses. Each group is updated from its own measurement; the loop ends
//! when all three match.

use serde::{Deserialize, Serialize};

use super::direct_shear::ShearRecord;
use crate::laws::SmoothJointProps;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointTargets {
    pub normal_stiffness_mpa_per_mm: f64,
    pub shear_stiffness_mpa_per_mm: f64,
    pub friction_angle_deg: f64,
    /// Relative tolerance of both stiffnesses, absolute of the angle (degrees).
    pub stiffness_tolerance: f64,
    pub angle_tolerance_deg: f64,
}

impl JointTargets {
    /// The laboratory values of Table 3 (Hawkesbury sandstone, sawn planar joint).
    pub fn hawkesbury() -> Self {
        JointTargets {
            normal_stiffness_mpa_per_mm: 28.77,
            shear_stiffness_mpa_per_mm: 6.42,
            friction_angle_deg: 37.62,
            stiffness_tolerance: 0.05,
            angle_tolerance_deg: 0.5,
        }
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct JointMeasurement {
    pub normal_stiffness_mpa_per_mm: f64,
    pub shear_stiffness_mpa_per_mm: f64,
    pub friction_angle_deg: f64,
    /// (σn, peak τ) of each planar test, MPa.
    pub peaks: Vec<(f64, f64)>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointIteration {
    pub number: usize,
    pub props: SmoothJointProps,
    pub measured: JointMeasurement,
    pub converged: bool,
}

/// System shear stiffness: the secant of τ against shear displacement to half the peak,
/// by the run summary's own definition (`measure::shear_curve`).
pub fn shear_stiffness(h: &[ShearRecord]) -> f64 {
    super::direct_shear::curve_metrics(h).shear_stiffness_mpa_per_mm
}

/// Friction angle of a cohesionless envelope τ = σn tan φ through the origin (least
/// squares), in degrees.
pub fn friction_angle_deg(peaks: &[(f64, f64)]) -> f64 {
    let sxx: f64 = peaks.iter().map(|p| p.0 * p.0).sum();
    let sxy: f64 = peaks.iter().map(|p| p.0 * p.1).sum();
    if sxx > 0.0 {
        (sxy / sxx).atan().to_degrees()
    } else {
        0.0
    }
}

/// One iteration's measurement from its tests' results: the normal deformability test's
/// system normal stiffness and the planar tests' histories, one per normal stress. The
/// study reads the shear stiffness at 1 MPa (or the first stress given).
pub fn measurement(
    system_normal_stiffness_mpa_per_mm: f64,
    normal_stresses: &[f64],
    histories: &[Vec<ShearRecord>],
) -> JointMeasurement {
    let mut peaks = Vec::new();
    let mut ks_sys = 0.0;
    for (&sn, h) in normal_stresses.iter().zip(histories) {
        let peak = super::direct_shear::curve_metrics(h).peak_shear_stress_mpa;
        if (sn - 1.0).abs() < 1e-9 || ks_sys == 0.0 {
            ks_sys = shear_stiffness(h);
        }
        peaks.push((sn, peak));
    }
    JointMeasurement {
        normal_stiffness_mpa_per_mm: system_normal_stiffness_mpa_per_mm,
        shear_stiffness_mpa_per_mm: ks_sys,
        friction_angle_deg: friction_angle_deg(&peaks),
        peaks,
    }
}

fn converged(m: &JointMeasurement, t: &JointTargets) -> bool {
    (m.normal_stiffness_mpa_per_mm / t.normal_stiffness_mpa_per_mm - 1.0).abs()
        <= t.stiffness_tolerance
        && (m.shear_stiffness_mpa_per_mm / t.shear_stiffness_mpa_per_mm - 1.0).abs()
            <= t.stiffness_tolerance
        && (m.friction_angle_deg - t.friction_angle_deg).abs() <= t.angle_tolerance_deg
}

/// The next properties. The system normal stiffness is the joint in series with the two
/// blocks, whose stiffness `rock_mpa_per_mm` (E/H) does not depend on the joint: the joint
/// part is found by removing the rock's compliance, then scaled to its target. Shear
/// stiffness scales likewise (the rock is far stiffer in shear than the joint), friction
/// through tan φ.
pub fn update(
    p: SmoothJointProps,
    m: &JointMeasurement,
    t: &JointTargets,
    rock_mpa_per_mm: f64,
) -> SmoothJointProps {
    let joint = |sys: f64| {
        let c = 1.0 / sys - 1.0 / rock_mpa_per_mm;
        if c > 0.0 { 1.0 / c } else { sys }
    };
    let kn_scale =
        joint(t.normal_stiffness_mpa_per_mm) / joint(m.normal_stiffness_mpa_per_mm.max(1e-6));
    let ks_scale = t.shear_stiffness_mpa_per_mm / m.shear_stiffness_mpa_per_mm.max(1e-6);
    let mu_scale =
        t.friction_angle_deg.to_radians().tan() / m.friction_angle_deg.max(1e-3).to_radians().tan();
    SmoothJointProps {
        kn_per_area: p.kn_per_area * kn_scale.clamp(0.1, 10.0),
        ks_per_area: p.ks_per_area * ks_scale.clamp(0.1, 10.0),
        friction: p.friction * mu_scale.clamp(0.5, 2.0),
        ..p
    }
}

/// The calibration loop: `measure(number, props)` runs one iteration's tests (the caller
/// decides where and how: `study::joint_calibration` keeps every test resumable), the
/// update rule gives the next properties, until all three match or the budget is spent.
pub fn calibrate<E>(
    start: SmoothJointProps,
    targets: &JointTargets,
    rock_mpa_per_mm: f64,
    max_iterations: usize,
    measure: &mut dyn FnMut(usize, SmoothJointProps) -> Result<JointMeasurement, E>,
    report: &mut dyn FnMut(&JointIteration),
) -> Result<(SmoothJointProps, Vec<JointIteration>), E> {
    let mut p = start;
    let mut its = Vec::new();
    for number in 1..=max_iterations {
        let m = measure(number, p)?;
        let ok = converged(&m, targets);
        let it = JointIteration {
            number,
            props: p,
            measured: m.clone(),
            converged: ok,
        };
        report(&it);
        its.push(it);
        if ok {
            break;
        }
        p = update(p, &m, targets, rock_mpa_per_mm);
    }
    Ok((p, its))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn friction_angle_of_a_cohesionless_envelope() {
        // τ = 0.78 σn exactly: φ = atan 0.78 = 37.95°.
        let peaks = [(1.0, 0.78), (2.0, 1.56), (5.0, 3.9)];
        assert!((friction_angle_deg(&peaks) - 0.78f64.atan().to_degrees()).abs() < 1e-12);
    }

    #[test]
    fn update_removes_the_rock_compliance_before_scaling() {
        // Rock 105 MPa/mm in series with a joint of 50 gives 33.87; the target 28.77 needs
        // a joint of 39.6, so the SJ normal stiffness scales by 39.6/50 = 0.792.
        let p = SmoothJointProps::from_mpa_per_mm(200.0, 50.0, 0.78);
        let m = JointMeasurement {
            normal_stiffness_mpa_per_mm: 1.0 / (1.0 / 50.0 + 1.0 / 105.0),
            shear_stiffness_mpa_per_mm: 6.42,
            friction_angle_deg: 37.62,
            peaks: vec![],
        };
        let q = update(p, &m, &JointTargets::hawkesbury(), 105.0);
        let joint_target = 1.0 / (1.0 / 28.77 - 1.0 / 105.0);
        assert!((q.kn_per_area / p.kn_per_area - joint_target / 50.0).abs() < 1e-9);
        assert!((q.ks_per_area - p.ks_per_area).abs() < 1e-3);
        assert!((q.friction - p.friction).abs() < 1e-12);
    }

    #[test]
    fn the_loop_converges_on_a_model_joint_and_stops_there() {
        // A model system: the joint (half as stiff as declared, as the old fade-in made
        // it) in series with 105 MPa/mm of rock; the shear stiffness a fixed share of k̄s;
        // a friction angle from 0.95 μj. The update rule is exact for the series springs
        // and the proportional parts, so the loop meets all three within a few iterations.
        let rock = 105.0;
        let mut calls = 0;
        let mut model = |_n: usize, p: SmoothJointProps| -> Result<JointMeasurement, ()> {
            calls += 1;
            let joint = 0.5 * p.kn_per_area / 1e9;
            Ok(JointMeasurement {
                normal_stiffness_mpa_per_mm: 1.0 / (1.0 / joint + 1.0 / rock),
                shear_stiffness_mpa_per_mm: 0.13 * p.ks_per_area / 1e9,
                friction_angle_deg: (0.95 * p.friction).atan().to_degrees(),
                peaks: vec![],
            })
        };
        let t = JointTargets::hawkesbury();
        let start = SmoothJointProps::from_mpa_per_mm(200.0, 50.0, 0.78);
        let (p, its) = calibrate(start, &t, rock, 10, &mut model, &mut |_| {}).unwrap();
        let last = its.last().unwrap();
        assert!(last.converged, "{its:?}");
        assert_eq!(its.len(), calls);
        assert!(its.len() <= 3, "{} iterations", its.len());
        // The returned properties are the converged iteration's, not one update past it.
        assert_eq!(p, last.props);
        let m = &last.measured;
        assert!((m.normal_stiffness_mpa_per_mm / 28.77 - 1.0).abs() <= 0.05);
        assert!((m.shear_stiffness_mpa_per_mm / 6.42 - 1.0).abs() <= 0.05);
        assert!((m.friction_angle_deg - 37.62).abs() <= 0.5);
    }
}
