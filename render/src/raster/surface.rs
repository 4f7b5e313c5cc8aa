//! The canvas as a drawing surface: shapes through tiny-skia with anti-aliasing, text through
//! `text::draw_text`, the clip as a tiny-skia mask.

use tiny_skia::{FillRule, LineCap, LineJoin, Mask, Paint, PathBuilder, Stroke, Transform};

use super::Canvas;
use crate::color::Color;
use crate::frame::PixelRect;
use crate::surface::{Cap, Join, PathOp, Shape, StrokeStyle, Surface, TextStyle};
use crate::text;

/// A canvas being drawn on, with the clip mask in force.
pub(crate) struct Raster<'a> {
    canvas: &'a mut Canvas,
    mask: Option<Mask>,
}

impl<'a> Raster<'a> {
    pub fn new(canvas: &'a mut Canvas) -> Raster<'a> {
        Raster { canvas, mask: None }
    }
}

fn paint(color: Color) -> Paint<'static> {
    let mut p = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    p.set_color(color.to_skia());
    p
}

fn path(shape: &Shape) -> Option<tiny_skia::Path> {
    let mut pb = PathBuilder::new();
    for op in &shape.ops {
        match *op {
            PathOp::MoveTo(x, y) => pb.move_to(x, y),
            PathOp::LineTo(x, y) => pb.line_to(x, y),
            PathOp::Close => pb.close(),
            PathOp::Circle(x, y, r) => pb.push_circle(x, y, r),
            PathOp::Rect(r) => {
                if let Some(rect) = tiny_skia::Rect::from_xywh(r.x, r.y, r.width, r.height) {
                    pb.push_rect(rect);
                }
            }
        }
    }
    pb.finish()
}

fn mask_of(width: u32, height: u32, area: PixelRect) -> Option<Mask> {
    let mut mask = Mask::new(width, height)?;
    let rect = tiny_skia::Rect::from_xywh(area.x, area.y, area.width, area.height)?;
    mask.fill_path(
        &PathBuilder::from_rect(rect),
        FillRule::Winding,
        false,
        Transform::identity(),
    );
    Some(mask)
}

impl Surface for Raster<'_> {
    fn width(&self) -> u32 {
        self.canvas.width()
    }

    fn height(&self) -> u32 {
        self.canvas.height()
    }

    fn fill(&mut self, shape: &Shape, color: Color) {
        if let Some(path) = path(shape) {
            self.canvas.pixmap.fill_path(
                &path,
                &paint(color),
                FillRule::Winding,
                Transform::identity(),
                self.mask.as_ref(),
            );
        }
    }

    fn stroke(&mut self, shape: &Shape, color: Color, style: &StrokeStyle) {
        let Some(path) = path(shape) else {
            return;
        };
        let stroke = Stroke {
            width: style.width,
            line_cap: match style.cap {
                Cap::Butt => LineCap::Butt,
                Cap::Round => LineCap::Round,
                Cap::Square => LineCap::Square,
            },
            line_join: match style.join {
                Join::Miter => LineJoin::Miter,
                Join::Round => LineJoin::Round,
            },
            dash: style.valid_dash(),
            ..Stroke::default()
        };
        self.canvas.pixmap.stroke_path(
            &path,
            &paint(color),
            &stroke,
            Transform::identity(),
            self.mask.as_ref(),
        );
    }

    fn text(&mut self, s: &str, at: (f32, f32), style: TextStyle) {
        text::draw_text(
            self.canvas,
            s,
            at,
            style.em,
            style.color,
            style.h,
            style.v,
            style.vertical,
        );
    }

    fn clip(&mut self, rect: Option<PixelRect>) {
        self.mask = rect.and_then(|r| mask_of(self.width(), self.height(), r));
    }
}
