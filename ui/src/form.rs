//! The parameter form being edited: one text per field, focus, cross-field rules.
//!
//! Validation runs on every keystroke so an error appears while the value is typed, and the
//! run cannot start until every enabled field holds an allowed value.

use crate::field::{FieldError, FieldKind, FieldSpec, FormSpec, with_unit};
use crate::params::{ParamValue, ParamValues};

/// The form being edited: one text per field (choices hold their option's name).
#[derive(Debug, Clone, PartialEq)]
pub struct Form {
    pub spec: FormSpec,
    pub texts: Vec<String>,
    /// Focused row: a field index, or `spec.fields.len()` for the start button.
    pub focus: usize,
}

impl Form {
    /// A form holding every field's default.
    pub fn new(spec: FormSpec) -> Self {
        let texts = spec.fields.iter().map(|f| f.default.to_string()).collect();
        Form {
            spec,
            texts,
            focus: 0,
        }
    }

    /// Resets to the defaults, then applies `values` (a preset's overrides).
    pub fn load(&mut self, values: &ParamValues) {
        for (field, text) in self.spec.fields.iter().zip(self.texts.iter_mut()) {
            *text = values.get(&field.key).unwrap_or(&field.default).to_string();
        }
        self.focus = 0;
    }

    /// Index of the start button row.
    pub fn start_row(&self) -> usize {
        self.spec.fields.len()
    }

    pub fn text_of(&self, key: &str) -> Option<&str> {
        let i = self.spec.fields.iter().position(|f| f.key == key)?;
        Some(&self.texts[i])
    }

    /// A disabled field is skipped by navigation and validation, and absent from the values.
    pub fn is_enabled(&self, index: usize) -> bool {
        match &self.spec.fields[index].enabled_when {
            None => true,
            Some(cond) => self.text_of(&cond.key) == Some(cond.equals.as_str()),
        }
    }

    /// The error of one field, including order rules where it is the upper bound.
    pub fn error(&self, index: usize) -> Option<FieldError> {
        if !self.is_enabled(index) {
            return None;
        }
        let field = &self.spec.fields[index];
        let value = match field.validate(&self.texts[index]) {
            Ok(v) => v,
            Err(e) => return Some(e),
        };
        for rule in self
            .spec
            .order_rules
            .iter()
            .filter(|r| r.upper == field.key)
        {
            let Some(lower_index) = self.spec.fields.iter().position(|f| f.key == rule.lower)
            else {
                continue;
            };
            let lower = &self.spec.fields[lower_index];
            let Ok(ParamValue::Float(lo)) = lower.validate(&self.texts[lower_index]) else {
                continue;
            };
            if let ParamValue::Float(hi) = value
                && hi < lo
            {
                return Some(FieldError::OutOfOrder {
                    label: field.label.clone(),
                    text: with_unit(self.texts[index].trim(), &field.unit),
                    other_label: lower.label.clone(),
                    other_text: with_unit(self.texts[lower_index].trim(), &lower.unit),
                });
            }
        }
        None
    }

    /// All current errors, in field order.
    pub fn errors(&self) -> Vec<(usize, FieldError)> {
        (0..self.spec.fields.len())
            .filter_map(|i| self.error(i).map(|e| (i, e)))
            .collect()
    }

    /// The values of every enabled field, or every error if any field is invalid.
    pub fn values(&self) -> Result<ParamValues, Vec<(usize, FieldError)>> {
        let errors = self.errors();
        if !errors.is_empty() {
            return Err(errors);
        }
        let mut values = ParamValues::new();
        for (i, field) in self.spec.fields.iter().enumerate() {
            if self.is_enabled(i)
                && let Ok(v) = field.validate(&self.texts[i])
            {
                values.insert(&field.key, v);
            }
        }
        Ok(values)
    }

    fn row_enabled(&self, row: usize) -> bool {
        row == self.start_row() || self.is_enabled(row)
    }

    /// Moves focus down (wrapping), skipping disabled fields.
    pub fn focus_next(&mut self) {
        let rows = self.start_row() + 1;
        for step in 1..=rows {
            let row = (self.focus + step) % rows;
            if self.row_enabled(row) {
                self.focus = row;
                return;
            }
        }
    }

    /// Moves focus up (wrapping), skipping disabled fields.
    pub fn focus_prev(&mut self) {
        let rows = self.start_row() + 1;
        for step in 1..=rows {
            let row = (self.focus + rows - step) % rows;
            if self.row_enabled(row) {
                self.focus = row;
                return;
            }
        }
    }

    /// The focused field's spec, unless the start button is focused.
    pub fn focused_field(&self) -> Option<&FieldSpec> {
        self.spec.fields.get(self.focus)
    }

    /// True when the focused field takes typed text (float or integer).
    pub fn focused_is_text(&self) -> bool {
        self.focused_field()
            .is_some_and(|f| !matches!(f.kind, FieldKind::Choice { .. }))
    }

    /// Types one character into the focused text field.
    pub fn type_char(&mut self, c: char) {
        if self.focused_is_text() {
            self.texts[self.focus].push(c);
        }
    }

    pub fn backspace(&mut self) {
        if self.focused_is_text() {
            self.texts[self.focus].pop();
        }
    }

    pub fn clear_focused(&mut self) {
        if self.focused_is_text() {
            self.texts[self.focus].clear();
        }
    }

    /// Steps the focused choice field through its options (`delta` ±1, wrapping).
    pub fn cycle_choice(&mut self, delta: isize) {
        let Some(FieldSpec {
            kind: FieldKind::Choice { options },
            ..
        }) = self.spec.fields.get(self.focus)
        else {
            return;
        };
        if options.is_empty() {
            return;
        }
        let n = options.len() as isize;
        let current = options
            .iter()
            .position(|o| *o == self.texts[self.focus])
            .unwrap_or(0) as isize;
        let next = (current + delta).rem_euclid(n) as usize;
        self.texts[self.focus] = options[next].clone();
        self.follow(self.focus);
    }

    /// Resets the fields that follow the choice at `index` to the texts the choices' new
    /// options pair them with.
    fn follow(&mut self, index: usize) {
        let key = &self.spec.fields[index].key;
        let updates: Vec<(usize, String)> = self
            .spec
            .fields
            .iter()
            .enumerate()
            .filter_map(|(i, f)| {
                let follows = f.follows.as_ref().filter(|fl| fl.keys.contains(key))?;
                let chosen: Vec<&str> = follows
                    .keys
                    .iter()
                    .map(|k| self.text_of(k).unwrap_or(""))
                    .collect();
                let (_, text) = follows.values.iter().find(|(o, _)| o == &chosen)?;
                Some((i, text.clone()))
            })
            .collect();
        for (i, text) in updates {
            self.texts[i] = text;
        }
    }

    /// Focuses the first invalid field, so a refused start shows the user where to look.
    pub fn focus_first_error(&mut self) {
        if let Some((i, _)) = self.errors().first() {
            self.focus = *i;
        }
    }
}

// The fixture is the integration tests' (the crate has no domain form or layout of its
// own); the run view's tests use its layout too.
#[cfg(test)]
#[path = "../tests/common/shear_form.rs"]
pub(crate) mod shear_form;

#[cfg(test)]
mod tests {
    use super::shear_form::default_form_spec;
    use super::*;

    fn form() -> Form {
        Form::new(default_form_spec())
    }

    fn index(form: &Form, key: &str) -> usize {
        form.spec.fields.iter().position(|f| f.key == key).unwrap()
    }

    #[test]
    fn defaults_are_valid() {
        let values = form().values().expect("defaults valid");
        assert_eq!(values.float("normal_stress_mpa"), Some(1.0));
        assert_eq!(values.choice("joint_method"), Some("genesis"));
        assert!(
            values.get("cns_stiffness_mpa_per_mm").is_none(),
            "CNL hides it"
        );
    }

    #[test]
    fn out_of_range_names_field_value_and_range() {
        let mut f = form();
        let i = index(&f, "normal_stress_mpa");
        f.texts[i] = "25".into();
        let msg = f.error(i).unwrap().to_string();
        assert_eq!(
            msg,
            "normal stress: 25 MPa is outside the allowed range [0.05, 20] MPa"
        );
        assert!(f.values().is_err());
    }

    #[test]
    fn garbage_and_empty_and_fractional_seed_are_errors() {
        let mut f = form();
        let i = index(&f, "shear_velocity_m_s");
        f.texts[i] = "fast".into();
        assert_eq!(
            f.error(i).unwrap().to_string(),
            "shear velocity: \"fast\" is not a number (allowed [0.001, 1] m/s)"
        );
        f.texts[i].clear();
        assert!(matches!(f.error(i), Some(FieldError::Empty { .. })));
        let s = index(&f, "seed");
        f.texts[s] = "1.5".into();
        assert!(matches!(f.error(s), Some(FieldError::NotInteger { .. })));
        f.texts[s] = "nan".into();
        assert!(f.error(s).is_some());
        let d = index(&f, "dmin_mm");
        f.texts[d] = "NaN".into();
        assert!(matches!(f.error(d), Some(FieldError::NotNumber { .. })));
    }

    #[test]
    fn dmax_below_dmin_is_refused() {
        let mut f = form();
        let i = index(&f, "dmax_mm");
        f.texts[i] = "0.2".into();
        assert_eq!(
            f.error(i).unwrap().to_string(),
            "Dmax: 0.2 mm is less than Dmin 0.28 mm (must be at least that)"
        );
    }

    #[test]
    fn cns_stiffness_is_enabled_only_under_cns() {
        let mut f = form();
        let k = index(&f, "cns_stiffness_mpa_per_mm");
        let b = index(&f, "boundary");
        assert!(!f.is_enabled(k));
        f.texts[k] = "oops".into();
        assert!(f.error(k).is_none(), "disabled fields are not validated");
        f.focus = b;
        f.cycle_choice(1);
        assert_eq!(f.texts[b], "CNS");
        assert!(f.is_enabled(k));
        assert!(f.error(k).is_some());
    }

    #[test]
    fn fields_that_follow_a_choice_take_its_values_and_stay_editable() {
        let mut f = form();
        let (q, d) = (index(&f, "quality"), index(&f, "dmin_mm"));
        assert_eq!(f.texts[q], "standard");
        f.focus = q;
        f.cycle_choice(-1);
        assert_eq!((f.texts[q].as_str(), f.texts[d].as_str()), ("draft", "0.8"));
        assert_eq!(f.text_of("dmax_mm"), Some("1.2"));
        f.texts[d] = "0.9".into();
        assert!(f.error(d).is_none());
        f.cycle_choice(2);
        assert_eq!(
            (f.texts[q].as_str(), f.texts[d].as_str()),
            ("paper", "0.14")
        );
    }

    #[test]
    fn open_ends_exclude_their_bound() {
        let mut spec = FieldSpec::float("s", "stress", "MPa", 0.0, 200.0, 1.0);
        spec.kind = FieldKind::Float {
            min: 0.0,
            max: 200.0,
            min_open: true,
            max_open: false,
        };
        assert!(spec.validate("0").is_err());
        assert!(spec.validate("200").is_ok());
        assert_eq!(spec.allowed(), "(0, 200] MPa");
    }

    #[test]
    fn navigation_skips_disabled_fields_and_wraps() {
        let mut f = form();
        let b = index(&f, "boundary");
        f.focus = b;
        f.focus_next();
        assert_eq!(f.spec.fields[f.focus].key, "shear_velocity_m_s");
        f.focus = f.start_row();
        f.focus_next();
        assert_eq!(f.focus, 0);
        f.focus_prev();
        assert_eq!(f.focus, f.start_row());
    }
}
