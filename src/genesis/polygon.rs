//! Closed polygons (vessels): area, inside test, distance to the boundary.

/// Signed area (positive when anticlockwise).
pub fn signed_area(poly: &[[f64; 2]]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|k| {
            let (a, b) = (poly[k], poly[(k + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        * 0.5
}

/// Even–odd rule.
pub fn contains(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
    let n = poly.len();
    let mut inside = false;
    let mut j = n - 1;
    for i in 0..n {
        let (a, b) = (poly[i], poly[j]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0];
            if p[0] < x {
                inside = !inside;
            }
        }
        j = i;
    }
    inside
}

pub fn distance_to_boundary(poly: &[[f64; 2]], p: [f64; 2]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|k| crate::step::neighbours::point_segment_dist2(p, poly[k], poly[(k + 1) % n]).sqrt())
        .fold(f64::INFINITY, f64::min)
}

pub fn bounding_box(poly: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in poly {
        for a in 0..2 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    (lo, hi)
}

/// A polygon approximating a circle, anticlockwise.
pub fn circle(centre: [f64; 2], radius: f64, sides: usize) -> Vec<[f64; 2]> {
    (0..sides)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / sides as f64;
            [centre[0] + radius * a.cos(), centre[1] + radius * a.sin()]
        })
        .collect()
}

pub fn rectangle(x0: f64, y0: f64, w: f64, h: f64) -> Vec<[f64; 2]> {
    vec![[x0, y0], [x0 + w, y0], [x0 + w, y0 + h], [x0, y0 + h]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_area_inside_and_distance() {
        let sq = rectangle(0.0, 0.0, 2.0, 1.0);
        assert!((signed_area(&sq) - 2.0).abs() < 1e-12);
        assert!(contains(&sq, [1.0, 0.5]));
        assert!(!contains(&sq, [2.5, 0.5]));
        assert!((distance_to_boundary(&sq, [1.0, 0.25]) - 0.25).abs() < 1e-12);
    }
}
