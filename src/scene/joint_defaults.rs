//! The smooth joint's default micro-properties, by particle size. A smooth joint's system
//! stiffness is k̄n·A summed over the joint contacts that touch, and how much of the joint
//! touches depends on the particles: the same k̄n = 79.157 MPa/mm gives a planar genesis
//! joint Kn = 29.4 MPa/mm with 0.8–1.2 mm disks and 44.5 MPa/mm with the study's
//! 0.28–0.42 mm (docs/model.md, "Smooth joint defaults by particle size"). So the values
//! are calibrated at each size a quality runs (`shearbox calibrate-joint --quality Q`),
//! against Table 3 of the study, and a scene that leaves them out takes the calibration
//! nearest its joint's particle size. A scene that sets them keeps them at every size.

/// One calibration of the smooth joint against Table 3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointCalibration {
    /// The smallest particle diameter at the joint the calibration ran with (mm).
    pub dmin_mm: f64,
    pub normal_stiffness_mpa_per_mm: f64,
    pub shear_stiffness_mpa_per_mm: f64,
    pub friction: f64,
    /// Where its record is kept.
    pub source: &'static str,
}

impl JointCalibration {
    /// k̄n, k̄s (MPa/mm) and μj, as a scene's `joint.sj_*` take them.
    pub fn values(&self) -> (f64, f64, f64) {
        (
            self.normal_stiffness_mpa_per_mm,
            self.shear_stiffness_mpa_per_mm,
            self.friction,
        )
    }
}

/// Every calibration, coarsest first.
pub const CALIBRATIONS: &[JointCalibration] = &[
    // Converged in four iterations at Kn 29.42, Ks 6.57 MPa/mm, φ 37.68° (targets 28.77,
    // 6.42, 37.62); the study's own micro-values (200, 50, 0.78) are its first iteration.
    JointCalibration {
        dmin_mm: 0.8,
        normal_stiffness_mpa_per_mm: 79.157,
        shear_stiffness_mpa_per_mm: 40.6277,
        friction: 0.8063,
        source: "assets/calibration/smooth-joint-draft-declared-stiffness.toml",
    },
    // The study's particle size (standard): converged in 5 iterations at Kn 28.87,
    // Ks 6.617 MPa/mm, φ 37.27° (docs/studies/long-runs.md).
    JointCalibration {
        dmin_mm: 0.28,
        normal_stiffness_mpa_per_mm: 29.309,
        shear_stiffness_mpa_per_mm: 18.8056,
        friction: 0.8766,
        source: "docs/studies/revision-1/calibration-standard/smooth-joint-standard.toml",
    },
];

/// The calibration whose particle size is nearest `dmin_mm` (by ratio: 0.4 mm is nearer
/// 0.28 than 0.8).
pub fn nearest(dmin_mm: f64) -> &'static JointCalibration {
    let distance = |c: &JointCalibration| (c.dmin_mm / dmin_mm).ln().abs();
    CALIBRATIONS
        .iter()
        .min_by(|a, b| distance(a).total_cmp(&distance(b)))
        .expect("at least one calibration")
}

/// How far a calibration's particle size may be from a run's before the run says so: a
/// factor of 1.5 either way (draft's 0.8 mm serves 0.53–1.2 mm).
pub const NEAR_RATIO: f64 = 1.5;

/// A warning for a run whose smooth joint has the values of a calibration made at a
/// particle size more than `NEAR_RATIO` away from its own: its defaults where no
/// calibration is near, or a calibration's values copied to another size. Values of the
/// scene's own are its author's business.
pub fn warning(dmin_mm: f64, values: (f64, f64, f64)) -> Option<String> {
    let c = CALIBRATIONS.iter().find(|c| c.values() == values)?;
    let ratio = (c.dmin_mm / dmin_mm).max(dmin_mm / c.dmin_mm);
    (ratio > NEAR_RATIO).then(|| {
        format!(
            "the smooth joint has the micro-properties calibrated with Dmin {} mm particles and this joint's are {dmin_mm} mm (×{ratio:.2}): its Kn, Ks and φ may be off Table 3; set joint.sj_* from `shearbox calibrate-joint` at this size",
            c.dmin_mm
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_calibration_is_chosen_by_ratio_and_far_ones_are_flagged() {
        let coarse = CALIBRATIONS.first().unwrap();
        assert_eq!(nearest(coarse.dmin_mm), coarse);
        assert_eq!(nearest(100.0), coarse);
        assert_eq!(nearest(1e-3), CALIBRATIONS.last().unwrap());
        let values = JointCalibration::values;
        assert!(warning(coarse.dmin_mm, values(coarse)).is_none());
        assert!(warning(coarse.dmin_mm * 1.49, values(coarse)).is_none());
        assert!(warning(coarse.dmin_mm / 1.51, values(coarse)).is_some());
        // A scene's own values are not a calibration's: no warning at any size.
        let own = (100.0, 30.0, 0.7);
        assert!(warning(coarse.dmin_mm / 10.0, own).is_none());
        for w in CALIBRATIONS.windows(2) {
            assert!(w[0].dmin_mm > w[1].dmin_mm, "coarsest first");
            // Between two calibrations the nearer by ratio is taken.
            let mid = (w[0].dmin_mm * w[1].dmin_mm).sqrt();
            assert_eq!(nearest(mid * 1.01), &w[0]);
            assert_eq!(nearest(mid * 0.99), &w[1]);
        }
    }
}
