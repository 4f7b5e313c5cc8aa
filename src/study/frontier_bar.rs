//! The bar a variant must keep (docs/frontier.md, "The bar"), and how sure its verdict is.
//!
//! A case's error is a difference of seed means, so it carries the seed scatter with it:
//! at JRC 10–12 and 4 MPa the reference's peak dilation has a sample SD of 0.49° over three
//! seeds, half the 1° bar. A verdict is therefore given with its certainty: beyond the
//! scatter when the error stands more than two standard errors from the bar's edge, within
//! it when less, unknown when no scatter has been measured for the comparison (one seed
//! on each side, or one pair of runs on the same specimen).

use serde::Serialize;

use super::frontier::CaseRow;

/// How many standard errors set an error apart from the bar's edge: about 95% for a
/// normal error. With three seeds a Student t would ask 4.3, so this is the lenient
/// reading; the report states the standard errors beside it for a stricter one.
pub const STANDARD_ERRORS: f64 = 2.0;

/// The accuracy a variant must keep on every case (`[frontier]` of the study file): peak
/// strength within `peak` (a fraction) of the reference and peak dilation within
/// `dilation_deg`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bar {
    pub peak: f64,
    pub dilation_deg: f64,
}

/// How far a verdict stands from the bar's edge, in the comparison's standard errors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Certainty {
    /// More than `STANDARD_ERRORS` from the edge: another seed would not change it.
    BeyondScatter,
    /// Nearer the edge than that: more seeds could turn it.
    WithinScatter,
    /// No scatter measured for the comparison.
    ScatterUnknown,
}

impl Certainty {
    /// The words a report puts beside a verdict.
    pub fn words(self) -> &'static str {
        match self {
            Certainty::BeyondScatter => "beyond 2 SE",
            Certainty::WithinScatter => "within 2 SE",
            Certainty::ScatterUnknown => "SE unknown",
        }
    }
}

/// One number's place against its tolerance.
fn certainty(error: f64, tolerance: f64, se: Option<f64>) -> Certainty {
    match se.filter(|s| s.is_finite()) {
        None => Certainty::ScatterUnknown,
        Some(s) if (error.abs() - tolerance).abs() > STANDARD_ERRORS * s => {
            Certainty::BeyondScatter
        }
        Some(_) => Certainty::WithinScatter,
    }
}

/// A verdict on the bar: within it or not, and how sure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Verdict {
    pub within: bool,
    pub certainty: Certainty,
}

/// The certainty of a "within" over several numbers or cases: as sure as the least sure.
fn all_of(c: impl Iterator<Item = Certainty>) -> Certainty {
    c.fold(Certainty::BeyondScatter, |a, b| match (a, b) {
        (Certainty::ScatterUnknown, _) | (_, Certainty::ScatterUnknown) => {
            Certainty::ScatterUnknown
        }
        (Certainty::WithinScatter, _) | (_, Certainty::WithinScatter) => Certainty::WithinScatter,
        _ => Certainty::BeyondScatter,
    })
}

/// The certainty of an "outside" over several failing numbers or cases: one clearly
/// outside decides it; an unknown scatter may hide one.
fn any_of(c: impl Iterator<Item = Certainty>) -> Certainty {
    c.fold(Certainty::WithinScatter, |a, b| match (a, b) {
        (Certainty::BeyondScatter, _) | (_, Certainty::BeyondScatter) => Certainty::BeyondScatter,
        (Certainty::ScatterUnknown, _) | (_, Certainty::ScatterUnknown) => {
            Certainty::ScatterUnknown
        }
        _ => Certainty::WithinScatter,
    })
}

impl Bar {
    /// One case: within on both numbers, or outside on one, with the certainty of that.
    /// A case whose peak error cannot be formed is outside, its certainty unknown.
    pub fn verdict(&self, c: &CaseRow) -> Verdict {
        let Some(peak) = c.peak_error.filter(|e| e.is_finite()) else {
            return Verdict {
                within: false,
                certainty: Certainty::ScatterUnknown,
            };
        };
        let numbers = [
            (peak, self.peak, c.peak_error_se),
            (
                c.peak_dilation_error_deg,
                self.dilation_deg,
                c.peak_dilation_error_se_deg,
            ),
        ];
        let failing: Vec<Certainty> = numbers
            .iter()
            .filter(|(e, t, _)| e.abs() > *t)
            .map(|&(e, t, s)| certainty(e, t, s))
            .collect();
        if failing.is_empty() {
            Verdict {
                within: true,
                certainty: all_of(numbers.iter().map(|&(e, t, s)| certainty(e, t, s))),
            }
        } else {
            Verdict {
                within: false,
                certainty: any_of(failing.into_iter()),
            }
        }
    }
}

/// Whether a variant keeps within the bar on every case it runs: no as soon as one
/// compared case is outside it (more cases cannot bring it back), yes once all
/// `planned_cases` are compared and within it, undecided (None) while some lack runs or
/// references. The certainty is the verdict's over the cases that make it.
pub fn within_bar(cases: &[CaseRow], planned_cases: usize, bar: Bar) -> Option<Verdict> {
    let verdicts: Vec<Verdict> = cases.iter().map(|c| bar.verdict(c)).collect();
    let outside: Vec<Certainty> = verdicts
        .iter()
        .filter(|v| !v.within)
        .map(|v| v.certainty)
        .collect();
    if !outside.is_empty() {
        Some(Verdict {
            within: false,
            certainty: any_of(outside.into_iter()),
        })
    } else if planned_cases > 0 && cases.len() >= planned_cases {
        Some(Verdict {
            within: true,
            certainty: all_of(verdicts.iter().map(|v| v.certainty)),
        })
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BAR: Bar = Bar {
        peak: 0.05,
        dilation_deg: 1.0,
    };

    fn case(peak_error: f64, dil: f64, peak_se: Option<f64>, dil_se: Option<f64>) -> CaseRow {
        CaseRow {
            peak_error: Some(peak_error),
            peak_dilation_error_deg: dil,
            peak_error_se: peak_se,
            peak_dilation_error_se_deg: dil_se,
            ..CaseRow::default()
        }
    }

    fn sure(peak_error: f64, dil: f64) -> CaseRow {
        case(peak_error, dil, Some(0.0), Some(0.0))
    }

    #[test]
    fn the_bar_fails_on_one_case_and_holds_only_on_all() {
        let within = |cases: &[CaseRow], planned| within_bar(cases, planned, BAR).map(|v| v.within);
        // Within on both numbers, including the edges: yes only once all cases are in.
        let good = [sure(0.05, -1.0), sure(-0.021, 0.3)];
        assert_eq!(within(&good, 2), Some(true));
        assert_eq!(within(&good, 4), None);
        assert_eq!(within(&[], 4), None);
        assert_eq!(within(&[], 0), None);
        // One case outside on either number decides, whatever is still missing.
        assert_eq!(within(&[sure(0.051, 0.0)], 4), Some(false));
        assert_eq!(within(&[sure(0.0, -1.01)], 4), Some(false));
        // A case whose error cannot be formed is not within, and nothing is sure of it.
        let unknown = CaseRow {
            peak_error: None,
            ..CaseRow::default()
        };
        assert_eq!(
            within_bar(&[unknown], 1, BAR),
            Some(Verdict {
                within: false,
                certainty: Certainty::ScatterUnknown
            })
        );
    }

    #[test]
    fn a_verdict_is_sure_only_two_standard_errors_from_the_bar_s_edge() {
        let v = |c: CaseRow| BAR.verdict(&c);
        let (beyond, inside, unknown) = (
            Certainty::BeyondScatter,
            Certainty::WithinScatter,
            Certainty::ScatterUnknown,
        );
        // The dilation 0.75° off with an SE of 0.1°: 0.25° from the edge is 2.5 SE.
        assert_eq!(v(case(0.0, 0.75, Some(0.001), Some(0.1))).certainty, beyond);
        // With an SE of 0.2° it is 1.25 SE: within the scatter of the edge.
        assert_eq!(v(case(0.0, 0.75, Some(0.001), Some(0.2))).certainty, inside);
        // 1.36° off with an SE of 0.57° (one seed against three at SD 0.49°): outside, but
        // 0.36° from the edge is 0.6 SE, so not sure; with no SE, unknown.
        let out = v(case(0.007, -1.36, Some(0.01), Some(0.57)));
        assert_eq!((out.within, out.certainty), (false, inside));
        assert_eq!(v(case(0.007, -1.36, Some(0.01), None)).certainty, unknown);
        // One number clearly outside decides, whatever the other's scatter.
        let clear = v(case(0.39, -1.36, Some(0.01), None));
        assert_eq!((clear.within, clear.certainty), (false, beyond));
        // A within is as sure as its least sure number.
        assert_eq!(v(case(0.0, 0.0, None, Some(0.1))).certainty, unknown);
        // Over a variant's cases: a within as sure as its least sure case, an outside as
        // sure as its surest failing case.
        let cases = [
            case(0.0, 0.0, Some(0.001), Some(0.1)),
            case(0.0, 0.5, Some(0.001), Some(0.3)),
        ];
        assert_eq!(
            within_bar(&cases, 2, BAR),
            Some(Verdict {
                within: true,
                certainty: inside
            })
        );
        let cases = [
            case(0.0, -1.2, Some(0.001), Some(0.3)),
            case(0.2, 0.0, Some(0.01), Some(0.1)),
        ];
        assert_eq!(
            within_bar(&cases, 4, BAR),
            Some(Verdict {
                within: false,
                certainty: beyond
            })
        );
    }
}
