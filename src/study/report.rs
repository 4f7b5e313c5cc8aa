//! The study's results, made from the run folders on disk: `results.csv`, `envelopes.csv`,
//! `findings.csv`, the same tables as Markdown, the figures, and `REPORT.md`, which sets
//! them beside the paper's findings. Every file is written atomically.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::StudyError;
use super::analysis::{RunRow, run_row};
use super::envelopes::{EnvelopeRow, envelope};
use super::findings::{Finding, Verdict, findings};
use super::mode;
use super::plan::{Plan, group_name};
use super::results::{self, RunResult};
use super::{scatter, tables};
use crate::output;

pub const REPORT: &str = "REPORT.md";

/// What the report found and wrote.
#[derive(Clone, Debug)]
pub struct StudyReport {
    pub rows: Vec<RunRow>,
    pub envelopes: Vec<EnvelopeRow>,
    pub findings: Vec<Finding>,
    /// Planned runs without a finished summary (the report covers the others).
    pub missing: Vec<String>,
    /// Every file written, the report first.
    pub files: Vec<PathBuf>,
    /// Why the figures are missing, if they are.
    pub figures_error: Option<String>,
    /// A study of variants: one row per variant against the reference (`frontier`).
    pub frontier: Vec<super::frontier::VariantRow>,
}

pub fn write_report(plan: &Plan, out: &Path) -> Result<StudyReport, StudyError> {
    if super::frontier_report::is_frontier(plan) {
        return super::frontier_report::write_frontier_report(plan, out);
    }
    let (results, missing) = results::collect(plan, out)?;
    let c = &plan.spec.criteria;
    let rows: Vec<RunRow> = results.iter().map(|r| run_row(r, c)).collect();
    let envelopes: Vec<EnvelopeRow> = plan
        .groups()
        .iter()
        .filter_map(|(p, m)| {
            let g: Vec<&RunRow> = rows
                .iter()
                .filter(|r| r.profile == *p && r.method == *m)
                .collect();
            (!g.is_empty()).then(|| envelope(&group_name(p, m), &g))
        })
        .collect();
    let found = findings(&rows, &results, &envelopes);
    let mut files = vec![out.join(REPORT)];
    let mut put_csv = |name: &str, w: &dyn Fn(&Path) -> Result<(), output::OutputError>| {
        let p = out.join(name);
        w(&p).map(|_| files.push(p))
    };
    put_csv("results.csv", &|p| output::write_csv(p, &rows))?;
    put_csv("envelopes.csv", &|p| output::write_csv(p, &envelopes))?;
    put_csv("findings.csv", &|p| output::write_csv(p, &found))?;
    // Several seeds: each case's mean and scatter over them (`scatter`).
    let scatter_md = if plan.spec.seeds.len() > 1 {
        let sc = scatter::scatter(&results);
        put_csv("scatter.csv", &|p| output::write_csv(p, &sc))?;
        Some(scatter::scatter_markdown(&sc))
    } else {
        None
    };
    let results_md = tables::results_markdown(&rows);
    let envelopes_md = tables::envelopes_markdown(&envelopes);
    for (name, text) in [("results.md", &results_md), ("envelopes.md", &envelopes_md)] {
        output::atomic_write(&out.join(name), text.as_bytes())?;
        files.push(out.join(name));
    }
    let (figs, figures_error) = figures(plan, out, &envelopes, &rows, &results, &mut files);
    let mut report = StudyReport {
        rows,
        envelopes,
        findings: found,
        missing,
        files,
        figures_error,
        frontier: Vec::new(),
    };
    let text = markdown(
        plan,
        &report,
        &results_md,
        &envelopes_md,
        scatter_md.as_deref(),
        &figs,
    );
    output::atomic_write(&out.join(REPORT), text.as_bytes())?;
    report.files.dedup();
    Ok(report)
}

/// (group, [(caption, path)]) of the figures written, and why none were, if so.
type FigureList = Vec<(String, Vec<(String, String)>)>;

#[cfg(feature = "figures")]
fn figures(
    plan: &Plan,
    out: &Path,
    envelopes: &[EnvelopeRow],
    rows: &[RunRow],
    results: &[RunResult],
    files: &mut Vec<PathBuf>,
) -> (FigureList, Option<String>) {
    if !plan.spec.figures || rows.is_empty() {
        return (Vec::new(), None);
    }
    let written = match super::figures::write_study_figures(
        out,
        envelopes,
        rows,
        results,
        &plan.spec.criteria,
    ) {
        Ok(w) => w,
        Err(e) => return (Vec::new(), Some(e.to_string())),
    };
    let mut list: FigureList = Vec::new();
    for g in &written.groups {
        let mut v = Vec::new();
        let mut add = |caption: &str, p: &Option<String>| {
            if let Some(p) = p {
                files.push(out.join(p));
                v.push((caption.to_string(), p.clone()));
            }
        };
        add(
            "shear stress and normal displacement per normal stress (Figs. 14/18)",
            &g.curves,
        );
        add(
            "peak shear strength against σn with the criteria (Figs. 16/20)",
            &g.envelope,
        );
        add(
            "peak dilation angle against σn, with Barton–Choubey's where it applies (Fig. 21)",
            &g.dilation,
        );
        list.push((g.group.clone(), v));
        // The SVG copies are the study's files too (the report links the PNGs).
        files.extend(g.svg.iter().map(|p| out.join(p)));
    }
    files.extend(written.svg.iter().map(|p| out.join(p)));
    let mut all = Vec::new();
    let mut add = |caption: &str, p: &Option<String>| {
        if let Some(p) = p {
            files.push(out.join(p));
            all.push((caption.to_string(), p.clone()));
        }
    };
    add("all peak strength envelopes", &written.envelope_grid);
    add("all peak dilation angles", &written.dilation_grid);
    if !all.is_empty() {
        list.insert(0, ("all groups".into(), all));
    }
    (list, None)
}

#[cfg(not(feature = "figures"))]
fn figures(
    plan: &Plan,
    _: &Path,
    _: &[EnvelopeRow],
    _: &[RunRow],
    _: &[RunResult],
    _: &mut Vec<PathBuf>,
) -> (FigureList, Option<String>) {
    let why = plan
        .spec
        .figures
        .then(|| "built without the `figures` feature".to_string());
    (Vec::new(), why)
}

fn markdown(
    plan: &Plan,
    r: &StudyReport,
    results_md: &str,
    envelopes_md: &str,
    scatter_md: Option<&str>,
    figs: &FigureList,
) -> String {
    let s = &plan.spec;
    let c = &s.criteria;
    let mut m = String::new();
    let first = plan.runs.first();
    let _ = writeln!(m, "# Study `{}`\n", s.name);
    if !s.description.is_empty() {
        let _ = writeln!(m, "{}\n", s.description);
    }
    let _ = writeln!(
        m,
        "Reproduces (and goes beyond) Bahaaddini, Sharrock & Hebblewhite (2013), *Numerical direct shear tests to model the shear behaviour of rock joints*, Computers and Geotechnics 51, 101–115. Rerun with `shearbox study {} --quality {} --out DIR` (finished runs are kept).\n",
        if crate::study::presets::names().contains(&s.name.as_str()) {
            s.name.clone()
        } else {
            plan.file.clone()
        },
        s.quality
    );
    let _ = writeln!(
        m,
        "- quality: {}; profiles: {}; methods: {}",
        s.quality,
        s.profiles.join(", "),
        s.methods.join(", ")
    );
    let _ = writeln!(
        m,
        "- normal stresses: {} MPa; seeds: {}; shear up to {} mm",
        tables::joined(&s.normal_stresses_mpa),
        tables::joined(&s.seeds),
        s.max_shear_mm
    );
    if let Some(run) = first {
        let sp = &run.spec.specimen;
        let _ = writeln!(
            m,
            "- specimen {} mm × {} mm, particles {}–{} mm, porosity {}, material `{}`; shear velocity {} m/s",
            sp.length_mm,
            sp.height_mm,
            sp.dmin_mm,
            sp.dmax_mm,
            sp.porosity,
            sp.material.name,
            run.spec.shear_velocity_m_s
        );
    }
    let _ = writeln!(
        m,
        "- runs finished: {} of {}{}\n",
        r.rows.len(),
        plan.runs.len(),
        if r.missing.is_empty() {
            String::new()
        } else {
            let first: Vec<&str> = r.missing.iter().take(6).map(String::as_str).collect();
            let more = r.missing.len() - first.len();
            let tail = if more > 0 {
                format!(" and {more} more")
            } else {
                String::new()
            };
            format!(" (not yet: {}{tail})", first.join(", "))
        }
    );
    let agrees = r
        .findings
        .iter()
        .filter(|f| f.verdict == Verdict::Agrees)
        .count();
    let judged = r
        .findings
        .iter()
        .filter(|f| f.verdict != Verdict::NotJudged)
        .count();
    let _ = writeln!(m, "## The study's findings beside these\n");
    let _ = writeln!(
        m,
        "{agrees} of {judged} judged findings agree. Where a finding differs, the likeliest reasons are named in *How to read it* below.\n"
    );
    if r.rows.is_empty() {
        let _ = writeln!(m, "No run has finished yet.");
    } else {
        m.push_str(&tables::findings_markdown(&r.findings));
    }
    let clashed: Vec<&EnvelopeRow> = r
        .envelopes
        .iter()
        .filter(|e| e.peaks_past_clash > 0)
        .collect();
    if !clashed.is_empty() {
        let _ = writeln!(m, "\n### Rig check: peaks past the box clash\n");
        let _ = writeln!(
            m,
            "The rig's side walls end half the box gap ({} mm) beyond the joint's end heights; the upper box rises with the dilation, but where the joint dilated less than its lower block's surface rose (worn or sheared asperities), past the shear listed below the upper box's left wall pushes the lower block's first asperity and the shear stress jumps: a rig effect, not the joint's. These groups' peaks (marked † in the runs table, with the peak before the clash beside them) lie past it, and so do the findings drawn from them (a mode transition decided by runs that peaked before the clash is still judged):\n",
            plan.runs.first().map_or(0.0, |r| r.spec.box_gap_mm)
        );
        for e in clashed {
            let _ = writeln!(
                m,
                "- {}: {} of {} peaks past {} mm",
                e.group,
                e.peaks_past_clash,
                e.runs,
                e.box_clash_mm.map_or("—".into(), |u| format!("{u:.2}"))
            );
        }
    }
    let _ = writeln!(m, "\n## Envelopes\n");
    let _ = writeln!(
        m,
        "Per profile and method: the least-squares line through the peaks, the best two-line fit (two σn at least on each side) and where its lines cross, the lowest σn whose run did not slide, and the mean errors against the criteria.\n"
    );
    m.push_str(envelopes_md);
    if let Some(table) = scatter_md {
        let _ = writeln!(m, "\n## Seed scatter\n");
        let _ = writeln!(
            m,
            "Per case, the mean over its finished seeds ± their sample standard deviation (with it as % of the mean for strengths and cracks): the floor below which a difference between two settings cannot be told from another seed.\n"
        );
        m.push_str(table);
    }
    let _ = writeln!(m, "\n## Runs\n");
    m.push_str(results_md);
    let _ = writeln!(m, "\n## Figures\n");
    if let Some(e) = &r.figures_error {
        let _ = writeln!(m, "No figures: {e}.\n");
    } else if figs.is_empty() {
        let _ = writeln!(
            m,
            "No figures (the study file sets `figures = false`, or nothing finished).\n"
        );
    }
    for (group, list) in figs {
        let _ = writeln!(m, "### {group}\n");
        for (caption, path) in list {
            let _ = writeln!(
                m,
                "![{group}: {caption}]({path})\n\n*{group}: {caption}.*\n"
            );
        }
    }
    let _ = writeln!(m, "## How to read it\n");
    let _ = writeln!(
        m,
        "- **Criteria** (docs/model.md, \"Shear strength criteria\"), with σc = {} MPa, σt = {} MPa (n = σc/σt = {:.2}), φb = {}°, σT = {} MPa, JCS = {} MPa: planar joints against Coulomb τ = σn tan φb; saw-tooth joints against Patton's sliding branch τ = σn tan(φb + i), i = the base angle (the study had no c_j for the other branch), and Ladanyi–Archambault (Fairhurst's S_R, k1 = 1.5, k2 = 4); JRC profiles against Barton–Choubey's strength and peak dilation with the class's back-calculated JRC and φr = φb.",
        c.ucs_mpa,
        c.tensile_strength_mpa,
        c.n(),
        c.basic_friction_deg,
        c.transition_stress_mpa,
        c.jcs()
    );
    let _ = writeln!(
        m,
        "- **Where the inputs come from**: σc is the laboratory UCS (Table 2); φb the laboratory friction angle of the sawn planar joint (Table 3); σT Mogi's transition stress, as the study; σt is not in the study: the default is the mean of Shearbox's Brazilian tests of the calibrated material (12 mm discs, five seeds, 3.9 MPa; the Table 1 material gives 4.7 MPa)."
    );
    let _ = writeln!(
        m,
        "- **Errors** are (model − criterion)/criterion: positive where the model is stronger or dilates more."
    );
    let _ = writeln!(
        m,
        "- **Mode**: from the cracks per particle diameter of joint length ρ (cracks per mm × mean diameter) and the post-peak drop δ = (τp − τr)/τp, τr the mean over the final 1 mm of shear (docs/measurements.md): ρ < {} sliding; otherwise δ ≥ {} shearing off, else asperity wear. A run that peaks at the end of its shear has δ ≈ 0 and cannot show shearing off.",
        mode::DAMAGE_CRACKS_PER_DIAMETER,
        mode::SHEAR_OFF_DROP
    );
    let _ = writeln!(
        m,
        "- **Box clash**: the shear at which a side wall of the rig first reaches into the other block (the upper box's left wall, which travels with the shear and rises with the dilation, meets the lower block's surface when that rises above the wall's end; the lower box's right wall meets the upper block's surface likewise). A peak at or past it (†) is the rig's; `box_gap_mm` in the study's `[test]` section moves it."
    );
    let _ = writeln!(
        m,
        "- **Peak dilation** is the least-squares slope of normal against shear displacement over 1 mm of shear centred on the peak of the 0.3 mm-filtered shear stress; residual, stiffness and friction angles as defined in docs/measurements.md."
    );
    let _ = writeln!(
        m,
        "- **Why numbers differ from the paper's**: the particles (the study used 0.14–0.21 mm for shear box genesis, the `paper` quality; `standard` uses 0.28–0.42 mm and `draft` 0.8–1.2 mm, so a tooth is a few disks high and asperities are blunter), the shear velocity, this engine's own macro-properties for the Table 1 micro-properties (a planar genesis joint mobilises about 0.93 μj, below the study's 37.81°), the synthetic JRC profiles (Barton & Choubey's digitised profiles cannot be shipped; ours are self-affine profiles of the class's Z2), and one seed per point where the study's scatter is unknown."
    );
    m
}
