//! The seed scatter of a study with several seeds: per case (profile, method, σn), the
//! mean and sample standard deviation over its seeds of the numbers a run is judged by.
//! It is what a reference is quoted with (issue 16, item 1) and the floor below which a
//! difference between settings cannot be told from another seed; the frontier's
//! "ref SD" columns are the same numbers (`frontier::Numbers`, `frontier::mean_sd`).

use std::fmt::Write as _;

use serde::Serialize;

use super::frontier::{Numbers, case_key, case_keys, dilation_at_reference_peak, mean_sd};
use super::results::RunResult;

/// One case over its seeds. Standard deviations are empty below two seeds.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct ScatterRow {
    pub profile: String,
    pub method: String,
    pub normal_stress_mpa: f64,
    pub seeds: usize,
    pub peak_shear_stress_mpa: f64,
    pub peak_shear_stress_sd_mpa: Option<f64>,
    pub shear_disp_at_peak_mm: f64,
    pub shear_disp_at_peak_sd_mm: Option<f64>,
    pub peak_dilation_deg: f64,
    pub peak_dilation_sd_deg: Option<f64>,
    /// Each seed's dilation angle read at the seeds' mean displacement at peak, by the
    /// peak dilation's window (`frontier::dilation_at_reference_peak`), over the seeds:
    /// the dilation's scatter apart from where each flat-topped peak fell, which is what
    /// a frontier's error at the reference's peak reads against.
    /// None where no seed's history could be read there.
    pub dilation_at_mean_peak_deg: Option<f64>,
    pub dilation_at_mean_peak_sd_deg: Option<f64>,
    pub residual_shear_stress_mpa: f64,
    pub residual_shear_stress_sd_mpa: Option<f64>,
    pub cracks: f64,
    pub cracks_sd: Option<f64>,
}

/// The cases in the order their first run appears.
pub fn scatter(results: &[RunResult]) -> Vec<ScatterRow> {
    let keys = case_keys(results.iter().map(|r| &r.run));
    keys.into_iter()
        .map(|k| {
            let mine: Vec<&RunResult> = results.iter().filter(|r| case_key(&r.run) == k).collect();
            let runs: Vec<Numbers> = mine.iter().map(|r| Numbers::of(r)).collect();
            let stat = |f: fn(&Numbers) -> f64| mean_sd(&runs.iter().map(f).collect::<Vec<_>>());
            let (peak, peak_sd) = stat(|n| n.peak_mpa);
            let (disp, disp_sd) = stat(|n| n.disp_at_peak_mm);
            let (dil, dil_sd) = stat(|n| n.peak_dilation_deg);
            let at_mean: Vec<f64> = mine
                .iter()
                .filter_map(|r| dilation_at_reference_peak(r, disp))
                .collect();
            let (dil_at, dil_at_sd) = if at_mean.is_empty() {
                (None, None)
            } else {
                let (m, sd) = mean_sd(&at_mean);
                (Some(m), sd)
            };
            let (res, res_sd) = stat(|n| n.residual_mpa);
            let (cracks, cracks_sd) = stat(|n| n.cracks);
            ScatterRow {
                profile: k.0,
                method: k.1,
                normal_stress_mpa: f64::from_bits(k.2),
                seeds: runs.len(),
                peak_shear_stress_mpa: peak,
                peak_shear_stress_sd_mpa: peak_sd,
                shear_disp_at_peak_mm: disp,
                shear_disp_at_peak_sd_mm: disp_sd,
                peak_dilation_deg: dil,
                peak_dilation_sd_deg: dil_sd,
                dilation_at_mean_peak_deg: dil_at,
                dilation_at_mean_peak_sd_deg: dil_at_sd,
                residual_shear_stress_mpa: res,
                residual_shear_stress_sd_mpa: res_sd,
                cracks,
                cracks_sd,
            }
        })
        .collect()
}

/// `mean ± SD` with the SD also as % of the mean where asked; the mean alone for one seed.
fn pm(mean: f64, sd: Option<f64>, digits: usize, relative: bool) -> String {
    match sd {
        Some(s) if relative && mean.abs() > 0.0 => {
            format!("{mean:.digits$} ± {s:.digits$} ({:.1}%)", 100.0 * s / mean)
        }
        Some(s) => format!("{mean:.digits$} ± {s:.digits$}"),
        None => format!("{mean:.digits$}"),
    }
}

pub fn scatter_markdown(rows: &[ScatterRow]) -> String {
    let mut m = String::from(
        "| case | seeds | τp MPa | u at peak mm | peak dilation ° | dilation ° at the mean peak | τr MPa | cracks |\n|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let _ = writeln!(
            m,
            "| {}-{} at {} MPa | {} | {} | {} | {} | {} | {} | {} |",
            r.profile,
            r.method,
            r.normal_stress_mpa,
            r.seeds,
            pm(r.peak_shear_stress_mpa, r.peak_shear_stress_sd_mpa, 3, true),
            pm(
                r.shear_disp_at_peak_mm,
                r.shear_disp_at_peak_sd_mm,
                2,
                false
            ),
            pm(r.peak_dilation_deg, r.peak_dilation_sd_deg, 2, false),
            r.dilation_at_mean_peak_deg.map_or("—".into(), |m| pm(
                m,
                r.dilation_at_mean_peak_sd_deg,
                2,
                false
            )),
            pm(
                r.residual_shear_stress_mpa,
                r.residual_shear_stress_sd_mpa,
                3,
                true
            ),
            pm(r.cracks, r.cracks_sd, 0, true),
        );
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_seed_shows_its_mean_alone_and_several_their_sample_deviation() {
        assert_eq!(pm(3.9, None, 3, true), "3.900");
        // 3.912, 3.939, 3.834 (the JRC 10–12 references at 4 MPa): mean 3.895, sample SD
        // 0.0545, 1.4% of the mean.
        let (m, sd) = mean_sd(&[3.912, 3.939, 3.834]);
        assert_eq!(pm(m, sd, 3, true), "3.895 ± 0.055 (1.4%)");
        assert_eq!(pm(1.0, Some(0.25), 2, false), "1.00 ± 0.25");
    }
}
