//! Line and scatter plots for the study's curves (docs/model.md, "Study findings and
//! figures"): shear stress and normal displacement against shear displacement (Figs. 14,
//! 18), peak strength against normal stress with the criteria (Figs. 16, 20), and Fig. 22's
//! several quantities on one shear displacement axis through extra y axes on the right.
//!
//! Sizes are in points of a 10-point body font: 1 pt = `font_px` / 10 pixels, so a plot
//! rendered twice as large looks the same, only sharper.

mod draw;
mod layout;
mod legend;
mod marks;
mod ticks;

pub use layout::{AxisMap, PlotLayout};

use serde::{Deserialize, Serialize};

use crate::color::Color;

/// A plot: one x axis, one or more y axes, series, legend and title.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Plot {
    pub title: Option<String>,
    pub x_axis: Axis,
    /// `[0]` on the left, `[1]` on the right, `[2..]` further right, each offset outward.
    pub y_axes: Vec<Axis>,
    pub series: Vec<Series>,
    pub legend: LegendPlacement,
    /// Light grid lines at the x ticks and the left axis's ticks.
    pub grid: bool,
    /// Font size (em) in pixels; `None` picks one from the image size.
    pub font_px: Option<f32>,
}

impl Default for Plot {
    fn default() -> Self {
        Plot {
            title: None,
            x_axis: Axis::default(),
            y_axes: vec![Axis::default()],
            series: Vec::new(),
            legend: LegendPlacement::Auto,
            grid: true,
            font_px: None,
        }
    }
}

/// An axis: label with its unit, e.g. "Shear displacement (mm)".
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Axis {
    pub label: String,
    /// Explicit [min, max]; `None` fits the data (padded, extended to whole ticks, keeping
    /// zero as the end when the data start there).
    pub range: Option<[f64; 2]>,
    /// Colour of this axis's labels (and spine, for right axes): tie an axis to its series.
    pub color: Option<Color>,
}

/// One data series.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Series {
    /// Legend text; empty keeps the series out of the legend.
    pub label: String,
    /// (x, y) in data units; a non-finite point breaks the line there.
    pub points: Vec<[f64; 2]>,
    /// Index into `Plot::y_axes`.
    pub y_axis: usize,
    /// `None` takes the next colour of `SERIES_PALETTE`.
    pub color: Option<Color>,
    pub line: Option<LineStyle>,
    pub marker: Option<Marker>,
}

impl Default for Series {
    fn default() -> Self {
        Series {
            label: String::new(),
            points: Vec::new(),
            y_axis: 0,
            color: None,
            line: Some(LineStyle::default()),
            marker: None,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LineStyle {
    pub width_pt: f32,
    pub dash: Dash,
}

impl Default for LineStyle {
    fn default() -> Self {
        LineStyle {
            width_pt: 1.5,
            dash: Dash::Solid,
        }
    }
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dash {
    #[default]
    Solid,
    Dashed,
    Dotted,
    DashDot,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Marker {
    pub shape: MarkerShape,
    /// Width of the marker.
    pub size_pt: f32,
    /// Filled, or open (outline on white) so that overlapping series stay readable.
    pub filled: bool,
}

impl Default for Marker {
    fn default() -> Self {
        Marker {
            shape: MarkerShape::Circle,
            size_pt: 6.0,
            filled: true,
        }
    }
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MarkerShape {
    #[default]
    Circle,
    Square,
    Diamond,
    TriangleUp,
    TriangleDown,
    Cross,
    Plus,
}

/// Where the legend goes. `Auto` takes the inside corner that covers the fewest data and,
/// if every corner covers some, moves the legend below the plot.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LegendPlacement {
    #[default]
    Auto,
    TopLeft,
    TopRight,
    BottomLeft,
    BottomRight,
    Below,
    Hidden,
}

impl Plot {
    /// A plot with labelled x and left y axes.
    pub fn new(x_label: impl Into<String>, y_label: impl Into<String>) -> Plot {
        Plot {
            x_axis: Axis::new(x_label),
            y_axes: vec![Axis::new(y_label)],
            ..Plot::default()
        }
    }

    pub fn title(mut self, title: impl Into<String>) -> Plot {
        self.title = Some(title.into());
        self
    }

    /// Adds a y axis on the right; returns the plot, the new axis has index `y_axes.len()-1`.
    pub fn add_y_axis(mut self, axis: Axis) -> Plot {
        self.y_axes.push(axis);
        self
    }

    pub fn x_range(mut self, min: f64, max: f64) -> Plot {
        self.x_axis.range = Some([min, max]);
        self
    }

    /// Sets the range of y axis `axis` (ignored if there is no such axis).
    pub fn y_range(mut self, axis: usize, min: f64, max: f64) -> Plot {
        if let Some(a) = self.y_axes.get_mut(axis) {
            a.range = Some([min, max]);
        }
        self
    }

    pub fn with_series(mut self, series: Series) -> Plot {
        self.series.push(series);
        self
    }

    pub fn legend(mut self, placement: LegendPlacement) -> Plot {
        self.legend = placement;
        self
    }
}

impl Axis {
    pub fn new(label: impl Into<String>) -> Axis {
        Axis {
            label: label.into(),
            ..Axis::default()
        }
    }

    pub fn range(mut self, min: f64, max: f64) -> Axis {
        self.range = Some([min, max]);
        self
    }

    pub fn color(mut self, color: Color) -> Axis {
        self.color = Some(color);
        self
    }
}

impl Series {
    /// A solid line through `points`.
    pub fn line(label: impl Into<String>, points: Vec<[f64; 2]>) -> Series {
        Series {
            label: label.into(),
            points,
            ..Series::default()
        }
    }

    /// Markers only, no line (model results against a criterion's line).
    pub fn markers(label: impl Into<String>, points: Vec<[f64; 2]>, shape: MarkerShape) -> Series {
        Series {
            label: label.into(),
            points,
            line: None,
            marker: Some(Marker {
                shape,
                ..Marker::default()
            }),
            ..Series::default()
        }
    }

    pub fn color(mut self, color: Color) -> Series {
        self.color = Some(color);
        self
    }

    pub fn on_axis(mut self, y_axis: usize) -> Series {
        self.y_axis = y_axis;
        self
    }

    pub fn dash(mut self, dash: Dash) -> Series {
        self.line.get_or_insert_with(LineStyle::default).dash = dash;
        self
    }

    pub fn width_pt(mut self, width_pt: f32) -> Series {
        self.line.get_or_insert_with(LineStyle::default).width_pt = width_pt;
        self
    }

    /// Adds markers at the data points (keeps the line, if any).
    pub fn with_marker(mut self, shape: MarkerShape, filled: bool) -> Series {
        self.marker = Some(Marker {
            shape,
            filled,
            ..Marker::default()
        });
        self
    }
}
