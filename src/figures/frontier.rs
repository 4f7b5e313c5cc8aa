//! The speed–accuracy frontier (docs/frontier.md): each setting's error against the
//! reference, one marker per setting, over the time one test costs, with the reference's
//! own seed scatter as a band the error cannot be read below.

use shearbox_render::{Color, Dash, MarkerShape, Plot, Series, series_color};

use super::curves::upper_end;
use super::{FigureError, Result};

/// One setting: its name, minutes per test and the error (a magnitude).
pub struct FrontierPoint {
    pub name: String,
    pub minutes: f64,
    pub error: f64,
}

/// `x_label` says how the minutes were counted; `y_label` names the error and its unit;
/// `scatter` is the reference's seed scatter in the same unit, drawn as a dashed line.
pub fn error_against_time(
    title: &str,
    x_label: &str,
    y_label: &str,
    points: &[FrontierPoint],
    scatter: Option<f64>,
) -> Result<Plot> {
    let pts: Vec<&FrontierPoint> = points
        .iter()
        .filter(|p| p.minutes.is_finite() && p.error.is_finite())
        .collect();
    if pts.is_empty() {
        return Err(FigureError::Empty {
            what: "frontier points",
        });
    }
    let shapes = [
        MarkerShape::Circle,
        MarkerShape::Square,
        MarkerShape::TriangleUp,
        MarkerShape::Diamond,
    ];
    let mut plot = Plot::new(x_label, y_label).title(title);
    for (k, p) in pts.iter().enumerate() {
        plot = plot.with_series(
            Series::markers(p.name.clone(), vec![[p.minutes, p.error]], shapes[k % 4])
                .color(series_color(k)),
        );
    }
    let x1 = 1.05 * pts.iter().map(|p| p.minutes).fold(0.0, f64::max).max(1e-3);
    let mut y1 = pts.iter().map(|p| p.error).fold(0.0, f64::max);
    if let Some(s) = scatter.filter(|s| s.is_finite() && *s > 0.0) {
        y1 = y1.max(s);
        plot = plot.with_series(
            Series::line("Reference seed scatter (SD)", vec![[0.0, s], [x1, s]])
                .color(Color::INK)
                .dash(Dash::Dashed),
        );
    }
    Ok(plot
        .x_range(0.0, x1)
        .y_range(0, 0.0, upper_end(1.05 * y1.max(1e-6))))
}
