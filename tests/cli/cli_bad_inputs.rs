//! Bad input through the real binary (issue 14): every case a tester tried, and the next
//! ones they would try, exits non-zero with one line that names the flag or field, the
//! value and what is allowed, before any work starts (no genesis, no files but a probe).
//! Each case ends within a second when refused; a hang would time this test out.

use std::path::PathBuf;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_shearbox");

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shearbox-bad-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `args`; asserts a refusal naming every word of `expect`, before any work.
fn refused(args: &[&str], expect: &[&str]) {
    let o = Command::new(BIN).args(args).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{args:?} was accepted: {err}");
    assert_ne!(o.status.code(), Some(101), "{args:?} panicked: {err}");
    // One line of ours; clap's own refusals add an indented list of the possible values
    // and its usage hint.
    let lines: Vec<&str> = err
        .lines()
        .filter(|l| {
            !l.trim().is_empty()
                && !l.starts_with(' ')
                && !l.starts_with("Usage:")
                && !l.starts_with("For more information")
        })
        .collect();
    assert_eq!(lines.len(), 1, "{args:?}: one line, got {err}");
    for w in expect {
        assert!(err.contains(w), "{args:?}: should name {w:?}: {err}");
    }
    assert!(
        err.len() < 400,
        "{args:?}: a message a person reads, not digits: {err}"
    );
}

#[test]
fn calibration_targets_and_counts_are_checked_in_the_flags_unit() {
    let d = temp_dir("cal");
    let out = d.join("m.toml");
    let out = out.to_str().unwrap();
    for v in ["-1", "0", "nan", "inf", "1e308"] {
        refused(
            &["calibrate", "--ucs-mpa", v, "--out", out],
            &["--ucs-mpa", "MPa"],
        );
        refused(
            &["calibrate", "--e-gpa", v, "--out", out],
            &["--e-gpa", "GPa"],
        );
        refused(
            &["calibrate", "--poisson", v, "--out", out],
            &["--poisson", "(0, 0.5)"],
        );
    }
    refused(&["calibrate", "--seeds", "0", "--out", out], &["--seeds"]);
    refused(
        &["calibrate", "--check-seeds", "0", "--out", out],
        &["--check-seeds"],
    );
    refused(
        &[
            "calibrate",
            "--check-first-seed",
            "18446744073709551615",
            "--out",
            out,
        ],
        &["--check-first-seed", "at most"],
    );
    refused(
        &["calibrate", "--width-mm", "1e308", "--out", out],
        &["--width-mm", "1e308", "[2, 2000] mm"],
    );
    refused(
        &["calibrate", "--out", d.to_str().unwrap()],
        &["--out", "is a folder"],
    );
    for (flag, v) in [
        ("--normal-stiffness", "nan"),
        ("--shear-stiffness", "-3"),
        ("--friction-angle", "90"),
        ("--normal-velocity", "nan"),
        ("--normal-stresses", "-1"),
        ("--max-iterations", "0"),
        ("--start-friction", "0"),
        ("--max-shear-mm", "1e-300"),
    ] {
        let arg = format!("{flag}={v}");
        refused(&["calibrate-joint", &arg, "--out", out], &[flag]);
    }
    assert!(!d.join("m.toml").exists() && !d.join("m.in-progress.toml").exists());
}

#[test]
fn lab_bench_profiles_and_threads_refuse_nonsense() {
    let d = temp_dir("lab");
    let file = d.join("afile");
    std::fs::write(&file, "x").unwrap();
    let out = d.join("lab");
    let out = out.to_str().unwrap();
    refused(
        &["lab", "uniaxial", "--width-mm", "1e308", "--out", out],
        &["--width-mm 1e308", "mm"],
    );
    refused(
        &["lab", "uniaxial", "--dmin-mm", "1e308", "--out", out],
        &["--dmin-mm 1e308"],
    );
    refused(
        &["lab", "uniaxial", "--dmax-mm", "0.2", "--out", out],
        &["--dmax-mm", "Dmin"],
    );
    refused(
        &["lab", "biaxial", "--confining-mpa", "-1", "--out", out],
        &["--confining-mpa"],
    );
    refused(
        &["lab", "uniaxial", "--out", file.to_str().unwrap()],
        &["--out", "is a file"],
    );
    refused(&["bench", "--sizes", "0"], &["--sizes"]);
    refused(&["bench", "--work", "0"], &["--work"]);
    refused(&["bench", "--what", "bogus"], &["bogus"]);
    refused(
        &["bench", "--thread-counts", "0"],
        &["--thread-counts", "[1, 1024]"],
    );
    refused(&["bench", "--code", "avx512"], &["avx512", "both"]);
    refused(&["bench", "--rounds", "0"], &["--rounds 0", "[1, 100]"]);
    refused(
        &["bench", "--rolling-friction", "-0.5"],
        &["--rolling-friction -0.5", "[0, 1]"],
    );
    refused(
        &["study", "ci", "--out", out, "--time-limit", "3x"],
        &["--time-limit", "3x", "2h30m"],
    );
    refused(
        &["study", "ci", "--out", out, "--time-limit=-5m"],
        &["--time-limit", "-5m"],
    );
    refused(
        &["study", "ci", "--out", out, "--time-limit", "5000years"],
        &["--time-limit", "5000years", "366 days"],
    );
    refused(
        &["study", "ci", "--out", out, "--only-what-fits"],
        &["--time-limit"],
    );
    refused(
        &["study", "ci", "--out", out, "--runs-at-once", "0"],
        &["--runs-at-once", "0", "1..=1024"],
    );
    refused(&["--threads", "0", "presets"], &["--threads"]);
    let huge = d.join("huge.csv");
    std::fs::write(&huge, "x_mm,y_mm\n0,0\n50,1e300\n100,0\n").unwrap();
    refused(
        &["profiles", huge.to_str().unwrap()],
        &["y_mm", "1e300", "100000 mm"],
    );
}

#[test]
fn scene_values_that_could_never_finish_are_refused_before_the_genesis() {
    let d = temp_dir("scene");
    let out = d.join("run");
    let out = out.to_str().unwrap();
    for (set, field) in [
        ("test.record_every_mm=1e-300", "test.record_every_mm"),
        ("test.timestep_s=1e-15", "test.timestep_s"),
        ("test.timestep_safety=1e-300", "test.timestep_safety"),
        ("test.shear_velocity_m_s=1e-300", "test.shear_velocity_m_s"),
        ("test.max_shear_mm=1e-300", "test.max_shear_mm"),
        ("test.normal_stress_mpa=-5", "test.normal_stress_mpa"),
    ] {
        refused(
            &["run", "default", "--batch", "--out", out, "--set", set],
            &[field],
        );
    }
    refused(
        &[
            "run",
            "default",
            "--batch",
            "--normal-stress",
            "-5",
            "--out",
            out,
        ],
        &["--normal-stress -5", "(0, 200] MPa"],
    );
    // Nothing was started: not even the folder was taken.
    assert!(!d.join("run").join("scene.toml").exists());
}

#[test]
fn a_folder_holding_another_run_is_refused_before_the_genesis() {
    let d = temp_dir("reuse");
    let out = d.join("run");
    std::fs::create_dir_all(&out).unwrap();
    // Another run's files (any scene, finished).
    std::fs::write(out.join("scene.toml"), "name = \"other\"\n").unwrap();
    std::fs::write(
        out.join("summary.json"),
        "{\"scene\": \"other\", \"finished\": true}",
    )
    .unwrap();
    let o = out.to_str().unwrap();
    refused(
        &["run", "planar-genesis", "--batch", "--out", o],
        &["another run", "--replace"],
    );
    assert_eq!(
        std::fs::read_to_string(out.join("scene.toml")).unwrap(),
        "name = \"other\"\n",
        "the other run's files are untouched"
    );
    refused(&["resume", o], &["checkpoint.json"]);
}

/// A scene's profile file is found beside the scene, whatever the working directory, and
/// the run's scene.toml keeps the path that was found; a missing one is refused naming the
/// path that was tried.
#[test]
fn a_scene_profile_resolves_beside_the_scene_and_a_missing_one_names_the_path_tried() {
    let d = temp_dir("profile-beside");
    std::fs::write(
        d.join("bump.csv"),
        "x_mm,y_mm\n0,0\n10,0.5\n20,0\n30,0.5\n40,0\n",
    )
    .unwrap();
    let scene = |profile: &str| {
        format!(
            "name = \"beside\"\nquality = \"draft\"\n[specimen]\nlength_mm = 20.0\nheight_mm = 8.0\n\
             dmin_mm = 0.5\ndmax_mm = 0.75\n[joint]\nprofile = \"{profile}\"\nmethod = \"smooth-joint\"\n\
             [test]\nmax_shear_mm = 0.05\n"
        )
    };
    std::fs::write(d.join("missing.toml"), scene("nothere.csv")).unwrap();
    std::fs::write(d.join("found.toml"), scene("bump.csv")).unwrap();
    let tried = d.join("nothere.csv");
    refused(
        &[
            "run",
            d.join("missing.toml").to_str().unwrap(),
            "--batch",
            "--out",
            d.join("o1").to_str().unwrap(),
        ],
        &["joint.profile", tried.to_str().unwrap()],
    );
    // Run from another directory: the profile beside the scene is the one used.
    let out = d.join("o2");
    let o = Command::new(BIN)
        .current_dir(std::env::temp_dir())
        .args(["--threads", "1", "run"])
        .arg(d.join("found.toml"))
        .args(["--batch", "--quiet", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let written = std::fs::read_to_string(out.join("scene.toml")).unwrap();
    let found = d.join("bump.csv");
    assert!(
        written.contains(found.to_str().unwrap()),
        "the run's scene names the profile it used: {written}"
    );
}

/// The joint flags are refused naming the flag, the value and what is allowed.
#[test]
fn run_profile_and_method_flags_refuse_nonsense() {
    let d = temp_dir("joint-flags");
    let out = d.join("o");
    let out = out.to_str().unwrap();
    refused(
        &[
            "run", "default", "--batch", "--method", "glue", "--out", out,
        ],
        &["--method glue", "bond-removal", "smooth-joint", "genesis"],
    );
    refused(
        &[
            "run",
            "default",
            "--batch",
            "--profile",
            "nope",
            "--out",
            out,
        ],
        &["joint.profile", "nope", "sawtooth15"],
    );
    refused(
        &["presets", "--show", "nothere"],
        &["nothere", "not an embedded preset"],
    );
}
