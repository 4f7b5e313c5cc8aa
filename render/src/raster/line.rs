//! Anti-aliased line segments with round caps ("capsules"), scanned row by row.
//!
//! Coverage of a pixel is the overlap of the line's cross-section [−w/2, w/2] with the
//! pixel's footprint projected on the line's normal, [d − f/2, d + f/2], divided by f: `d` is
//! the distance from the pixel centre to the segment and f = |cos θ| + |sin θ| the width of a
//! unit pixel seen across a line at angle θ. This keeps the ink per unit length equal to the
//! width at every angle and for sub-pixel widths too (force chains: width ∝ force). For each
//! row only the pixels inside the capsule grown by f/2 are visited, so a long diagonal costs
//! its area, not its bounding box.

use super::{Canvas, Clip};

/// Strokes the segment (x0, y0)-(x1, y1) with `width` pixels in premultiplied `color`.
pub(crate) fn stroke_segment(
    canvas: &mut Canvas,
    clip: Clip,
    (x0, y0): (f32, f32),
    (x1, y1): (f32, f32),
    width: f32,
    color: [u8; 4],
) {
    if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite() && width.is_finite())
        || width <= 0.0
    {
        return;
    }
    let hw = 0.5 * width;
    let (dx, dy) = (x1 - x0, y1 - y0);
    let len = (dx * dx + dy * dy).sqrt();
    // Unit direction; a zero-length segment is a dot (both caps coincide).
    let (ux, uy) = if len > 1e-6 {
        (dx / len, dy / len)
    } else {
        (1.0, 0.0)
    };
    let foot = ux.abs() + uy.abs();
    let half_foot = 0.5 * foot;
    let inv_foot = 256.0 / foot;
    let reach = hw + half_foot;
    // The capsule's straight part: a rectangle with corners p0 ± reach·n, p1 ± reach·n.
    let (nx, ny) = (-uy * reach, ux * reach);
    let quad = [
        (x0 + nx, y0 + ny),
        (x1 + nx, y1 + ny),
        (x1 - nx, y1 - ny),
        (x0 - nx, y0 - ny),
    ];
    let j0 = ((y0.min(y1) - reach - 0.5).ceil() as i32).max(clip.y0);
    let j1 = ((y0.max(y1) + reach - 0.5).floor() as i32).min(clip.y1 - 1);
    let width_px = canvas.width() as usize;
    let data = canvas.pixmap.data_mut();
    for j in j0..=j1 {
        let yc = j as f32 + 0.5;
        let Some((xl, xr)) = row_extent(yc, (x0, y0), (x1, y1), reach, &quad, len > 1e-6) else {
            continue;
        };
        let i0 = ((xl - 0.5).ceil() as i32).max(clip.x0);
        let i1 = ((xr - 0.5).floor() as i32).min(clip.x1 - 1);
        let row = j as usize * width_px;
        for i in i0..=i1 {
            let (px, py) = (i as f32 + 0.5 - x0, yc - y0);
            let t = (px * ux + py * uy).clamp(0.0, len);
            let (ex, ey) = (px - t * ux, py - t * uy);
            let d = (ex * ex + ey * ey).sqrt();
            let overlap = (d + half_foot).min(hw) - (d - half_foot).max(-hw);
            let cov = (overlap.max(0.0) * inv_foot).min(256.0) as u32;
            if cov > 0 {
                Canvas::blend_at(data, 4 * (row + i as usize), color, cov);
            }
        }
    }
}

/// The x-interval where the horizontal line y = yc crosses the capsule of radius `reach`
/// (union of the two end circles and the rectangle between them; the capsule is convex).
fn row_extent(
    yc: f32,
    p0: (f32, f32),
    p1: (f32, f32),
    reach: f32,
    quad: &[(f32, f32); 4],
    has_body: bool,
) -> Option<(f32, f32)> {
    let mut lo = f32::INFINITY;
    let mut hi = f32::NEG_INFINITY;
    for (px, py) in [p0, p1] {
        let dy = yc - py;
        if dy.abs() <= reach {
            let h = (reach * reach - dy * dy).sqrt();
            lo = lo.min(px - h);
            hi = hi.max(px + h);
        }
    }
    if has_body {
        for k in 0..4 {
            let (a, b) = (quad[k], quad[(k + 1) % 4]);
            if (a.1 - yc) * (b.1 - yc) <= 0.0 && a.1 != b.1 {
                let x = a.0 + (yc - a.1) * (b.0 - a.0) / (b.1 - a.1);
                lo = lo.min(x);
                hi = hi.max(x);
            }
        }
    }
    (lo <= hi).then_some((lo, hi))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Color;

    fn ink(canvas: &Canvas) -> f64 {
        canvas
            .pixmap
            .data()
            .chunks_exact(4)
            .map(|p| f64::from(255 - p[0]) / 255.0)
            .sum()
    }

    #[test]
    fn ink_matches_the_capsule_area_at_any_angle() {
        use std::f32::consts::{FRAC_PI_2, FRAC_PI_4};
        for angle in [0.0f32, 0.3, FRAC_PI_4, 1.2, FRAC_PI_2] {
            for w in [0.5f32, 1.0, 3.0] {
                let mut c = Canvas::new(60, 60, Color::WHITE).unwrap();
                let clip = c.full_clip();
                let (s, co) = angle.sin_cos();
                let p0 = (30.0 - 15.0 * co, 30.0 - 15.0 * s);
                let p1 = (30.0 + 15.0 * co, 30.0 + 15.0 * s);
                stroke_segment(&mut c, clip, p0, p1, w, [0, 0, 0, 255]);
                let r = f64::from(w) / 2.0;
                let area = 30.0 * 2.0 * r + std::f64::consts::PI * r * r;
                let got = ink(&c);
                assert!(
                    (got - area).abs() < 0.05 * area,
                    "angle {angle} w {w}: {got} vs {area}"
                );
            }
        }
    }

    #[test]
    fn wider_lines_cover_more_pixels_across() {
        let across = |w: f32| {
            let mut c = Canvas::new(40, 40, Color::WHITE).unwrap();
            let clip = c.full_clip();
            stroke_segment(&mut c, clip, (5.0, 20.0), (35.0, 20.0), w, [0, 0, 0, 255]);
            (0..40)
                .filter(|&y| c.pixmap.pixel(20, y).unwrap().red() < 128)
                .count()
        };
        assert!(across(1.0) < across(3.0) && across(3.0) < across(7.0));
        assert_eq!(across(6.0), 6);
    }

    #[test]
    fn degenerate_and_non_finite_segments_do_not_panic() {
        let mut c = Canvas::new(10, 10, Color::WHITE).unwrap();
        let clip = c.full_clip();
        stroke_segment(&mut c, clip, (5.0, 5.0), (5.0, 5.0), 2.0, [0, 0, 0, 255]);
        stroke_segment(
            &mut c,
            clip,
            (f32::NAN, 5.0),
            (5.0, 5.0),
            2.0,
            [0, 0, 0, 255],
        );
        stroke_segment(&mut c, clip, (-1e30, 5.0), (1e30, 5.0), 2.0, [0, 0, 0, 255]);
        stroke_segment(
            &mut c,
            clip,
            (0.0, 0.0),
            (9.0, 9.0),
            f32::NAN,
            [0, 0, 0, 255],
        );
        assert!(c.pixmap.pixel(5, 5).unwrap().red() < 128);
    }
}
