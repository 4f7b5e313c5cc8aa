//! Small serde helpers the scene and material files share: a field at its neutral value is
//! left out of a written file, so adding it changes no existing file or run id.

/// For `skip_serializing_if`: a zero that means "not used".
pub(crate) fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// For `default`: a factor of one, which changes nothing.
pub(crate) fn one() -> f64 {
    1.0
}

/// For `skip_serializing_if`: a factor of one.
pub(crate) fn is_one(v: &f64) -> bool {
    *v == 1.0
}
