//! The study's tables as Markdown (the CSV files are the rows serialised as they are):
//! per run, per group's envelope, and the findings beside the paper's.

use super::analysis::RunRow;
use super::envelopes::EnvelopeRow;
use super::findings::Finding;

fn f(x: f64, decimals: usize) -> String {
    format!("{x:.decimals$}")
}

fn opt(x: Option<f64>, decimals: usize) -> String {
    x.map_or("—".into(), |x| f(x, decimals))
}

fn pct(x: Option<f64>) -> String {
    x.map_or("—".into(), |x| format!("{:+.1}%", 100.0 * x))
}

/// Markdown cells may not hold a bare `|`.
fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

/// "Patton 1.309 (+4.6%); L–A 1.452 (−5.2%)": each applicable criterion and its error.
/// A list as the reports print it: `0.5, 1, 2`.
pub fn joined<T: ToString>(xs: &[T]) -> String {
    xs.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

pub fn criteria_cell(r: &RunRow) -> String {
    let mut parts = Vec::new();
    let mut add = |name: &str, v: Option<f64>, e: Option<f64>, unit: &str| {
        if let Some(v) = v {
            parts.push(format!("{name} {v:.3}{unit} ({})", pct(e)));
        }
    };
    add("Coulomb", r.coulomb_mpa, r.coulomb_error, "");
    add("Patton", r.patton_mpa, r.patton_error, "");
    add(
        "L–A",
        r.ladanyi_archambault_mpa,
        r.ladanyi_archambault_error,
        "",
    );
    add("B–C", r.barton_choubey_mpa, r.barton_choubey_error, "");
    add(
        "B–C dn",
        r.barton_choubey_dilation_deg,
        r.barton_choubey_dilation_error,
        "°",
    );
    if parts.is_empty() {
        "—".into()
    } else {
        parts.join("; ")
    }
}

pub fn results_markdown(rows: &[RunRow]) -> String {
    let mut s = String::from(
        "| run | σn (MPa) | τp (MPa) | u at peak (mm) | peak dilation (°) | τr (MPa) | drop | cracks T / S (at peak) | cracks per diameter | mode | criteria (MPa, error) | box clash from (mm): τ before |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let clash = match r.box_clash_mm {
            None => "—".to_string(),
            Some(u) => format!("{u:.2}: {}", opt(r.peak_before_clash_mpa, 3)),
        };
        s.push_str(&format!(
            "| {} | {} | {}{} | {} | {} | {} | {:.0}% | {} / {} ({} / {}) | {} | {} | {} | {} |\n",
            cell(&r.run),
            r.normal_stress_mpa,
            f(r.peak_shear_stress_mpa, 3),
            if r.peak_past_clash { " †" } else { "" },
            f(r.shear_disp_at_peak_mm, 2),
            f(r.peak_dilation_deg, 1),
            f(r.residual_shear_stress_mpa, 3),
            100.0 * r.post_peak_drop,
            r.cracks_tensile,
            r.cracks_shear,
            r.cracks_tensile_at_peak,
            r.cracks_shear_at_peak,
            f(r.cracks_per_diameter, 3),
            r.mode,
            cell(&criteria_cell(r)),
            clash,
        ));
    }
    s
}

fn line(c: Option<f64>, slope: Option<f64>) -> String {
    match (c, slope) {
        (Some(c), Some(m)) => format!("τ = {m:.3}σn {c:+.3}"),
        _ => "—".into(),
    }
}

pub fn envelopes_markdown(envs: &[EnvelopeRow]) -> String {
    let mut s = String::from(
        "| group | runs | line fit (R²) | low-σn line | high-σn line | lines cross at (MPa) | first non-sliding σn (MPa) | Patton, sliding runs | L–A | B–C strength | B–C dilation | Coulomb |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let mean_abs = |x: Option<f64>| x.map_or("—".into(), |x| format!("{:.1}%", 100.0 * x));
    for e in envs {
        s.push_str(&format!(
            "| {} | {} | {} ({}) | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            cell(&e.group),
            e.runs,
            line(e.line_cohesion_mpa, e.line_slope),
            opt(e.line_r_squared, 3),
            line(e.low_cohesion_mpa, e.low_slope),
            line(e.high_cohesion_mpa, e.high_slope),
            opt(e.bilinear_transition_mpa, 2),
            opt(e.mode_transition_mpa, 2),
            mean_abs(e.patton_sliding_mean_abs_error),
            mean_abs(e.ladanyi_archambault_mean_abs_error),
            match e.barton_choubey_mean_abs_error {
                Some(_) => format!(
                    "{} (mean {})",
                    mean_abs(e.barton_choubey_mean_abs_error),
                    pct(e.barton_choubey_mean_error)
                ),
                None => "—".into(),
            },
            pct(e.barton_choubey_dilation_mean_error),
            mean_abs(e.coulomb_mean_abs_error),
        ));
    }
    s
}

pub fn findings_markdown(findings: &[Finding]) -> String {
    if findings.is_empty() {
        return "The study published no finding for these groups.\n".into();
    }
    let mut s =
        String::from("| scope | the study found | measured here | verdict |\n|---|---|---|---|\n");
    for x in findings {
        s.push_str(&format!(
            "| {} | {} | {} | {} |\n",
            cell(&x.scope),
            cell(&x.published),
            cell(&x.measured),
            x.verdict.mark()
        ));
    }
    s
}
