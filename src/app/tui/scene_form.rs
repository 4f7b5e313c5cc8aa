//! The parameter form as the engine sees it: built from the scene schema (its paths are
//! the form's keys, its ranges the form's), the presets as form values, and a validated
//! form set back onto a [`Scene`] field by field through `Scene::set`, then checked by
//! `Scene::resolve` like any scene file.
//!
//! Particle size and shear velocity follow the quality (and, for the paper quality's
//! particle size, the joint method) when it is changed, and stay editable.

use shearbox::joints::builtin_names;
use shearbox::labs::limits::{NumberField, Range};
use shearbox::scene::schema::{self, Loading, Method};
use shearbox::scene::{Quality, Scene, SpecimenSection, presets};
use shearbox_ui::{
    ChartLabels, EnabledWhen, FieldKind, FieldSpec, Follows, FormSpec, OrderRule, ParamValue,
    ParamValues, Preset, RunLayout, RunRequest,
};

/// A numeric field with the schema's label, unit and range (`hi` replacing an upper end
/// that depends on the specimen).
fn number(path: &str, hi: Option<f64>, default: f64) -> FieldSpec {
    let f = schema::number_field(path).unwrap_or_else(|| panic!("{path} is not in the schema"));
    form_field(f, hi.map_or(f.range, |h| f.range.up_to(h)), default)
}

/// The form's field of a schema field (a scene's or a lab's), over `range`.
pub fn form_field(f: &NumberField, range: Range, default: f64) -> FieldSpec {
    FieldSpec {
        kind: FieldKind::Float {
            min: range.lo,
            max: range.hi,
            min_open: range.lo_open,
            max_open: range.hi_open,
        },
        ..FieldSpec::float(f.path, f.label, range.unit, range.lo, range.hi, default)
    }
}

fn choice(path: &str, label: &str, options: &[&str], default: &str) -> FieldSpec {
    FieldSpec::choice(path, label, options, default)
}

fn titled(f: FieldSpec) -> FieldSpec {
    FieldSpec {
        in_title: true,
        ..f
    }
}

/// The quality choice, each option noted with what the committed frontier measured for
/// it (its minutes a test and its errors against the converged references, the lines of
/// `shearbox run --help`), so a user picks a quality knowing what it costs and misses.
fn quality_field(qualities: &[&str], default: &str) -> FieldSpec {
    use shearbox::study::frontier_presets::{committed_presets, preset_note};
    let rows = committed_presets().unwrap_or_default();
    FieldSpec {
        notes: Quality::ALL
            .iter()
            .map(|&q| (q.name().to_string(), preset_note(q, &rows)))
            .collect(),
        ..choice("quality", "quality", qualities, default)
    }
}

/// A field that takes `value(quality, method)` whenever either choice changes.
fn follows_quality(f: FieldSpec, value: impl Fn(Quality, Method) -> f64) -> FieldSpec {
    let mut values = Vec::new();
    for q in Quality::ALL {
        for m in Method::ALL {
            values.push((
                vec![q.name().to_string(), m.name().to_string()],
                value(q, m).to_string(),
            ));
        }
    }
    FieldSpec {
        follows: Some(Follows {
            keys: vec!["quality".into(), "joint.method".into()],
            values,
        }),
        ..f
    }
}

/// The run screen of a direct shear test (docs/model.md, "Direct shear rig"): shear stress
/// and normal displacement against shear displacement, the x axis spanning the run's
/// maximum shear, σn as the level, the energy panel and every key.
pub fn run_layout(max_shear_mm: f64) -> RunLayout {
    RunLayout {
        chart: ChartLabels::new("shear stress (MPa)", "mm"),
        second_chart: Some(ChartLabels::new("normal displacement (mm)", "mm")),
        x_min_span: max_shear_mm,
        x_unit: "mm".into(),
        y_unit: "MPa".into(),
        peak_label: "peak τ".into(),
        level: Some(("σn".into(), "MPa".into())),
        energy: true,
        single_step: true,
        checkpoints: true,
        export: true,
    }
}

/// The direct shear form: every field a scene path, every range the schema's.
pub fn form_spec() -> FormSpec {
    let d = presets::preset(presets::DEFAULT).expect("the default preset");
    let half_length = 0.5 * SpecimenSection::default().length_mm;
    let profiles = builtin_names();
    let methods: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
    let loadings: Vec<&str> = Loading::ALL.iter().map(|l| l.name()).collect();
    let qualities: Vec<&str> = Quality::ALL.iter().map(|q| q.name()).collect();
    let (dmin, dmax) = d.quality.particle_size_mm(d.joint.method);
    let cns = FieldSpec {
        enabled_when: Some(EnabledWhen {
            key: "test.loading".into(),
            equals: Loading::Cns.name().into(),
        }),
        ..number("test.cns_stiffness_mpa_per_mm", None, 1.0)
    };
    FormSpec {
        fields: vec![
            titled(choice(
                "joint.profile",
                "profile",
                profiles,
                &d.joint.profile,
            )),
            titled(choice(
                "joint.method",
                "joint method",
                &methods,
                d.joint.method.name(),
            )),
            titled(number(
                "test.normal_stress_mpa",
                None,
                d.test.normal_stress_mpa,
            )),
            titled(choice(
                "test.loading",
                "loading",
                &loadings,
                d.test.loading.name(),
            )),
            cns,
            quality_field(&qualities, d.quality.name()),
            follows_quality(
                number(
                    "test.shear_velocity_m_s",
                    None,
                    d.quality.shear_velocity_m_s(),
                ),
                |q, _| q.shear_velocity_m_s(),
            ),
            follows_quality(number("specimen.dmin_mm", None, dmin), |q, m| {
                q.particle_size_mm(m).0
            }),
            follows_quality(number("specimen.dmax_mm", None, dmax), |q, m| {
                q.particle_size_mm(m).1
            }),
            number("test.max_shear_mm", Some(half_length), d.test.max_shear_mm),
            FieldSpec::seed(),
        ],
        order_rules: vec![OrderRule {
            lower: "specimen.dmin_mm".into(),
            upper: "specimen.dmax_mm".into(),
        }],
        extent_key: Some("test.max_shear_mm".into()),
    }
}

/// What the form shows for a scene: every field, defaults resolved through the quality.
pub fn form_values(scene: &Scene) -> ParamValues {
    let (dmin0, dmax0) = scene.quality.particle_size_mm(scene.joint.method);
    let t = &scene.test;
    let mut v = ParamValues::new()
        .with(
            "joint.profile",
            ParamValue::Choice(scene.joint.profile.clone()),
        )
        .with(
            "joint.method",
            ParamValue::Choice(scene.joint.method.name().into()),
        )
        .with(
            "test.normal_stress_mpa",
            ParamValue::Float(t.normal_stress_mpa),
        )
        .with("test.loading", ParamValue::Choice(t.loading.name().into()))
        .with("quality", ParamValue::Choice(scene.quality.name().into()))
        .with(
            "test.shear_velocity_m_s",
            ParamValue::Float(
                t.shear_velocity_m_s
                    .unwrap_or(scene.quality.shear_velocity_m_s()),
            ),
        )
        .with(
            "specimen.dmin_mm",
            ParamValue::Float(scene.specimen.dmin_mm.unwrap_or(dmin0)),
        )
        .with(
            "specimen.dmax_mm",
            ParamValue::Float(scene.specimen.dmax_mm.unwrap_or(dmax0)),
        )
        .with("test.max_shear_mm", ParamValue::Float(t.max_shear_mm))
        .with(
            "seed",
            ParamValue::Int(i64::try_from(scene.seed).unwrap_or(i64::MAX)),
        );
    if t.loading == Loading::Cns {
        v.insert(
            "test.cns_stiffness_mpa_per_mm",
            ParamValue::Float(t.cns_stiffness_mpa_per_mm),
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

/// `planar-genesis-cnl1MPa-draft`: the run's name, and so its output folder `out/<name>`.
/// Two runs differing in anything the name shows get separate folders.
fn run_name(scene: &Scene) -> String {
    let j = &scene.joint;
    let t = &scene.test;
    let mut name = format!(
        "{}-{}-{}{}MPa-{}",
        j.profile,
        j.method.name(),
        t.loading.name(),
        t.normal_stress_mpa,
        scene.quality.name()
    );
    if scene.seed != 1 {
        name.push_str(&format!("-seed{}", scene.seed));
    }
    name
}

/// Sets a validated form onto a scene: the request's preset (or the `<profile>-<method>`
/// preset) with every form field set at its path. The scene is not resolved here:
/// `Scene::resolve` then checks what only the engine knows (Dmax/Dmin ≤ 3, ten particles
/// in the height).
pub fn scene_from_request(req: &RunRequest) -> Result<Scene, String> {
    let v = &req.values;
    let choice = |key: &str| {
        v.choice(key)
            .ok_or_else(|| format!("the form sent no choice for {key}"))
    };
    let (profile, method) = (choice("joint.profile")?, choice("joint.method")?);
    let mut scene = match &req.preset {
        Some(name) => presets::preset(name).ok_or_else(|| format!("no preset named {name}"))?,
        None => presets::preset(&format!("{profile}-{method}"))
            .or_else(|| presets::preset(presets::DEFAULT))
            .ok_or("the embedded presets are missing")?,
    };
    for field in &form_spec().fields {
        let key = field.key.as_str();
        let text = match v.get(key) {
            Some(ParamValue::Choice(c)) => toml::Value::String(c.clone()).to_string(),
            Some(ParamValue::Int(i)) if *i < 0 => {
                return Err(format!("{key}: {i} must not be negative"));
            }
            Some(other) => other.to_string(),
            // A disabled field (the CNS stiffness under CNL) keeps the scene's value.
            None if field
                .enabled_when
                .as_ref()
                .is_some_and(|c| v.choice(&c.key) != Some(c.equals.as_str())) =>
            {
                continue;
            }
            None => return Err(format!("the form sent no value for {key}")),
        };
        scene.set(key, &text).map_err(|e| e.to_string())?;
    }
    scene.name = run_name(&scene);
    scene.description = format!(
        "{profile}, {method}, {} {} MPa, set in the terminal interface{}",
        scene.test.loading.label(),
        scene.test.normal_stress_mpa,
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
                if field.key != "test.cns_stiffness_mpa_per_mm" {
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
                ("joint.profile", ParamValue::Choice("jrc8-10".into())),
                ("joint.method", ParamValue::Choice("smooth-joint".into())),
                ("test.normal_stress_mpa", ParamValue::Float(2.5)),
                ("test.loading", ParamValue::Choice("cns".into())),
                ("test.cns_stiffness_mpa_per_mm", ParamValue::Float(3.0)),
                ("test.shear_velocity_m_s", ParamValue::Float(0.05)),
                ("specimen.dmin_mm", ParamValue::Float(0.6)),
                ("specimen.dmax_mm", ParamValue::Float(0.9)),
                ("test.max_shear_mm", ParamValue::Float(1.5)),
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
    fn the_form_offers_exactly_what_the_scene_accepts() {
        let spec = form_spec();
        let mut numbers = 0;
        for f in &spec.fields {
            let FieldKind::Float {
                min,
                max,
                min_open,
                max_open,
            } = f.kind
            else {
                continue;
            };
            numbers += 1;
            let s = schema::number_field(&f.key).unwrap_or_else(|| panic!("{}", f.key));
            assert_eq!(
                (min, min_open, max_open),
                (s.range.lo, s.range.lo_open, s.range.hi_open)
            );
            assert_eq!(f.unit, s.range.unit, "{}", f.key);
            if f.key == "test.max_shear_mm" {
                assert_eq!(max, 0.5 * SpecimenSection::default().length_mm);
            } else {
                assert_eq!(max, s.range.hi, "{}", f.key);
            }
        }
        assert_eq!(numbers, 6);
        let paths = shearbox::scene::set::paths();
        for f in &spec.fields {
            assert!(paths.contains(&f.key), "{} is not a scene path", f.key);
        }
    }

    #[test]
    fn changing_the_quality_or_method_sets_the_particle_size_and_velocity() {
        let mut form = Form::new(form_spec());
        form.load(&form_values(&presets::preset("planar-genesis").unwrap()));
        let at = |form: &Form, k: &str| form.text_of(k).unwrap().to_string();
        assert_eq!(at(&form, "quality"), "standard");
        form.focus = form
            .spec
            .fields
            .iter()
            .position(|f| f.key == "quality")
            .unwrap();
        form.cycle_choice(-1);
        assert_eq!(at(&form, "quality"), "draft");
        assert_eq!(at(&form, "specimen.dmin_mm"), "0.8");
        assert_eq!(at(&form, "specimen.dmax_mm"), "1.2");
        assert_eq!(at(&form, "test.shear_velocity_m_s"), "0.5");
        let req = RunRequest {
            preset: Some("planar-genesis".into()),
            values: form.values().unwrap(),
        };
        let spec = scene_from_request(&req).unwrap().resolve("form").unwrap();
        assert_eq!((spec.specimen.dmin_mm, spec.specimen.dmax_mm), (0.8, 1.2));
        // Paper quality: the finer genesis size, and back to the coarser one for a method
        // in one assembly.
        form.cycle_choice(2);
        assert_eq!(at(&form, "specimen.dmin_mm"), "0.14");
        form.focus = form
            .spec
            .fields
            .iter()
            .position(|f| f.key == "joint.method")
            .unwrap();
        form.cycle_choice(-1);
        assert_eq!(at(&form, "joint.method"), "smooth-joint");
        assert_eq!(at(&form, "specimen.dmin_mm"), "0.28");
    }

    #[test]
    fn cnl_ignores_a_stale_stiffness_and_cns_needs_one() {
        let req = request(None, &[("test.loading", ParamValue::Choice("cnl".into()))]);
        let spec = scene_from_request(&req).unwrap().resolve("form").unwrap();
        assert_eq!(spec.loading, NormalLoading::Cnl);

        let mut req = request(None, &[("test.loading", ParamValue::Choice("cns".into()))]);
        req.values.0.remove("test.cns_stiffness_mpa_per_mm");
        let err = scene_from_request(&req).unwrap_err();
        assert!(err.contains("test.cns_stiffness_mpa_per_mm"), "{err}");
    }

    #[test]
    fn each_quality_is_noted_with_what_the_committed_frontier_measured() {
        // The form's notes are the `--help` lines less the name (issue 16, item 7).
        use shearbox::study::frontier_presets::{committed_presets, preset_sentence};
        let rows = committed_presets().unwrap();
        let spec = form_spec();
        let quality = spec.fields.iter().find(|f| f.key == "quality").unwrap();
        for q in Quality::ALL {
            let note = quality.note(q.name()).unwrap();
            assert_eq!(format!("{}: {note}", q.name()), preset_sentence(q, &rows));
        }
        // The draft preset has been measured: its note gives minutes and errors.
        assert!(quality.note("draft").unwrap().contains("min a test"));
    }

    #[test]
    fn what_only_the_engine_checks_is_left_to_resolve() {
        // The form accepts Dmin 0.1 / Dmax 2 (each in range, in order); the engine refuses a
        // ratio above 3 and names the field.
        let req = request(
            None,
            &[
                ("specimen.dmin_mm", ParamValue::Float(0.1)),
                ("specimen.dmax_mm", ParamValue::Float(2.0)),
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
        req.values.0.remove("test.normal_stress_mpa");
        assert!(
            scene_from_request(&req)
                .unwrap_err()
                .contains("test.normal_stress_mpa")
        );
        let req = request(None, &[("seed", ParamValue::Int(-1))]);
        assert!(scene_from_request(&req).unwrap_err().contains("seed"));
    }
}
