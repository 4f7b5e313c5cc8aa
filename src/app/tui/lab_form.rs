//! The laboratory tests as the home screen offers them (issue 3): uniaxial compression,
//! the Brazilian disc and biaxial compression, each a preset with its own form and run
//! screen, and a validated form mapped back onto the lab's spec.
//!
//! The default sample is small, so a test finishes in a minute or two: 20 × 40 mm (a
//! 20 mm disc) with the study's particles (Dmin 0.28, Dmax 0.42 mm), about 7 000
//! particles. The study's 42 × 84 mm is a matter of typing it in.

use std::path::{Path, PathBuf};

use shearbox::assets::{DEFAULT_MATERIAL, MATERIALS};
use shearbox::labs::biaxial::BiaxialSpec;
use shearbox::labs::brazilian::BrazilianSpec;
use shearbox::labs::common::SampleSpec;
use shearbox::labs::lab::{LabKind, LabSpec};
use shearbox::labs::uniaxial::UniaxialSpec;
use shearbox_ui::{
    ChartLabels, FieldSpec, FormSpec, OrderRule, ParamValues, Preset, RunLayout, RunRequest,
};

/// What the home screen shows of a laboratory test: its preset, description, run screen.
pub trait LabPreset: Sized {
    fn preset_name(self) -> &'static str;
    fn description(self) -> &'static str;
    fn from_preset(name: &str) -> Option<Self>;
    fn layout(self) -> RunLayout;
}

impl LabPreset for LabKind {
    /// The preset's name on the home screen, and so the request's.
    fn preset_name(self) -> &'static str {
        match self {
            LabKind::Uniaxial => "uniaxial-compression",
            LabKind::Brazilian => "brazilian-disc",
            LabKind::Biaxial => "biaxial-compression",
        }
    }

    fn description(self) -> &'static str {
        match self {
            LabKind::Uniaxial => "UCS, E and ν of a 20 × 40 mm sample (study 42 × 84)",
            LabKind::Brazilian => "tensile strength σt of a 20 mm disc (study 42 mm)",
            LabKind::Biaxial => "peak σ1 of a 20 × 40 mm sample at σ3 = 5 MPa",
        }
    }

    fn from_preset(name: &str) -> Option<LabKind> {
        LabKind::ALL.into_iter().find(|k| k.preset_name() == name)
    }

    /// The run screen: its curve with its axis titles, the peak named as the lab names it;
    /// no energy panel (the labs do not keep the ledger) and no single steps (a lab reports
    /// once per record); checkpoints as the shear test has them (`tui::lab`).
    fn layout(self) -> RunLayout {
        let (title, x_title, x_unit, y_unit, peak, level) = match self {
            LabKind::Uniaxial => (
                "axial stress (MPa)",
                "axial strain (%)",
                "%",
                "MPa",
                "peak σ",
                None,
            ),
            LabKind::Biaxial => (
                "axial stress σ1 (MPa)",
                "axial strain (%)",
                "%",
                "MPa",
                "peak σ1",
                Some(("σ3".to_string(), "MPa".to_string())),
            ),
            LabKind::Brazilian => (
                "load (kN/m)",
                "platen displacement (mm)",
                "mm",
                "kN/m",
                "peak F",
                None,
            ),
        };
        RunLayout {
            chart: ChartLabels::new(title, x_title),
            second_chart: None,
            x_min_span: 0.0,
            x_unit: x_unit.into(),
            y_unit: y_unit.into(),
            peak_label: peak.into(),
            level,
            energy: false,
            single_step: false,
            checkpoints: true,
            export: true,
        }
    }
}

/// The form of one lab: its fields and ranges are `labs::fields`, the ones the lab checks
/// its spec against; what depends on more than one field (a specimen at least five
/// particles across, a disc ten, Dmax/Dmin) the lab refuses with the field named.
pub fn form_spec(kind: LabKind) -> FormSpec {
    let mut fields: Vec<FieldSpec> = shearbox::labs::fields::of(kind)
        .into_iter()
        .map(|f| super::scene_form::form_field(f, f.range, default_of(kind, f.path)))
        .collect();
    fields.extend([
        FieldSpec::choice(
            "material",
            "material",
            &MATERIALS.iter().map(|(n, _)| *n).collect::<Vec<_>>(),
            DEFAULT_MATERIAL,
        ),
        FieldSpec::seed(),
    ]);
    FormSpec {
        fields,
        order_rules: vec![OrderRule {
            lower: "dmin_mm".into(),
            upper: "dmax_mm".into(),
        }],
        extent_key: None,
    }
}

/// The form's starting value of `path`: the small sample of this module's header, the
/// study's particles and each lab's platen velocity.
fn default_of(kind: LabKind, path: &str) -> f64 {
    match path {
        "width_mm" | "diameter_mm" => 20.0,
        "height_mm" => 40.0,
        "confining_stress_mpa" => 5.0,
        "dmin_mm" => 0.28,
        "dmax_mm" => 0.42,
        "platen_velocity_m_s" if kind == LabKind::Brazilian => 0.02,
        "platen_velocity_m_s" => 0.05,
        _ => panic!("{path} has no default in the lab form"),
    }
}

/// The home screen's second group.
pub fn ui_presets() -> Vec<Preset> {
    LabKind::ALL
        .into_iter()
        .map(|kind| Preset {
            name: kind.preset_name().into(),
            description: kind.description().into(),
            values: ParamValues::new(),
            form: Some(form_spec(kind)),
            layout: Some(kind.layout()),
        })
        .collect()
}

/// What the form needs to know of a spec before it runs.
pub trait LabSpecEstimate {
    fn particle_estimate(&self) -> usize;
}

impl LabSpecEstimate for LabSpec {
    /// Particles the genesis will make, about.
    fn particle_estimate(&self) -> usize {
        let (area_mm2, porosity, dmin, dmax) = match self {
            LabSpec::Uniaxial(s) => sample_area(&s.sample),
            LabSpec::Biaxial(s) => sample_area(&s.base.sample),
            LabSpec::Brazilian(s) => (
                std::f64::consts::PI / 4.0 * s.diameter_mm * s.diameter_mm,
                0.16,
                s.dmin_mm,
                s.dmax_mm,
            ),
        };
        shearbox::genesis::particle_count(area_mm2 * 1e-6, porosity, dmin * 1e-3, dmax * 1e-3)
    }
}

fn sample_area(s: &SampleSpec) -> (f64, f64, f64, f64) {
    (s.width_mm * s.height_mm, s.porosity, s.dmin_mm, s.dmax_mm)
}

/// A lab to run, with its name (and so its folder `out/<name>`) and the run screen's title.
#[derive(Debug, Clone, PartialEq)]
pub struct LabLaunch {
    pub spec: LabSpec,
    pub name: String,
    pub title: String,
    pub dir: PathBuf,
}

fn float_of(v: &ParamValues, key: &str) -> Result<f64, String> {
    v.float(key)
        .ok_or_else(|| format!("the form sent no number for {key}"))
}

/// `20`, `0.28`, `2.5`: a number as a folder name spells it.
fn num(v: f64) -> String {
    format!("{v}")
}

/// The lab a request asks for, if it asks for one (its preset is a lab's).
pub fn lab_request(req: &RunRequest, out_root: &Path) -> Option<Result<LabLaunch, String>> {
    let kind = LabKind::from_preset(req.preset.as_deref()?)?;
    Some(launch(kind, &req.values, out_root))
}

fn launch(kind: LabKind, v: &ParamValues, out_root: &Path) -> Result<LabLaunch, String> {
    let material_name = v
        .choice("material")
        .ok_or("the form sent no material")?
        .to_string();
    let material = shearbox::assets::material(&material_name).map_err(|e| e.to_string())?;
    let seed = v
        .int("seed")
        .ok_or("the form sent no seed")
        .and_then(|s| u64::try_from(s).map_err(|_| "the seed must not be negative"))?;
    let (dmin, dmax) = (float_of(v, "dmin_mm")?, float_of(v, "dmax_mm")?);
    let velocity = float_of(v, "platen_velocity_m_s")?;
    let particles = format!("d{}-seed{seed}", num(dmin));
    let rectangle = || -> Result<(SampleSpec, String), String> {
        let (w, h) = (float_of(v, "width_mm")?, float_of(v, "height_mm")?);
        Ok((
            SampleSpec {
                width_mm: w,
                height_mm: h,
                dmin_mm: dmin,
                dmax_mm: dmax,
                porosity: 0.16,
                seed,
            },
            format!("{}x{}mm", num(w), num(h)),
        ))
    };
    let (spec, size, shown) = match kind {
        LabKind::Uniaxial => {
            let (sample, size) = rectangle()?;
            let shown = format!("{} × {} mm", num(sample.width_mm), num(sample.height_mm));
            let mut spec = UniaxialSpec::study(material, seed);
            spec.sample = sample;
            spec.platen_velocity_m_s = velocity;
            (LabSpec::Uniaxial(spec), size, shown)
        }
        LabKind::Biaxial => {
            let (sample, size) = rectangle()?;
            let s3 = float_of(v, "confining_stress_mpa")?;
            let shown = format!(
                "{} × {} mm · σ3 {} MPa",
                num(sample.width_mm),
                num(sample.height_mm),
                num(s3)
            );
            let mut base = UniaxialSpec::study(material, seed);
            base.sample = sample;
            base.platen_velocity_m_s = velocity;
            let spec = BiaxialSpec {
                base,
                confining_stress_mpa: s3,
            };
            (
                LabSpec::Biaxial(spec),
                format!("{}MPa-{size}", num(s3)),
                shown,
            )
        }
        LabKind::Brazilian => {
            let d = float_of(v, "diameter_mm")?;
            let mut spec = BrazilianSpec::standard(material, seed);
            spec.diameter_mm = d;
            spec.dmin_mm = dmin;
            spec.dmax_mm = dmax;
            spec.platen_velocity_m_s = velocity;
            (
                LabSpec::Brazilian(spec),
                format!("{}mm", num(d)),
                format!("⌀ {} mm", num(d)),
            )
        }
    };
    // Refused here, before a thread or a folder exists, as `shearbox lab` refuses it.
    spec.validate().map_err(|e| e.to_string())?;
    let mut name = format!("{}-{size}-{particles}", kind.slug());
    if material_name != DEFAULT_MATERIAL {
        name.push_str(&format!("-{material_name}"));
    }
    Ok(LabLaunch {
        title: format!(
            "{} · {shown} · Dmin {} mm · seed {seed}",
            kind.preset_name().replace('-', " "),
            num(dmin)
        ),
        dir: out_root.join(&name),
        name,
        spec,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use shearbox_ui::{FieldKind, Form, ParamValue};

    /// The form's ranges are the lab's own: every numeric field is a `labs::fields` field
    /// with its range, and a value just beyond either end, sent as the form would, is
    /// refused by the lab's check with the field named, before any genesis.
    #[test]
    fn each_lab_form_takes_its_fields_and_ranges_from_the_labs_schema() {
        for kind in LabKind::ALL {
            let spec = form_spec(kind);
            let mut numeric = 0;
            for f in &spec.fields {
                let FieldKind::Float { min, max, .. } = f.kind else {
                    continue;
                };
                numeric += 1;
                let field = shearbox::labs::fields::field(&f.key).expect("a lab field");
                assert_eq!((min, max), (field.range.lo, field.range.hi), "{}", f.key);
                for beyond in [min - 0.5 * min.abs().max(1e-3), max * 1.5] {
                    if !beyond.is_finite() {
                        continue;
                    }
                    let err = launch(
                        kind,
                        &request(kind, &[(&f.key, ParamValue::Float(beyond))]).values,
                        Path::new("out"),
                    )
                    .err()
                    .unwrap_or_else(|| panic!("{kind:?} {} = {beyond} was accepted", f.key));
                    assert!(err.contains(&f.key), "{kind:?} {}: {err}", f.key);
                }
            }
            assert_eq!(numeric, shearbox::labs::fields::of(kind).len(), "{kind:?}");
        }
    }

    fn request(kind: LabKind, edits: &[(&str, ParamValue)]) -> RunRequest {
        let form = Form::new(form_spec(kind));
        let mut values = form.values().expect("the defaults are valid");
        for (k, val) in edits {
            values.insert(k, val.clone());
        }
        RunRequest {
            preset: Some(kind.preset_name().into()),
            values,
        }
    }

    #[test]
    fn each_lab_preset_maps_its_defaults_onto_the_small_sample() {
        let root = Path::new("out");
        let presets = ui_presets();
        assert_eq!(presets.len(), 3);
        for kind in LabKind::ALL {
            let l = lab_request(&request(kind, &[]), root).unwrap().unwrap();
            assert_eq!(l.spec.kind(), kind);
            assert!(l.dir.starts_with("out"), "{}", l.dir.display());
            let estimate = l.spec.particle_estimate();
            assert!((1_000..10_000).contains(&estimate), "{kind:?}: {estimate}");
        }
        let l = lab_request(&request(LabKind::Uniaxial, &[]), root)
            .unwrap()
            .unwrap();
        assert_eq!(l.name, "uniaxial-20x40mm-d0.28-seed1");
        assert_eq!(
            l.title,
            "uniaxial compression · 20 × 40 mm · Dmin 0.28 mm · seed 1"
        );
        let LabSpec::Uniaxial(s) = &l.spec else {
            unreachable!()
        };
        assert_eq!((s.sample.width_mm, s.sample.height_mm), (20.0, 40.0));
        assert_eq!((s.sample.dmin_mm, s.sample.dmax_mm), (0.28, 0.42));
        assert_eq!(s.platen_velocity_m_s, 0.05);
    }

    #[test]
    fn the_studys_full_size_is_a_parameter() {
        let req = request(
            LabKind::Biaxial,
            &[
                ("width_mm", ParamValue::Float(42.0)),
                ("height_mm", ParamValue::Float(84.0)),
                ("confining_stress_mpa", ParamValue::Float(10.0)),
                ("seed", ParamValue::Int(3)),
            ],
        );
        let l = lab_request(&req, Path::new("out")).unwrap().unwrap();
        assert_eq!(l.name, "biaxial-10MPa-42x84mm-d0.28-seed3");
        let LabSpec::Biaxial(s) = &l.spec else {
            unreachable!()
        };
        assert_eq!(
            (s.base.sample.width_mm, s.base.sample.height_mm),
            (42.0, 84.0)
        );
        assert_eq!(s.confining_stress_mpa, 10.0);
        assert_eq!(s.base.sample.seed, 3);

        let req = request(
            LabKind::Brazilian,
            &[("diameter_mm", ParamValue::Float(42.0))],
        );
        let l = lab_request(&req, Path::new("out")).unwrap().unwrap();
        assert_eq!(l.name, "brazilian-42mm-d0.28-seed1");
        assert!(l.title.contains("⌀ 42 mm"), "{}", l.title);
    }

    #[test]
    fn direct_shear_requests_are_not_labs_and_bad_ones_say_why() {
        let shear = RunRequest {
            preset: Some("planar-genesis".into()),
            values: ParamValues::new(),
        };
        assert!(lab_request(&shear, Path::new("out")).is_none());
        let mut req = request(LabKind::Uniaxial, &[]);
        req.values.0.remove("height_mm");
        let err = lab_request(&req, Path::new("out")).unwrap().unwrap_err();
        assert!(err.contains("height_mm"), "{err}");
    }
}
