//! The report of a study of variants: `results.csv` of every run, `frontier.csv` (one row
//! per variant), `frontier-cases.csv` (per variant and case), the same as Markdown, the
//! error-against-time figures and `REPORT.md`. The criteria's envelopes and findings are
//! left out: they would mix settings.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::analysis::{RunRow, run_row};
use super::frontier::{
    CaseRow, Comparison, VariantRow, case_keys, cases, fastest_rate, variant_row,
};
use super::frontier_bar::Bar;
use super::plan::Plan;
use super::report::{REPORT, StudyReport};
use super::results::{self, RunResult};
use super::spec::StudySpec;
use super::tables;
use super::{StudyError, io_error};
use crate::output;

/// The reference's runs: another study's folder or one of this study's variants.
fn reference_runs(
    plan: &Plan,
    results: &[RunResult],
) -> Result<(String, Vec<RunResult>), StudyError> {
    let f = plan.spec.frontier.clone().unwrap_or_default();
    if let Some(name) = &f.reference_variant {
        let runs = results
            .iter()
            .filter(|r| &r.run.variant == name)
            .cloned()
            .collect();
        return Ok((format!("variant `{name}` of this study"), runs));
    }
    let Some(dir) = &f.reference_study else {
        return Ok(("none (the study file has no [frontier])".into(), Vec::new()));
    };
    let dir = Path::new(dir);
    let file = dir.join("study.toml");
    let text = std::fs::read_to_string(&file).map_err(|e| {
        io_error(
            &file,
            format!("{e}: frontier.reference_study must be the folder of a study run with `shearbox study … --out DIR`"),
        )
    })?;
    let spec = StudySpec::parse(&text, &file.display().to_string())?;
    let reference = Plan::new(spec, &file.display().to_string())?;
    let (runs, _) = results::collect(&reference, dir)?;
    // A reference run of another scene than its study now gives (the scenes' defaults
    // changed since it ran) would be compared with variants of the new one.
    for r in &runs {
        let at = reference.run_dir(dir, &r.run);
        if let Err(StudyError::Stale { .. }) = super::run_files::status(&at, &r.run.scene) {
            return Err(StudyError::Io {
                path: at.display().to_string(),
                why: "this reference run was made with another scene than its study file gives now (the scenes' defaults changed since): run the reference study again into a new folder".into(),
            });
        }
    }
    Ok((
        format!("study `{}` in {}", reference.spec.name, dir.display()),
        runs,
    ))
}

pub fn write_frontier_report(plan: &Plan, out: &Path) -> Result<StudyReport, StudyError> {
    let (results, missing) = results::collect(plan, out)?;
    let c = &plan.spec.criteria;
    let rows: Vec<RunRow> = results.iter().map(|r| run_row(r, c)).collect();
    let (reference_name, reference) = reference_runs(plan, &results)?;
    let reference: Vec<&RunResult> = reference.iter().collect();
    // One rate for every test's minutes, so a reference run made in a session three times
    // slower than the variants' does not make them look faster: the fastest the reference
    // ran at, or without reference runs the fastest of this study's.
    let rate = fastest_rate(reference.iter().copied()).or_else(|| fastest_rate(results.iter()));
    let mut all_cases: Vec<CaseRow> = Vec::new();
    let mut variants: Vec<VariantRow> = Vec::new();
    let f = plan.spec.frontier.clone().unwrap_or_default();
    let bar = Bar {
        peak: f.peak_tolerance_pct / 100.0,
        dilation_deg: f.dilation_tolerance_deg,
    };
    for v in &plan.spec.variants {
        let mine: Vec<&RunResult> = results.iter().filter(|r| r.run.variant == v.name).collect();
        let c = cases(&v.name, &mine, &reference);
        let planned = case_keys(plan.runs.iter().filter(|r| r.variant == v.name));
        let mut row = variant_row(
            &v.name,
            &v.description,
            mine.len(),
            &c,
            planned.len(),
            bar,
            rate,
        );
        row.preset = v.preset.map_or(String::new(), |q| q.name().to_string());
        variants.push(row);
        all_cases.extend(c);
    }
    let mut files = vec![out.join(REPORT)];
    for (name, res) in [
        (
            "results.csv",
            output::write_csv(&out.join("results.csv"), &rows),
        ),
        (
            "frontier.csv",
            output::write_csv(&out.join("frontier.csv"), &variants),
        ),
        (
            "frontier-cases.csv",
            output::write_csv(&out.join("frontier-cases.csv"), &all_cases),
        ),
    ] {
        res?;
        files.push(out.join(name));
    }
    let table = format!(
        "{}\n{}\n{}",
        variants_markdown(&variants),
        bar_words(&variants, bar),
        super::frontier_presets::presets_markdown(&variants)
    );
    output::atomic_write(&out.join("frontier.md"), table.as_bytes())?;
    files.push(out.join("frontier.md"));
    let (figs, figures_error) = figures(plan, out, &variants, rate, &mut files);
    let text = markdown(
        plan,
        rate,
        &reference_name,
        reference.len(),
        &rows,
        &missing,
        &table,
        &all_cases,
        &figs,
        figures_error.as_deref(),
    );
    output::atomic_write(&out.join(REPORT), text.as_bytes())?;
    Ok(StudyReport {
        rows,
        envelopes: Vec::new(),
        findings: Vec::new(),
        missing,
        files,
        figures_error,
        frontier: variants,
    })
}

/// A fraction in %, signed.
pub(super) fn pct(v: Option<f64>, digits: usize) -> String {
    cell(v.map(|x| 100.0 * x), digits)
}

pub(super) fn cell(v: Option<f64>, digits: usize) -> String {
    v.filter(|x| x.is_finite())
        .map_or("—".into(), |x| format!("{x:+.digits$}"))
}

pub(super) fn minutes(s: f64) -> String {
    format!("{:.1}", s / 60.0)
}

fn giga(particle_steps: f64) -> String {
    format!("{:.1}", particle_steps / 1e9)
}

/// The report's one rate, in words, for the axis and the text.
fn rate_words(rate: Option<f64>) -> String {
    rate.map_or("no run with a time".into(), |r| {
        format!("{:.1} M particle-steps/s", r / 1e6)
    })
}

pub fn variants_markdown(rows: &[VariantRow]) -> String {
    let mut m = String::from(
        "| variant | cases | runs | particles | G particle-steps/test | min/test | speed-up | peak err % (ref SD %) | disp. at peak err mm | peak dilation err ° (ref SD °) | dilation err at ref peak ° | residual err % | cracks err % | within the bar |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let _ = writeln!(
            m,
            "| {} | {} of {} | {} | {:.0} | {} | {} | {} | {} ({}) | {} | {} ({}) | {} | {} | {} | {} |",
            r.variant,
            r.cases,
            r.planned_cases,
            r.runs,
            r.particles,
            giga(r.particle_steps_per_test),
            r.seconds_at_rate.map_or("—".into(), minutes),
            r.speedup.map_or("—".into(), |s| format!("{s:.2}×")),
            pct(r.peak_error, 1),
            r.reference_peak_scatter
                .map_or("—".into(), |s| format!("{:.1}", 100.0 * s)),
            cell(r.disp_at_peak_error_mm, 3),
            cell(r.peak_dilation_error_deg, 2),
            r.reference_dilation_scatter_deg
                .map_or("—".into(), |s| format!("{s:.2}")),
            cell(r.dilation_at_reference_peak_error_deg, 2),
            pct(r.residual_error, 1),
            pct(r.cracks_error, 0),
            verdict_cell(r),
        );
    }
    m
}

/// The bar column: the verdict, and how sure it is (`frontier_bar::Certainty`).
fn verdict_cell(r: &VariantRow) -> String {
    let word = match r.within_bar {
        Some(true) => "yes",
        Some(false) => "no",
        None => return "—".into(),
    };
    match r.bar_certainty {
        Some(c) => format!("{word} ({})", c.words()),
        None => word.into(),
    }
}

/// What the bar column says, in words: which variants keep within it on every case, and
/// the cheapest of them, the one a quality preset can take.
fn bar_words(rows: &[VariantRow], bar: Bar) -> String {
    let names = |want: Option<bool>| -> Vec<&str> {
        rows.iter()
            .filter(|r| r.within_bar == want)
            .map(|r| r.variant.as_str())
            .collect()
    };
    let list = |v: Vec<&str>| {
        if v.is_empty() {
            "none".to_string()
        } else {
            v.iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ")
        }
    };
    let cheapest = rows
        .iter()
        .filter(|r| r.within_bar == Some(true))
        .filter_map(|r| r.speedup.map(|s| (r, s)))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    let mut m = format!(
        "**The bar**: peak strength within {}% and peak dilation within {}° of the reference on every case a variant runs (`[frontier]` `peak_tolerance_pct`, `dilation_tolerance_deg`); a verdict is sure when its error stands more than {} standard errors from the bar's edge (beyond 2 SE), not when nearer (within 2 SE), and unknown where no scatter was measured for the comparison (SE unknown; docs/frontier.md). Within it: {}. Outside it on at least one case: {}. Not decided yet (cases without runs or references): {}.",
        100.0 * bar.peak,
        bar.dilation_deg,
        super::frontier_bar::STANDARD_ERRORS,
        list(names(Some(true))),
        list(names(Some(false))),
        list(names(None)),
    );
    match cheapest {
        Some((r, s)) => {
            let _ = write!(
                m,
                " The cheapest within it: `{}`, {s:.2}× less work than the reference ({}).",
                r.variant,
                r.bar_certainty.map_or("", |c| c.words())
            );
        }
        None => m.push_str(" No variant is within it on all its cases yet."),
    }
    m.push('\n');
    m
}

fn cases_markdown(rows: &[CaseRow]) -> String {
    let mut m = String::from(
        "| variant | profile | method | σn MPa | seeds (ref) | compared with | τp MPa (ref) | err % (± SE) | u at peak mm (ref) | dilation ° (ref) | err ° (± SE) | err at ref peak ° | residual MPa (ref) | cracks (ref) | G particle-steps/test (ref) | wall min/test as run (ref) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let se = |v: Option<f64>, digits: usize| v.map_or("—".into(), |x| format!("{x:.digits$}"));
    for c in rows {
        let _ = writeln!(
            m,
            "| {} | {} | {} | {} | {} ({}) | {} | {:.3} ({:.3}) | {} (± {}) | {:.3} ({:.3}) | {:.2} ({:.2}) | {} (± {}) | {} | {:.3} ({:.3}) | {:.0} ({:.0}) | {} ({}) | {} ({}) |",
            c.variant,
            c.profile,
            c.method,
            c.normal_stress_mpa,
            c.seeds,
            c.reference_seeds,
            match c.compared_with {
                Comparison::SameSpecimens => "the same specimens",
                Comparison::SeedMeans => "the seed mean",
            },
            c.peak_shear_stress_mpa,
            c.reference_peak_shear_stress_mpa,
            pct(c.peak_error, 1),
            se(c.peak_error_se.map(|x| 100.0 * x), 1),
            c.shear_disp_at_peak_mm,
            c.reference_shear_disp_at_peak_mm,
            c.peak_dilation_deg,
            c.reference_peak_dilation_deg,
            cell(Some(c.peak_dilation_error_deg), 2),
            se(c.peak_dilation_error_se_deg, 2),
            cell(c.dilation_at_reference_peak_error_deg, 2),
            c.residual_shear_stress_mpa,
            c.reference_residual_shear_stress_mpa,
            c.cracks,
            c.reference_cracks,
            giga(c.particle_steps_per_test),
            giga(c.reference_particle_steps_per_test),
            minutes(c.seconds_per_test),
            minutes(c.reference_seconds_per_test),
        );
    }
    m
}

/// (caption, path relative to the study folder) of each figure written.
type Figures = Vec<(String, String)>;

#[cfg(feature = "figures")]
fn figures(
    plan: &Plan,
    out: &Path,
    variants: &[VariantRow],
    rate: Option<f64>,
    files: &mut Vec<PathBuf>,
) -> (Figures, Option<String>) {
    use crate::figures::{FigureOptions, FrontierPoint, error_against_time, write_plot_png_svg};
    if !plan.spec.figures || variants.iter().all(|v| v.cases == 0) {
        return (Vec::new(), None);
    }
    let dir = out.join(super::figures::FOLDER);
    let opts = FigureOptions::default();
    let mut list = Vec::new();
    // (file, title, axis label, the error, the reference's scatter in the same unit)
    type Pick = fn(&VariantRow) -> Option<f64>;
    let panels: [(&str, &str, &str, Pick, Pick); 2] = [
        (
            "frontier_peak.png",
            "Peak strength against the reference",
            "Worst-case |error| in peak shear strength (%)",
            |v| v.peak_error.map(|e| 100.0 * e),
            |v| v.reference_peak_scatter.map(|s| 100.0 * s),
        ),
        (
            "frontier_dilation.png",
            "Peak dilation against the reference",
            "Worst-case |error| in peak dilation angle (°)",
            |v| v.peak_dilation_error_deg,
            |v| v.reference_dilation_scatter_deg,
        ),
    ];
    for (name, title, label, error, scatter) in panels {
        let mut points: Vec<FrontierPoint> = variants
            .iter()
            .filter_map(|v| {
                Some(FrontierPoint {
                    name: v.variant.clone(),
                    minutes: v.seconds_at_rate? / 60.0,
                    error: error(v)?.abs(),
                })
            })
            .collect();
        // The reference itself, at no error, where its tests' time puts it.
        let compared: Vec<&VariantRow> = variants.iter().filter(|v| v.cases > 0).collect();
        if !compared.is_empty() {
            let s = compared
                .iter()
                .filter_map(|v| v.reference_seconds_at_rate)
                .sum::<f64>();
            points.insert(
                0,
                FrontierPoint {
                    name: "reference".into(),
                    minutes: s / compared.len() as f64 / 60.0,
                    error: 0.0,
                },
            );
        }
        let sd = variants.iter().filter_map(scatter).reduce(f64::max);
        let x_label = format!(
            "Minutes per test, genesis included, at {}",
            rate_words(rate)
        );
        let written = error_against_time(title, &x_label, label, &points, sd)
            .and_then(|plot| write_plot_png_svg(&dir, name, &plot, &opts));
        match written {
            Ok(paths) => {
                files.extend(paths.iter().cloned());
                list.push((
                    title.to_string(),
                    format!("{}/{name}", super::figures::FOLDER),
                ));
            }
            Err(e) => return (list, Some(e.to_string())),
        }
    }
    (list, None)
}

#[cfg(not(feature = "figures"))]
fn figures(
    plan: &Plan,
    _: &Path,
    _: &[VariantRow],
    _: Option<f64>,
    _: &mut Vec<PathBuf>,
) -> (Figures, Option<String>) {
    let why = plan
        .spec
        .figures
        .then(|| "built without the `figures` feature".to_string());
    (Vec::new(), why)
}

#[allow(clippy::too_many_arguments)]
fn markdown(
    plan: &Plan,
    rate: Option<f64>,
    reference_name: &str,
    reference_runs: usize,
    rows: &[RunRow],
    missing: &[String],
    table: &str,
    cases: &[CaseRow],
    figs: &Figures,
    figures_error: Option<&str>,
) -> String {
    let s = &plan.spec;
    let mut m = String::new();
    let _ = writeln!(m, "# Frontier `{}`\n", s.name);
    if !s.description.is_empty() {
        let _ = writeln!(m, "{}\n", s.description);
    }
    let _ = writeln!(
        m,
        "Each variant runs the sweep (profiles {}; methods {}; σn {} MPa; seeds {}; {} mm of shear) with one setting changed, and is measured against the reference, {reference_name} ({reference_runs} finished runs). Rebuild with `shearbox study {} --out DIR` (finished runs are kept; docs/frontier.md).\n",
        s.profiles.join(", "),
        s.methods.join(", "),
        tables::joined(&s.normal_stresses_mpa),
        tables::joined(&s.seeds),
        s.max_shear_mm,
        if crate::study::presets::names().contains(&s.name.as_str()) {
            s.name.clone()
        } else {
            plan.file.clone()
        },
    );
    let _ = writeln!(
        m,
        "- runs finished: {} of {}{}",
        rows.len(),
        plan.runs.len(),
        if missing.is_empty() {
            String::new()
        } else {
            format!(" ({} still to run)", missing.len())
        }
    );
    for v in &s.variants {
        let _ = writeln!(
            m,
            "- `{}`: {}{}",
            v.name,
            if let Some(q) = v.preset {
                format!(
                    "the `{}` preset as `shearbox run --quality {}` gives it",
                    q.name(),
                    q.name()
                )
            } else if v.set.is_empty() {
                "the study's own settings".to_string()
            } else {
                v.set.join("; ")
            },
            if v.description.is_empty() {
                String::new()
            } else {
                format!(" — {}", v.description)
            }
        );
    }
    let _ = writeln!(m, "\n## Variants\n");
    let _ = writeln!(
        m,
        "Each error is the worst case over the profiles and normal stresses, sign kept (positive: the variant is stronger, later, steeper). A case compares a variant that changes only the test with the reference's runs on the same specimens, whose scatter then cancels, and a variant with other specimens with the mean of the reference's seeds (the cases' table says which, with each error's standard error). The reference's seed scatter (sample SD) beside it is the floor below which an error cannot be read. A test's cost is its work: its particle-steps and its genesis's (for a summary older than that count, its genesis's wall time at the rate the run itself stepped at). Speed-up is the reference's work per test over the variant's, which no machine or load changes; the minutes are that work at one rate, {}, the fastest any reference run stepped at (the nearest to the machine alone; the runs met different machines and loads: their wall times as run are in the cases' table and `frontier.csv`).\n",
        rate_words(rate)
    );
    m.push_str(table);
    let _ = writeln!(m, "\n## Figures\n");
    if let Some(e) = figures_error {
        let _ = writeln!(m, "No figures: {e}.\n");
    }
    for (caption, path) in figs {
        let _ = writeln!(
            m,
            "![{caption}]({path})\n\n*{caption}: worst-case error against the minutes a test costs at {}; dashed, the reference's seed scatter.*\n",
            rate_words(rate)
        );
    }
    let _ = writeln!(m, "## Cases\n");
    m.push_str(&cases_markdown(cases));
    m
}

/// Lets `report::write_report` hand a study of variants over.
pub(super) fn is_frontier(plan: &Plan) -> bool {
    !plan.spec.variants.is_empty()
}
