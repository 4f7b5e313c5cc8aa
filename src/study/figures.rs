//! The study's figures (docs/model.md, "Study findings and figures"), through
//! `crate::figures` and the render crate, into `DIR/figures/`: per (profile, method) group
//! the shear stress and normal displacement curves per normal stress (Figs. 14/18), the
//! peak strength against σn with the criteria and the fitted envelope (Figs. 16/20) and the
//! peak dilation angle against Barton–Choubey's (Fig. 21); with several groups, the
//! envelopes and dilations side by side in one grid each, as the paper sets them. Each is
//! a figure of plots, so each PNG has its SVG beside it (`curves_<group>.svg`, ...).

use std::path::{Path, PathBuf};

use shearbox_render::{Figure, Panel};

use super::analysis::{self, RunRow, profile_kind};
use super::envelopes::EnvelopeRow;
use super::results::RunResult;
use super::spec::CriteriaInputs;
use crate::figures::{
    FigureOptions, Result, peak_dilation, peak_envelope, shear_curves_by_normal_stress,
    write_figure_png_svg, write_plot_png_svg,
};

pub const FOLDER: &str = "figures";

/// The files written for one group, relative to the study folder.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GroupFigures {
    pub group: String,
    pub curves: Option<String>,
    pub envelope: Option<String>,
    pub dilation: Option<String>,
    /// The SVG copies of the three, in that order.
    pub svg: Vec<String>,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct StudyFigures {
    pub groups: Vec<GroupFigures>,
    pub envelope_grid: Option<String>,
    pub dilation_grid: Option<String>,
    /// The SVG copies of the two grids.
    pub svg: Vec<String>,
}

fn rel(name: &str) -> String {
    format!("{FOLDER}/{name}")
}

/// The (PNG, SVG) pair just written, relative to the study folder.
fn rel_pair(written: &[PathBuf; 2]) -> (String, String) {
    let name = |p: &PathBuf| rel(&p.file_name().unwrap_or_default().to_string_lossy());
    (name(&written[0]), name(&written[1]))
}

/// The fitted envelope as one curve: the two lines to where they cross when that lies
/// inside the sweep, else the single line.
fn fitted_curve(e: &EnvelopeRow, max_sn: f64) -> Option<(String, Vec<[f64; 2]>)> {
    let at = |c: f64, m: f64, s: f64| [s, c + m * s];
    if let (Some(c0), Some(m0), Some(c1), Some(m1), Some(t)) = (
        e.low_cohesion_mpa,
        e.low_slope,
        e.high_cohesion_mpa,
        e.high_slope,
        e.bilinear_transition_mpa,
    ) && t > 0.0
        && t < max_sn
    {
        return Some((
            "Bilinear fit".into(),
            vec![at(c0, m0, 0.0), at(c0, m0, t), at(c1, m1, max_sn)],
        ));
    }
    let (c, m) = (e.line_cohesion_mpa?, e.line_slope?);
    Some(("Line fit".into(), vec![at(c, m, 0.0), at(c, m, max_sn)]))
}

struct GroupPlots {
    files: GroupFigures,
    envelope: Option<shearbox_render::Plot>,
    dilation: Option<shearbox_render::Plot>,
}

fn group_plots(
    dir: &Path,
    env: &EnvelopeRow,
    rows: &[&RunRow],
    results: &[&RunResult],
    c: &CriteriaInputs,
) -> Result<GroupPlots> {
    let fig_dir = dir.join(FOLDER);
    let g = &env.group;
    let mut files = GroupFigures {
        group: g.clone(),
        ..GroupFigures::default()
    };
    let opts = FigureOptions {
        title: Some(g.clone()),
        ..FigureOptions::default()
    };
    let mut by_sn: Vec<(f64, &[crate::labs::direct_shear::ShearRecord])> = results
        .iter()
        .map(|r| (r.run.normal_stress_mpa, r.history.as_slice()))
        .collect();
    by_sn.sort_by(|a, b| a.0.total_cmp(&b.0));
    let curves_fig = shear_curves_by_normal_stress(&by_sn, &opts)?;
    let (png, svg) = rel_pair(&write_figure_png_svg(
        &fig_dir,
        &format!("curves_{g}.png"),
        &curves_fig,
    )?);
    files.curves = Some(png);
    files.svg.push(svg);

    let max_sn = rows.iter().map(|r| r.normal_stress_mpa).fold(0.0, f64::max) * 1.05;
    let kind = profile_kind(&env.profile);
    let mut curves = analysis::criterion_curves(kind, c, max_sn);
    curves.extend(fitted_curve(env, max_sn));
    let points: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r.normal_stress_mpa, r.peak_shear_stress_mpa))
        .collect();
    let envelope = peak_envelope(&points, &curves, &opts)?;
    let name = format!("envelope_{g}.png");
    let (png, svg) = rel_pair(&write_plot_png_svg(&fig_dir, &name, &envelope, &opts)?);
    files.envelope = Some(png);
    files.svg.push(svg);

    // The model's dilation as the mean per σn (seeds), B–C's at the same stresses.
    let mut sns: Vec<f64> = rows.iter().map(|r| r.normal_stress_mpa).collect();
    sns.sort_by(f64::total_cmp);
    sns.dedup();
    let measured: Vec<(f64, f64)> = sns
        .iter()
        .map(|&s| {
            let v: Vec<f64> = rows
                .iter()
                .filter(|r| r.normal_stress_mpa == s)
                .map(|r| r.peak_dilation_deg)
                .collect();
            (s, v.iter().sum::<f64>() / v.len() as f64)
        })
        .collect();
    let predicted: Vec<(f64, f64)> = sns
        .iter()
        .filter_map(|&s| {
            analysis::predict(kind, c, s)
                .barton_choubey_dilation_deg
                .map(|d| (s, d))
        })
        .collect();
    let dilation = peak_dilation(&measured, &predicted, &opts)?;
    let name = format!("dilation_{g}.png");
    let (png, svg) = rel_pair(&write_plot_png_svg(&fig_dir, &name, &dilation, &opts)?);
    files.dilation = Some(png);
    files.svg.push(svg);
    Ok(GroupPlots {
        files,
        envelope: Some(envelope),
        dilation: Some(dilation),
    })
}

/// Writes every figure; a group without a finished run is left out.
pub fn write_study_figures(
    dir: &Path,
    envelopes: &[EnvelopeRow],
    rows: &[RunRow],
    results: &[RunResult],
    c: &CriteriaInputs,
) -> Result<StudyFigures> {
    let mut out = StudyFigures::default();
    let (mut env_panels, mut dil_panels) = (Vec::new(), Vec::new());
    for e in envelopes {
        let idx: Vec<usize> = (0..rows.len())
            .filter(|&k| rows[k].profile == e.profile && rows[k].method == e.method)
            .collect();
        if idx.is_empty() {
            continue;
        }
        let g_rows: Vec<&RunRow> = idx.iter().map(|&k| &rows[k]).collect();
        let g_res: Vec<&RunResult> = idx.iter().map(|&k| &results[k]).collect();
        let p = group_plots(dir, e, &g_rows, &g_res, c)?;
        env_panels.extend(p.envelope.map(Panel::plot));
        dil_panels.extend(p.dilation.map(Panel::plot));
        out.groups.push(p.files);
    }
    if env_panels.len() > 1 {
        let fig_dir = dir.join(FOLDER);
        let columns = env_panels.len().min(3);
        // Cells of 800 × 640 px leave each plot its legend below and readable ticks.
        let grid = |panels| Figure::grid(800 * columns as u32, columns, 640, panels);
        let (png, svg) = rel_pair(&write_figure_png_svg(
            &fig_dir,
            "envelopes.png",
            &grid(env_panels),
        )?);
        out.envelope_grid = Some(png);
        out.svg.push(svg);
        let (png, svg) = rel_pair(&write_figure_png_svg(
            &fig_dir,
            "dilations.png",
            &grid(dil_panels),
        )?);
        out.dilation_grid = Some(png);
        out.svg.push(svg);
    }
    Ok(out)
}
