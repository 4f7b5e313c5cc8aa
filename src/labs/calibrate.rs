//! Automatic inverse calibration of the bonded-particle micro-properties against a rock's
//! UCS, E and ν, in the order the study follows (docs/model.md, "Rock calibration"; after
//! Potyondy & Cundall): moduli for E, stiffness ratios for ν, bond strengths for UCS. Each
//! iteration runs the uniaxial test on several seeds and updates all three groups from the
//! seed means; E scales linearly with the moduli, UCS nearly linearly with the strengths,
//! and ν is found by a secant search on the logarithm of the stiffness ratio.

use serde::{Deserialize, Serialize};

use super::common::{LabError, Silent};
use super::uniaxial::{self, UniaxialResult, UniaxialSpec};
use crate::material::{BondModel, RockMaterial};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationTargets {
    pub ucs_mpa: f64,
    pub youngs_modulus_gpa: f64,
    pub poisson_ratio: f64,
    /// Accepted relative error of UCS and E, and absolute error of ν.
    pub ucs_tolerance: f64,
    pub modulus_tolerance: f64,
    pub poisson_tolerance: f64,
}

impl CalibrationTargets {
    /// Hawkesbury sandstone, the study's Table 2 laboratory values, with the acceptance
    /// bands of issue 3 (UCS 3%, E 5%, ν 0.03) tightened to half so the ten-seed check
    /// that follows calibration has room for sampling scatter.
    pub fn hawkesbury() -> Self {
        CalibrationTargets {
            ucs_mpa: 27.4,
            youngs_modulus_gpa: 4.2,
            poisson_ratio: 0.2,
            ucs_tolerance: 0.015,
            modulus_tolerance: 0.025,
            poisson_tolerance: 0.015,
        }
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    pub mean: f64,
    pub sd: f64,
}

impl Stats {
    pub fn of(xs: &[f64]) -> Stats {
        let n = xs.len().max(1) as f64;
        let mean = xs.iter().sum::<f64>() / n;
        let var = if xs.len() > 1 {
            xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)
        } else {
            0.0
        };
        Stats {
            mean,
            sd: var.sqrt(),
        }
    }

    /// Coefficient of variation in per cent.
    pub fn cv_percent(&self) -> f64 {
        if self.mean != 0.0 {
            100.0 * self.sd / self.mean.abs()
        } else {
            0.0
        }
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MacroProperties {
    pub ucs_mpa: Stats,
    pub youngs_modulus_gpa: Stats,
    pub poisson_ratio: Stats,
    pub seeds: Vec<u64>,
}

impl MacroProperties {
    pub fn from_results(results: &[UniaxialResult], seeds: Vec<u64>) -> Self {
        let pick =
            |f: fn(&UniaxialResult) -> f64| Stats::of(&results.iter().map(f).collect::<Vec<_>>());
        MacroProperties {
            ucs_mpa: pick(|r| r.ucs_mpa),
            youngs_modulus_gpa: pick(|r| r.youngs_modulus_gpa),
            poisson_ratio: pick(|r| r.poisson_ratio),
            seeds,
        }
    }

    /// The study's Table 2 layout: average, SD and CV of each property.
    pub fn table(&self, lab: Option<&CalibrationTargets>) -> String {
        let mut s = String::from("| | UCS (MPa) | E (GPa) | ν |\n|---|---|---|---|\n");
        if let Some(t) = lab {
            s += &format!(
                "| laboratory | {:.2} | {:.2} | {:.3} |\n",
                t.ucs_mpa, t.youngs_modulus_gpa, t.poisson_ratio
            );
        }
        let (u, e, n) = (&self.ucs_mpa, &self.youngs_modulus_gpa, &self.poisson_ratio);
        s += &format!(
            "| model average | {:.2} | {:.3} | {:.3} |\n",
            u.mean, e.mean, n.mean
        );
        s += &format!("| model SD | {:.2} | {:.3} | {:.4} |\n", u.sd, e.sd, n.sd);
        s += &format!(
            "| model CV (%) | {:.2} | {:.2} | {:.2} |\n",
            u.cv_percent(),
            e.cv_percent(),
            n.cv_percent()
        );
        s
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Iteration {
    pub number: usize,
    pub material: Option<RockMaterial>,
    pub measured: MacroProperties,
    pub converged: bool,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CalibrationResult {
    pub material: Option<RockMaterial>,
    pub iterations: Vec<Iteration>,
    pub converged: bool,
}

/// Runs the uniaxial test of `base` (its material replaced) once per seed; `on_test`
/// sees each result as it comes (a full-size test takes minutes).
pub fn measure(
    base: &UniaxialSpec,
    material: &RockMaterial,
    seeds: &[u64],
    on_test: &mut dyn FnMut(u64, &UniaxialResult),
) -> Result<(MacroProperties, Vec<UniaxialResult>), LabError> {
    let mut results = Vec::new();
    for &seed in seeds {
        let mut spec = base.clone();
        spec.material = material.clone();
        spec.sample.seed = seed;
        let r = uniaxial::run(&spec, &mut Silent)?;
        on_test(seed, &r);
        results.push(r);
    }
    Ok((
        MacroProperties::from_results(&results, seeds.to_vec()),
        results,
    ))
}

fn stiffness_ratio(m: &RockMaterial) -> f64 {
    m.ball_kn_over_ks
}

/// The three update rules, applied in the study's order.
fn update(
    m: &RockMaterial,
    got: &MacroProperties,
    t: &CalibrationTargets,
    nu_history: &[(f64, f64)],
) -> RockMaterial {
    let mut next = m.clone();
    // 1. E is proportional to the moduli (ball and bond alike).
    let e_scale = t.youngs_modulus_gpa / got.youngs_modulus_gpa.mean.max(1e-6);
    next.ball_modulus_gpa *= e_scale;
    // 2. ν rises with k_n/k_s: secant on ln(ratio) once two points exist, else a first
    //    step of Δln r = 4 Δν (PFC2D's ν grows by about 0.2 per decade of the ratio).
    let r = stiffness_ratio(m).ln();
    let dnu = t.poisson_ratio - got.poisson_ratio.mean;
    let new_ln = match nu_history {
        [.., (r0, n0), (r1, n1)] if (n1 - n0).abs() > 1e-4 && (r1 - r0).abs() > 1e-6 => {
            r1 + (t.poisson_ratio - n1) * (r1 - r0) / (n1 - n0)
        }
        _ => r + 4.0 * dnu,
    };
    let ratio = new_ln.clamp(r - 0.7, r + 0.7).exp().clamp(1.0, 10.0);
    next.ball_kn_over_ks = ratio;
    // 3. UCS scales with the bond strengths (means and SDs together, the CV kept).
    let s_scale = t.ucs_mpa / got.ucs_mpa.mean.max(1e-6);
    if let BondModel::Parallel {
        modulus_gpa,
        kn_over_ks,
        tensile_strength_mpa,
        shear_strength_mpa,
        ..
    } = &mut next.bond
    {
        *modulus_gpa *= e_scale;
        *kn_over_ks = ratio;
        for s in [tensile_strength_mpa, shear_strength_mpa] {
            s.mean *= s_scale;
            s.sd *= s_scale;
        }
    }
    if let BondModel::Contact {
        tensile_strength_mpa,
        shear_strength_mpa,
    } = &mut next.bond
    {
        for s in [tensile_strength_mpa, shear_strength_mpa] {
            s.mean *= s_scale;
            s.sd *= s_scale;
        }
    }
    next
}

fn converged(got: &MacroProperties, t: &CalibrationTargets) -> bool {
    (got.ucs_mpa.mean / t.ucs_mpa - 1.0).abs() <= t.ucs_tolerance
        && (got.youngs_modulus_gpa.mean / t.youngs_modulus_gpa - 1.0).abs() <= t.modulus_tolerance
        && (got.poisson_ratio.mean - t.poisson_ratio).abs() <= t.poisson_tolerance
}

/// Iterates until every target is met or `max_iterations` pass; `report` sees each
/// iteration as it finishes.
pub fn calibrate(
    base: &UniaxialSpec,
    start: &RockMaterial,
    targets: &CalibrationTargets,
    seeds: &[u64],
    max_iterations: usize,
    report: &mut dyn FnMut(&Iteration),
    on_test: &mut dyn FnMut(u64, &UniaxialResult),
) -> Result<CalibrationResult, LabError> {
    let mut m = start.clone();
    let mut out = CalibrationResult::default();
    let mut nu_history: Vec<(f64, f64)> = Vec::new();
    for number in 1..=max_iterations {
        let (got, _) = measure(base, &m, seeds, on_test)?;
        nu_history.push((stiffness_ratio(&m).ln(), got.poisson_ratio.mean));
        let ok = converged(&got, targets);
        let it = Iteration {
            number,
            material: Some(m.clone()),
            measured: got.clone(),
            converged: ok,
        };
        report(&it);
        out.iterations.push(it);
        if ok {
            out.converged = true;
            break;
        }
        m = update(&m, &got, targets, &nu_history);
    }
    out.material = Some(m);
    Ok(out)
}
