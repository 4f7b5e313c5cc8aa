//! The saw-tooth findings (docs/model.md, "Study findings and figures"; Figs. 14–17): the
//! mode transition per base angle, Patton and Ladanyi–Archambault, dilation and peak
//! displacement against σn, the 2 MPa comparison, tensile cracks first, and the transition
//! falling with the angle.

use super::{Finding, Group, Verdict, finding, num, pct, trend};
use crate::study::analysis::{ProfileKind, RunRow, profile_kind};
use crate::study::mode::Mode;

fn modes(g: &Group) -> String {
    g.rows
        .iter()
        .map(|r| format!("{} MPa {}", num(r.normal_stress_mpa), r.mode))
        .collect::<Vec<_>>()
        .join(", ")
}

pub(super) fn findings(g: &Group, angle: f64, out: &mut Vec<Finding>) {
    let published = match angle as i64 {
        15 => Some(3.0),
        25 => Some(2.0),
        35 => Some(1.0),
        _ => None,
    };
    if let Some(t) = published {
        let text = format!("sliding below {} MPa, then wear and shearing off", num(t));
        let tested_above = g
            .rows
            .iter()
            .map(|r| r.normal_stress_mpa)
            .filter(|s| *s >= t)
            .min_by(f64::total_cmp);
        let measured = match g.envelope.mode_transition_mpa {
            Some(x) => format!("first non-sliding run at {} MPa ({})", num(x), modes(g)),
            None => format!("every run slid ({})", modes(g)),
        };
        let verdict = match (g.envelope.mode_transition_mpa, tested_above) {
            (_, None) => Verdict::NotJudged,
            (x, Some(first)) => Verdict::of(x == Some(first)),
        };
        let mut f = finding(g.name, &text, measured, verdict);
        f.clash_safe = super::transition_clear_of_clash(g);
        out.push(f);
    }
    let sliding: Vec<f64> = g
        .rows
        .iter()
        .filter(|r| r.mode_kind == Mode::Sliding)
        .filter_map(|r| r.patton_error)
        .collect();
    let worst = sliding.iter().copied().map(f64::abs).fold(0.0, f64::max);
    out.push(finding(
        g.name,
        "Patton's sliding branch matches the peaks of the runs that slide (within 10%)",
        if sliding.is_empty() {
            "no run slid".into()
        } else {
            format!(
                "{} sliding run(s): errors {}",
                sliding.len(),
                sliding
                    .iter()
                    .map(|e| pct(*e))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        },
        if sliding.is_empty() {
            Verdict::NotJudged
        } else {
            Verdict::of(worst <= 0.10)
        },
    ));
    if let Some(e) = g.envelope.ladanyi_archambault_mean_abs_error {
        out.push(finding(
            g.name,
            "good agreement with Ladanyi–Archambault (ours: mean |error| within 15%)",
            format!("mean |error| {:.1}%", 100.0 * e),
            Verdict::of(e <= 0.15),
        ));
    }
    falls_with_stress(g, out);
    if let Some(s) = trend(&g.rows, |r| r.shear_disp_at_peak_mm) {
        out.push(finding(
            g.name,
            "the shear displacement at the peak rises with σn",
            format!("slope {:+.3} mm/MPa", s),
            Verdict::of(s > 0.0),
        ));
    }
    let at2 = match angle as i64 {
        15 => Some((
            Mode::Sliding,
            "at 2 MPa the 15° joint slides with few cracks",
        )),
        25 => Some((
            Mode::AsperityWear,
            "at 2 MPa the 25° joint wears its first asperity",
        )),
        35 => Some((
            Mode::ShearingOff,
            "at 2 MPa the 35° joint shears its asperities off",
        )),
        _ => None,
    };
    if let Some((want, text)) = at2 {
        let runs: Vec<&&RunRow> = g
            .rows
            .iter()
            .filter(|r| r.normal_stress_mpa == 2.0)
            .collect();
        out.push(match runs.first() {
            None => finding(g.name, text, "no run at 2 MPa".into(), Verdict::NotJudged),
            Some(r) => finding(
                g.name,
                text,
                format!("{}, {} cracks", r.mode, r.cracks_tensile + r.cracks_shear),
                Verdict::of(runs.iter().all(|r| r.mode_kind == want)),
            ),
        });
    }
    tensile_first(g, out);
}

/// "Asperity damage starts with tensile cracks": the first record with cracks of every
/// damaged run has at least as many tensile as shear cracks.
fn tensile_first(g: &Group, out: &mut Vec<Finding>) {
    let firsts: Vec<(u64, u64)> = g
        .rows
        .iter()
        .zip(&g.results)
        .filter(|(r, _)| r.mode_kind != Mode::Sliding)
        .filter_map(|(_, res)| {
            res.history
                .iter()
                .find(|h| h.cracks_tensile + h.cracks_shear > 0)
                .map(|h| (h.cracks_tensile, h.cracks_shear))
        })
        .collect();
    if firsts.is_empty() {
        return;
    }
    let ok = firsts.iter().filter(|(t, s)| t >= s).count();
    out.push(finding(
        g.name,
        "asperity damage starts with tensile cracks",
        format!(
            "{ok} of {} damaged run(s) crack first in tension",
            firsts.len()
        ),
        Verdict::of(ok == firsts.len()),
    ));
}

pub(super) fn falls_with_stress(g: &Group, out: &mut Vec<Finding>) {
    if let Some(s) = trend(&g.rows, |r| r.peak_dilation_deg) {
        out.push(finding(
            g.name,
            "the peak dilation falls as σn rises",
            format!("slope {:+.2}°/MPa", s),
            Verdict::of(s < 0.0),
        ));
    }
}

/// "The transition stress falls as the base angle rises (15° above 25° above 35°)".
pub(super) fn across(groups: &[Group], out: &mut Vec<Finding>) {
    let mut saw: Vec<(f64, Option<f64>)> = groups
        .iter()
        .filter(|g| g.method == "genesis")
        .filter_map(|g| match profile_kind(g.profile) {
            Some(ProfileKind::SawTooth { base_angle_deg }) => {
                Some((base_angle_deg, g.envelope.mode_transition_mpa))
            }
            _ => None,
        })
        .collect();
    if saw.len() < 2 {
        return;
    }
    saw.sort_by(|a, b| a.0.total_cmp(&b.0));
    // A joint that slid at every stress has its transition above the sweep.
    let key = |t: Option<f64>| t.unwrap_or(f64::INFINITY);
    let falls = saw.windows(2).all(|w| key(w[0].1) > key(w[1].1));
    let clear = groups
        .iter()
        .filter(|g| g.method == "genesis")
        .filter(|g| matches!(profile_kind(g.profile), Some(ProfileKind::SawTooth { .. })))
        .all(super::transition_clear_of_clash);
    let mut f = finding(
        "saw-tooth joints, genesis",
        "the transition stress falls as the base angle rises: 3, 2 and 1 MPa for 15°, 25°, 35°",
        saw.iter()
            .map(|(a, t)| {
                format!(
                    "{}°: {}",
                    num(*a),
                    t.map_or("above the sweep".into(), |t| format!("{} MPa", num(t)))
                )
            })
            .collect::<Vec<_>>()
            .join(", "),
        Verdict::of(falls),
    );
    f.clash_safe = clear;
    out.push(f);
}
