//! What a laboratory reads off a direct shear curve, computed from the recorded history
//! alone (docs/measurements.md has every definition and why each window is what it is).
//!
//! Every window is a fixed *shear displacement* in millimetres, never a share of the test's
//! range: the same trajectory gives the same numbers whether the test stopped at 3 mm or at
//! 5 mm. The windows are wider than a record interval at every quality (0.005–0.02 mm) and
//! narrower than any feature the numbers describe (a tooth of the study's saw-tooth is
//! 10 mm long; a planar joint's peak is a plateau).

use serde::{Deserialize, Serialize};

/// Width of the centred moving average that the peak is read from (mm). A planar genesis
/// joint at draft ripples by 2–6% of its plateau (particles slipping past one another on a
/// 0.8–1.2 mm packing, a few tenths of a millimetre apart); averaged over 0.3 mm its peak
/// lies within 3% of its residual in every seed and normal stress measured (0.2 mm left up
/// to 3.4%). Wider windows cut sharp peaks: a bond-removal joint's brittle peak, 0.05 mm
/// into the shear, lost 17% at 0.4 mm (docs/measurements.md has the tables).
pub const PEAK_FILTER_MM: f64 = 0.3;

/// Width of the window, centred on the peak where the record allows, over which the peak
/// dilation angle is the least-squares slope of normal against shear displacement (mm).
/// The platen of a draft planar joint wanders by ±10 µm over a few tenths of a
/// millimetre as particles pass one another: over 0.5 mm that alone reads as up to ±2.2°,
/// over 1 mm under 1°. A millimetre spans 50–200 records, and a saw-tooth face of the
/// study (5 mm of shear or more per face) is straight over it.
pub const DILATION_WINDOW_MM: f64 = 1.0;

/// The residual strength is the mean over this final interval of the record (mm), or over
/// the second half of the record if the test is shorter than twice this.
pub const RESIDUAL_INTERVAL_MM: f64 = 1.0;

/// One direct shear record as the measurements see it: shear displacement (mm), shear
/// stress (MPa), normal displacement (mm, positive = dilation) and normal stress (MPa).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CurvePoint {
    pub shear_mm: f64,
    pub tau_mpa: f64,
    pub normal_mm: f64,
    pub sigma_mpa: f64,
}

/// The numbers of one shear curve. Angles in degrees, stiffness in MPa/mm.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CurveMetrics {
    /// The maximum of the shear stress averaged over `PEAK_FILTER_MM`.
    pub peak_shear_stress_mpa: f64,
    /// The largest single recorded sample (ripple included).
    pub peak_shear_stress_raw_mpa: f64,
    /// Where the filtered curve has its maximum.
    pub shear_disp_at_peak_mm: f64,
    /// Index of the record nearest the peak (for crack counts at the peak).
    #[serde(skip)]
    pub peak_index: usize,
    /// Slope of normal against shear displacement over `DILATION_WINDOW_MM` centred on the
    /// peak.
    pub peak_dilation_deg: f64,
    /// Secant of normal against shear displacement from the start of shear to the peak.
    pub mean_dilation_to_peak_deg: f64,
    /// Mean shear stress over the final `RESIDUAL_INTERVAL_MM`.
    pub residual_shear_stress_mpa: f64,
    /// Pre-peak joint shear stiffness: the secant to half the (filtered) peak, as ASTM
    /// D5607 and the ISRM suggested method report it.
    pub shear_stiffness_mpa_per_mm: f64,
    /// atan(τ_peak / σn) with σn averaged like τ at the peak.
    pub peak_friction_deg: f64,
    /// atan(τ_residual / σn) with σn averaged over the residual interval.
    pub residual_friction_deg: f64,
    /// The peak lies within half a filter width of the last record: the strength may not
    /// have been reached.
    pub peak_at_end: bool,
}

/// Mean of `value` over the records whose shear displacement lies in [from, to].
fn mean_over(c: &[CurvePoint], from: f64, to: f64, value: impl Fn(&CurvePoint) -> f64) -> f64 {
    let (sum, n) = c
        .iter()
        .filter(|p| p.shear_mm >= from && p.shear_mm <= to)
        .fold((0.0, 0usize), |(s, n), p| (s + value(p), n + 1));
    if n == 0 { f64::NAN } else { sum / n as f64 }
}

/// The centred moving average of τ and σn over `width` mm at every record: the integral
/// of the piecewise-linear record over [u − width/2, u + width/2], cut to the record's
/// extent, divided by the length covered. An integral rather than a mean of samples does
/// not depend on how many records happen to fall inside the window, and it removes a
/// periodic ripple exactly when the window spans whole wavelengths.
pub fn filtered(c: &[CurvePoint], width: f64) -> Vec<(f64, f64)> {
    let half = 0.5 * width;
    let mut out = Vec::with_capacity(c.len());
    let mut lo = 0usize;
    for p in c {
        let (a, b) = (p.shear_mm - half, p.shear_mm + half);
        while lo + 1 < c.len() && c[lo + 1].shear_mm <= a {
            lo += 1;
        }
        let (mut it, mut is, mut len) = (0.0, 0.0, 0.0);
        let mut k = lo;
        while k + 1 < c.len() && c[k].shear_mm < b {
            let (p0, p1) = (c[k], c[k + 1]);
            let (x0, x1) = (p0.shear_mm.max(a), p1.shear_mm.min(b));
            let span = p1.shear_mm - p0.shear_mm;
            if x1 > x0 && span > 0.0 {
                let at = |x: f64, f: fn(&CurvePoint) -> f64| {
                    f(&p0) + (f(&p1) - f(&p0)) * (x - p0.shear_mm) / span
                };
                let tau = |q: &CurvePoint| q.tau_mpa;
                let sig = |q: &CurvePoint| q.sigma_mpa;
                it += 0.5 * (at(x0, tau) + at(x1, tau)) * (x1 - x0);
                is += 0.5 * (at(x0, sig) + at(x1, sig)) * (x1 - x0);
                len += x1 - x0;
            }
            k += 1;
        }
        out.push(if len > 0.0 {
            (it / len, is / len)
        } else {
            (p.tau_mpa, p.sigma_mpa)
        });
    }
    out
}

/// Least-squares slope of normal against shear displacement over [from, to]; None with
/// fewer than three records or no spread.
pub fn dilation_slope(c: &[CurvePoint], from: f64, to: f64) -> Option<f64> {
    let w: Vec<&CurvePoint> = c
        .iter()
        .filter(|p| p.shear_mm >= from && p.shear_mm <= to)
        .collect();
    if w.len() < 3 {
        return None;
    }
    let n = w.len() as f64;
    let mx = w.iter().map(|p| p.shear_mm).sum::<f64>() / n;
    let my = w.iter().map(|p| p.normal_mm).sum::<f64>() / n;
    let sxx: f64 = w.iter().map(|p| (p.shear_mm - mx).powi(2)).sum();
    let sxy: f64 = w
        .iter()
        .map(|p| (p.shear_mm - mx) * (p.normal_mm - my))
        .sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// Shear displacement where τ first reaches `target`, interpolated between records.
fn first_reaching(c: &[CurvePoint], target: f64) -> Option<f64> {
    let k = c.iter().position(|p| p.tau_mpa >= target)?;
    if k == 0 {
        return Some(c[0].shear_mm);
    }
    let (a, b) = (c[k - 1], c[k]);
    let t = (target - a.tau_mpa) / (b.tau_mpa - a.tau_mpa);
    Some(a.shear_mm + t * (b.shear_mm - a.shear_mm))
}

fn angle_deg(ratio: f64) -> f64 {
    if ratio.is_finite() {
        ratio.atan().to_degrees()
    } else {
        0.0
    }
}

/// The three windows of the definitions (mm). The defaults are the summary's; others
/// serve to show how the numbers depend on them (`shearbox measure --peak-filter-mm …`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Windows {
    pub peak_filter_mm: f64,
    pub dilation_window_mm: f64,
    pub residual_interval_mm: f64,
}

impl Default for Windows {
    fn default() -> Self {
        Windows {
            peak_filter_mm: PEAK_FILTER_MM,
            dilation_window_mm: DILATION_WINDOW_MM,
            residual_interval_mm: RESIDUAL_INTERVAL_MM,
        }
    }
}

/// The dilation angle (°) at shear displacement `at_mm` as the peak's is measured: the
/// slope over the dilation window centred there where the record allows; near either end
/// the window keeps its width and slides inside the record (a peak 0.2 mm into the shear
/// is measured over the first window's width, not over half of it). The frontier reads a
/// variant's curve at the reference's peak with it, apart from where its own peak fell.
pub fn dilation_at_deg(c: &[CurvePoint], at_mm: f64, w: &Windows) -> Option<f64> {
    let (first, last) = (c.first()?, c.last()?);
    let width = w.dilation_window_mm.min(last.shear_mm - first.shear_mm);
    let from = (at_mm - 0.5 * width)
        .max(first.shear_mm)
        .min(last.shear_mm - width);
    dilation_slope(c, from, from + width).map(angle_deg)
}

/// Every number of a shear curve by the summary's definitions; all zero for an empty
/// record.
pub fn measure(c: &[CurvePoint]) -> CurveMetrics {
    measure_with(c, &Windows::default())
}

/// Every number of a shear curve with the given windows.
pub fn measure_with(c: &[CurvePoint], w: &Windows) -> CurveMetrics {
    let mut m = CurveMetrics::default();
    let (Some(first), Some(last)) = (c.first(), c.last()) else {
        return m;
    };
    // A record shorter than the filter: every window would cover all of it and the "peak"
    // would be the record's mean, below its own residual on a rising curve (0.05 mm of a
    // draft planar joint read 0.45 MPa against a residual of 0.87); half the record then,
    // and the peak-at-end warning says the strength was not reached.
    let record = last.shear_mm - first.shear_mm;
    let peak_width = if record < w.peak_filter_mm {
        0.5 * record.max(0.0)
    } else {
        w.peak_filter_mm
    };
    let f = filtered(c, peak_width);
    let (k, &(peak, sigma_at_peak)) = f
        .iter()
        .enumerate()
        .fold(
            None,
            |best: Option<(usize, &(f64, f64))>, (k, v)| match best {
                Some((_, b)) if b.0 >= v.0 => best,
                _ => Some((k, v)),
            },
        )
        .expect("a non-empty record");
    m.peak_shear_stress_mpa = peak;
    m.peak_shear_stress_raw_mpa = c
        .iter()
        .map(|p| p.tau_mpa)
        .fold(f64::NEG_INFINITY, f64::max);
    m.peak_index = k;
    let up = c[k].shear_mm;
    m.shear_disp_at_peak_mm = up;
    m.peak_at_end = last.shear_mm - up < 0.5 * peak_width.max(1e-12);
    m.peak_dilation_deg = dilation_at_deg(c, up, w).unwrap_or(0.0);
    let travelled = up - first.shear_mm;
    if travelled > 0.0 {
        m.mean_dilation_to_peak_deg = angle_deg((c[k].normal_mm - first.normal_mm) / travelled);
    }
    let span = last.shear_mm - first.shear_mm;
    let interval = if span >= 2.0 * w.residual_interval_mm {
        w.residual_interval_mm
    } else {
        0.5 * span
    };
    let from = last.shear_mm - interval;
    m.residual_shear_stress_mpa = mean_over(c, from, last.shear_mm, |p| p.tau_mpa);
    let sigma_residual = mean_over(c, from, last.shear_mm, |p| p.sigma_mpa);
    if peak > 0.0
        && let Some(u50) = first_reaching(c, 0.5 * peak)
        && u50 > first.shear_mm
    {
        m.shear_stiffness_mpa_per_mm = 0.5 * peak / (u50 - first.shear_mm);
    }
    if sigma_at_peak > 0.0 {
        m.peak_friction_deg = angle_deg(peak / sigma_at_peak);
    }
    if sigma_residual > 0.0 {
        m.residual_friction_deg = angle_deg(m.residual_shear_stress_mpa / sigma_residual);
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve(n: usize, du: f64, f: impl Fn(f64) -> (f64, f64)) -> Vec<CurvePoint> {
        (0..n)
            .map(|k| {
                let u = k as f64 * du;
                let (tau, v) = f(u);
                CurvePoint {
                    shear_mm: u,
                    tau_mpa: tau,
                    normal_mm: v,
                    sigma_mpa: 1.0,
                }
            })
            .collect()
    }

    #[test]
    fn the_filter_removes_ripple_that_the_raw_maximum_keeps() {
        // A plateau of 1 MPa reached at 0.3 mm with a ±3% ripple of wavelength 0.1 mm: an
        // integral average over 0.3 mm (three whole wavelengths, whose ends fall on records)
        // leaves the plateau exactly, up to rounding.
        let c = curve(201, 0.01, |u| {
            let tau = (u / 0.3).min(1.0) + 0.03 * (2.0 * std::f64::consts::PI * u / 0.1).sin();
            (tau, 0.0)
        });
        let m = measure(&c);
        // Sampled every 0.01 mm, the sine's crest is caught at 0.4π past a zero.
        let raw = 1.0 + 0.03 * (0.4 * std::f64::consts::PI).sin();
        assert!((m.peak_shear_stress_raw_mpa - raw).abs() < 1e-12);
        assert!(
            (m.peak_shear_stress_mpa - 1.0).abs() < 1e-9,
            "{}",
            m.peak_shear_stress_mpa
        );
        assert!((m.residual_shear_stress_mpa - 1.0).abs() < 2e-3);
        assert!((m.peak_friction_deg - 45.0).abs() < 1e-6);
    }

    #[test]
    fn the_dilation_at_a_displacement_is_the_slope_of_the_window_centred_there() {
        // Flat to 1 mm, then up a 20° face: a 1 mm window centred at 2 mm lies on the face
        // (exact for a straight line); centred at 0.25 mm it slides to [0, 1] and is flat;
        // centred at 1 mm it straddles the corner, and the least-squares slope over
        // [0.5, 1.5] of f = t·max(x, 0), x = u − 1, is ∫x·f / ∫x² = t·(1/24)/(1/12) = t/2.
        let t = 20f64.to_radians().tan();
        let c = curve(401, 0.01, |u| (1.0, t * (u - 1.0).max(0.0)));
        let w = Windows::default();
        let at = |u: f64| dilation_at_deg(&c, u, &w).unwrap();
        assert!((at(2.0) - 20.0).abs() < 1e-9, "{}", at(2.0));
        assert!(at(0.25).abs() < 1e-9, "{}", at(0.25));
        // Sampled every 0.01 mm the sums are the integrals to O(h²): 1e-3 of the slope.
        let corner = (0.5 * t).atan().to_degrees();
        assert!(
            (at(1.0) - corner).abs() < 0.02,
            "{} against {corner}",
            at(1.0)
        );
        // Past the record's end the window slides back inside it.
        assert_eq!(at(10.0), at(4.0 - 0.5));
        assert_eq!(dilation_at_deg(&[], 1.0, &w), None);
    }

    #[test]
    fn dilation_and_stiffness_of_an_ideal_saw_tooth_curve() {
        // τ rises at 10 MPa/mm to 1 MPa at 0.1 mm, more slowly to 2 MPa at 1 mm, then
        // falls at 0.5 MPa/mm; the normal displacement climbs a 30° face from 0.2 mm on.
        // The filtered maximum of that corner lies where τ(u + 0.15) = τ(u − 0.15):
        // (u − 0.25)/0.9 + 0.5 u = 1.425, u = 1.7028/1.6111 = 1.0569 mm. The peak dilation is the face's slope (exact for a
        // straight line), the shear stiffness 10 MPa/mm (the curve is a line through the
        // origin up to half the peak).
        let slope = 30f64.to_radians().tan();
        let c = curve(301, 0.01, |u| {
            let tau = if u <= 0.1 {
                10.0 * u
            } else if u <= 1.0 {
                1.0 + (u - 0.1) / 0.9
            } else {
                2.0 - 0.5 * (u - 1.0)
            };
            (tau, slope * (u - 0.2).max(0.0))
        });
        let m = measure(&c);
        assert!(
            (m.shear_disp_at_peak_mm - 1.0569).abs() < 0.011,
            "{}",
            m.shear_disp_at_peak_mm
        );
        assert!(
            (m.peak_dilation_deg - 30.0).abs() < 1e-9,
            "{}",
            m.peak_dilation_deg
        );
        let up = m.shear_disp_at_peak_mm;
        let mean = (slope * (up - 0.2) / up).atan().to_degrees();
        assert!((m.mean_dilation_to_peak_deg - mean).abs() < 1e-9);
        assert!((m.shear_stiffness_mpa_per_mm - 10.0).abs() < 1e-9);
        assert!(!m.peak_at_end);
    }

    #[test]
    fn the_numbers_do_not_depend_on_where_the_test_stopped() {
        // One trajectory cut at 3 mm and at 5 mm (records every 0.02 mm): the peak, its
        // displacement and the peak dilation are the same numbers, bit for bit.
        let full = curve(251, 0.02, |u| {
            let tau = 1.5 * (1.0 - (-u / 0.4).exp()) - 0.2 * (u - 1.0).clamp(0.0, 1.0);
            (tau, 0.05 * (u * 3.0).sin() + 0.1 * u)
        });
        let short: Vec<CurvePoint> = full
            .iter()
            .copied()
            .filter(|p| p.shear_mm <= 3.0 + 1e-9)
            .collect();
        let (a, b) = (measure(&full), measure(&short));
        assert_eq!(a.peak_shear_stress_mpa, b.peak_shear_stress_mpa);
        assert_eq!(a.shear_disp_at_peak_mm, b.shear_disp_at_peak_mm);
        assert_eq!(a.peak_dilation_deg, b.peak_dilation_deg);
    }

    #[test]
    fn a_curve_still_rising_flags_its_peak_at_the_end() {
        let c = curve(101, 0.02, |u| (u, 0.0));
        assert!(measure(&c).peak_at_end);
        assert_eq!(measure(&[]), CurveMetrics::default());
    }

    #[test]
    fn a_record_shorter_than_the_peak_filter_keeps_its_peak_above_its_residual() {
        // 0.05 mm of a rising curve, a record every 0.005 mm: the filter is cut to half the
        // record, so the peak is read near the end, flagged, and not below the residual
        // (the mean of the second half), as the whole record's mean was.
        let c = curve(11, 0.005, |u| (20.0 * u, 0.0));
        let m = measure(&c);
        assert!(m.peak_at_end);
        assert!(
            m.peak_shear_stress_mpa >= m.residual_shear_stress_mpa,
            "{m:?}"
        );
        // The mean of τ = 20u over [0.0375, 0.05], the last half-window: 0.875 MPa.
        assert!((m.peak_shear_stress_mpa - 0.875).abs() < 1e-9, "{m:?}");
    }

    #[test]
    fn a_peak_near_the_start_is_measured_over_the_whole_dilation_window() {
        // The peak comes at 0.2 mm; the normal displacement contracts by 10 µm over the
        // first 0.1 mm and then climbs at 2°. A window cut at the start would fit half a
        // millimetre dominated by the contraction; the window slides instead to [0, 1] mm,
        // whose least-squares slope is set by the climb.
        let climb = 2f64.to_radians().tan();
        let c = curve(151, 0.01, |u| {
            let tau = if u <= 0.2 {
                5.0 * u
            } else {
                1.0 - 0.1 * (u - 0.2)
            };
            let v = if u <= 0.1 {
                -0.1 * u
            } else {
                -0.01 + climb * (u - 0.1)
            };
            (tau, v)
        });
        let m = measure(&c);
        let from_zero = dilation_slope(&c, 0.0, 1.0).unwrap().atan().to_degrees();
        assert_eq!(m.peak_dilation_deg, from_zero);
        assert!(
            (m.peak_dilation_deg - 2.0).abs() < 1.0,
            "{}",
            m.peak_dilation_deg
        );
    }
}
