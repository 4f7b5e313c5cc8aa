//! The parameter form as the engine sees it: the ui crate's direct shear form with the
//! engine's profile names, the presets as form values, and a validated form mapped back
//! onto a [`Scene`].
//!
//! The form shows particle size and shear velocity explicitly, so they are used as typed;
//! the quality field then only sets what the form does not show (the recording interval).

use shearbox::joints::builtin_names;
use shearbox::scene::{Quality, Scene, presets};
use shearbox_ui::{
    FieldKind, FormSpec, ParamValue, ParamValues, Preset, RunRequest, default_form_spec,
};

/// The ui's form with the profile choice listing the profiles the engine ships.
pub fn form_spec() -> FormSpec {
    let mut spec = default_form_spec();
    if let Some(field) = spec.fields.iter_mut().find(|f| f.key == "profile") {
        field.kind = FieldKind::Choice {
            options: builtin_names().iter().map(|s| s.to_string()).collect(),
        };
        field.default = ParamValue::Choice("planar".into());
    }
    spec
}

/// What the form shows for a scene: every field, defaults resolved through the quality.
pub fn form_values(scene: &Scene) -> ParamValues {
    let method = scene.joint.method.as_str();
    let (dmin0, dmax0) = scene.quality.particle_size_mm(method);
    let cns = scene.test.loading == "cns";
    let mut v = ParamValues::new()
        .with("profile", ParamValue::Choice(scene.joint.profile.clone()))
        .with("joint_method", ParamValue::Choice(method.to_string()))
        .with(
            "normal_stress_mpa",
            ParamValue::Float(scene.test.normal_stress_mpa),
        )
        .with(
            "boundary",
            ParamValue::Choice(if cns { "CNS" } else { "CNL" }.into()),
        )
        .with(
            "shear_velocity_m_s",
            ParamValue::Float(
                scene
                    .test
                    .shear_velocity_m_s
                    .unwrap_or(scene.quality.shear_velocity_m_s()),
            ),
        )
        .with(
            "dmin_mm",
            ParamValue::Float(scene.specimen.dmin_mm.unwrap_or(dmin0)),
        )
        .with(
            "dmax_mm",
            ParamValue::Float(scene.specimen.dmax_mm.unwrap_or(dmax0)),
        )
        .with(
            "max_shear_disp_mm",
            ParamValue::Float(scene.test.max_shear_mm),
        )
        .with("quality", ParamValue::Choice(scene.quality.name().into()))
        .with(
            "seed",
            ParamValue::Int(i64::try_from(scene.seed).unwrap_or(i64::MAX)),
        );
    if cns {
        v.insert(
            "cns_stiffness_mpa_per_mm",
            ParamValue::Float(scene.test.cns_stiffness_mpa_per_mm),
        );
    }
    v
}

/// The embedded scenes as the home screen's presets.
pub fn ui_presets() -> Vec<Preset> {
    presets::names()
        .into_iter()
        .filter_map(|name| {
            let scene = presets::preset(&name)?;
            Some(Preset {
                values: form_values(&scene),
                description: scene.description.clone(),
                name,
                ..Default::default()
            })
        })
        .collect()
}

fn float(v: &ParamValues, key: &str) -> Result<f64, String> {
    v.float(key)
        .ok_or_else(|| format!("the form sent no number for {key}"))
}

fn choice<'a>(v: &'a ParamValues, key: &str) -> Result<&'a str, String> {
    v.choice(key)
        .ok_or_else(|| format!("the form sent no choice for {key}"))
}

/// `planar-genesis-cnl1MPa-draft`: the run's name, and so its output folder `out/<name>`.
/// Two runs differing in anything the name shows get separate folders.
fn run_name(profile: &str, method: &str, loading: &str, sn: f64, q: Quality, seed: u64) -> String {
    let mut name = format!("{profile}-{method}-{loading}{sn}MPa-{}", q.name());
    if seed != 1 {
        name.push_str(&format!("-seed{seed}"));
    }
    name
}

/// Maps a validated form onto a scene: the request's preset (or the `<profile>-<method>`
/// preset) with every form field applied. The scene is not resolved here: `Scene::resolve`
/// then checks what only the engine knows (Dmax/Dmin ≤ 3, ten particles in the height).
pub fn scene_from_request(req: &RunRequest) -> Result<Scene, String> {
    let v = &req.values;
    let profile = choice(v, "profile")?;
    let method = choice(v, "joint_method")?;
    let base = match &req.preset {
        Some(name) => presets::preset(name).ok_or_else(|| format!("no preset named {name}"))?,
        None => presets::preset(&format!("{profile}-{method}"))
            .or_else(|| presets::preset(presets::DEFAULT))
            .ok_or("the embedded presets are missing")?,
    };
    let mut scene = base;
    let quality_name = choice(v, "quality")?;
    let quality = Quality::parse(quality_name)
        .ok_or_else(|| format!("quality {quality_name}: must be draft, standard or paper"))?;
    let seed = v
        .int("seed")
        .ok_or("the form sent no seed")
        .and_then(|s| u64::try_from(s).map_err(|_| "the seed must not be negative"))?;
    let (loading, cns_stiffness) = match choice(v, "boundary")? {
        "CNL" => ("cnl", scene.test.cns_stiffness_mpa_per_mm),
        "CNS" => ("cns", float(v, "cns_stiffness_mpa_per_mm")?),
        other => return Err(format!("boundary {other}: must be CNL or CNS")),
    };
    let sn = float(v, "normal_stress_mpa")?;

    scene.joint.profile = profile.to_string();
    scene.joint.method = method.to_string();
    scene.test.normal_stress_mpa = sn;
    scene.test.loading = loading.to_string();
    scene.test.cns_stiffness_mpa_per_mm = cns_stiffness;
    scene.test.shear_velocity_m_s = Some(float(v, "shear_velocity_m_s")?);
    scene.test.max_shear_mm = float(v, "max_shear_disp_mm")?;
    scene.specimen.dmin_mm = Some(float(v, "dmin_mm")?);
    scene.specimen.dmax_mm = Some(float(v, "dmax_mm")?);
    scene.quality = quality;
    scene.seed = seed;
    scene.name = run_name(profile, method, loading, sn, quality, seed);
    scene.description = format!(
        "{profile}, {method}, {} {sn} MPa, set in the terminal interface{}",
        loading.to_uppercase(),
        req.preset
            .as_ref()
            .map(|p| format!(" from preset {p}"))
            .unwrap_or_default()
    );
    Ok(scene)
}

#[cfg(test)]
mod tests {
    use super::*;
    use shearbox::labs::direct_shear::NormalLoading;
    use shearbox_ui::Form;

    fn request(preset: Option<&str>, edits: &[(&str, ParamValue)]) -> RunRequest {
        let mut form = Form::new(form_spec());
        if let Some(scene) = preset.and_then(presets::preset) {
            form.load(&form_values(&scene));
        }
        let mut values = form.values().expect("the form starts valid");
        for (k, val) in edits {
            values.insert(k, val.clone());
        }
        RunRequest {
            preset: preset.map(String::from),
            values,
        }
    }

    #[test]
    fn every_preset_loads_into_the_form_and_validates() {
        let presets = ui_presets();
        assert_eq!(presets.len(), presets::names().len());
        let mut form = Form::new(form_spec());
        for p in &presets {
            form.load(&p.values);
            let values = form
                .values()
                .unwrap_or_else(|e| panic!("{}: {:?}", p.name, e));
            // Every field the form has was supplied, none fell back to a ui default.
            for field in &form.spec.fields {
                if field.key != "cns_stiffness_mpa_per_mm" {
                    assert!(p.values.get(&field.key).is_some(), "{}", field.key);
                }
            }
            let req = RunRequest {
                preset: Some(p.name.clone()),
                values,
            };
            let scene = scene_from_request(&req).unwrap();
            scene.resolve(&p.name).unwrap();
        }
    }

    #[test]
    fn a_preset_unchanged_runs_as_the_preset() {
        let req = request(Some("sawtooth25-bond-removal"), &[]);
        let scene = scene_from_request(&req).unwrap();
        let preset = presets::preset("sawtooth25-bond-removal").unwrap();
        let (a, b) = (scene.resolve("form").unwrap(), preset.resolve("p").unwrap());
        assert_eq!(a.specimen.dmin_mm, b.specimen.dmin_mm);
        assert_eq!(a.specimen.dmax_mm, b.specimen.dmax_mm);
        assert_eq!(a.shear_velocity_m_s, b.shear_velocity_m_s);
        assert_eq!(a.max_shear_mm, b.max_shear_mm);
        assert_eq!(a.normal_stress_mpa, b.normal_stress_mpa);
        assert_eq!(a.record_every_mm, b.record_every_mm);
        assert_eq!(scene.joint, preset.joint);
        assert_eq!(scene.name, "sawtooth25-bond-removal-cnl1MPa-standard");
    }

    #[test]
    fn every_field_reaches_the_scene() {
        let req = request(
            None,
            &[
                ("profile", ParamValue::Choice("jrc8-10".into())),
                ("joint_method", ParamValue::Choice("smooth-joint".into())),
                ("normal_stress_mpa", ParamValue::Float(2.5)),
                ("boundary", ParamValue::Choice("CNS".into())),
                ("cns_stiffness_mpa_per_mm", ParamValue::Float(3.0)),
                ("shear_velocity_m_s", ParamValue::Float(0.05)),
                ("dmin_mm", ParamValue::Float(0.6)),
                ("dmax_mm", ParamValue::Float(0.9)),
                ("max_shear_disp_mm", ParamValue::Float(1.5)),
                ("quality", ParamValue::Choice("paper".into())),
                ("seed", ParamValue::Int(7)),
            ],
        );
        let scene = scene_from_request(&req).unwrap();
        assert_eq!(scene.name, "jrc8-10-smooth-joint-cns2.5MPa-paper-seed7");
        assert_eq!(scene.quality, Quality::Paper);
        assert_eq!(scene.seed, 7);
        let spec = scene.resolve("form").unwrap();
        assert_eq!(spec.normal_stress_mpa, 2.5);
        assert_eq!(
            spec.loading,
            NormalLoading::Cns {
                stiffness_mpa_per_mm: 3.0
            }
        );
        assert_eq!(spec.shear_velocity_m_s, 0.05);
        assert_eq!((spec.specimen.dmin_mm, spec.specimen.dmax_mm), (0.6, 0.9));
        assert_eq!(spec.max_shear_mm, 1.5);
        assert_eq!(spec.record_every_mm, Quality::Paper.record_every_mm());
        assert_eq!(spec.specimen.seed, 7);
        assert_eq!(spec.specimen.profile.name, "jrc8-10");
    }

    #[test]
    fn cnl_ignores_a_stale_stiffness_and_cns_needs_one() {
        let req = request(None, &[("boundary", ParamValue::Choice("CNL".into()))]);
        let spec = scene_from_request(&req).unwrap().resolve("form").unwrap();
        assert_eq!(spec.loading, NormalLoading::Cnl);

        let mut req = request(None, &[("boundary", ParamValue::Choice("CNS".into()))]);
        req.values.0.remove("cns_stiffness_mpa_per_mm");
        let err = scene_from_request(&req).unwrap_err();
        assert!(err.contains("cns_stiffness_mpa_per_mm"), "{err}");
    }

    #[test]
    fn what_only_the_engine_checks_is_left_to_resolve() {
        // The form accepts Dmin 0.1 / Dmax 2 (each in range, in order); the engine refuses a
        // ratio above 3 and names the field.
        let req = request(
            None,
            &[
                ("dmin_mm", ParamValue::Float(0.1)),
                ("dmax_mm", ParamValue::Float(2.0)),
            ],
        );
        let scene = scene_from_request(&req).unwrap();
        let err = scene.resolve(&scene.name).unwrap_err().to_string();
        assert!(err.contains("specimen.dmax_mm"), "{err}");
    }

    #[test]
    fn bad_requests_say_what_is_wrong() {
        let req = request(Some("no-such-preset"), &[]);
        assert!(
            scene_from_request(&req)
                .unwrap_err()
                .contains("no-such-preset")
        );
        let mut req = request(None, &[]);
        req.values.0.remove("normal_stress_mpa");
        assert!(
            scene_from_request(&req)
                .unwrap_err()
                .contains("normal_stress_mpa")
        );
        let req = request(None, &[("seed", ParamValue::Int(-1))]);
        assert!(scene_from_request(&req).unwrap_err().contains("seed"));
    }
}
