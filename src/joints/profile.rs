//! A joint profile: a polyline y(x) in millimetres, and the geometry the engine asks of it.
//!
//! Outside [x_first, x_last] the profile is taken as continuing horizontally at its end
//! heights, so `height_at`, `slope_at` and `unit_normal_at` describe one consistent curve
//! everywhere (a disk just beyond the box edge sees a flat joint, not an extrapolated tooth).

use serde::{Deserialize, Serialize};

use super::error::ProfileError;

/// Upper bound on the number of points `resample` will create (guards memory on absurd
/// input such as a 10^300 mm long profile).
pub const MAX_RESAMPLED_POINTS: usize = 10_000_000;

/// Tolerance of the span check: a profile digitised to 99.9999999 mm still spans 100 mm.
pub const SPAN_TOLERANCE_MM: f64 = 1e-6;

/// A profile coordinate beyond ±100 m is a unit mix-up, not a joint; the bound also keeps
/// slopes and their squares (Z2) finite.
pub const COORDINATE_MAX_MM: f64 = 1e5;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    pub name: String,
    /// Where the points come from (a paper, a file, a generator and its parameters).
    pub source: String,
    /// Nominal spacing of the points.
    pub sampling_mm: f64,
    /// (x_mm, y_mm), x strictly increasing.
    pub points: Vec<(f64, f64)>,
}

/// Which height becomes y = 0 in [`Profile::normalised`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Datum {
    /// The mean height (line integral of y over the length, divided by the length) is 0.
    MeanZero,
    /// The lowest point is at y = 0.
    MinZero,
}

impl Profile {
    /// A checked profile from points; `sampling_mm` is set to the mean spacing.
    pub fn from_points(
        name: &str,
        source: &str,
        points: Vec<(f64, f64)>,
    ) -> Result<Profile, ProfileError> {
        let n = points.len();
        let sampling_mm = if n >= 2 {
            (points[n - 1].0 - points[0].0) / (n - 1) as f64
        } else {
            1.0
        };
        let p = Profile {
            name: name.to_string(),
            source: source.to_string(),
            sampling_mm,
            points,
        };
        p.validate()?;
        Ok(p)
    }

    fn label(&self) -> String {
        format!("<profile {}>", self.name)
    }

    /// At least two points, all finite, x strictly increasing, a finite length and a
    /// positive finite sampling. The file loader checks the same with line numbers.
    pub fn validate(&self) -> Result<(), ProfileError> {
        let file = self.label();
        if self.points.len() < 2 {
            return Err(ProfileError::TooFewPoints {
                file,
                count: self.points.len(),
            });
        }
        for (i, &(x, y)) in self.points.iter().enumerate() {
            for (field, v) in [("x_mm", x), ("y_mm", y)] {
                if !(v.is_finite() && v.abs() <= COORDINATE_MAX_MM) {
                    return Err(ProfileError::OutOfRange {
                        file,
                        line: i + 1,
                        field: field.to_string(),
                        value: crate::labs::limits::tidy(v.to_string()),
                    });
                }
            }
            if i > 0 && x <= self.points[i - 1].0 {
                return Err(ProfileError::NotIncreasing {
                    file,
                    line: i + 1,
                    value: x,
                    previous: self.points[i - 1].0,
                    previous_line: i,
                });
            }
        }
        if !self.length_mm().is_finite() {
            return Err(ProfileError::bad_parameter(
                &file,
                "length_mm",
                self.length_mm(),
                "a finite length",
            ));
        }
        if !(self.sampling_mm.is_finite() && self.sampling_mm > 0.0) {
            return Err(ProfileError::bad_parameter(
                &file,
                "sampling_mm",
                self.sampling_mm,
                "a finite number > 0",
            ));
        }
        Ok(())
    }

    /// The specimen check: once shifted so that x starts at 0, the profile covers
    /// [0, length_mm] (it may be longer).
    pub fn validate_span(&self, length_mm: f64) -> Result<(), ProfileError> {
        self.validate_span_in(&self.label(), length_mm)
    }

    pub(crate) fn validate_span_in(&self, file: &str, length_mm: f64) -> Result<(), ProfileError> {
        if !(length_mm.is_finite() && length_mm > 0.0) {
            return Err(ProfileError::bad_parameter(
                file,
                "specimen length_mm",
                length_mm,
                "a finite number > 0",
            ));
        }
        let reaches_mm = self.length_mm();
        if reaches_mm.is_nan() || reaches_mm + SPAN_TOLERANCE_MM < length_mm {
            let reaches_mm = if reaches_mm.is_nan() { 0.0 } else { reaches_mm };
            return Err(ProfileError::TooShort {
                file: file.to_string(),
                length_mm,
                reaches_mm,
                short_mm: length_mm - reaches_mm,
            });
        }
        Ok(())
    }

    pub fn x_first_mm(&self) -> f64 {
        self.points.first().map_or(f64::NAN, |p| p.0)
    }

    pub fn x_last_mm(&self) -> f64 {
        self.points.last().map_or(f64::NAN, |p| p.0)
    }

    /// Horizontal extent x_last − x_first (the specimen length it can cover).
    pub fn length_mm(&self) -> f64 {
        match self.points.len() {
            0 => 0.0,
            _ => self.x_last_mm() - self.x_first_mm(),
        }
    }

    /// Length along the polyline, Σ √(Δx² + Δy²): the true trace length of the joint.
    pub fn trace_length_mm(&self) -> f64 {
        self.points
            .windows(2)
            .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
            .sum()
    }

    /// Index i of the segment [points[i], points[i+1]] that holds x (a vertex belongs to
    /// the segment on its right, the last point to the last segment); `None` outside the
    /// profile, for NaN, or with fewer than two points.
    pub fn segment_at(&self, x_mm: f64) -> Option<usize> {
        let n = self.points.len();
        if n < 2 || !(x_mm >= self.points[0].0 && x_mm <= self.points[n - 1].0) {
            return None;
        }
        Some(crate::polyline::segment_index(&self.points, x_mm))
    }

    /// Height y(x) by linear interpolation; the end heights beyond the ends; NaN for NaN
    /// or for a profile without points (`crate::polyline`, shared with the smooth joints).
    pub fn height_at(&self, x_mm: f64) -> f64 {
        crate::polyline::height_at(&self.points, x_mm)
    }

    /// dy/dx of the local segment; 0 beyond the ends (the horizontal continuation).
    pub fn slope_at(&self, x_mm: f64) -> f64 {
        match self.segment_at(x_mm) {
            Some(i) => {
                let (x0, y0) = self.points[i];
                let (x1, y1) = self.points[i + 1];
                (y1 - y0) / (x1 - x0)
            }
            None if x_mm.is_nan() => f64::NAN,
            None => 0.0,
        }
    }

    /// Inclination of the local segment in degrees, positive when y rises with x.
    pub fn segment_angle_deg_at(&self, x_mm: f64) -> f64 {
        self.slope_at(x_mm).atan().to_degrees()
    }

    /// Upward unit normal (n_x, n_y) = (−s, 1)/√(1 + s²) of the local segment, s its slope.
    /// In the smooth-joint convention n̂_j = (sin θ_p, cos θ_p) (docs/model.md, "Smooth
    /// joint") this is the dip θ_p = −atan(s).
    pub fn unit_normal_at(&self, x_mm: f64) -> (f64, f64) {
        let a = self.slope_at(x_mm).atan();
        (-a.sin(), a.cos())
    }

    /// Unit tangent (t_x, t_y) of the local segment, pointing towards +x.
    pub fn unit_tangent_at(&self, x_mm: f64) -> (f64, f64) {
        let a = self.slope_at(x_mm).atan();
        (a.cos(), a.sin())
    }

    /// Mean height: ∫ y dx / (x_last − x_first) by the trapezoidal rule (exact for the
    /// polyline), so unevenly spaced points are weighted by the length they stand for.
    pub fn mean_height_mm(&self) -> f64 {
        let len = self.length_mm();
        if self.points.len() < 2 || len <= 0.0 {
            return self.points.first().map_or(f64::NAN, |p| p.1);
        }
        let area: f64 = self
            .points
            .windows(2)
            .map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0))
            .sum();
        area / len
    }

    pub fn min_height_mm(&self) -> f64 {
        self.points.iter().map(|p| p.1).fold(f64::NAN, f64::min)
    }

    pub fn max_height_mm(&self) -> f64 {
        self.points.iter().map(|p| p.1).fold(f64::NAN, f64::max)
    }

    /// Every point moved by (dx, dy).
    pub fn shifted(&self, dx_mm: f64, dy_mm: f64) -> Profile {
        Profile {
            points: self
                .points
                .iter()
                .map(|&(x, y)| (x + dx_mm, y + dy_mm))
                .collect(),
            ..self.clone()
        }
    }

    /// Shifted so that x starts at 0 and the chosen datum is at y = 0.
    pub fn normalised(&self, datum: Datum) -> Profile {
        let dy = match datum {
            Datum::MeanZero => self.mean_height_mm(),
            Datum::MinZero => self.min_height_mm(),
        };
        let dy = if dy.is_finite() { dy } else { 0.0 };
        let dx = self.x_first_mm();
        let dx = if dx.is_finite() { dx } else { 0.0 };
        self.shifted(-dx, -dy)
    }

    /// The profile sampled every `spacing_mm` from x_first by linear interpolation:
    /// x_k = x_first + k·spacing for k = 0..=⌊length/spacing⌋. When the length is not a
    /// whole number of spacings the remainder (< spacing) at the end is dropped, so the
    /// spacing stays uniform.
    pub fn resample(&self, spacing_mm: f64) -> Result<Profile, ProfileError> {
        let what = format!("resampling {}", self.label());
        if !(spacing_mm.is_finite() && spacing_mm > 0.0) {
            return Err(ProfileError::bad_parameter(
                &what,
                "spacing_mm",
                spacing_mm,
                "a finite number > 0",
            ));
        }
        self.validate()?;
        let len = self.length_mm();
        // The small relative allowance keeps 100 mm / 0.5 mm at 200 segments, not 199.
        let segments = (len / spacing_mm * (1.0 + 1e-12)).floor();
        if segments < 1.0 {
            return Err(ProfileError::bad_parameter(
                &what,
                "spacing_mm",
                spacing_mm,
                &format!("at most the profile length {len} mm"),
            ));
        }
        if segments >= MAX_RESAMPLED_POINTS as f64 {
            return Err(ProfileError::bad_parameter(
                &what,
                "spacing_mm",
                spacing_mm,
                &format!(
                    "at least length/{MAX_RESAMPLED_POINTS} = {} mm",
                    len / MAX_RESAMPLED_POINTS as f64
                ),
            ));
        }
        let segments = segments as usize;
        let x0 = self.x_first_mm();
        let x_last = self.x_last_mm();
        let mut points = Vec::with_capacity(segments + 1);
        let mut seg = 0usize;
        for k in 0..=segments {
            let x = (x0 + k as f64 * spacing_mm).min(x_last);
            // Walk the segments forward instead of a binary search per sample.
            while seg + 2 < self.points.len() && self.points[seg + 1].0 <= x {
                seg += 1;
            }
            let (xa, ya) = self.points[seg];
            let (xb, yb) = self.points[seg + 1];
            let y = if x <= xa {
                ya
            } else if x >= xb {
                yb
            } else {
                ya + (yb - ya) * (x - xa) / (xb - xa)
            };
            points.push((x, y));
        }
        Ok(Profile {
            sampling_mm: spacing_mm,
            points,
            ..self.clone()
        })
    }
}
