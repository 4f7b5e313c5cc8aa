//! Plots of a study of several runs: the peak strength envelope against the criteria
//! (docs/model.md, "Study findings and figures"; Figs. 16/20) and the peak dilation angle
//! measured against Barton and Choubey's prediction (Fig. 21), both against the normal
//! stress from the origin.

use shearbox_render::{Color, Dash, MarkerShape, Plot, Series, series_color};

use super::curves::upper_end;
use super::{FigureError, FigureOptions, Result};

const NORMAL_STRESS: &str = "Normal stress σ_{n} (MPa)";

fn finite(points: &[(f64, f64)]) -> Vec<[f64; 2]> {
    points
        .iter()
        .map(|&(x, y)| [x, y])
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .collect()
}

/// Both axes from the origin: x a little past the largest value (so an end marker is
/// whole), y to a labelled tick above it.
fn from_origin(mut plot: Plot) -> Plot {
    let pts = plot.series.iter().flat_map(|s| &s.points);
    let (xm, ym) = pts.fold((0.0f64, 0.0f64), |(x, y), p| {
        let ok = p[0].is_finite() && p[1].is_finite();
        if ok {
            (x.max(p[0]), y.max(p[1]))
        } else {
            (x, y)
        }
    });
    let (x1, y1) = (if xm > 0.0 { 1.05 * xm } else { 1.0 }, upper_end(1.03 * ym));
    plot = plot.x_range(0.0, x1);
    plot.y_range(0, 0.0, y1)
}

/// The line styles of criterion curves: a colour and a dash each, so they stay apart in
/// greyscale print.
fn criterion_style(k: usize) -> (Color, Dash) {
    let dashes = [Dash::Solid, Dash::Dashed, Dash::DashDot, Dash::Dotted];
    (series_color(k), dashes[k % dashes.len()])
}

/// Peak shear strength against normal stress: the model's peaks as markers, each
/// criterion (named, as computed by `criteria`) as a line.
pub fn peak_envelope(
    points: &[(f64, f64)],
    curves: &[(String, Vec<[f64; 2]>)],
    opts: &FigureOptions,
) -> Result<Plot> {
    let model = finite(points);
    if model.is_empty() && curves.iter().all(|(_, c)| c.is_empty()) {
        return Err(FigureError::Empty {
            what: "peak strengths",
        });
    }
    let mut plot = Plot::new(NORMAL_STRESS, "Peak shear stress τ_{p} (MPa)");
    plot.title = Some(
        opts.title
            .clone()
            .unwrap_or_else(|| "Peak shear strength".into()),
    );
    for (k, (name, c)) in curves.iter().enumerate() {
        let (color, dash) = criterion_style(k);
        plot = plot.with_series(
            Series::line(name.clone(), c.clone())
                .color(color)
                .dash(dash),
        );
    }
    if !model.is_empty() {
        plot = plot.with_series(
            Series::markers("Model (peak)", model, MarkerShape::Circle).color(Color::INK),
        );
    }
    Ok(from_origin(plot))
}

/// Peak dilation angle against normal stress: the model's (from the slope of normal
/// against shear displacement at the peak) and Barton–Choubey's d_n (docs/model.md, "Shear
/// strength criteria").
pub fn peak_dilation(
    measured: &[(f64, f64)],
    predicted: &[(f64, f64)],
    opts: &FigureOptions,
) -> Result<Plot> {
    let (m, p) = (finite(measured), finite(predicted));
    if m.is_empty() && p.is_empty() {
        return Err(FigureError::Empty {
            what: "peak dilation angles",
        });
    }
    let mut plot = Plot::new(NORMAL_STRESS, "Peak dilation angle d_{n} (°)");
    plot.title = Some(
        opts.title
            .clone()
            .unwrap_or_else(|| "Peak dilation angle".into()),
    );
    if !p.is_empty() {
        plot = plot.with_series(
            Series::line("Barton–Choubey", p)
                .color(series_color(0))
                .dash(Dash::Dashed)
                .with_marker(MarkerShape::Square, false),
        );
    }
    if !m.is_empty() {
        plot = plot.with_series(
            Series::line("Model", m)
                .color(Color::INK)
                .with_marker(MarkerShape::Circle, true),
        );
    }
    // Negative angles (contraction at the peak) keep their own range below zero.
    let lowest = plot
        .series
        .iter()
        .flat_map(|s| &s.points)
        .map(|q| q[1])
        .fold(0.0, f64::min);
    let plot = from_origin(plot);
    Ok(if lowest < 0.0 {
        let top = plot.y_axes[0].range.map_or(1.0, |r| r[1]);
        plot.y_range(0, -upper_end(-lowest), top)
    } else {
        plot
    })
}
