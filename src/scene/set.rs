//! One field of a scene set by its path and a value in TOML syntax, `test.normal_stress_mpa`
//! = `2`, as the command line's `--set` and the workbench's form do. The value goes through
//! the same deserialisation as a scene file, so a wrong type is refused as the file would
//! be, and `Scene::resolve` then checks its range.

use super::{Scene, SceneError};

/// Every path `set` accepts, in file order: the leaves of a scene with every optional
/// field present.
pub fn paths() -> Vec<String> {
    let mut out = Vec::new();
    if let Ok(toml::Value::Table(t)) = toml::Value::try_from(template()) {
        leaves(&t, "", &mut out);
    }
    out
}

fn template() -> Scene {
    let mut s = super::presets::preset(super::presets::DEFAULT).expect("the default preset");
    s.specimen.dmin_mm = Some(0.0);
    s.specimen.dmax_mm = Some(0.0);
    s.joint.band_width_mm = Some(0.0);
    s.joint.sj_orientation_mm = Some(0.0);
    s.joint.sj_normal_stiffness_mpa_per_mm = Some(0.0);
    s.joint.sj_shear_stiffness_mpa_per_mm = Some(0.0);
    s.joint.sj_friction = Some(0.0);
    s.test.shear_velocity_m_s = Some(0.0);
    s.test.record_every_mm = Some(0.0);
    s.test.timestep_s = Some(0.0);
    // Left out of a file while 0 (it keeps old scenes' run ids), so set to be listed.
    s.output.vtk_every_mm = 1.0;
    s.test.density_scale = 2.0;
    s.specimen.far_field_scale = 2.0;
    s.specimen.fine_band_mm = Some(0.0);
    s.specimen.grading_mm = Some(0.0);
    s.test.consolidation_tolerance = 0.02;
    s.test.servo_integral_steps = Some(1.0);
    s
}

fn leaves(t: &toml::Table, prefix: &str, out: &mut Vec<String>) {
    for (k, v) in t {
        let path = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            toml::Value::Table(inner) => leaves(inner, &path, out),
            _ => out.push(path),
        }
    }
}

/// The value as TOML (`2`, `true`, `[0.5, 1]`, `"planar"`); a bare word that is not TOML
/// (`planar`, `cns`) is taken as a string.
fn parse_value(text: &str) -> toml::Value {
    let text = text.trim();
    toml::from_str::<toml::Table>(&format!("v = {text}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(text.to_string()))
}

impl Scene {
    /// Sets the field at `path` (`test.normal_stress_mpa`) to `value` (TOML syntax). An
    /// unknown path is refused with the list of valid ones; a value of the wrong kind as a
    /// scene file's would be. Ranges are `resolve`'s.
    pub fn set(&mut self, path: &str, value: &str) -> Result<(), SceneError> {
        self.set_from("--set", path, value)
    }

    /// `set`, its refusals naming `source` (the flag that asked, `--method glue`) as the
    /// place the value came from.
    pub fn set_from(&mut self, source: &str, path: &str, value: &str) -> Result<(), SceneError> {
        let bad = |why: String| SceneError::Field {
            file: source.into(),
            field: path.to_string(),
            value: crate::labs::limits::tidy(value.to_string()),
            why,
        };
        let valid = paths();
        if !valid.iter().any(|p| p == path) {
            return Err(bad(format!(
                "no such field; the fields are {}",
                valid.join(", ")
            )));
        }
        let mut root = toml::Value::try_from(&*self).map_err(|e| bad(e.to_string()))?;
        let mut at = &mut root;
        let mut keys = path.split('.').peekable();
        while let Some(k) = keys.next() {
            let toml::Value::Table(t) = at else {
                return Err(bad("not a field".into()));
            };
            if keys.peek().is_none() {
                t.insert(k.to_string(), parse_value(value));
                break;
            }
            at = t
                .entry(k.to_string())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        }
        let scene: Scene = root
            .try_into()
            .map_err(|e: toml::de::Error| bad(e.message().trim().replace('\n', " ")))?;
        *self = scene;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Loading, Method, presets};

    fn scene() -> Scene {
        presets::preset("planar-genesis").unwrap()
    }

    #[test]
    fn numbers_words_and_lists_reach_their_fields() {
        let mut s = scene();
        s.set("test.normal_stress_mpa", "2.5").unwrap();
        s.set("test.loading", "cns").unwrap();
        s.set("joint.method", "smooth-joint").unwrap();
        s.set("specimen.dmin_mm", "0.6").unwrap();
        s.set("output.frames_at_mm", "[0.5, 1]").unwrap();
        s.set("output.figures", "true").unwrap();
        s.set("seed", "7").unwrap();
        assert_eq!(s.test.normal_stress_mpa, 2.5);
        assert_eq!(s.test.loading, Loading::Cns);
        assert_eq!(s.joint.method, Method::SmoothJoint);
        assert_eq!(s.specimen.dmin_mm, Some(0.6));
        assert_eq!(s.output.frames_at_mm, vec![0.5, 1.0]);
        assert!(s.output.figures);
        assert_eq!(s.seed, 7);
    }

    #[test]
    fn a_field_left_out_of_files_while_zero_is_still_settable() {
        assert!(paths().contains(&"output.vtk_every_mm".to_string()));
        let mut s = scene();
        s.set("output.vtk_every_mm", "0.25").unwrap();
        assert_eq!(s.output.vtk_every_mm, 0.25);
    }

    #[test]
    fn an_integer_sets_a_real_field() {
        let mut s = scene();
        s.set("test.max_shear_mm", "3").unwrap();
        assert_eq!(s.test.max_shear_mm, 3.0);
    }

    #[test]
    fn unknown_paths_and_wrong_kinds_are_refused_by_name() {
        let mut s = scene();
        let e = s.set("test.normal_stress", "2").unwrap_err().to_string();
        assert!(
            e.contains("test.normal_stress") && e.contains("test.normal_stress_mpa"),
            "{e}"
        );
        let e = s.set("test.loading", "cnx").unwrap_err().to_string();
        assert!(e.contains("test.loading") && e.contains("cnx"), "{e}");
        let e = s
            .set("test.normal_stress_mpa", "high")
            .unwrap_err()
            .to_string();
        assert!(e.contains("test.normal_stress_mpa"), "{e}");
        assert_eq!(s, scene(), "a refused value leaves the scene as it was");
    }

    #[test]
    fn every_schema_number_is_a_settable_path() {
        let paths = paths();
        for f in crate::scene::schema::NUMBERS {
            assert!(paths.iter().any(|p| p == f.path), "{}", f.path);
        }
    }
}
