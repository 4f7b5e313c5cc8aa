//! The drawing surface plots and composed figures are drawn on: paths stroked or filled,
//! text at an anchor, an optional clip rectangle. Two implement it: the raster canvas
//! (`raster::surface`, tiny-skia and the shipped font) and the SVG writer (`svg`), so one
//! layout and one drawing pass give both the PNG and the vector figure.

use crate::color::Color;
use crate::frame::PixelRect;
use crate::text::{HAlign, VAlign};

/// A point in pixels (x, y down).
pub(crate) type Point = (f32, f32);

/// One step of a path, in pixels (y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum PathOp {
    MoveTo(f32, f32),
    LineTo(f32, f32),
    Close,
    /// A closed circle: centre and radius.
    Circle(f32, f32, f32),
    /// A closed axis-aligned rectangle.
    Rect(PixelRect),
}

/// A path of several contours, built once and drawn by either surface.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Shape {
    pub ops: Vec<PathOp>,
}

impl Shape {
    pub fn new() -> Shape {
        Shape::default()
    }

    pub fn rect(rect: PixelRect) -> Shape {
        Shape {
            ops: vec![PathOp::Rect(rect)],
        }
    }

    pub fn move_to(&mut self, x: f32, y: f32) {
        self.ops.push(PathOp::MoveTo(x, y));
    }

    pub fn line_to(&mut self, x: f32, y: f32) {
        self.ops.push(PathOp::LineTo(x, y));
    }

    pub fn close(&mut self) {
        self.ops.push(PathOp::Close);
    }

    pub fn circle(&mut self, x: f32, y: f32, r: f32) {
        self.ops.push(PathOp::Circle(x, y, r));
    }

    /// Straight lines between pairs of points, each its own contour.
    pub fn lines(lines: &[(Point, Point)]) -> Shape {
        let mut s = Shape::new();
        for &((x0, y0), (x1, y1)) in lines {
            s.move_to(x0, y0);
            s.line_to(x1, y1);
        }
        s
    }
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) enum Cap {
    #[default]
    Butt,
    Round,
    Square,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) enum Join {
    #[default]
    Miter,
    Round,
}

/// How a path is stroked; the defaults are tiny-skia's and SVG's (butt caps, miter joins
/// with limit 4).
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct StrokeStyle {
    pub width: f32,
    pub cap: Cap,
    pub join: Join,
    /// Dash and gap lengths in pixels; an invalid pattern (odd count, negative or all
    /// zero) draws the line solid, as tiny-skia does.
    pub dash: Option<Vec<f32>>,
}

impl StrokeStyle {
    pub fn new(width: f32) -> StrokeStyle {
        StrokeStyle {
            width,
            ..StrokeStyle::default()
        }
    }

    pub fn cap(mut self, cap: Cap) -> StrokeStyle {
        self.cap = cap;
        self
    }

    pub fn join(mut self, join: Join) -> StrokeStyle {
        self.join = join;
        self
    }

    /// The dash pattern if it is one tiny-skia accepts, else `None` (solid).
    pub fn valid_dash(&self) -> Option<tiny_skia::StrokeDash> {
        tiny_skia::StrokeDash::new(self.dash.clone()?, 0.0)
    }
}

/// Size, colour and placement of a string relative to its anchor point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TextStyle {
    pub em: f32,
    pub color: Color,
    pub h: HAlign,
    pub v: VAlign,
    /// Reading bottom to top (y-axis labels), alignments taken along the turned baseline.
    pub vertical: bool,
}

impl TextStyle {
    pub fn new(em: f32, color: Color, h: HAlign, v: VAlign) -> TextStyle {
        TextStyle {
            em,
            color,
            h,
            v,
            vertical: false,
        }
    }

    pub fn vertical(mut self) -> TextStyle {
        self.vertical = true;
        self
    }
}

/// Something plots and figures can be drawn on.
pub(crate) trait Surface {
    /// Size of the current drawing area in pixels (a figure's panel, when inside one).
    fn width(&self) -> u32;
    fn height(&self) -> u32;
    fn fill(&mut self, shape: &Shape, color: Color);
    fn stroke(&mut self, shape: &Shape, color: Color, style: &StrokeStyle);
    /// Draws `text` (with `_{..}` / `^{..}` markup) anchored at `at`; empty text or a
    /// non-finite anchor draws nothing.
    fn text(&mut self, text: &str, at: (f32, f32), style: TextStyle);
    /// Clips what follows to `rect`, or (`None`) ends the clip.
    fn clip(&mut self, rect: Option<PixelRect>);
    /// Marks the start of a named part (a series, the legend): the SVG keeps it as a
    /// group, the raster ignores it.
    fn begin_group(&mut self, _class: &str, _label: &str) {}
    fn end_group(&mut self) {}
}
