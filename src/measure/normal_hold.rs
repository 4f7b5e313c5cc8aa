//! How closely the measured normal stress followed the servo's target while a direct shear
//! test sheared: under constant normal load the target is the set σn, under constant normal
//! stiffness σn0 + K·(normal displacement) at each record. A CNL test's strength is read
//! against the set σn, so a reader needs to know how far the platen let it wander
//! (docs/measurements.md, "The normal stress's hold").

use serde::{Deserialize, Serialize};

use super::shear_curve::{CurvePoint, PEAK_FILTER_MM, filtered};

/// Deviations of σn from its target over the shear records, in percent of the target.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct NormalStressHold {
    /// Root mean square of the deviation of each record (a sample of one step).
    pub rms_percent: f64,
    /// The largest deviation of a record, either way.
    pub max_percent: f64,
    /// Share of the records (0–1) within 1% of the target.
    pub within_one_percent: f64,
    /// The largest deviation of σn averaged over the peak's filter window (0.3 mm of
    /// shear, as the peak friction angle averages it) from the target averaged alike.
    pub filtered_max_percent: f64,
}

/// The hold over records of (shear displacement mm, measured σn, target σn), σn in any
/// one unit, in shear order. `None` without records or where a target is not positive
/// (the deviation has no scale there).
pub fn hold(records: &[(f64, f64, f64)]) -> Option<NormalStressHold> {
    if records.is_empty() || records.iter().any(|r| r.2.is_nan() || r.2 <= 0.0) {
        return None;
    }
    let dev = |measured: f64, target: f64| (measured - target) / target;
    let (mut sum2, mut max, mut within) = (0.0, 0.0f64, 0usize);
    for &(_, measured, target) in records {
        let d = dev(measured, target);
        sum2 += d * d;
        max = max.max(d.abs());
        within += usize::from(d.abs() <= 0.01);
    }
    // The curve filter averages its τ and σn columns: here the measured and target σn.
    let as_curve: Vec<CurvePoint> = records
        .iter()
        .map(|&(shear_mm, measured, target)| CurvePoint {
            shear_mm,
            tau_mpa: measured,
            normal_mm: 0.0,
            sigma_mpa: target,
        })
        .collect();
    let filtered_max = filtered(&as_curve, PEAK_FILTER_MM)
        .into_iter()
        .map(|(measured, target)| dev(measured, target).abs())
        .fold(0.0, f64::max);
    let n = records.len() as f64;
    Some(NormalStressHold {
        rms_percent: 100.0 * (sum2 / n).sqrt(),
        max_percent: 100.0 * max,
        within_one_percent: within as f64 / n,
        filtered_max_percent: 100.0 * filtered_max,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deviations_are_percent_of_the_target_record_by_record() {
        // Against a target of 2: 2.01 is +0.5% (within), 1.9 is −5%, 2 is 0.
        let r = [
            (0.0, 2.01, 2.0),
            (0.1, 1.9, 2.0),
            (0.2, 2.0, 2.0),
            (0.3, 2.0, 2.0),
        ];
        let h = hold(&r).unwrap();
        assert!((h.max_percent - 5.0).abs() < 1e-9);
        // √((0.5² + 5² + 0 + 0)/4).
        assert!((h.rms_percent - (25.25f64 / 4.0).sqrt()).abs() < 1e-9);
        assert_eq!(h.within_one_percent, 0.75);
        // Averaged over 0.3 mm the excursions shrink: never past the largest record's.
        assert!(h.filtered_max_percent > 0.0 && h.filtered_max_percent < h.max_percent);
        // A target that moves (CNS) is followed record by record: no deviation at all.
        let cns = hold(&[(0.0, 1.0, 1.0), (0.1, 1.2, 1.2), (0.2, 1.5, 1.5)]).unwrap();
        assert_eq!((cns.rms_percent, cns.max_percent), (0.0, 0.0));
        assert_eq!(
            (cns.within_one_percent, cns.filtered_max_percent),
            (1.0, 0.0)
        );
    }

    #[test]
    fn a_ripple_averages_out_over_whole_wavelengths() {
        // ±4% with a 0.1 mm period, recorded every 0.01 mm: the 0.3 mm window spans three
        // wavelengths, so the averaged σn is the target, to rounding, away from the ends
        // (where the window is cut and a part-wavelength remains).
        let r: Vec<_> = (0..=200)
            .map(|k| {
                let u = 0.01 * k as f64;
                (
                    u,
                    1.0 + 0.04 * (2.0 * std::f64::consts::PI * u / 0.1).sin(),
                    1.0,
                )
            })
            .collect();
        let h = hold(&r).unwrap();
        // Ten records a wavelength: the largest sampled is 4% × sin 72°.
        let top = 4.0 * (0.4 * std::f64::consts::PI).sin();
        assert!((h.max_percent - top).abs() < 1e-9, "{h:?}");
        // The cut windows at the ends hold less than a wavelength's excess: under 4%/π.
        assert!(h.filtered_max_percent < 4.0 / std::f64::consts::PI, "{h:?}");
        let inner = filtered(
            &r.iter()
                .map(|&(shear_mm, m, t)| CurvePoint {
                    shear_mm,
                    tau_mpa: m,
                    normal_mm: 0.0,
                    sigma_mpa: t,
                })
                .collect::<Vec<_>>(),
            PEAK_FILTER_MM,
        );
        assert!(inner[15..186].iter().all(|(m, _)| (m - 1.0).abs() < 1e-9));
    }

    #[test]
    fn no_records_or_no_scale_give_no_hold() {
        assert_eq!(hold(&[]), None);
        assert_eq!(hold(&[(0.0, 1.0, 0.0)]), None);
        assert_eq!(hold(&[(0.0, 1.0, 1.0), (0.1, 1.0, f64::NAN)]), None);
    }
}
