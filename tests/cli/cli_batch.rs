//! The command-line contract (issues 4 and 8), through the real binary: the result files
//! and their columns, one clear error line for bad input, and Ctrl-C in batch mode leaving
//! a checkpoint and valid partial results from which `resume` finishes the run exactly as
//! an uninterrupted one (also across thread counts).

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_shearbox");

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shearbox-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A small, coarse saw-tooth scene: seconds of genesis, a few seconds of shear.
fn scene(dir: &Path) -> PathBuf {
    let p = dir.join("scene.toml");
    std::fs::write(
        &p,
        "name = \"cli\"\nquality = \"draft\"\n[specimen]\nlength_mm = 40.0\nheight_mm = 16.0\n\
         [joint]\nprofile = \"sawtooth25\"\nmethod = \"genesis\"\n[test]\nnormal_stress_mpa = 2.0\nmax_shear_mm = 1.6\n",
    )
    .unwrap();
    p
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn batch_run_writes_the_promised_files_and_columns() {
    let d = temp_dir("files");
    let out = d.join("out");
    let st = Command::new(BIN)
        .args([
            "run",
            scene(&d).to_str().unwrap(),
            "--batch",
            "--max-shear-mm",
            "0.3",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let header = read(&out.join("history.csv"))
        .lines()
        .next()
        .unwrap()
        .to_string();
    for col in [
        "shear_disp_mm",
        "shear_stress_mpa",
        "normal_disp_mm",
        "normal_stress_mpa",
        "cracks_tensile",
        "cracks_shear",
    ] {
        assert!(
            header.split(',').any(|c| c == col),
            "history.csv lacks {col}: {header}"
        );
    }
    let summary: serde_json::Value =
        serde_json::from_str(&read(&out.join("summary.json"))).unwrap();
    for key in [
        "peak_shear_stress_mpa",
        "shear_disp_at_peak_mm",
        "peak_dilation_deg",
        "residual_shear_stress_mpa",
        "cracks_tensile",
        "cracks_shear",
        "particles",
        "steps",
        "wall_seconds",
    ] {
        assert!(
            summary.get(key).is_some_and(|v| v.is_number()),
            "summary.json lacks {key}"
        );
    }
    assert_eq!(summary["finished"], true);
}

#[test]
fn bad_input_exits_nonzero_with_one_line_naming_the_field() {
    for (args, word) in [
        (vec!["run", "nope-genesis", "--batch"], "nope-genesis"),
        (
            vec!["run", "planar-genesis", "--batch", "--quality", "ultra"],
            "--quality",
        ),
        (
            vec!["run", "planar-genesis", "--batch", "--max-shear-mm", "0"],
            "--max-shear-mm",
        ),
        (
            vec!["run", "planar-genesis", "--batch", "--max-shear-mm", "90"],
            "max_shear_mm",
        ),
        (
            vec!["run", "tests/scenes/bad/nan_velocity.toml", "--batch"],
            "shear_velocity_m_s",
        ),
    ] {
        let o = Command::new(BIN).args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?} should fail");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: one line: {err}");
        assert!(err.contains(word), "{args:?}: should name {word}: {err}");
    }
}

/// A flag that changes σn changes what the run says it is: the header, the scene.toml's
/// description and the summary state the σn that ran, not the preset's 1 MPa.
/// A 24 mm × 14 mm planar genesis test at draft, 0.05 mm of shear, with `extra` flags.
fn small_planar(extra: &[&str], out: &Path) -> std::process::Output {
    Command::new(BIN)
        .args(["run", "planar-genesis", "--batch", "--quality", "draft"])
        .args(["--max-shear-mm", "0.05"])
        .args([
            "--set",
            "specimen.length_mm=24",
            "--set",
            "specimen.height_mm=14",
        ])
        .args(extra)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

#[test]
fn an_overridden_normal_stress_is_what_the_run_says_it_ran() {
    let d = temp_dir("caption");
    let out = d.join("out");
    let o = small_planar(&["--normal-stress", "2"], &out);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let header = err.lines().next().unwrap();
    assert!(
        header.contains("CNL 2 MPa") && !header.contains("CNL 1 MPa"),
        "{header}"
    );
    assert!(header.contains("draft quality, seed 1"), "{header}");
    // Before any work, what it will cost (docs/cost.md).
    let estimate = err.lines().nth(1).unwrap();
    assert!(
        estimate.starts_with("  estimate: about") && estimate.contains("on this machine"),
        "{estimate}"
    );
    let scene: toml::Value = toml::from_str(&read(&out.join("scene.toml"))).unwrap();
    assert!(
        scene["description"].as_str().unwrap().contains("CNL 2 MPa"),
        "{scene}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&read(&out.join("summary.json"))).unwrap();
    assert_eq!(summary["normal_stress_mpa"], 2.0);
    // How closely σn held its 2 MPa while shearing, in the summary and, from the history
    // alone, by `measure`: one function over the same records (history.csv round-trips
    // every f64), so the same numbers exactly.
    let hold = &summary["normal_stress_hold"];
    let (rms, max, within) = (
        hold["rms_percent"].as_f64().unwrap(),
        hold["max_percent"].as_f64().unwrap(),
        hold["within_one_percent"].as_f64().unwrap(),
    );
    assert!(
        0.0 <= rms && rms <= max && (0.0..=1.0).contains(&within),
        "{hold}"
    );
    let m = Command::new(BIN)
        .arg("measure")
        .arg(&out)
        .args(["--normal-stress", "2"])
        .output()
        .unwrap();
    assert!(m.status.success(), "{}", String::from_utf8_lossy(&m.stderr));
    let measured: serde_json::Value = serde_json::from_slice(&m.stdout).unwrap();
    assert_eq!(&measured["normal_stress_hold"], hold);
    for (args, word) in [
        (
            vec!["--normal-stress", "0"],
            "--normal-stress 0: must lie in (0, 200] MPa",
        ),
        (vec!["--cns-stiffness", "1"], "--normal-stress"),
    ] {
        let m = Command::new(BIN)
            .arg("measure")
            .arg(&out)
            .args(&args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&m.stderr);
        assert!(!m.status.success() && err.contains(word), "{args:?}: {err}");
    }

    // --quiet: the result line alone, no header, estimate or progress.
    let quiet = d.join("quiet");
    let o = small_planar(&["--quiet"], &quiet);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.lines().all(|l| l.starts_with("warning:")),
        "only warnings may print: {err}"
    );
    assert!(String::from_utf8_lossy(&o.stdout).contains("peak τ"));
}

/// Starts the README's main job and sends Ctrl-C once `lines` lines of stderr are out;
/// returns the exit code, the lines before and after, and the run folder.
fn interrupt_after(tag: &str, lines: usize) -> (Option<i32>, Vec<String>, Vec<String>, PathBuf) {
    let d = temp_dir(tag);
    let out = d.join("out");
    let mut child = Command::new(BIN)
        .args(["run", "default", "--batch", "--quality", "draft", "--out"])
        .arg(&out)
        .stderr(Stdio::piped())
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let pid = child.id().to_string();
    let mut err = BufReader::new(child.stderr.take().unwrap());
    let mut before = Vec::new();
    for _ in 0..lines {
        let mut l = String::new();
        err.read_line(&mut l).unwrap();
        before.push(l);
    }
    Command::new("kill").args(["-INT", &pid]).status().unwrap();
    let rest: Vec<String> = err.lines().map(|l| l.unwrap()).collect();
    let status = child.wait().unwrap();
    (status.code(), before, rest, out)
}

/// Ctrl-C during the genesis is acted on within a block of steps, not when the genesis
/// ends: nothing to checkpoint yet, exit 130, only the scene in the folder.
#[test]
fn ctrl_c_during_the_genesis_stops_it() {
    // Line 1 is the header, line 2 the estimate: the genesis has begun.
    let (code, before, rest, out) = interrupt_after("genesis-int", 2);
    assert!(before[1].contains("estimate:"), "{before:?}");
    assert_eq!(code, Some(130), "{before:?}{rest:?}");
    assert!(
        rest.iter()
            .any(|l| l.contains("interrupted during the genesis")),
        "{rest:?}"
    );
    assert!(
        !rest.iter().any(|l| l.contains("specimen ready")),
        "the genesis ran to its end: {rest:?}"
    );
    let files: Vec<_> = std::fs::read_dir(&out).unwrap().collect();
    assert_eq!(files.len(), 1, "only scene.toml");
}

/// Ctrl-C straight after the header lands in the cost estimate's timing (or, on a fast
/// machine, the genesis): either way a clean stop with exit 130, never a panic.
#[test]
fn ctrl_c_during_the_estimate_is_a_clean_stop() {
    let (code, before, rest, out) = interrupt_after("estimate-int", 1);
    assert_eq!(code, Some(130), "{before:?}{rest:?}");
    assert!(
        rest.iter().any(|l| l.contains("interrupted during")),
        "{rest:?}"
    );
    assert!(!rest.iter().any(|l| l.contains("panicked")), "{rest:?}");
    let files: Vec<_> = std::fs::read_dir(&out).unwrap().collect();
    assert_eq!(files.len(), 1, "only scene.toml");
}

#[test]
fn ctrl_c_checkpoints_and_resume_matches_an_uninterrupted_run() {
    let d = temp_dir("resume");
    let sc = scene(&d);
    let whole = d.join("whole");
    let st = Command::new(BIN)
        .args([
            "--threads",
            "1",
            "run",
            sc.to_str().unwrap(),
            "--batch",
            "--out",
            whole.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );

    let cut = d.join("cut");
    let mut child = Command::new(BIN)
        .args([
            "--threads",
            "2",
            "run",
            sc.to_str().unwrap(),
            "--batch",
            "--out",
            cut.to_str().unwrap(),
        ])
        .stderr(Stdio::piped())
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let pid = child.id().to_string();
    let err = BufReader::new(child.stderr.take().unwrap());
    let mut interrupted = false;
    let mut log = Vec::new();
    for line in err.lines() {
        let line = line.unwrap();
        if !interrupted && line.contains("Shearing") {
            // A scheduler's kill or a shutdown: SIGTERM is handled as Ctrl-C's SIGINT is.
            Command::new("kill").args(["-TERM", &pid]).status().unwrap();
            interrupted = true;
        }
        log.push(line);
    }
    let status = child.wait().unwrap();
    assert!(interrupted, "never saw the shearing phase: {log:?}");
    assert_eq!(status.code(), Some(130), "{log:?}");
    assert!(cut.join("checkpoint.json").exists());
    let partial: serde_json::Value =
        serde_json::from_str(&read(&cut.join("summary.json"))).unwrap();
    assert_eq!(partial["finished"], false);
    assert!(read(&cut.join("history.csv")).lines().count() >= 2);

    let st = Command::new(BIN)
        .args(["resume", cut.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    assert_eq!(
        read(&whole.join("history.csv")),
        read(&cut.join("history.csv")),
        "resumed history differs"
    );
    assert_eq!(
        read(&whole.join("cracks.csv")),
        read(&cut.join("cracks.csv"))
    );
}

/// `presets --show NAME` prints the preset as a complete scene that parses back to the
/// same scene; a scene file comes out with every default filled in.
#[test]
fn presets_show_prints_a_scene_to_start_from() {
    let o = Command::new(BIN)
        .args(["presets", "--show", "default"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    let shown = shearbox::scene::Scene::parse(&text, "shown").unwrap();
    assert_eq!(shown, shearbox::scene::presets::preset("default").unwrap());
    let d = temp_dir("show");
    let o = Command::new(BIN)
        .args(["presets", "--show"])
        .arg(scene(&d))
        .output()
        .unwrap();
    let text = String::from_utf8(o.stdout).unwrap();
    // Defaults the file left out are written out.
    for key in [
        "timestep_safety = 0.8",
        "damping = 0.7",
        "loading = \"cnl\"",
    ] {
        assert!(text.contains(key), "{key} missing from:\n{text}");
    }
}

/// `run --profile NAME --method METHOD` is what the run ran: its scene.toml says so.
#[test]
fn run_profile_and_method_flags_set_the_joint() {
    let d = temp_dir("profile-flag");
    let out = d.join("out");
    let o = Command::new(BIN)
        .args(["--threads", "1", "run"])
        .arg(scene(&d))
        .args([
            "--batch",
            "--quiet",
            "--profile",
            "planar",
            "--method",
            "smooth-joint",
            "--max-shear-mm",
            "0.05",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let ran = shearbox::scene::Scene::parse(&read(&out.join("scene.toml")), "ran").unwrap();
    assert_eq!(ran.joint.profile, "planar");
    assert_eq!(
        ran.joint.method,
        shearbox::scene::schema::Method::SmoothJoint
    );
}

#[test]
fn the_animation_flag_writes_a_gif_and_no_figures_means_none() {
    let d = temp_dir("animation");
    let st = small_planar(&["--animation"], &d.join("gif"));
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let gif = std::fs::read(d.join("gif").join("animation.gif")).unwrap();
    assert!(gif.starts_with(b"GIF89a"), "not a GIF");
    // One graphic control block per frame: more than one frame, at most the 40 intervals'
    // 41 (a frame is taken at most once per block of steps).
    let frames = gif.windows(3).filter(|w| *w == [0x21, 0xF9, 0x04]).count();
    assert!((2..=41).contains(&frames), "{frames} frames");
    // The scene asking for an animation, the flag asking for no figures: none at all.
    let st = small_planar(
        &["--set", "output.animation=true", "--no-figures"],
        &d.join("none"),
    );
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let pictures: Vec<_> = std::fs::read_dir(d.join("none"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.ends_with(".png") || n.ends_with(".gif") || n.ends_with(".svg"))
        .collect();
    assert!(pictures.is_empty(), "--no-figures wrote {pictures:?}");
}

#[test]
fn run_help_and_the_readme_state_each_preset_s_measured_error_from_the_committed_frontier() {
    // Issue 16, item 7: `--help` says what the frontier measured for draft, standard and
    // paper, in the report's own sentences, read from the committed frontier.csv; a help
    // that drifted from the report would fail here.
    use shearbox::scene::Quality;
    use shearbox::study::frontier_presets::{preset_sentence, read_presets};
    let csv = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/studies/revision-1/frontier/frontier.csv"),
    )
    .unwrap();
    let rows = read_presets(&csv).unwrap();
    // The committed frontier marks the draft and standard presets' variants.
    assert!(rows.iter().any(|r| r.preset == "draft"), "{rows:?}");
    assert!(rows.iter().any(|r| r.preset == "standard"), "{rows:?}");
    let o = Command::new(BIN).args(["run", "--help"]).output().unwrap();
    assert!(o.status.success());
    let help = String::from_utf8_lossy(&o.stdout);
    // The README's "Quality presets" list says the same (rebuilt with the report).
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    for q in Quality::ALL {
        let sentence = preset_sentence(q, &rows);
        assert!(help.contains(&sentence), "help lacks {sentence:?}:\n{help}");
        assert!(
            readme.contains(&format!("- {sentence}\n")),
            "README.md lacks the line \"- {sentence}\""
        );
    }
    // The short help (-h) stays one line.
    let o = Command::new(BIN).args(["run", "-h"]).output().unwrap();
    let short = String::from_utf8_lossy(&o.stdout);
    assert!(
        !short.contains("not measured") && !short.contains("min a test"),
        "{short}"
    );
}

/// `bench --rounds` runs every configuration once a round and reads its ratios from the
/// rounds' median times: each round's rows are there, and the summary says what it is of.
#[test]
fn the_engine_bench_in_rounds_prints_each_round_and_the_medians() {
    let o = Command::new(BIN)
        .args([
            "bench",
            "--what",
            "engine",
            "--sizes",
            "300",
            "--work",
            "6000",
            "--rounds",
            "3",
            "--code",
            "baseline",
            "--thread-counts",
            "1,2",
        ])
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{out}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    for r in 1..=3 {
        assert!(out.contains(&format!("round {r} of 3")), "{out}");
    }
    let rows = out
        .lines()
        .filter(|l| l.trim_start().starts_with("300 "))
        .count();
    assert_eq!(rows, 6, "three rounds of two thread counts: {out}");
    assert!(out.contains("speed-up 1 → 2 threads at 300: "), "{out}");
    assert!(out.contains("median of 3 rounds"), "{out}");
}
