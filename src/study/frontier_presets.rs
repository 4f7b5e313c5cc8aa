//! The quality presets as a frontier measured them (issue 16, item 7): each preset's
//! variant (`Variant::preset`), its error against the converged references and its cost,
//! in one sentence that the report's "Quality presets" table, the README and
//! `shearbox run --help` all print, so the three cannot disagree. The help reads the
//! committed `frontier.csv` of the model revision's frontier, the report its own rows.

use std::fmt::Write as _;

use super::frontier::VariantRow;
use super::frontier_report::{cell, minutes, pct};
use crate::scene::Quality;

/// The frontier of this model revision as committed, which `shearbox run --help` and the
/// terminal workbench's form quote.
const COMMITTED: &str = include_str!("../../docs/studies/revision-1/frontier/frontier.csv");

/// The preset rows of the committed frontier (`COMMITTED`).
pub fn committed_presets() -> Result<Vec<VariantRow>, csv::Error> {
    read_presets(COMMITTED)
}

/// The preset rows of a `frontier.csv` (a study's report writes it), in file order.
pub fn read_presets(csv_text: &str) -> Result<Vec<VariantRow>, csv::Error> {
    let mut r = csv::Reader::from_reader(csv_text.as_bytes());
    let mut rows = Vec::new();
    for row in r.deserialize::<VariantRow>() {
        let row = row?;
        if !row.preset.is_empty() {
            rows.push(row);
        }
    }
    Ok(rows)
}

/// One preset in words: its cost, its worst-case errors and the bar's verdict, or why
/// there is nothing to say yet.
pub fn preset_sentence(quality: Quality, rows: &[VariantRow]) -> String {
    format!("{}: {}", quality.name(), preset_note(quality, rows))
}

/// `preset_sentence` without the preset's name, for where the name stands beside it.
pub fn preset_note(quality: Quality, rows: &[VariantRow]) -> String {
    let name = quality.name();
    let Some(r) = rows.iter().find(|r| r.preset == name) else {
        return "not measured by the frontier (no variant runs it)".into();
    };
    if r.cases == 0 {
        return format!(
            "not measured yet (variant `{}`, 0 of {} cases)",
            r.variant, r.planned_cases
        );
    }
    let mut m = format!(
        "about {} min a test",
        r.seconds_at_rate.map_or("—".into(), minutes)
    );
    if let Some(s) = r.speedup {
        let _ = write!(m, " ({s:.1}× less work than the reference)");
    }
    let _ = write!(
        m,
        ", peak strength {}%, peak dilation {}° ({}° where the reference peaks), worst of {} of {} cases, {} run(s)",
        pct(r.peak_error, 1),
        cell(r.peak_dilation_error_deg, 2),
        cell(r.dilation_at_reference_peak_error_deg, 2),
        r.cases,
        r.planned_cases,
        r.runs
    );
    let verdict = match r.within_bar {
        Some(true) => "within the bar",
        Some(false) => "outside the bar",
        None => "the bar not decided yet",
    };
    let _ = write!(m, "; {verdict}");
    if let Some(c) = r.bar_certainty {
        let _ = write!(m, " ({})", c.words());
    }
    m
}

/// The report's "Quality presets" paragraph: one line per preset, measured or not.
pub fn presets_markdown(rows: &[VariantRow]) -> String {
    let mut m = String::from(
        "**Quality presets** (the variants that run a preset as `shearbox run --quality` gives it, `preset = \"…\"`; errors are the worst case, sign kept):\n\n",
    );
    for q in Quality::ALL {
        let _ = writeln!(m, "- {}", preset_sentence(q, rows));
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::frontier_bar::Certainty;

    fn row(preset: &str, cases: usize) -> VariantRow {
        VariantRow {
            variant: format!("p_{preset}"),
            preset: preset.into(),
            cases,
            planned_cases: 4,
            runs: 3 * cases,
            seconds_at_rate: Some(90.0),
            speedup: Some(19.67),
            peak_error: Some(0.4157),
            peak_dilation_error_deg: Some(-5.3646),
            dilation_at_reference_peak_error_deg: Some(-2.4885),
            within_bar: Some(false),
            bar_certainty: Some(Certainty::BeyondScatter),
            ..VariantRow::default()
        }
    }

    #[test]
    fn the_help_reads_from_frontier_csv_what_the_report_says() {
        let rows = vec![
            row("draft", 4),
            row("standard", 0),
            VariantRow {
                variant: "v1".into(),
                ..VariantRow::default()
            },
        ];
        let dir = std::env::temp_dir().join(format!("shearbox-presets-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("frontier.csv");
        crate::output::write_csv(&path, &rows).unwrap();
        let read = read_presets(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        // The knob `v1` is no preset; the two presets come back as the report has them.
        assert_eq!(read, rows[..2]);
        let draft = preset_sentence(Quality::Draft, &read);
        assert_eq!(
            draft,
            "draft: about 1.5 min a test (19.7× less work than the reference), peak strength +41.6%, peak dilation -5.36° (-2.49° where the reference peaks), worst of 4 of 4 cases, 12 run(s); outside the bar (beyond 2 SE)"
        );
        assert_eq!(
            preset_sentence(Quality::Standard, &read),
            "standard: not measured yet (variant `p_standard`, 0 of 4 cases)"
        );
        assert_eq!(
            preset_sentence(Quality::Paper, &read),
            "paper: not measured by the frontier (no variant runs it)"
        );
        assert!(presets_markdown(&rows).contains(&format!("- {draft}\n")));
    }
}
