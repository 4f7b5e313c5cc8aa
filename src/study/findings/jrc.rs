//! The JRC findings (docs/model.md, "Study findings and figures"; Figs. 20–22):
//! Barton–Choubey strength and peak dilation per class, dilation against σn, Fig. 22's
//! crack history, and "most classes within 15%".

use super::sawtooth::falls_with_stress;
use super::{Finding, Group, Verdict, finding, num, pct};
use crate::study::analysis::{ProfileKind, profile_kind};

pub(super) fn findings(g: &Group, out: &mut Vec<Finding>) {
    let e = g.envelope;
    let over = matches!(g.profile, "jrc6-8" | "jrc8-10");
    if let (Some(abs), Some(signed)) =
        (e.barton_choubey_mean_abs_error, e.barton_choubey_mean_error)
    {
        let measured = format!(
            "mean error {}, mean |error| {:.1}%",
            pct(signed),
            100.0 * abs
        );
        out.push(if over {
            finding(
                g.name,
                "peak strength slightly above Barton–Choubey (ours: mean error in (0, +25%])",
                measured,
                Verdict::of(signed > 0.0 && signed <= 0.25),
            )
        } else {
            finding(
                g.name,
                "peak strength matches Barton–Choubey (within 15%)",
                measured,
                Verdict::of(abs <= 0.15),
            )
        });
    }
    let dil: Vec<(f64, f64, f64)> = g
        .rows
        .iter()
        .filter_map(|r| {
            r.barton_choubey_dilation_deg
                .map(|p| (r.normal_stress_mpa, r.peak_dilation_deg, p))
        })
        .collect();
    if !dil.is_empty() {
        let listed = dil
            .iter()
            .map(|(s, m, p)| format!("{} MPa {:.1}° vs {:.1}°", num(*s), m, p))
            .collect::<Vec<_>>()
            .join(", ");
        let mean_signed = e.barton_choubey_dilation_mean_error.unwrap_or(0.0);
        let lowest = dil.iter().min_by(|a, b| a.0.total_cmp(&b.0)).unwrap();
        let (text, verdict) = match g.profile {
            "jrc4-6" | "jrc6-8" => (
                "peak dilation below Barton–Choubey's".to_string(),
                Verdict::of(mean_signed < 0.0),
            ),
            "jrc12-14" | "jrc18-20" => (
                "peak dilation above Barton–Choubey's at low σn".to_string(),
                Verdict::of(lowest.1 > lowest.2),
            ),
            "jrc0-2" | "jrc2-4" => (
                "peak dilation very small, as Barton–Choubey's (ours: below 5°)".to_string(),
                Verdict::of(dil.iter().all(|d| d.1 < 5.0)),
            ),
            _ => (
                "peak dilation close to Barton–Choubey's (ours: mean |error| within 30%)"
                    .to_string(),
                Verdict::of(
                    dil.iter().map(|d| ((d.1 - d.2) / d.2).abs()).sum::<f64>() / dil.len() as f64
                        <= 0.30,
                ),
            ),
        };
        out.push(finding(
            g.name,
            &text,
            format!("model vs B–C: {listed}"),
            verdict,
        ));
    }
    falls_with_stress(g, out);
    if g.profile == "jrc18-20" {
        fig22(g, out);
    }
}

/// Fig. 22, JRC 18–20 at 4 MPa: few cracks before 0.5 mm, many from the peak on.
fn fig22(g: &Group, out: &mut Vec<Finding>) {
    let Some((r, res)) = g
        .rows
        .iter()
        .zip(&g.results)
        .find(|(r, _)| r.normal_stress_mpa == 4.0)
    else {
        return;
    };
    let total = r.cracks_tensile + r.cracks_shear;
    let early = res
        .history
        .iter()
        .take_while(|h| h.shear_disp_mm <= 0.5)
        .last()
        .map_or(0, |h| h.cracks_tensile + h.cracks_shear);
    let at_peak = r.cracks_tensile_at_peak + r.cracks_shear_at_peak;
    out.push(finding(
        g.name,
        "at 4 MPa few cracks before 0.5 mm (ours: ≤ 10% of all) and most after the peak",
        format!("{early} cracks by 0.5 mm, {at_peak} by the peak, {total} in all"),
        Verdict::of(total > 0 && early as f64 <= 0.1 * total as f64 && total - at_peak > at_peak),
    ));
}

/// "Barton–Choubey peak strength within 15% for most JRC classes" (issue 5).
pub(super) fn across(groups: &[Group], out: &mut Vec<Finding>) {
    let errs: Vec<(&str, f64)> = groups
        .iter()
        .filter(|g| g.method == "genesis")
        .filter_map(|g| match profile_kind(g.profile) {
            Some(ProfileKind::Jrc { .. }) => g
                .envelope
                .barton_choubey_mean_abs_error
                .map(|e| (g.profile, e)),
            _ => None,
        })
        .collect();
    if errs.len() < 2 {
        return;
    }
    let within = errs.iter().filter(|e| e.1 <= 0.15).count();
    out.push(finding(
        "JRC profiles, genesis",
        "peak strength within 15% of Barton–Choubey for most JRC classes",
        format!("{within} of {} classes within 15%", errs.len()),
        Verdict::of(2 * within > errs.len()),
    ));
}
