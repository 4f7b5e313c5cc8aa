//! The embedded scenes: every case of the study, named `<profile>-<method>` so scripts can
//! address them, and `default`, the main job of the README.

use super::{JointSection, Method, OutputSection, Quality, Scene, SpecimenSection, TestSection};

pub const PROFILES: &[&str] = &[
    "planar",
    "sawtooth15",
    "sawtooth25",
    "sawtooth35",
    "jrc0-2",
    "jrc2-4",
    "jrc4-6",
    "jrc6-8",
    "jrc8-10",
    "jrc10-12",
    "jrc12-14",
    "jrc14-16",
    "jrc16-18",
    "jrc18-20",
];

pub const METHODS: &[&str] = &["bond-removal", "smooth-joint", "genesis"];

/// The main job: a saw-tooth 15° joint by shear box genesis at 1 MPa, with figures.
pub const DEFAULT: &str = "default";

fn describe(profile: &str, method: &str) -> String {
    format!(
        "{}, {}, CNL 1 MPa",
        profile_label(profile),
        method_label(method)
    )
}

fn profile_label(profile: &str) -> String {
    match profile {
        "planar" => "planar joint".to_string(),
        p if p.starts_with("sawtooth") && p[8..].parse::<f64>().is_ok() => {
            format!("saw-tooth joint, base angle {}°", &p[8..])
        }
        p if p.starts_with("jrc") && crate::joints::builtin(p).is_some() => {
            format!("synthetic JRC {} profile", &p[3..])
        }
        // A profile file: its name without the folders and the extension.
        p => format!(
            "profile {}",
            std::path::Path::new(p)
                .file_stem()
                .map_or(p.into(), |s| s.to_string_lossy())
        ),
    }
}

fn method_label(method: &str) -> &'static str {
    match method {
        "bond-removal" => "bond removal",
        "smooth-joint" => "smooth joint in one assembly",
        _ => "shear box genesis",
    }
}

/// What the scene runs, from its own fields: the caption of its figures, and its
/// description once an override has changed what the preset's text says.
pub fn caption(scene: &Scene) -> String {
    format!(
        "{}, {}, {} {} MPa",
        profile_label(&scene.joint.profile),
        method_label(scene.joint.method.name()),
        scene.test.loading.label(),
        crate::labs::limits::show(scene.test.normal_stress_mpa)
    )
}

pub fn names() -> Vec<String> {
    let mut v = vec![DEFAULT.to_string()];
    for p in PROFILES {
        for m in METHODS {
            v.push(format!("{p}-{m}"));
        }
    }
    v
}

pub fn preset(name: &str) -> Option<Scene> {
    if name == DEFAULT {
        let mut s = preset("sawtooth15-genesis")?;
        s.name = DEFAULT.to_string();
        s.description = "saw-tooth 15° joint by shear box genesis, CNL 1 MPa, with figures (the README's main job)".into();
        s.output.figures = true;
        return Some(s);
    }
    let (profile, method) = METHODS
        .iter()
        .find_map(|m| name.strip_suffix(&format!("-{m}")).map(|p| (p, *m)))?;
    if !PROFILES.contains(&profile) {
        return None;
    }
    Some(Scene {
        name: name.to_string(),
        description: describe(profile, method),
        seed: 1,
        quality: Quality::Standard,
        specimen: SpecimenSection::default(),
        joint: JointSection {
            profile: profile.to_string(),
            method: Method::parse(method).expect("METHODS are the Method names"),
            band_width_mm: None,
            joint_friction: 0.005,
            sj_normal_stiffness_mpa_per_mm: None,
            sj_shear_stiffness_mpa_per_mm: None,
            sj_friction: None,
            sj_spin: false,
            sj_orientation_mm: None,
        },
        test: TestSection::default(),
        output: OutputSection::default(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_preset_methods_are_the_schema_methods() {
        let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
        assert_eq!(METHODS, names.as_slice());
    }

    #[test]
    fn every_preset_resolves_and_is_named_profile_method() {
        let names = names();
        assert_eq!(names.len(), 1 + PROFILES.len() * METHODS.len());
        for n in &names {
            let s = preset(n).unwrap();
            assert_eq!(&s.name, n);
            s.resolve(n).unwrap();
        }
        assert!(preset("jrc16-18-genesis").is_some());
        assert!(preset("jrc16-18-nothing").is_none());
    }

    #[test]
    fn a_run_folder_names_the_servo_integral_a_run_used() {
        // The integral time a run used is in its scene.toml, whichever quality chose it,
        // and reading that file back runs the same servo; 2 000 steps at standard and
        // paper stays out, as every build before draft's shorter default wrote it, so
        // those runs keep their ids (docs/studies/revision-1/ holds them).
        let steps = |quality: Quality, set: Option<f64>| {
            let mut s = preset("sawtooth25-genesis").unwrap();
            s.quality = quality;
            s.test.servo_integral_steps = set;
            let text = s.run_toml().unwrap();
            let back = Scene::parse(&text, "scene.toml").unwrap();
            let ran = back.resolve("scene.toml").unwrap().servo_integral_steps;
            assert_eq!(ran, s.resolve("x").unwrap().servo_integral_steps);
            (back.test.servo_integral_steps, ran)
        };
        assert_eq!(steps(Quality::Standard, None), (None, 2000.0));
        assert_eq!(steps(Quality::Paper, Some(2000.0)), (None, 2000.0));
        assert_eq!(steps(Quality::Standard, Some(100.0)), (Some(100.0), 100.0));
        assert_eq!(steps(Quality::Draft, None), (Some(100.0), 100.0));
        assert_eq!(steps(Quality::Draft, Some(2000.0)), (Some(2000.0), 2000.0));
        assert_eq!(steps(Quality::Draft, Some(0.0)), (Some(0.0), 0.0));
    }

    #[test]
    fn a_preset_round_trips_through_toml() {
        let s = preset("sawtooth25-bond-removal").unwrap();
        let text = toml::to_string(&s).unwrap();
        assert_eq!(Scene::parse(&text, "x").unwrap(), s);
    }
}
