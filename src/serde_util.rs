//! Small serde helpers the scene and material files share: a field at its neutral value is
//! left out of a written file, so adding it changes no existing file or run id.

/// For `skip_serializing_if`: a zero that means "not used".
pub(crate) fn is_zero(v: &f64) -> bool {
    *v == 0.0
}
