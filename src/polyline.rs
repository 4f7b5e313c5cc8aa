//! The one piecewise-linear curve y(x) of the crate: a joint profile, whether the user's
//! (`joints::Profile`, in mm, points as tuples) or the trace a smooth joint follows
//! (`laws::smooth_joint`, in metres, points as arrays). Both read their heights and
//! segments here, so a disk is put on the side of a joint by the same arithmetic that
//! later orients the joint under it.
//!
//! Points are sorted by x. Beyond the ends the curve continues flat (heights) and the end
//! segments extend (segment lookups).

/// A point of a polyline, in whatever units its owner keeps.
pub trait Vertex {
    fn x(&self) -> f64;
    fn y(&self) -> f64;
}

impl Vertex for [f64; 2] {
    fn x(&self) -> f64 {
        self[0]
    }
    fn y(&self) -> f64 {
        self[1]
    }
}

impl Vertex for (f64, f64) {
    fn x(&self) -> f64 {
        self.0
    }
    fn y(&self) -> f64 {
        self.1
    }
}

/// Index i of the segment [i, i+1] under `x`: a vertex belongs to the segment on its right,
/// the last point to the last segment, and abscissae beyond the ends to the end segments.
/// Needs at least two points.
pub fn segment_index<P: Vertex>(points: &[P], x: f64) -> usize {
    debug_assert!(points.len() >= 2);
    let right = points.partition_point(|p| p.x() <= x);
    right.clamp(1, points.len() - 1) - 1
}

/// Height at `x` by linear interpolation, the end heights beyond the ends; NaN for NaN or
/// for no points.
pub fn height_at<P: Vertex>(points: &[P], x: f64) -> f64 {
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return f64::NAN;
    };
    if x.is_nan() {
        return f64::NAN;
    }
    if x <= first.x() {
        return first.y();
    }
    if x >= last.x() {
        return last.y();
    }
    let i = segment_index(points, x);
    let (a, b) = (&points[i], &points[i + 1]);
    let t = (x - a.x()) / (b.x() - a.x());
    a.y() + t * (b.y() - a.y())
}

/// Upward unit normal (−Δy, Δx)/|Δ| of the segment under `x` (end segments extended);
/// straight up for fewer than two points or a segment of zero length.
pub fn segment_normal<P: Vertex>(points: &[P], x: f64) -> [f64; 2] {
    if points.len() < 2 {
        return [0.0, 1.0];
    }
    let i = segment_index(points, x);
    let (a, b) = (&points[i], &points[i + 1]);
    let (dx, dy) = (b.x() - a.x(), b.y() - a.y());
    let len = (dx * dx + dy * dy).sqrt();
    if len == 0.0 {
        return [0.0, 1.0];
    }
    [-dy / len, dx / len]
}

/// Shortest distance from `p` to the curve's segments (not continued beyond its ends).
pub fn distance<P: Vertex>(points: &[P], p: [f64; 2]) -> f64 {
    points
        .windows(2)
        .map(|w| {
            let a = [w[0].x(), w[0].y()];
            let b = [w[1].x(), w[1].y()];
            crate::step::neighbours::point_segment_dist2(p, a, b)
        })
        .fold(f64::INFINITY, f64::min)
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_point_kinds_give_the_same_heights_and_segments() {
        let arrays = [[0.0, 0.0], [2.0, 1.0], [3.0, 1.0]];
        let tuples = [(0.0, 0.0), (2.0, 1.0), (3.0, 1.0)];
        for x in [-1.0, 0.0, 0.5, 2.0, 2.5, 3.0, 9.0] {
            assert_eq!(
                height_at(&arrays, x).to_bits(),
                height_at(&tuples, x).to_bits()
            );
            assert_eq!(segment_index(&arrays, x), segment_index(&tuples, x));
        }
        assert_eq!(height_at(&arrays, 1.0), 0.5);
        assert_eq!(height_at(&arrays, -1.0), 0.0);
        assert_eq!(height_at(&arrays, 9.0), 1.0);
        // A vertex belongs to the segment on its right; the last point to the last one.
        assert_eq!(segment_index(&arrays, 2.0), 1);
        assert_eq!(segment_index(&arrays, 3.0), 1);
        assert_eq!(segment_index(&arrays, -5.0), 0);
        assert!(height_at::<[f64; 2]>(&[], 1.0).is_nan());
        assert!(height_at(&arrays, f64::NAN).is_nan());
    }

    #[test]
    fn the_normal_of_a_rising_segment_leans_back() {
        let n = segment_normal(&[[0.0, 0.0], [1.0, 1.0]], 0.5);
        let h = 0.5f64.sqrt();
        assert!((n[0] + h).abs() < 1e-15 && (n[1] - h).abs() < 1e-15);
        assert_eq!(segment_normal(&[[0.0, 0.0], [0.0, 0.0]], 0.0), [0.0, 1.0]);
    }
}
