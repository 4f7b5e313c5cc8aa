//! What the run screen shows for one kind of run: chart titles and axis labels, the
//! names of the panel's readouts, and which panels and keys are offered. The binary picks
//! one per run (a preset carries it, or a telemetry message); this crate knows only the
//! direct shear default ([`RunLayout::direct_shear`]).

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

impl RunLayout {
    /// A direct shear test (docs/model.md, "Direct shear rig"): shear stress and normal
    /// displacement against shear displacement, the x axis spanning the run's maximum shear
    /// displacement.
    pub fn direct_shear(max_shear_disp_mm: f64) -> Self {
        RunLayout {
            chart: ChartLabels::new("shear stress (MPa)", "mm"),
            second_chart: Some(ChartLabels::new("normal displacement (mm)", "mm")),
            x_min_span: max_shear_disp_mm,
            x_unit: "mm".into(),
            y_unit: "MPa".into(),
            peak_label: "peak τ".into(),
            level: Some(("σn".into(), "MPa".into())),
            energy: true,
            single_step: true,
            checkpoints: true,
            export: true,
        }
    }
}

impl Default for RunLayout {
    fn default() -> Self {
        RunLayout::direct_shear(0.0)
    }
}
