//! Series marks: polylines clipped to the data area and marker symbols, shared by the data
//! area and the legend samples.

use super::{Dash, LineStyle, Marker, MarkerShape};
use crate::color::Color;
use crate::frame::PixelRect;
use crate::surface::{Cap, Join, Shape, StrokeStyle, Surface};

/// Splits a polyline into runs of segments clipped to `area` grown by `margin` (Liang–Barsky
/// in f64), so that points far outside the range never reach the f32 rasteriser.
pub(super) fn clipped_runs(
    px: &[Option<[f64; 2]>],
    area: PixelRect,
    margin: f64,
) -> Vec<Vec<(f32, f32)>> {
    let (x0, y0) = (f64::from(area.x) - margin, f64::from(area.y) - margin);
    let (x1, y1) = (
        f64::from(area.right()) + margin,
        f64::from(area.bottom()) + margin,
    );
    let mut runs: Vec<Vec<(f32, f32)>> = Vec::new();
    let mut open = false;
    for pair in px.windows(2) {
        let (Some(a), Some(b)) = (pair[0], pair[1]) else {
            open = false;
            continue;
        };
        let Some((p, q, clipped_end)) = clip_segment(a, b, (x0, y0, x1, y1)) else {
            open = false;
            continue;
        };
        let p = (p[0] as f32, p[1] as f32);
        let q = (q[0] as f32, q[1] as f32);
        match runs.last_mut() {
            Some(run) if open && run.last() == Some(&p) => run.push(q),
            _ => runs.push(vec![p, q]),
        }
        open = !clipped_end;
    }
    runs
}

/// The part of segment a-b inside the rectangle, and whether its end was cut.
fn clip_segment(
    a: [f64; 2],
    b: [f64; 2],
    (x0, y0, x1, y1): (f64, f64, f64, f64),
) -> Option<([f64; 2], [f64; 2], bool)> {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a[0] - x0),
        (dx, x1 - a[0]),
        (-dy, a[1] - y0),
        (dy, y1 - a[1]),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| [a[0] + t * dx, a[1] + t * dy];
    Some((at(t0), at(t1), t1 < 1.0))
}

/// Widest line or marker drawn, pixels: beyond this a style value is a slip, and far larger
/// strokes make tiny-skia's rasteriser overflow.
const MAX_MARK_PX: f32 = 256.0;

/// A series' line width in pixels, `None` for a non-finite width.
pub(super) fn line_width_px(line: LineStyle, pt: f32) -> Option<f32> {
    let w = line.width_pt * pt;
    w.is_finite().then(|| w.clamp(0.5, MAX_MARK_PX))
}

/// A marker's size in pixels, `None` for a non-finite size.
pub(super) fn marker_size_px(marker: Marker, pt: f32) -> Option<f32> {
    let s = marker.size_pt * pt;
    s.is_finite().then(|| s.clamp(2.0, MAX_MARK_PX))
}

/// Strokes polylines (pixel coordinates) in a series' line style.
pub(super) fn stroke_polyline(
    surface: &mut dyn Surface,
    runs: &[Vec<(f32, f32)>],
    color: Color,
    line: LineStyle,
    pt: f32,
) {
    let Some(width) = line_width_px(line, pt) else {
        return;
    };
    let mut shape = Shape::new();
    for run in runs.iter().filter(|r| r.len() >= 2) {
        shape.move_to(run[0].0, run[0].1);
        for &(x, y) in &run[1..] {
            shape.line_to(x, y);
        }
    }
    if shape.ops.is_empty() {
        return;
    }
    // Dash lengths scale with the line width (as in matplotlib) so patterns read at any width.
    let u = width.max(pt);
    let (dash, cap) = match line.dash {
        Dash::Solid => (None, Cap::Round),
        Dash::Dashed => (Some(vec![3.7 * u, 1.6 * u]), Cap::Butt),
        Dash::Dotted => (Some(vec![0.01, 2.0 * width.max(1.0)]), Cap::Round),
        Dash::DashDot => (Some(vec![3.2 * u, 1.4 * u, 0.01, 1.4 * u]), Cap::Round),
    };
    let style = StrokeStyle {
        dash,
        ..StrokeStyle::new(width).cap(cap).join(Join::Round)
    };
    surface.stroke(&shape, color, &style);
}

/// Draws one marker at each pixel position.
pub(super) fn draw_marker_set(
    surface: &mut dyn Surface,
    pts: &[(f32, f32)],
    color: Color,
    marker: Marker,
    pt: f32,
) {
    let Some(size) = marker_size_px(marker, pt) else {
        return;
    };
    if pts.is_empty() {
        return;
    }
    let r = 0.5 * size;
    let mut outline = Shape::new();
    for &(x, y) in pts {
        push_marker(&mut outline, marker.shape, x, y, r);
    }
    let solid = !matches!(marker.shape, MarkerShape::Cross | MarkerShape::Plus);
    if solid {
        let fill = if marker.filled { color } else { Color::WHITE };
        surface.fill(&outline, fill);
    }
    let edge = if solid { 0.9 * pt } else { 1.3 * pt };
    surface.stroke(&outline, color, &StrokeStyle::new(edge.max(1.0)));
}

fn push_marker(shape: &mut Shape, kind: MarkerShape, x: f32, y: f32, r: f32) {
    let poly = |shape: &mut Shape, pts: &[(f32, f32)]| {
        shape.move_to(x + pts[0].0, y + pts[0].1);
        for &(dx, dy) in &pts[1..] {
            shape.line_to(x + dx, y + dy);
        }
        shape.close();
    };
    match kind {
        MarkerShape::Circle => shape.circle(x, y, r),
        MarkerShape::Square => {
            let s = 0.88 * r; // equal visual weight with the circle
            poly(shape, &[(-s, -s), (s, -s), (s, s), (-s, s)]);
        }
        MarkerShape::Diamond => poly(
            shape,
            &[(0.0, -1.15 * r), (r, 0.0), (0.0, 1.15 * r), (-r, 0.0)],
        ),
        MarkerShape::TriangleUp => poly(shape, &[(0.0, -1.15 * r), (r, 0.75 * r), (-r, 0.75 * r)]),
        MarkerShape::TriangleDown => {
            poly(shape, &[(0.0, 1.15 * r), (r, -0.75 * r), (-r, -0.75 * r)])
        }
        MarkerShape::Cross => {
            let s = 0.8 * r;
            shape.move_to(x - s, y - s);
            shape.line_to(x + s, y + s);
            shape.move_to(x - s, y + s);
            shape.line_to(x + s, y - s);
        }
        MarkerShape::Plus => {
            shape.move_to(x - r, y);
            shape.line_to(x + r, y);
            shape.move_to(x, y - r);
            shape.line_to(x, y + r);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_far_outside_are_clipped_not_lost() {
        let area = PixelRect {
            x: 10.0,
            y: 10.0,
            width: 100.0,
            height: 100.0,
        };
        let px = [
            Some([0.0, 60.0]),
            Some([1e12, 60.0]),
            None,
            Some([50.0, 50.0]),
            Some([60.0, 60.0]),
        ];
        let runs = clipped_runs(&px, area, 0.0);
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0], vec![(10.0, 60.0), (110.0, 60.0)]);
        assert_eq!(runs[1], vec![(50.0, 50.0), (60.0, 60.0)]);
    }

    #[test]
    fn a_run_continues_through_inside_points() {
        let area = PixelRect {
            x: 0.0,
            y: 0.0,
            width: 100.0,
            height: 100.0,
        };
        let px = [Some([1.0, 1.0]), Some([2.0, 2.0]), Some([3.0, 1.0])];
        assert_eq!(clipped_runs(&px, area, 0.0).len(), 1);
    }
}
