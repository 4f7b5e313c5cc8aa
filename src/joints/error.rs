//! Errors for reading, checking and generating joint profiles.
//!
//! Every message names where the problem is (`file`: a path, or `<profile NAME>` for a
//! profile built in memory), the line when there is one, the field, the offending value
//! and what would have been accepted.

use thiserror::Error;

#[derive(Clone, Debug, PartialEq, Error)]
pub enum ProfileError {
    #[error("{file}: cannot read the file: {message}")]
    Io { file: String, message: String },

    #[error(
        "{file}:{line}: the text is not valid UTF-8 (byte {byte} of the file); allowed: UTF-8 or ASCII text"
    )]
    NotUtf8 {
        file: String,
        line: usize,
        byte: usize,
    },

    #[error("{file}:{line}: expected 2 fields `x_mm,y_mm`, found {found} in {text:?}")]
    FieldCount {
        file: String,
        line: usize,
        found: usize,
        text: String,
    },

    #[error("{file}:{line}: {field} = {value:?} is not a number; allowed: {allowed}")]
    NotANumber {
        file: String,
        line: usize,
        field: String,
        value: String,
        allowed: String,
    },

    #[error(
        "{file}:{line}: {field} = {value:?} is out of range; allowed: a finite number within \
         ±{max} mm",
        max = super::profile::COORDINATE_MAX_MM
    )]
    OutOfRange {
        file: String,
        line: usize,
        field: String,
        value: String,
    },

    #[error(
        "{file}:{line}: x_mm = {value} does not increase; allowed: x_mm > {previous} \
         (the point on line {previous_line}); x must be strictly increasing"
    )]
    NotIncreasing {
        file: String,
        line: usize,
        value: f64,
        previous: f64,
        previous_line: usize,
    },

    #[error("{file}:{line}: header `{field}: {value}` is not accepted; allowed: {allowed}")]
    BadHeader {
        file: String,
        line: usize,
        field: String,
        value: String,
        allowed: String,
    },

    #[error("{file}: {count} point(s) of x_mm,y_mm; allowed: at least 2 points")]
    TooFewPoints { file: String, count: usize },

    #[error(
        "{file}: the profile must cover [0, {length_mm}] mm once shifted to start at x = 0, \
         but it reaches only x = {reaches_mm} mm ({short_mm} mm short)"
    )]
    TooShort {
        file: String,
        length_mm: f64,
        reaches_mm: f64,
        short_mm: f64,
    },

    #[error("{what}: {field} = {value} is out of range; allowed: {allowed}")]
    BadParameter {
        what: String,
        field: String,
        value: f64,
        allowed: String,
    },
}

impl ProfileError {
    pub(crate) fn bad_parameter(what: &str, field: &str, value: f64, allowed: &str) -> Self {
        ProfileError::BadParameter {
            what: what.to_string(),
            field: field.to_string(),
            value,
            allowed: allowed.to_string(),
        }
    }
}
