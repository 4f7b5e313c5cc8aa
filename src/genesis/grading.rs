//! Graded resolution: fine particles only where the joint needs them, coarser ones beyond
//! (docs/model.md, "Graded resolution"). The diameter range at a point is the fine one,
//! [Dmin, Dmax], times a scale that is 1 within `fine_half_width` of the joint trace,
//! `coarse_factor` beyond a further `transition`, and linear in between, so no layer of
//! large disks meets a layer of small ones at a step. Placement draws positions with a
//! density ∝ 1/scale², the number of disks of that size a unit of area holds at the same
//! porosity.

use serde::{Deserialize, Serialize};

use super::polygon;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SizeField {
    /// The joint trace the fine band follows (m).
    pub trace: Vec<[f64; 2]>,
    /// Half-thickness of the fine band (m), measured from the trace.
    pub fine_half_width_m: f64,
    /// Width of the grading from fine to coarse (m).
    pub transition_m: f64,
    /// Diameter factor of the far field (> 1).
    pub coarse_factor: f64,
}

impl SizeField {
    /// The diameter factor at `p`.
    pub fn scale(&self, p: [f64; 2]) -> f64 {
        let d = crate::polyline::distance(&self.trace, p) - self.fine_half_width_m;
        if d <= 0.0 {
            1.0
        } else if d >= self.transition_m {
            self.coarse_factor
        } else {
            1.0 + (self.coarse_factor - 1.0) * d / self.transition_m
        }
    }
}

/// Disks of diameters uniform in [dmin, dmax] × scale(p) that `poly` holds at `porosity`:
/// the integral of (1 − porosity) / (π E[D²] scale² / 4) over the area, on a grid of
/// cells a tenth of the transition or the fine Dmin, whichever is smaller.
pub fn particle_count(
    poly: &[[f64; 2]],
    field: &SizeField,
    porosity: f64,
    dmin: f64,
    dmax: f64,
) -> usize {
    let (lo, hi) = polygon::bounding_box(poly);
    let cell = dmin.min(0.1 * field.transition_m.max(dmin));
    let nx = ((hi[0] - lo[0]) / cell).ceil().max(1.0) as usize;
    let ny = ((hi[1] - lo[1]) / cell).ceil().max(1.0) as usize;
    let (cx, cy) = ((hi[0] - lo[0]) / nx as f64, (hi[1] - lo[1]) / ny as f64);
    let per_disk = std::f64::consts::PI * super::mean_d2(dmin, dmax) / 4.0;
    let mut n = 0.0;
    for iy in 0..ny {
        for ix in 0..nx {
            let p = [
                lo[0] + (ix as f64 + 0.5) * cx,
                lo[1] + (iy as f64 + 0.5) * cy,
            ];
            if polygon::contains(poly, p) {
                let s = field.scale(p);
                n += cx * cy * (1.0 - porosity) / (per_disk * s * s);
            }
        }
    }
    n.round() as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_rises_linearly_from_the_band_to_the_far_field() {
        let f = SizeField {
            trace: vec![[0.0, 0.0], [10.0, 0.0]],
            fine_half_width_m: 1.0,
            transition_m: 2.0,
            coarse_factor: 3.0,
        };
        assert_eq!(f.scale([5.0, 0.5]), 1.0);
        assert_eq!(f.scale([5.0, -1.0]), 1.0);
        assert_eq!(f.scale([5.0, 2.0]), 2.0);
        assert_eq!(f.scale([5.0, -3.0]), 3.0);
        assert_eq!(f.scale([5.0, 9.0]), 3.0);
        // A 10 × 8 box about the trace: area 20 at scale 1 (|y| ≤ 1), 40 on the ramps at a
        // mean 1/s² of ∫₁³ dy/y² / 2 = 1/3 (s = |y| there), 20 at 1/9 (|y| > 3).
        let poly = polygon::rectangle(0.0, -4.0, 10.0, 8.0);
        let n = particle_count(&poly, &f, 0.0, 1.0, 1.0) as f64;
        let exact = (20.0 + 40.0 / 3.0 + 20.0 / 9.0) / (std::f64::consts::PI / 4.0);
        assert!((n / exact - 1.0).abs() < 0.01, "{n} vs {exact}");
    }
}
