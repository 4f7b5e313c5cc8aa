//! Per (profile, method) group: the peak-strength envelope fitted as a line and, with at
//! least two normal stresses on each side, as two lines with the best breakpoint (the
//! study's Fig. 6 way); the transition stress as where those lines cross, and as the
//! lowest normal stress whose run did not slide (the study's Figs. 14–17 way); and the
//! mean errors against the group's criteria.

use serde::Serialize;

use super::analysis::RunRow;
use super::mode::Mode;
use crate::criteria::{fit_bilinear, fit_line};

/// One row of `envelopes.csv`.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct EnvelopeRow {
    pub group: String,
    pub profile: String,
    pub method: String,
    pub runs: usize,
    pub line_cohesion_mpa: Option<f64>,
    pub line_slope: Option<f64>,
    pub line_friction_deg: Option<f64>,
    pub line_r_squared: Option<f64>,
    pub low_cohesion_mpa: Option<f64>,
    pub low_slope: Option<f64>,
    pub high_cohesion_mpa: Option<f64>,
    pub high_slope: Option<f64>,
    /// σn where the two fitted lines cross.
    pub bilinear_transition_mpa: Option<f64>,
    pub bilinear_r_squared: Option<f64>,
    /// The lowest σn at which a run did not slide.
    pub mode_transition_mpa: Option<f64>,
    /// Mean |relative error| over the runs that slid (Patton's branch).
    pub patton_sliding_mean_abs_error: Option<f64>,
    pub ladanyi_archambault_mean_abs_error: Option<f64>,
    pub barton_choubey_mean_abs_error: Option<f64>,
    /// Signed means: above 0 the model is stronger / dilates more than the criterion.
    pub barton_choubey_mean_error: Option<f64>,
    pub barton_choubey_dilation_mean_error: Option<f64>,
    pub coulomb_mean_abs_error: Option<f64>,
    /// The group's box clash (the same geometry for every run), and how many of its
    /// peaks lie past it.
    pub box_clash_mm: Option<f64>,
    pub peaks_past_clash: usize,
}

fn mean(v: impl Iterator<Item = f64>) -> Option<f64> {
    let (n, s) = v.fold((0usize, 0.0), |(n, s), x| (n + 1, s + x));
    (n > 0).then(|| s / n as f64)
}

/// The envelope of one group's rows (all of one profile and method).
pub fn envelope(group: &str, rows: &[&RunRow]) -> EnvelopeRow {
    let pts: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r.normal_stress_mpa, r.peak_shear_stress_mpa))
        .collect();
    let mut e = EnvelopeRow {
        group: group.to_string(),
        profile: rows.first().map(|r| r.profile.clone()).unwrap_or_default(),
        method: rows.first().map(|r| r.method.clone()).unwrap_or_default(),
        runs: rows.len(),
        ..EnvelopeRow::default()
    };
    if let Ok(l) = fit_line(&pts) {
        e.line_cohesion_mpa = Some(l.cohesion_mpa);
        e.line_slope = Some(l.slope);
        e.line_friction_deg = Some(l.friction_angle_deg);
        e.line_r_squared = Some(l.r_squared);
    }
    if let Ok(b) = fit_bilinear(&pts) {
        e.low_cohesion_mpa = Some(b.low.cohesion_mpa);
        e.low_slope = Some(b.low.slope);
        e.high_cohesion_mpa = Some(b.high.cohesion_mpa);
        e.high_slope = Some(b.high.slope);
        e.bilinear_transition_mpa = b.transition_stress_mpa;
        e.bilinear_r_squared = Some(b.r_squared);
    }
    e.mode_transition_mpa = rows
        .iter()
        .filter(|r| r.mode_kind != Mode::Sliding)
        .map(|r| r.normal_stress_mpa)
        .min_by(f64::total_cmp);
    e.patton_sliding_mean_abs_error = mean(
        rows.iter()
            .filter(|r| r.mode_kind == Mode::Sliding)
            .filter_map(|r| r.patton_error.map(f64::abs)),
    );
    e.ladanyi_archambault_mean_abs_error = mean(
        rows.iter()
            .filter_map(|r| r.ladanyi_archambault_error.map(f64::abs)),
    );
    e.barton_choubey_mean_abs_error = mean(
        rows.iter()
            .filter_map(|r| r.barton_choubey_error.map(f64::abs)),
    );
    e.barton_choubey_mean_error = mean(rows.iter().filter_map(|r| r.barton_choubey_error));
    e.barton_choubey_dilation_mean_error =
        mean(rows.iter().filter_map(|r| r.barton_choubey_dilation_error));
    e.coulomb_mean_abs_error = mean(rows.iter().filter_map(|r| r.coulomb_error.map(f64::abs)));
    e.box_clash_mm = rows
        .iter()
        .filter_map(|r| r.box_clash_mm)
        .min_by(f64::total_cmp);
    e.peaks_past_clash = rows.iter().filter(|r| r.peak_past_clash).count();
    e
}
