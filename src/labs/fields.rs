//! The laboratory tests' numeric fields, once, as `scene::schema` holds the direct shear
//! test's: each spec key, what it is called and its range. The labs check a spec against
//! them (`check`), the workbench's lab form is built from them and `shearbox lab` checks
//! its flags against the same ranges, so the three cannot disagree.

use super::common::{LabError, invalid};
use super::lab::LabKind;
use super::limits::{self, NumberField, number};

/// Every numeric field of a laboratory test's spec.
pub const NUMBERS: &[NumberField] = &[
    number("width_mm", "width", limits::SAMPLE_SIDE_MM),
    number("height_mm", "height", limits::SAMPLE_SIDE_MM),
    number("diameter_mm", "diameter", limits::SAMPLE_SIDE_MM),
    number(
        "confining_stress_mpa",
        "confining stress σ3",
        limits::CONFINING_STRESS_MPA,
    ),
    number("dmin_mm", "Dmin", limits::DMIN_MM),
    number("dmax_mm", "Dmax", limits::DMAX_MM),
    number(
        "platen_velocity_m_s",
        "platen velocity",
        limits::PLATEN_VELOCITY_M_S,
    ),
];

/// The field at `path`.
pub fn field(path: &str) -> Option<&'static NumberField> {
    NUMBERS.iter().find(|f| f.path == path)
}

/// The numeric fields of `kind`'s spec, in the order a form shows them.
pub fn of(kind: LabKind) -> Vec<&'static NumberField> {
    let paths: &[&str] = match kind {
        LabKind::Uniaxial => &["width_mm", "height_mm"],
        LabKind::Biaxial => &["width_mm", "height_mm", "confining_stress_mpa"],
        LabKind::Brazilian => &["diameter_mm"],
    };
    paths
        .iter()
        .chain(&["dmin_mm", "dmax_mm", "platen_velocity_m_s"])
        .map(|p| field(p).unwrap_or_else(|| panic!("{p} is not in labs::fields::NUMBERS")))
        .collect()
}

/// `v` within the range of the field at `path`, or the error naming both.
pub fn check(path: &'static str, v: f64) -> Result<(), LabError> {
    let f = field(path).unwrap_or_else(|| panic!("{path} is not in labs::fields::NUMBERS"));
    f.range
        .check(v)
        .map(|_| ())
        .map_err(|why| invalid(path, v, &why))
}

/// A polydisperse band the packing can fill: both sizes in range, Dmax ≥ Dmin and
/// Dmax/Dmin within `limits::DMAX_OVER_DMIN`.
pub fn check_particle_sizes(dmin: f64, dmax: f64) -> Result<(), LabError> {
    check("dmin_mm", dmin)?;
    check("dmax_mm", dmax)?;
    limits::DMAX_OVER_DMIN
        .check(dmax / dmin)
        .map(|_| ())
        .map_err(|why| {
            invalid(
                "dmax_mm",
                dmax,
                &format!(
                    "Dmax/Dmin = {} {why}",
                    limits::tidy((dmax / dmin).to_string())
                ),
            )
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_lab_field_is_in_the_table_once() {
        for (i, f) in NUMBERS.iter().enumerate() {
            assert!(
                NUMBERS[i + 1..].iter().all(|g| g.path != f.path),
                "{}",
                f.path
            );
        }
        for kind in LabKind::ALL {
            assert!(of(kind).len() >= 4);
        }
    }
}
