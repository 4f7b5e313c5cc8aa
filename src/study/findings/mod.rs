//! The study's published findings (docs/model.md, "Joint methods" and "Study findings and
//! figures") beside what this study measured, each with a verdict. A finding is only listed
//! for a group the study reported on (by profile and method) and judged with the tolerance
//! written in its text; where the paper's words are qualitative ("slight", "very small")
//! the tolerance is ours and says so.

mod contrasts;
mod jrc;
mod sawtooth;

use serde::Serialize;

use super::analysis::{ProfileKind, RunRow, profile_kind};
use super::envelopes::EnvelopeRow;
use super::results::RunResult;
use crate::criteria::fit_line;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub enum Verdict {
    Agrees,
    Differs,
    /// The sweep cannot tell (a stress not run, too few points).
    #[default]
    NotJudged,
}

impl Verdict {
    pub fn mark(self) -> &'static str {
        match self {
            Verdict::Agrees => "agrees",
            Verdict::Differs => "differs",
            Verdict::NotJudged => "not judged",
        }
    }

    fn of(ok: bool) -> Verdict {
        if ok {
            Verdict::Agrees
        } else {
            Verdict::Differs
        }
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Finding {
    /// A group (`sawtooth15-genesis`) or a set of them (`saw-tooth joints, genesis`).
    pub scope: String,
    pub published: String,
    pub measured: String,
    pub verdict: Verdict,
    /// Drawn only from runs whose peaks came before any box clash, so a clash elsewhere in
    /// the group does not void it.
    #[serde(skip)]
    pub clash_safe: bool,
}

/// One group's rows and results, in plan order.
struct Group<'a> {
    name: &'a str,
    profile: &'a str,
    method: &'a str,
    rows: Vec<&'a RunRow>,
    results: Vec<&'a RunResult>,
    envelope: &'a EnvelopeRow,
}

fn pct(x: f64) -> String {
    format!("{:+.1}%", 100.0 * x)
}

fn num(x: f64) -> String {
    let s = format!("{x:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// Slope of y against σn over the group's runs, if there are two distinct σn.
fn trend(rows: &[&RunRow], y: impl Fn(&RunRow) -> f64) -> Option<f64> {
    let pts: Vec<(f64, f64)> = rows.iter().map(|r| (r.normal_stress_mpa, y(r))).collect();
    fit_line(&pts).ok().map(|l| l.slope)
}

fn finding(scope: &str, published: &str, measured: String, verdict: Verdict) -> Finding {
    Finding {
        scope: scope.to_string(),
        published: published.to_string(),
        measured,
        verdict,
        clash_safe: false,
    }
}

/// The runs that decide a group's mode transition (every run at or below the first
/// non-sliding σn, all of them if every run slid) peaked before any box clash.
fn transition_clear_of_clash(g: &Group) -> bool {
    let upto = g.envelope.mode_transition_mpa.unwrap_or(f64::INFINITY);
    g.rows
        .iter()
        .filter(|r| r.normal_stress_mpa <= upto)
        .all(|r| !r.peak_past_clash)
}

/// Every finding the study published that this study's groups can be held against.
pub fn findings(rows: &[RunRow], results: &[RunResult], envelopes: &[EnvelopeRow]) -> Vec<Finding> {
    let groups: Vec<Group> = envelopes
        .iter()
        .map(|e| {
            let idx: Vec<usize> = (0..rows.len())
                .filter(|&k| rows[k].profile == e.profile && rows[k].method == e.method)
                .collect();
            Group {
                name: &e.group,
                profile: &e.profile,
                method: &e.method,
                rows: idx.iter().map(|&k| &rows[k]).collect(),
                results: idx.iter().map(|&k| &results[k]).collect(),
                envelope: e,
            }
        })
        .collect();
    let mut out = Vec::new();
    for g in &groups {
        let from = out.len();
        match (profile_kind(g.profile), g.method) {
            (Some(ProfileKind::SawTooth { base_angle_deg }), "genesis") => {
                sawtooth::findings(g, base_angle_deg, &mut out)
            }
            (Some(ProfileKind::Jrc { .. }), "genesis") => jrc::findings(g, &mut out),
            (Some(ProfileKind::Planar), "genesis") => contrasts::planar_genesis(g, &mut out),
            (Some(ProfileKind::Planar), "smooth-joint") => contrasts::smooth_joint(g, &mut out),
            (_, "bond-removal") => contrasts::bond_removal(g, &mut out),
            _ => {}
        }
        if g.envelope.peaks_past_clash > 0 {
            rig_clash(g.envelope, &mut out[from..]);
        }
    }
    let clashed = |saw: bool| {
        envelopes.iter().find(|e| {
            let kind = profile_kind(&e.profile);
            let of_kind = if saw {
                matches!(kind, Some(ProfileKind::SawTooth { .. }))
            } else {
                matches!(kind, Some(ProfileKind::Jrc { .. }))
            };
            of_kind && e.method == "genesis" && e.peaks_past_clash > 0
        })
    };
    let from = out.len();
    sawtooth::across(&groups, &mut out);
    if let Some(e) = clashed(true) {
        rig_clash(e, &mut out[from..]);
    }
    let from = out.len();
    jrc::across(&groups, &mut out);
    if let Some(e) = clashed(false) {
        rig_clash(e, &mut out[from..]);
    }
    out
}

/// A finding drawn from peaks the rig made (see `clash`) says nothing of the joint: it is
/// kept, with the reason, but not judged.
fn rig_clash(e: &EnvelopeRow, findings: &mut [Finding]) {
    for f in findings
        .iter_mut()
        .filter(|f| f.verdict != Verdict::NotJudged && !f.clash_safe)
    {
        f.measured = format!(
            "{} — not judged: {} of {} peaks of {} lie past the box clash at {} mm",
            f.measured,
            e.peaks_past_clash,
            e.runs,
            e.group,
            e.box_clash_mm.map_or("—".into(), |u| format!("{u:.2}"))
        );
        f.verdict = Verdict::NotJudged;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(sigma_n: f64, past_clash: bool) -> RunRow {
        RunRow {
            normal_stress_mpa: sigma_n,
            peak_past_clash: past_clash,
            ..RunRow::default()
        }
    }

    fn clear(rows: &[RunRow], transition: Option<f64>) -> bool {
        let envelope = EnvelopeRow {
            mode_transition_mpa: transition,
            ..EnvelopeRow::default()
        };
        let g = Group {
            name: "g",
            profile: "sawtooth35",
            method: "genesis",
            rows: rows.iter().collect(),
            results: Vec::new(),
            envelope: &envelope,
        };
        transition_clear_of_clash(&g)
    }

    #[test]
    fn a_transition_stands_when_only_later_peaks_clash() {
        let rows = [
            row(0.5, false),
            row(1.0, false),
            row(4.0, true),
            row(5.0, true),
        ];
        // Decided by 0.5 and 1 MPa, both before the clash.
        assert!(clear(&rows, Some(1.0)));
        // Decided by a run that clashed.
        assert!(!clear(&rows, Some(4.0)));
        // Every run slid: all of them decide it, and two clashed.
        assert!(!clear(&rows, None));
        assert!(clear(&rows[..2], None));
    }
}
