//! Each run against the criteria that apply to its profile (docs/model.md, "Shear strength
//! criteria"), with the study's choices: a planar joint against Coulomb with the basic
//! friction, τ = σn·tan φb; a saw-tooth joint against Patton's sliding branch with i = the
//! base angle (the study had no c_j for the other branch) and against Ladanyi–Archambault;
//! a JRC-class profile against Barton–Choubey's strength and peak dilation with the class's
//! back-calculated JRC, JCS = σc and φr = φb. A relative error is
//! (model − criterion)/criterion: positive when the model is the stronger (or dilates more).

use serde::Serialize;

use super::clash;
use super::mode::{self, Mode};
use super::results::RunResult;
use super::spec::CriteriaInputs;
use crate::criteria::{BartonChoubey, LadanyiArchambault, Patton};
use crate::joints::jrc::jrc_class;

/// What a profile is to the criteria.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ProfileKind {
    Planar,
    SawTooth { base_angle_deg: f64 },
    Jrc { jrc: f64 },
}

pub fn profile_kind(profile: &str) -> Option<ProfileKind> {
    if profile == "planar" {
        return Some(ProfileKind::Planar);
    }
    if let Some(a) = profile.strip_prefix("sawtooth") {
        return a
            .parse()
            .ok()
            .map(|base_angle_deg| ProfileKind::SawTooth { base_angle_deg });
    }
    jrc_class(profile).map(|c| ProfileKind::Jrc { jrc: c.jrc })
}

/// The criteria's predictions at one normal stress; `None` where a criterion does not
/// apply to the profile or has no value there (Barton–Choubey above JCS).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Predictions {
    pub coulomb_mpa: Option<f64>,
    pub patton_mpa: Option<f64>,
    pub ladanyi_archambault_mpa: Option<f64>,
    pub barton_choubey_mpa: Option<f64>,
    pub barton_choubey_dilation_deg: Option<f64>,
}

pub fn patton(c: &CriteriaInputs, i_deg: f64) -> Patton {
    Patton {
        phi_mu_deg: c.basic_friction_deg,
        i_deg,
        cj_mpa: 0.0,
        phi_r_deg: c.basic_friction_deg,
        sigma_transition_mpa: f64::INFINITY,
    }
}

pub fn ladanyi_archambault(c: &CriteriaInputs, i_deg: f64) -> LadanyiArchambault {
    LadanyiArchambault::new(
        c.basic_friction_deg,
        i_deg,
        c.ucs_mpa,
        c.n(),
        c.transition_stress_mpa,
    )
}

pub fn barton_choubey(c: &CriteriaInputs, jrc: f64) -> BartonChoubey {
    BartonChoubey {
        jrc,
        jcs_mpa: c.jcs(),
        phi_r_deg: c.basic_friction_deg,
    }
}

pub fn predict(kind: Option<ProfileKind>, c: &CriteriaInputs, sn: f64) -> Predictions {
    let mut p = Predictions::default();
    match kind {
        Some(ProfileKind::Planar) => {
            p.coulomb_mpa = Some(sn * c.basic_friction_deg.to_radians().tan());
        }
        Some(ProfileKind::SawTooth { base_angle_deg: i }) => {
            p.patton_mpa = patton(c, i).shear_strength_mpa(sn).ok();
            p.ladanyi_archambault_mpa = ladanyi_archambault(c, i).shear_strength_mpa(sn).ok();
        }
        Some(ProfileKind::Jrc { jrc }) => {
            let bc = barton_choubey(c, jrc);
            p.barton_choubey_mpa = bc.shear_strength_mpa(sn).ok();
            p.barton_choubey_dilation_deg = bc.peak_dilation_deg(sn).ok();
        }
        None => {}
    }
    p
}

/// The criterion curves of a profile from 0 to `max_sn` (Barton–Choubey from a twentieth
/// of it: its log diverges at 0), for the envelope figures.
pub fn criterion_curves(
    kind: Option<ProfileKind>,
    c: &CriteriaInputs,
    max_sn: f64,
) -> Vec<(String, Vec<[f64; 2]>)> {
    let xs = |from: f64| -> Vec<f64> {
        (0..=60)
            .map(|k| from + (max_sn - from) * k as f64 / 60.0)
            .collect()
    };
    let curve = |name: &str, from: f64, f: &dyn Fn(f64) -> Option<f64>| {
        let pts: Vec<[f64; 2]> = xs(from)
            .into_iter()
            .filter_map(|x| f(x).map(|y| [x, y]))
            .collect();
        (name.to_string(), pts)
    };
    match kind {
        Some(ProfileKind::Planar) => vec![curve("Coulomb τ = σn tan φb", 0.0, &|s| {
            predict(kind, c, s).coulomb_mpa
        })],
        Some(ProfileKind::SawTooth { .. }) => vec![
            curve("Patton (sliding)", 0.0, &|s| predict(kind, c, s).patton_mpa),
            curve("Ladanyi–Archambault", 0.0, &|s| {
                predict(kind, c, s).ladanyi_archambault_mpa
            }),
        ],
        Some(ProfileKind::Jrc { .. }) => vec![curve("Barton–Choubey", max_sn / 20.0, &|s| {
            predict(kind, c, s).barton_choubey_mpa
        })],
        None => Vec::new(),
    }
}

/// One row of `results.csv`.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct RunRow {
    pub run: String,
    /// The study variant ("" and left out of the file in a study without variants).
    #[serde(skip_serializing_if = "String::is_empty")]
    pub variant: String,
    pub profile: String,
    pub method: String,
    pub normal_stress_mpa: f64,
    pub seed: u64,
    pub peak_shear_stress_mpa: f64,
    pub shear_disp_at_peak_mm: f64,
    pub peak_dilation_deg: f64,
    pub residual_shear_stress_mpa: f64,
    /// (peak − residual)/peak.
    pub post_peak_drop: f64,
    pub cracks_tensile: u64,
    pub cracks_shear: u64,
    pub cracks_tensile_at_peak: u64,
    pub cracks_shear_at_peak: u64,
    pub cracks_per_mm: f64,
    /// Broken bonds per particle diameter of joint (see `mode`).
    pub cracks_per_diameter: f64,
    pub mode: &'static str,
    pub coulomb_mpa: Option<f64>,
    pub coulomb_error: Option<f64>,
    pub patton_mpa: Option<f64>,
    pub patton_error: Option<f64>,
    pub ladanyi_archambault_mpa: Option<f64>,
    pub ladanyi_archambault_error: Option<f64>,
    pub barton_choubey_mpa: Option<f64>,
    pub barton_choubey_error: Option<f64>,
    pub barton_choubey_dilation_deg: Option<f64>,
    pub barton_choubey_dilation_error: Option<f64>,
    /// Shear at which a box wall reaches into the other block (see `clash`), if within
    /// the test; the peak before it, and whether the peak lies past it.
    pub box_clash_mm: Option<f64>,
    pub peak_before_clash_mpa: Option<f64>,
    pub peak_past_clash: bool,
    pub particles: usize,
    /// The run's own time: loading, consolidation and shear. In a study the genesis is
    /// shared by the runs of a specimen (`study::specimens`) and is not in it.
    pub wall_seconds: f64,
    #[serde(skip)]
    pub mode_kind: Mode,
}

fn rel(model: f64, criterion: Option<f64>) -> Option<f64> {
    criterion
        .filter(|c| c.abs() > 1e-12)
        .map(|c| (model - c) / c)
}

pub fn run_row(r: &RunResult, c: &CriteriaInputs) -> RunRow {
    let s = &r.summary;
    let cracks = s.cracks_tensile + s.cracks_shear;
    let rho = mode::cracks_per_diameter(cracks, r.joint_length_mm(), r.mean_diameter_mm());
    let drop = mode::post_peak_drop(s.peak_shear_stress_mpa, s.residual_shear_stress_mpa);
    let m = mode::classify(rho, drop);
    let p = predict(profile_kind(&r.run.profile), c, r.run.normal_stress_mpa);
    let tau = s.peak_shear_stress_mpa;
    let clash = clash::box_clash_mm(&r.run.spec, &r.history);
    RunRow {
        run: r.run.name.clone(),
        variant: r.run.variant.clone(),
        profile: r.run.profile.clone(),
        method: r.run.method.clone(),
        normal_stress_mpa: r.run.normal_stress_mpa,
        seed: r.run.seed,
        peak_shear_stress_mpa: tau,
        shear_disp_at_peak_mm: s.shear_disp_at_peak_mm,
        peak_dilation_deg: s.peak_dilation_deg,
        residual_shear_stress_mpa: s.residual_shear_stress_mpa,
        post_peak_drop: drop,
        cracks_tensile: s.cracks_tensile,
        cracks_shear: s.cracks_shear,
        cracks_tensile_at_peak: s.cracks_tensile_at_peak,
        cracks_shear_at_peak: s.cracks_shear_at_peak,
        cracks_per_mm: cracks as f64 / r.joint_length_mm(),
        cracks_per_diameter: rho,
        mode: m.name(),
        coulomb_mpa: p.coulomb_mpa,
        coulomb_error: rel(tau, p.coulomb_mpa),
        patton_mpa: p.patton_mpa,
        patton_error: rel(tau, p.patton_mpa),
        ladanyi_archambault_mpa: p.ladanyi_archambault_mpa,
        ladanyi_archambault_error: rel(tau, p.ladanyi_archambault_mpa),
        barton_choubey_mpa: p.barton_choubey_mpa,
        barton_choubey_error: rel(tau, p.barton_choubey_mpa),
        barton_choubey_dilation_deg: p.barton_choubey_dilation_deg,
        barton_choubey_dilation_error: rel(s.peak_dilation_deg, p.barton_choubey_dilation_deg),
        box_clash_mm: clash,
        peak_before_clash_mpa: clash.and_then(|u| clash::peak_before_mpa(&r.history, u)),
        peak_past_clash: clash.is_some_and(|u| s.shear_disp_at_peak_mm >= u),
        particles: s.particles,
        wall_seconds: s.wall_seconds,
        mode_kind: m,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_profile_gets_its_criteria() {
        let c = CriteriaInputs::default();
        assert_eq!(profile_kind("planar"), Some(ProfileKind::Planar));
        assert_eq!(
            profile_kind("sawtooth25"),
            Some(ProfileKind::SawTooth {
                base_angle_deg: 25.0
            })
        );
        assert_eq!(
            profile_kind("jrc18-20"),
            Some(ProfileKind::Jrc { jrc: 18.7 })
        );
        // Planar at 2 MPa: 2·tan 37.62° = 1.5413.
        let p = predict(profile_kind("planar"), &c, 2.0);
        assert!((p.coulomb_mpa.unwrap() - 1.5413).abs() < 1e-3);
        assert!(p.patton_mpa.is_none() && p.barton_choubey_mpa.is_none());
        // Saw-tooth 15° at 1 MPa: tan(52.62°) = 1.3089.
        let p = predict(profile_kind("sawtooth15"), &c, 1.0);
        assert!((p.patton_mpa.unwrap() - 1.3089).abs() < 1e-3);
        assert!(p.ladanyi_archambault_mpa.unwrap() > p.patton_mpa.unwrap());
        // JRC 18.7 at 1 MPa: 37.62 + 18.7·log10(27.4) = 64.51°, τ = 2.0971.
        let p = predict(profile_kind("jrc18-20"), &c, 1.0);
        assert!((p.barton_choubey_mpa.unwrap() - 2.0971).abs() < 1e-3);
        // Above JCS Barton–Choubey has no value.
        assert!(
            predict(profile_kind("jrc2-4"), &c, 30.0)
                .barton_choubey_mpa
                .is_none()
        );
        assert_eq!(
            rel(1.1, Some(1.0)).map(|e| (e * 1e6).round()),
            Some(100000.0)
        );
    }
}
