//! Form fields as data (supplied by the binary) and the validation of one field's text.
//!
//! Every error message names the field, the value and what is allowed, so it reads on its
//! own in the error list under the form.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::params::ParamValue;

/// What a field accepts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum FieldKind {
    /// A real number between `min` and `max`, either end open (excluded) or closed.
    Float {
        min: f64,
        max: f64,
        #[serde(default)]
        min_open: bool,
        #[serde(default)]
        max_open: bool,
    },
    /// A whole number within `[min, max]`.
    Integer { min: i64, max: i64 },
    /// One of a fixed list, cycled with ←/→.
    Choice { options: Vec<String> },
}

/// A field is enabled only while another (choice) field has a given value, e.g. the CNS
/// stiffness only under CNS.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnabledWhen {
    pub key: String,
    pub equals: String,
}

/// A field whose value follows choices: when any of the choice fields `keys` changes, the
/// field is reset to the text paired with their current options (the particle size that a
/// quality and a method imply, say). The user may still edit it afterwards.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Follows {
    pub keys: Vec<String>,
    /// (the options of `keys`, in order; the text this field takes).
    pub values: Vec<(Vec<String>, String)>,
}

/// One form field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FieldSpec {
    /// Key in [`ParamValues`](crate::params::ParamValues), with its unit: `normal_stress_mpa`.
    pub key: String,
    /// What the user reads (`normal stress`).
    pub label: String,
    /// Unit shown after the value and in error messages; empty for none.
    pub unit: String,
    pub kind: FieldKind,
    pub default: ParamValue,
    pub enabled_when: Option<EnabledWhen>,
    #[serde(default)]
    pub follows: Option<Follows>,
    /// Shown in the title of the run the form starts.
    #[serde(default)]
    pub in_title: bool,
    /// For a choice: (option, a note on what choosing it gives), shown under the form
    /// while that option is chosen (a quality's measured accuracy and cost).
    #[serde(default)]
    pub notes: Vec<(String, String)>,
}

/// Two float fields that must be ordered (Dmin ≤ Dmax).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrderRule {
    pub lower: String,
    pub upper: String,
}

/// The whole form as data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FormSpec {
    pub fields: Vec<FieldSpec>,
    pub order_rules: Vec<OrderRule>,
    /// The field whose value is the extent of the run's charts (a direct shear test's
    /// maximum shear displacement); `None`: the run screen's layout says.
    #[serde(default)]
    pub extent_key: Option<String>,
}

/// Why a field's text is not an allowed value. Every message names the field, the value and
/// what is allowed, so it can be shown on its own.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FieldError {
    #[error("{label}: a value is required (allowed {allowed})")]
    Empty { label: String, allowed: String },
    #[error("{label}: \"{text}\" is not a number (allowed {allowed})")]
    NotNumber {
        label: String,
        text: String,
        allowed: String,
    },
    #[error("{label}: \"{text}\" is not a whole number (allowed {allowed})")]
    NotInteger {
        label: String,
        text: String,
        allowed: String,
    },
    #[error("{label}: {text} is outside the allowed range {allowed}")]
    OutOfRange {
        label: String,
        text: String,
        allowed: String,
    },
    #[error("{label}: \"{text}\" is not one of {allowed}")]
    UnknownChoice {
        label: String,
        text: String,
        allowed: String,
    },
    #[error("{label}: {text} is less than {other_label} {other_text} (must be at least that)")]
    OutOfOrder {
        label: String,
        text: String,
        other_label: String,
        other_text: String,
    },
}

pub(crate) fn with_unit(text: &str, unit: &str) -> String {
    if unit.is_empty() {
        text.to_string()
    } else {
        format!("{text} {unit}")
    }
}

impl FieldSpec {
    /// A number in [min, max], always enabled.
    pub fn float(key: &str, label: &str, unit: &str, min: f64, max: f64, default: f64) -> Self {
        FieldSpec {
            key: key.into(),
            label: label.into(),
            unit: unit.into(),
            kind: FieldKind::Float {
                min,
                max,
                min_open: false,
                max_open: false,
            },
            default: ParamValue::Float(default),
            enabled_when: None,
            follows: None,
            in_title: false,
            notes: Vec::new(),
        }
    }

    /// One of `options`, always enabled.
    pub fn choice(key: &str, label: &str, options: &[&str], default: &str) -> Self {
        FieldSpec {
            key: key.into(),
            label: label.into(),
            unit: String::new(),
            kind: FieldKind::Choice {
                options: options.iter().map(|s| s.to_string()).collect(),
            },
            default: ParamValue::Choice(default.into()),
            enabled_when: None,
            follows: None,
            in_title: false,
            notes: Vec::new(),
        }
    }

    /// The random seed of a run: any u32, 1 by default.
    pub fn seed() -> Self {
        FieldSpec {
            key: "seed".into(),
            label: "seed".into(),
            unit: String::new(),
            kind: FieldKind::Integer {
                min: 0,
                max: u32::MAX as i64,
            },
            default: ParamValue::Int(1),
            enabled_when: None,
            follows: None,
            in_title: false,
            notes: Vec::new(),
        }
    }

    /// The note on the option `text` names, if the field has one for it.
    pub fn note(&self, text: &str) -> Option<&str> {
        self.notes
            .iter()
            .find(|(o, _)| o == text)
            .map(|(_, n)| n.as_str())
    }

    /// The allowed values as text: `[0.05, 20] MPa`, `(0, 200] MPa`, or the options joined
    /// by `/`.
    pub fn allowed(&self) -> String {
        match &self.kind {
            FieldKind::Float {
                min,
                max,
                min_open,
                max_open,
            } => with_unit(
                &format!(
                    "{}{min}, {max}{}",
                    if *min_open { '(' } else { '[' },
                    if *max_open { ')' } else { ']' }
                ),
                &self.unit,
            ),
            FieldKind::Integer { min, max } => with_unit(&format!("[{min}, {max}]"), &self.unit),
            FieldKind::Choice { options } => options.join("/"),
        }
    }

    /// Parses and range-checks one field's text.
    pub fn validate(&self, text: &str) -> Result<ParamValue, FieldError> {
        let label = self.label.clone();
        let allowed = self.allowed();
        let trimmed = text.trim();
        if trimmed.is_empty() {
            return Err(FieldError::Empty { label, allowed });
        }
        let out_of_range = || FieldError::OutOfRange {
            label: self.label.clone(),
            text: with_unit(trimmed, &self.unit),
            allowed: self.allowed(),
        };
        match &self.kind {
            FieldKind::Float {
                min,
                max,
                min_open,
                max_open,
            } => {
                let v: f64 = trimmed.parse().ok().filter(|v: &f64| v.is_finite()).ok_or(
                    FieldError::NotNumber {
                        label,
                        text: trimmed.to_string(),
                        allowed,
                    },
                )?;
                let below = if *min_open { v <= *min } else { v < *min };
                let above = if *max_open { v >= *max } else { v > *max };
                if below || above {
                    return Err(out_of_range());
                }
                Ok(ParamValue::Float(v))
            }
            FieldKind::Integer { min, max } => {
                let v: i64 = trimmed.parse().map_err(|_| FieldError::NotInteger {
                    label,
                    text: trimmed.to_string(),
                    allowed,
                })?;
                if v < *min || v > *max {
                    return Err(out_of_range());
                }
                Ok(ParamValue::Int(v))
            }
            FieldKind::Choice { options } => options
                .iter()
                .find(|o| o.as_str() == trimmed)
                .map(|o| ParamValue::Choice(o.clone()))
                .ok_or(FieldError::UnknownChoice {
                    label,
                    text: trimmed.to_string(),
                    allowed,
                }),
        }
    }
}
