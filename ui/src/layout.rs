//! What the run screen shows for one kind of run: chart titles and axis labels, the
//! names of the panel's readouts, and which panels and keys are offered. The binary picks
//! one per run (a preset carries it, the config gives the main form's, or a telemetry
//! message brings it); this crate names no quantity of its own (the default is blank).

use serde::{Deserialize, Serialize};

/// Titles of one chart.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChartLabels {
    /// Over the chart: `shear stress (MPa)`.
    pub title: String,
    /// At the end of the x axis: `mm`.
    pub x_title: String,
    /// At the top of the y axis; usually empty, the title says it.
    pub y_title: String,
}

impl ChartLabels {
    pub fn new(title: &str, x_title: &str) -> Self {
        ChartLabels {
            title: title.into(),
            x_title: x_title.into(),
            y_title: String::new(),
        }
    }
}

/// The run screen's configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunLayout {
    /// `y1` against `x`.
    pub chart: ChartLabels,
    /// `y2` against `x`; `None` gives the first chart the whole row.
    pub second_chart: Option<ChartLabels>,
    /// The x axis spans at least this (the run's target), so the curve's progress across
    /// the chart matches the gauge; 0 lets the axis follow the data.
    pub x_min_span: f64,
    /// Units of `x` and `y1` in the panel's peak line: `peak τ 2.40 MPa at 0.79 mm`.
    pub x_unit: String,
    pub y_unit: String,
    /// How the peak of `y1` is named: `peak τ`.
    pub peak_label: String,
    /// Name and unit of `level` in the panel (`σn`, `MPa`); `None` hides the line.
    pub level: Option<(String, String)>,
    /// The energy balance panel.
    pub energy: bool,
    /// Keys offered while the run goes: single step, checkpoint, export.
    pub single_step: bool,
    pub checkpoints: bool,
    pub export: bool,
}

/// A run screen that names nothing: one unlabelled chart, every key offered, until the
/// binary's telemetry brings the run's own layout.
impl Default for RunLayout {
    fn default() -> Self {
        RunLayout {
            chart: ChartLabels::new("", ""),
            second_chart: None,
            x_min_span: 0.0,
            x_unit: String::new(),
            y_unit: String::new(),
            peak_label: "peak".into(),
            level: None,
            energy: false,
            single_step: true,
            checkpoints: true,
            export: true,
        }
    }
}
