//! Envelope fits through (σn, τ) points in MPa: a least-squares straight line
//! τ = c + σn·tan φ, and a bilinear envelope of two such lines with the best breakpoint
//! (the study's Fig. 6 reports its envelopes this way).

use serde::{Deserialize, Serialize};

use super::CriterionError;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LineFit {
    /// Intercept c (MPa).
    pub cohesion_mpa: f64,
    /// Slope tan φ.
    pub slope: f64,
    /// φ = atan(slope), degrees (negative for a falling line).
    pub friction_angle_deg: f64,
    /// Coefficient of determination 1 − SS_res/SS_tot (1 when all τ are equal and fitted).
    pub r_squared: f64,
    /// Sum of squared residuals (MPa²).
    pub sse: f64,
    pub points: usize,
}

impl LineFit {
    pub fn shear_stress_mpa(&self, sigma_n_mpa: f64) -> f64 {
        self.cohesion_mpa + self.slope * sigma_n_mpa
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BilinearFit {
    /// The line through the low-stress points.
    pub low: LineFit,
    /// The line through the high-stress points.
    pub high: LineFit,
    /// Largest σn of the low group and smallest σn of the high group.
    pub split_mpa: (f64, f64),
    /// σn where the two lines cross, (c_high − c_low)/(slope_low − slope_high); `None`
    /// when they are parallel. It may lie outside `split_mpa`: the lines are fitted
    /// independently, as in the study's figures.
    pub transition_stress_mpa: Option<f64>,
    /// Total squared residual of both lines (MPa²).
    pub sse: f64,
    /// 1 − sse/SS_tot over all points.
    pub r_squared: f64,
}

const LINE: &str = "line fit";
const BILINEAR: &str = "bilinear fit";

fn fit_error(fit: &'static str, message: String) -> CriterionError {
    CriterionError::Fit { fit, message }
}

fn check_points(fit: &'static str, points: &[(f64, f64)]) -> Result<(), CriterionError> {
    for (k, &(s, t)) in points.iter().enumerate() {
        if !(s.is_finite() && t.is_finite()) {
            return Err(fit_error(
                fit,
                format!("point {k} (sigma_n = {s}, tau = {t}) is not finite; allowed: finite MPa"),
            ));
        }
    }
    Ok(())
}

/// Least-squares τ = c + σn·tan φ. Needs two distinct σn.
pub fn fit_line(points: &[(f64, f64)]) -> Result<LineFit, CriterionError> {
    check_points(LINE, points)?;
    let n = points.len();
    if n < 2 {
        return Err(fit_error(
            LINE,
            format!("{n} point(s); allowed: at least 2 with distinct sigma_n"),
        ));
    }
    let nf = n as f64;
    let mx = points.iter().map(|p| p.0).sum::<f64>() / nf;
    let my = points.iter().map(|p| p.1).sum::<f64>() / nf;
    let sxx: f64 = points.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let syy: f64 = points.iter().map(|p| (p.1 - my) * (p.1 - my)).sum();
    if sxx <= 0.0 {
        return Err(fit_error(
            LINE,
            format!("all {n} points have sigma_n = {mx} MPa; allowed: at least 2 distinct sigma_n"),
        ));
    }
    let slope = sxy / sxx;
    let cohesion = my - slope * mx;
    let sse: f64 = points
        .iter()
        .map(|p| {
            let r = p.1 - (cohesion + slope * p.0);
            r * r
        })
        .sum();
    let r_squared = if syy > 0.0 { 1.0 - sse / syy } else { 1.0 };
    Ok(LineFit {
        cohesion_mpa: cohesion,
        slope,
        friction_angle_deg: slope.atan().to_degrees(),
        r_squared,
        sse,
        points: n,
    })
}

/// Two lines, one through the points below a breakpoint and one through those above,
/// with the breakpoint that minimises the total squared residual. Every split between two
/// distinct σn that leaves each side two distinct σn is tried, so repeated tests at one σn
/// always stay in the same group. Needs at least two distinct σn on each side.
pub fn fit_bilinear(points: &[(f64, f64)]) -> Result<BilinearFit, CriterionError> {
    check_points(BILINEAR, points)?;
    let mut sorted = points.to_vec();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best: Option<(f64, usize, LineFit, LineFit)> = None;
    for split in 1..sorted.len() {
        if sorted[split - 1].0 == sorted[split].0 {
            continue;
        }
        let (lo, hi) = sorted.split_at(split);
        let (Ok(low), Ok(high)) = (fit_line(lo), fit_line(hi)) else {
            continue;
        };
        let sse = low.sse + high.sse;
        if best.as_ref().is_none_or(|b| sse < b.0) {
            best = Some((sse, split, low, high));
        }
    }
    let Some((sse, split, low, high)) = best else {
        return Err(fit_error(
            BILINEAR,
            format!(
                "{} point(s) cannot be split into two groups of at least 2 distinct sigma_n each",
                points.len()
            ),
        ));
    };
    let my = sorted.iter().map(|p| p.1).sum::<f64>() / sorted.len() as f64;
    let syy: f64 = sorted.iter().map(|p| (p.1 - my) * (p.1 - my)).sum();
    let dslope = low.slope - high.slope;
    let transition = (dslope != 0.0)
        .then(|| (high.cohesion_mpa - low.cohesion_mpa) / dslope)
        .filter(|t| t.is_finite());
    Ok(BilinearFit {
        low,
        high,
        split_mpa: (sorted[split - 1].0, sorted[split].0),
        transition_stress_mpa: transition,
        sse,
        r_squared: if syy > 0.0 { 1.0 - sse / syy } else { 1.0 },
    })
}
