//! The allowed range of every number a direct shear test takes, in one place: the scene
//! schema checks a scene file against these, the lab checks a spec built in code (a study,
//! a calibration, a checkpoint) against the same ones, and the workbench's form shows them.
//!
//! Where a bound is not a physical impossibility it is the edge of what this engine can
//! finish: e.g. a record every 0.1 µm of shear or a shear of 1 mm/s would take days.

use std::fmt;

/// One numeric field a user sets (a scene's or a lab's): where it sits, what a person calls
/// it, and its range before any bound that depends on the specimen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NumberField {
    /// Its key: `test.normal_stress_mpa` in a scene file, `width_mm` in a lab spec.
    pub path: &'static str,
    /// What a person calls it: `normal stress`.
    pub label: &'static str,
    pub range: Range,
}

/// A field of a table of fields (`scene::schema::NUMBERS`, `labs::fields::NUMBERS`).
pub const fn number(path: &'static str, label: &'static str, range: Range) -> NumberField {
    NumberField { path, label, range }
}

/// An interval of allowed values with its unit; either end open or closed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub lo: f64,
    pub hi: f64,
    pub lo_open: bool,
    pub hi_open: bool,
    pub unit: &'static str,
}

impl Range {
    pub const fn closed(lo: f64, hi: f64, unit: &'static str) -> Range {
        Range {
            lo,
            hi,
            lo_open: false,
            hi_open: false,
            unit,
        }
    }

    /// (lo, hi]: the usual range of a strictly positive quantity.
    pub const fn above(lo: f64, hi: f64, unit: &'static str) -> Range {
        Range {
            lo,
            hi,
            lo_open: true,
            hi_open: false,
            unit,
        }
    }

    /// [lo, hi).
    pub const fn below(lo: f64, hi: f64, unit: &'static str) -> Range {
        Range {
            lo,
            hi,
            lo_open: false,
            hi_open: true,
            unit,
        }
    }

    /// The same range with another upper end (a bound that depends on the specimen).
    pub const fn up_to(self, hi: f64) -> Range {
        Range { hi, ..self }
    }

    pub fn contains(&self, v: f64) -> bool {
        v.is_finite()
            && (if self.lo_open {
                v > self.lo
            } else {
                v >= self.lo
            })
            && (if self.hi_open {
                v < self.hi
            } else {
                v <= self.hi
            })
    }

    /// `Ok(v)` inside the range, else "must lie in (0, 200] MPa".
    pub fn check(&self, v: f64) -> Result<f64, String> {
        if self.contains(v) {
            Ok(v)
        } else {
            Err(format!("must lie in {self}"))
        }
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}{}, {}{}",
            if self.lo_open { '(' } else { '[' },
            show(self.lo),
            show(self.hi),
            if self.hi_open || self.hi.is_infinite() {
                ')'
            } else {
                ']'
            }
        )?;
        if !self.unit.is_empty() {
            write!(f, " {}", self.unit)?;
        }
        Ok(())
    }
}

/// A number as a message shows it: six significant digits, and powers of ten where
/// plain digits would run long (1e308 is "1e308", not 309 digits; 2.8e-4 not
/// "0.00028000000000000003").
pub fn show(v: f64) -> String {
    if !v.is_finite() || v == 0.0 {
        return if v.is_infinite() && v > 0.0 {
            "∞".into()
        } else {
            format!("{v}")
        };
    }
    let rounded: f64 = format!("{v:.5e}").parse().unwrap_or(v);
    if (1e-4..1e7).contains(&rounded.abs()) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}

/// A value already turned into text by a caller: a long number is shown as `show` would.
pub fn tidy(value: String) -> String {
    match value.parse::<f64>() {
        Ok(v) if value.len() > 10 => show(v),
        _ => value,
    }
}

pub const NORMAL_STRESS_MPA: Range = Range::above(0.0, 200.0, "MPa");
/// Far beyond either end of what a rock joint test means (the summary flags a test above
/// about 1 m/s as not quasi-static), kept wide so stability can be tested at the extremes:
/// at 1 µm/s a micrometre of shear already takes a second of model time.
pub const SHEAR_VELOCITY_M_S: Range = Range::closed(1e-6, 100.0, "m/s");
/// The upper end is half the specimen's length (`up_to`); below a micrometre of shear no
/// record would show anything but the rig's start.
pub const MAX_SHEAR_MM: Range = Range::closed(1e-3, f64::INFINITY, "mm");
/// 0.1 µm is finer than any particle's motion in a step at any quality; the upper end is
/// the test's shear (`up_to`).
pub const RECORD_EVERY_MM: Range = Range::closed(1e-4, f64::INFINITY, "mm");
/// The upper end is a quarter of the specimen's height (`up_to`), open.
pub const BOX_GAP_MM: Range = Range::below(0.0, f64::INFINITY, "mm");
pub const DAMPING: Range = Range::below(0.0, 1.0, "");
/// 0 measures the rising block's vertical damping from rest (PFC's way); a millimetre of
/// shear is longer than any asperity's rise at draft size, beyond which the average no
/// longer follows the dilation at all.
pub const DAMPING_FRAME_AVERAGE_MM: Range = Range::closed(0.0, 1.0, "mm");
pub const CNS_STIFFNESS_MPA_PER_MM: Range = Range::above(0.0, 1e4, "MPa/mm");
pub const CONSOLIDATION_MAX_STEPS: Range = Range::closed(1.0, 1e9, "steps");
/// Below 0.1% the servo's own ripple under a settled load (about 0.3% SD at standard
/// size, docs/cost.md) would keep it from ever ending; above 20% the shear would start
/// under a load that is not the test's.
pub const CONSOLIDATION_TOLERANCE: Range = Range::closed(1e-3, 0.2, "");
/// The platen servo's integral time in steps; 0 is a proportional servo (PFC's).
pub const SERVO_INTEGRAL_STEPS: Range = Range::closed(0.0, 1e6, "steps");
/// 1 is the true density; beyond 10 000 the step is 100 times the critical one's scale
/// and no quasi-static test is left to protect.
pub const DENSITY_SCALE: Range = Range::closed(1.0, 1e4, "");
/// The critical step of any disk this engine accepts (Dmin ≥ 0.05 mm) is above 1e-10 s.
pub const TIMESTEP_S: Range = Range::below(1e-10, 1e-3, "s");
pub const TIMESTEP_SAFETY: Range = Range::below(0.01, 1.0, "");

/// 1 is a uniform specimen; beyond 4 the far field's disks are too few across a block of
/// the study's size to carry its stress as a continuum does.
pub const FAR_FIELD_SCALE: Range = Range::closed(1.0, 4.0, "");
/// Open at 0 (the joint's own disks are fine); the upper end is half the specimen's
/// height (`up_to`).
pub const FINE_BAND_MM: Range = Range::above(0.0, f64::INFINITY, "mm");
pub const GRADING_MM: Range = Range::closed(0.0, f64::INFINITY, "mm");
pub const SPECIMEN_LENGTH_MM: Range = Range::closed(5.0, 2000.0, "mm");
pub const SPECIMEN_HEIGHT_MM: Range = Range::closed(2.0, 2000.0, "mm");
pub const DMIN_MM: Range = Range::closed(0.05, 20.0, "mm");
pub const DMAX_MM: Range = Range::closed(0.05, 60.0, "mm");
/// The Potyondy–Cundall packing needs a polydisperse assembly that is not too wide.
pub const DMAX_OVER_DMIN: Range = Range::closed(1.0, 3.0, "");
pub const POROSITY: Range = Range {
    lo: 0.05,
    hi: 0.5,
    lo_open: true,
    hi_open: true,
    unit: "",
};
pub const ISOTROPIC_STRESS_MPA: Range = Range::above(0.0, 100.0, "MPa");

/// Bond removal's unbonded band; the upper end is a quarter of the height, open.
pub const BAND_WIDTH_MM: Range = Range::below(0.0, f64::INFINITY, "mm");
pub const FRICTION: Range = Range::closed(0.0, 10.0, "");
pub const SJ_STIFFNESS_MPA_PER_MM: Range = Range::above(0.0, 1e5, "MPa/mm");
/// The upper end is a quarter of the length (`up_to`).
pub const SJ_ORIENTATION_MM: Range = Range::closed(0.0, f64::INFINITY, "mm");

pub const FRAME_EVERY_MM: Range = Range::closed(0.0, f64::INFINITY, "mm");
pub const CHECKPOINT_EVERY_MM: Range = Range::closed(0.0, f64::INFINITY, "mm");
pub const FRAME_PX: Range = Range::closed(64.0, 16384.0, "pixels");

// The laboratory tests and calibrations (`shearbox lab`, `calibrate`, `calibrate-joint`).

/// A sample's width or height; the particle count (≤ 5 million) bounds it further.
pub const SAMPLE_SIDE_MM: Range = Range::closed(2.0, 2000.0, "mm");
/// Open at 0: a biaxial test without confinement is the uniaxial one.
pub const CONFINING_STRESS_MPA: Range = Range::above(0.0, 200.0, "MPa");
/// Calibration targets: far beyond any rock at the upper ends.
pub const UCS_MPA: Range = Range::above(0.0, 1000.0, "MPa");
pub const YOUNGS_MODULUS_GPA: Range = Range::above(0.0, 1000.0, "GPa");
/// An isotropic solid's Poisson's ratio lies below 0.5; a bonded disk packing cannot
/// reach zero or a negative one.
pub const POISSON_RATIO: Range = Range {
    lo: 0.0,
    hi: 0.5,
    lo_open: true,
    hi_open: true,
    unit: "",
};
pub const FRICTION_ANGLE_DEG: Range = Range {
    lo: 0.0,
    hi: 90.0,
    lo_open: true,
    hi_open: true,
    unit: "°",
};
/// The platen of a normal deformability test: as the shear velocity's.
pub const PLATEN_VELOCITY_M_S: Range = SHEAR_VELOCITY_M_S;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_open_and_closed_as_written() {
        assert!(!NORMAL_STRESS_MPA.contains(0.0));
        assert!(NORMAL_STRESS_MPA.contains(200.0));
        assert!(!NORMAL_STRESS_MPA.contains(f64::NAN));
        assert!(!NORMAL_STRESS_MPA.contains(f64::INFINITY));
        assert!(DAMPING.contains(0.0) && !DAMPING.contains(1.0));
        assert_eq!(NORMAL_STRESS_MPA.to_string(), "(0, 200] MPa");
        assert_eq!(DAMPING.to_string(), "[0, 1)");
        assert_eq!(
            NORMAL_STRESS_MPA.up_to(50.0).check(60.0).unwrap_err(),
            "must lie in (0, 50] MPa"
        );
        assert_eq!(TIMESTEP_S.to_string(), "[1e-10, 0.001) s");
        assert_eq!(MAX_SHEAR_MM.to_string(), "[0.001, ∞) mm");
    }

    #[test]
    fn numbers_in_messages_stay_short() {
        assert_eq!(show(1e308), "1e308");
        assert_eq!(show(0.00028000000000000003), "0.00028");
        assert_eq!(show(1e-300), "1e-300");
        assert_eq!(show(27.4), "27.4");
        assert_eq!(show(-5.0), "-5");
        assert_eq!(show(f64::NAN), "NaN");
        assert_eq!(tidy("0.000000000000001".into()), "1e-15");
        assert_eq!(tidy("dmin_m".into()), "dmin_m");
    }
}
