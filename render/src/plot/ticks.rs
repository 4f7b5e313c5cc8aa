//! "Nice" axis ranges and ticks: steps of 1, 2, 2.5 or 5 × 10^k, ranges extended to whole
//! steps so both ends are labelled, as in a typeset figure.

/// Multipliers of a power of ten accepted as tick steps.
const NICE: [f64; 4] = [1.0, 2.0, 2.5, 5.0];

/// The smallest nice step not smaller than `raw` (positive, finite).
pub(crate) fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(raw.log10().floor());
    for m in NICE.iter().chain(&[10.0]) {
        let step = m * p;
        if step >= raw * (1.0 - 1e-9) {
            return step;
        }
    }
    10.0 * p
}

/// The next nice step strictly above `step`.
pub(crate) fn next_step(step: f64) -> f64 {
    nice_step(step * 1.000_001)
}

/// Ticks at multiples of `step` inside [lo, hi] (with a little tolerance for rounding).
pub(crate) fn ticks_in(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && step.is_finite() && step > 0.0) || hi < lo {
        return Vec::new();
    }
    // More than a thousand ticks, or tick indices beyond f64's exact integers, mean a range
    // no axis can label; give none rather than nonsense.
    let span = (hi - lo) / step;
    if span.is_nan() || span > 1000.0 || (lo / step).abs() > 1e15 || (hi / step).abs() > 1e15 {
        return Vec::new();
    }
    let eps = 1e-9 * step;
    let first = ((lo - eps) / step).ceil() as i64;
    let last = ((hi + eps) / step).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            // Exact zero rather than 1e-17, so its label is "0".
            if v.abs() < eps { 0.0 } else { v }
        })
        .collect()
}

/// Digits after the decimal point needed to print multiples of `step` exactly.
pub(crate) fn decimals_for(step: f64) -> usize {
    for d in 0..=8 {
        let scaled = step * 10f64.powi(d);
        if (scaled - scaled.round()).abs() < 1e-6 * scaled.max(1.0) {
            return d as usize;
        }
    }
    8
}

/// The largest nice step strictly below `step`.
pub(crate) fn prev_step(step: f64) -> f64 {
    let p = 10f64.powf(step.log10().floor());
    let below = [5.0, 2.5, 2.0, 1.0]
        .iter()
        .map(|m| m * p)
        .find(|&s| s < step * (1.0 - 1e-9));
    below.unwrap_or(0.5 * p)
}

/// A data extent widened into a plot range: `pad` (fraction of the span) on both sides but
/// never across zero (stress from the origin keeps its origin), then out to whole steps so
/// both ends carry a label. Of the nice steps around span/`target`, the one is taken that
/// best balances wasted space against distance from `target` intervals; if even that wastes
/// more than 15% of the plot, the padded range is kept as is, with ticks inside it.
pub(crate) fn auto_range(data: Option<(f64, f64)>, pad: f64, target: usize) -> (f64, f64, f64) {
    let (mut min, mut max) = data.unwrap_or((0.0, 1.0));
    if max - min <= f64::EPSILON * max.abs().max(min.abs()).max(1e-300) {
        let d = if min == 0.0 { 1.0 } else { 0.1 * min.abs() };
        (min, max) = (min - d, max + d);
        if data.is_some_and(|(a, _)| a >= 0.0) && min < 0.0 {
            (min, max) = (0.0, max.max(2.0 * d));
        }
    }
    let span = max - min;
    let mut lo = min - pad * span;
    let mut hi = max + pad * span;
    if min >= 0.0 && lo < 0.0 {
        lo = 0.0;
    }
    if max <= 0.0 && hi > 0.0 {
        hi = 0.0;
    }
    let target = target.max(1) as f64;
    let raw = nice_step((hi - lo) / target);
    let score = |step: f64| {
        let (a, b, _) = snap(lo, hi, step);
        let waste = (b - a) / (hi - lo) - 1.0;
        let n = (b - a) / step;
        (waste, waste + 0.5 * (n - target).abs() / target)
    };
    let best = [prev_step(raw), raw, next_step(raw)]
        .into_iter()
        .min_by(|&a, &b| score(a).1.total_cmp(&score(b).1))
        .unwrap_or(raw);
    if score(best).0 > 0.15 {
        return (lo, hi, best);
    }
    snap(lo, hi, best)
}

/// Extends [lo, hi] outward to multiples of `step`.
pub(crate) fn snap(lo: f64, hi: f64, step: f64) -> (f64, f64, f64) {
    let eps = 1e-9 * step;
    let lo = ((lo + eps) / step).floor() * step;
    let hi = ((hi - eps) / step).ceil() * step;
    (lo, if hi > lo { hi } else { lo + step }, step)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_nice() {
        assert_eq!(nice_step(0.9), 1.0);
        assert_eq!(nice_step(1.1), 2.0);
        assert_eq!(nice_step(2.2), 2.5);
        assert_eq!(nice_step(3.0), 5.0);
        assert_eq!(nice_step(6.0), 10.0);
        assert!((nice_step(0.00031) - 0.0005).abs() < 1e-15);
        assert_eq!(next_step(2.0), 2.5);
        assert_eq!(prev_step(2.0), 1.0);
        assert_eq!(prev_step(1.0), 0.5);
        assert_eq!(nice_step(f64::NAN), 1.0);
    }

    #[test]
    fn ticks_cover_the_range_and_zero_is_exact() {
        assert_eq!(ticks_in(-0.3, 0.31, 0.1).len(), 7);
        let t = ticks_in(-0.2, 0.2, 0.1);
        assert_eq!(t[2], 0.0);
        assert!(ticks_in(0.0, f64::INFINITY, 1.0).is_empty());
        assert!(ticks_in(-1e308, 1e308, 1.0).is_empty());
        assert!(ticks_in(1e300, 1e300 + 1e284, 1e283).is_empty());
        assert_eq!(ticks_in(1e300, 1e300 + 1e290, 1e289).len(), 11);
    }

    #[test]
    fn decimals_follow_the_step() {
        assert_eq!(decimals_for(1.0), 0);
        assert_eq!(decimals_for(0.5), 1);
        assert_eq!(decimals_for(0.25), 2);
        assert_eq!(decimals_for(2.5), 1);
        assert_eq!(decimals_for(200.0), 0);
    }

    #[test]
    fn auto_range_keeps_the_origin_and_ends_on_ticks() {
        // Shear stress 0..2.37 MPa: starts at 0, ends on a tick above the peak.
        let (lo, hi, step) = auto_range(Some((0.0, 2.37)), 0.03, 5);
        assert_eq!(lo, 0.0);
        assert!((2.37 * 1.03..=3.0).contains(&hi), "{hi}");
        assert!((hi / step - (hi / step).round()).abs() < 1e-9);
        // Normal displacement -0.05..0.4 mm crosses zero: padded both sides.
        let (lo, hi, _) = auto_range(Some((-0.05, 0.4)), 0.03, 5);
        assert!(lo < -0.05 && hi > 0.4);
        // 0..6.24 with about 7 intervals: step 1 up to 7, not step 2 up to 8.
        assert_eq!(auto_range(Some((0.0, 6.0)), 0.04, 7), (0.0, 7.0, 1.0));
        // Constant data still gives a usable range.
        let (lo, hi, _) = auto_range(Some((3.0, 3.0)), 0.03, 5);
        assert!(lo < 3.0 && hi > 3.0);
        let (lo, hi, _) = auto_range(None, 0.03, 5);
        assert!(lo <= 0.0 && hi >= 1.0);
    }
}
