//! Study files: good and bad fixtures side by side (tests/studies/good, tests/studies/bad).
//! Each bad file says on its first line, `# expect: a | b`, what its error must contain:
//! the file, the field, the value and what is allowed.

use std::path::Path;

use shearbox::labs::direct_shear::NormalLoading;
use shearbox::specimens::JointMethod;
use shearbox::study::{Plan, presets};

fn plan_of(path: &Path) -> Result<Plan, shearbox::study::StudyError> {
    let file = path.display().to_string();
    let (spec, file) = presets::load(&file)?;
    Plan::new(spec, &file)
}

#[test]
fn bad_study_files_are_refused_with_the_field_the_value_and_the_range() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/studies/bad");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let expect = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect: "))
            .unwrap_or_else(|| panic!("{} lacks its '# expect:' line", path.display()));
        let err = match plan_of(&path) {
            Ok(_) => panic!("{} was accepted", path.display()),
            Err(e) => e.to_string(),
        };
        for needle in expect.split(" | ") {
            assert!(
                err.contains(needle.trim()),
                "{}: error {err:?} lacks {needle:?}",
                path.display()
            );
        }
        seen += 1;
    }
    assert!(seen >= 10, "only {seen} bad fixtures");
}

#[test]
fn a_good_file_reaches_every_run_scene_with_its_overrides() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/studies/good/overrides.toml");
    let plan = plan_of(&path).unwrap();
    assert_eq!(plan.runs.len(), 2 * 2 * 2);
    assert_eq!(plan.runs[0].name, "planar-bond-removal-sn0.5-seed1");
    assert_eq!(plan.runs[7].name, "jrc4-6-bond-removal-sn2-seed2");
    for r in &plan.runs {
        let s = &r.spec;
        assert_eq!((s.specimen.length_mm, s.specimen.height_mm), (100.0, 30.0));
        assert_eq!(s.specimen.porosity, 0.18);
        assert_eq!((s.specimen.dmin_mm, s.specimen.dmax_mm), (0.8, 1.2));
        assert_eq!(s.max_shear_mm, 2.0);
        assert_eq!(s.shear_velocity_m_s, 0.4);
        assert_eq!(
            s.loading,
            NormalLoading::Cns {
                stiffness_mpa_per_mm: 2.0
            }
        );
        assert_eq!(
            s.specimen.method,
            JointMethod::BondRemoval {
                band_width_mm: 2.0,
                joint_friction: 0.15
            }
        );
        assert_eq!(s.timestep, shearbox::TimeStep::Auto { safety: 0.5 });
        assert_eq!(s.specimen.seed, r.seed);
        assert_eq!(s.normal_stress_mpa, r.normal_stress_mpa);
    }
    assert_eq!(plan.spec.criteria.jcs(), 20.0);
    assert_eq!(plan.spec.criteria.n(), 27.4 / 3.0);
    assert_eq!(plan.groups().len(), 2);
}

#[test]
fn the_command_lists_the_embedded_studies_and_names_a_bad_file() {
    let exe = env!("CARGO_BIN_EXE_shearbox");
    let out = std::process::Command::new(exe)
        .args(["study", "--list"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for name in ["sawtooth", "jrc", "bond-removal", "smooth-joint", "ci"] {
        assert!(
            text.lines().any(|l| l.starts_with(&format!("{name}\t"))),
            "{text}"
        );
    }
    let bad = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/studies/bad/bad-quality.toml");
    let out = std::process::Command::new(exe)
        .args(["study", bad.to_str().unwrap(), "--out"])
        .arg(std::env::temp_dir().join("shearbox-never-written"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("quality = \"fast\" is invalid"), "{err}");
}
