//! Studies on a cluster (issue 17; docs/studies/cluster.md): a small study run in one go,
//! run as two parts into two folders and merged, and run as the per-run commands of
//! `--list` side by side in one folder gives the same runs and the same report; a merge
//! refuses folders of another study or scene and names the runs it lacks; bad `--shard`
//! values are refused before any work.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};

/// Three draft runs (one specimen at three normal stresses) on the smallest specimen a
/// draft genesis allows (height 10 Dmax): the machinery is under test, not the physics.
const STUDY: &str = "name = \"cluster\"\nquality = \"draft\"\nprofiles = [\"planar\"]\n\
    methods = [\"bond-removal\"]\nnormal_stresses_mpa = [0.5, 1.0, 2.0]\nmax_shear_mm = 0.3\n\
    checkpoint_every_mm = 0.0\n[specimen]\nlength_mm = 30.0\nheight_mm = 12.0\n";

const RUNS: [&str; 3] = [
    "planar-bond-removal-sn0.5-seed1",
    "planar-bond-removal-sn1-seed1",
    "planar-bond-removal-sn2-seed1",
];

/// The report's tables and text, which a merge must write as the run in one go does.
const TABLES: [&str; 6] = [
    "results.csv",
    "envelopes.csv",
    "findings.csv",
    "results.md",
    "envelopes.md",
    "REPORT.md",
];

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shearbox-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_shearbox"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn succeeded(what: &str, child: Child) -> Output {
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{what} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// results.csv without its `wall_seconds` column: a measured time, the one number of a
/// run that is not a function of its scene.
fn without_wall_seconds(csv: &[u8]) -> String {
    let text = String::from_utf8(csv.to_vec()).unwrap();
    assert!(
        !text.contains('"'),
        "a quoted field: split on commas no longer holds"
    );
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let wall = header.iter().position(|c| *c == "wall_seconds").unwrap();
    text.lines()
        .map(|l| {
            let mut f: Vec<&str> = l.split(',').collect();
            f.remove(wall);
            f.join(",")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn history(study: &Path, run: &str) -> Vec<u8> {
    read(&study.join("runs").join(run).join("history.csv"))
}

fn run_folders(study: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(study.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn a_study_in_parts_merged_and_as_listed_commands_reports_as_in_one_go() {
    let d = temp_dir("cluster");
    let spec = d.join("cluster.toml");
    std::fs::write(&spec, STUDY).unwrap();
    let (a, b1, b2, c, l) = (
        d.join("a"),
        d.join("b1"),
        d.join("b2"),
        d.join("c"),
        d.join("listed"),
    );

    let listed = succeeded(
        "--list",
        spawn(&["study", s(&spec), "--list", "--out", s(&l)]),
    );
    let lines: Vec<String> = String::from_utf8(listed.stdout)
        .unwrap()
        .lines()
        .map(String::from)
        .collect();
    assert_eq!(lines.len(), RUNS.len(), "{lines:?}");
    for (k, line) in lines.iter().enumerate() {
        assert!(line.ends_with(&format!("--shard {}/3", k + 1)), "{line}");
    }
    assert!(!l.exists(), "--list writes nothing");

    // All at once: the study in one go (A), its two parts in two folders (B1: the first
    // run, B2: the other two), and the listed commands side by side in one folder.
    let t0 = std::time::Instant::now();
    let mut jobs = vec![
        ("one go", spawn(&["study", s(&spec), "--out", s(&a)])),
        (
            "part 1/2",
            spawn(&["study", s(&spec), "--shard", "1/2", "--out", s(&b1)]),
        ),
        (
            "part 2/2",
            spawn(&["study", s(&spec), "--shard", "2/2", "--out", s(&b2)]),
        ),
    ];
    for line in &lines {
        let sh = Command::new("sh")
            .args(["-c", line])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        jobs.push(("a listed command", sh));
    }
    for (what, job) in jobs {
        succeeded(what, job);
    }
    eprintln!(
        "cluster study, every way at once: {:.1} s",
        t0.elapsed().as_secs_f64()
    );

    // The parts wrote their runs, nothing else of the report; a lock is held only while
    // a run runs, and the folder's specimens went once all its runs had finished.
    assert_eq!(run_folders(&b1), [RUNS[0]]);
    assert_eq!(run_folders(&b2), [RUNS[1], RUNS[2]]);
    assert_eq!(run_folders(&l), RUNS);
    for part in [&b1, &b2, &l] {
        for f in TABLES {
            assert!(!part.join(f).exists(), "a part wrote {f}");
        }
    }
    assert!(!l.join("specimens").exists());
    for run in RUNS {
        assert!(!l.join("runs").join(run).join("run.lock").exists());
        // Runs are deterministic: the same history whichever way it was run.
        assert!(
            history(&a, run) == history(&l, run),
            "{run}: listed ≠ one go"
        );
    }

    let merged = succeeded(
        "--merge",
        spawn(&["study", s(&spec), "--merge", s(&b1), s(&b2), "--out", s(&c)]),
    );
    let said = String::from_utf8_lossy(&merged.stderr);
    assert!(said.contains("merged 3 run(s)"), "{said}");
    assert_eq!(run_folders(&c), RUNS);
    for f in TABLES {
        let (one, parts) = (read(&a.join(f)), read(&c.join(f)));
        if f == "results.csv" {
            assert_eq!(without_wall_seconds(&one), without_wall_seconds(&parts));
        } else {
            assert!(
                one == parts,
                "{f} of the merge differs from the one-go run's"
            );
        }
    }
    for fig in std::fs::read_dir(a.join("figures")).unwrap() {
        let name = fig.unwrap().file_name();
        let p = Path::new("figures").join(&name);
        assert!(read(&a.join(&p)) == read(&c.join(&p)), "{}", p.display());
    }

    // A part's own folder can be the target: its run is kept, the others are copied.
    let again = succeeded(
        "a second merge",
        spawn(&[
            "study",
            s(&spec),
            "--merge",
            s(&b2),
            s(&b1),
            "--out",
            s(&b1),
        ]),
    );
    assert!(String::from_utf8_lossy(&again.stderr).contains("merged 2 run(s)"));
    assert_eq!(
        without_wall_seconds(&read(&b1.join("results.csv"))),
        without_wall_seconds(&read(&a.join("results.csv")))
    );

    refusals(&d, &spec, &b1, &b2);
    std::fs::remove_dir_all(&d).unwrap();
}

/// A merge of a folder missing runs names them and still writes the report of the
/// others; folders of another study or another scene are refused before any copy.
fn refusals(d: &Path, spec: &Path, b1: &Path, b2: &Path) {
    let part = d.join("only-part-2");
    let out = spawn(&["study", s(spec), "--merge", s(b2), "--out", s(&part)])
        .wait_with_output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        err.contains("1 run(s) are finished in none of the folders"),
        "{err}"
    );
    assert!(err.contains(RUNS[0]), "{err}");
    let report = std::fs::read_to_string(part.join("REPORT.md")).unwrap();
    assert!(report.contains("runs finished: 2 of 3"), "{report}");

    // A run of another scene under this study's run name: the study file changed.
    let other_scene = d.join("other-scene");
    let from = b2.join("runs").join(RUNS[1]);
    let to = other_scene.join("runs").join(RUNS[1]);
    std::fs::create_dir_all(&to).unwrap();
    for f in ["history.csv", "cracks.csv", "summary.json"] {
        std::fs::copy(from.join(f), to.join(f)).unwrap();
    }
    let scene = std::fs::read_to_string(from.join("scene.toml")).unwrap();
    let edited = scene.replace("max_shear_mm = 0.3", "max_shear_mm = 0.2");
    assert_ne!(scene, edited, "scene.toml lacks max_shear_mm = 0.3");
    std::fs::write(to.join("scene.toml"), edited).unwrap();
    // A run folder no run of this study has.
    let other_study = d.join("other-study");
    std::fs::create_dir_all(other_study.join("runs/sawtooth15-genesis-sn1-seed1")).unwrap();

    for (folder, needle) in [
        (&other_scene, "another scene than this study's"),
        (&other_study, "is not a run of study `cluster`"),
    ] {
        let target = d.join("never-merged");
        let out = spawn(&[
            "study",
            s(spec),
            "--merge",
            s(b1),
            s(folder),
            "--out",
            s(&target),
        ])
        .wait_with_output()
        .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{} was merged", folder.display());
        assert!(err.contains(needle), "{err}");
        assert!(
            !target.join("runs").exists(),
            "a refused merge copied a run"
        );
        let _ = std::fs::remove_dir_all(&target);
    }
}

#[test]
fn bad_shard_values_are_refused_naming_the_flag_the_value_and_the_range() {
    let d = temp_dir("cluster-bad-shard");
    let spec = d.join("cluster.toml");
    std::fs::write(&spec, STUDY).unwrap();
    let out = d.join("never-written");
    for (bad, range) in [
        ("0/2", "1 ≤ I ≤ N = 2"),
        ("3/2", "1 ≤ I ≤ N = 2"),
        ("1/0", "N ≥ 1"),
        ("x", "1 ≤ I ≤ N"),
    ] {
        let r = spawn(&["study", s(&spec), "--shard", bad, "--out", s(&out)])
            .wait_with_output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(!r.status.success(), "--shard {bad} was accepted");
        assert!(err.contains("--shard"), "{bad}: {err}");
        assert!(err.contains(&format!("'{bad}'")), "{bad}: {err}");
        assert!(err.contains(range), "{bad}: {err}");
        assert!(!out.exists(), "--shard {bad} wrote {}", out.display());
    }
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_study_at_its_time_limit_exits_75_saying_what_is_left() {
    let d = temp_dir("cluster-time-limit");
    let spec = d.join("cluster.toml");
    std::fs::write(&spec, STUDY).unwrap();
    let out = d.join("study");
    // A limit already reached: nothing starts, and a job script learns from the status
    // (75, EX_TEMPFAIL) that the same command has more to do.
    let r = spawn(&[
        "study",
        s(&spec),
        "--out",
        s(&out),
        "--time-limit",
        "0s",
        "--only-what-fits",
    ])
    .wait_with_output()
    .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(75), "{err}");
    assert!(err.contains("3 run(s) left"), "{err}");
    assert!(err.contains("run the same command again"), "{err}");
    assert!(
        run_folders(&out)
            .iter()
            .all(|r| !out.join("runs").join(r).join("summary.json").exists())
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn the_plan_gives_each_run_and_the_whole_an_estimate_before_any_work() {
    let d = temp_dir("cluster-plan");
    let spec = d.join("cluster.toml");
    std::fs::write(&spec, STUDY).unwrap();
    let out = d.join("study");
    let r = succeeded(
        "--plan",
        spawn(&[
            "study",
            s(&spec),
            "--out",
            s(&out),
            "--plan",
            "--runs-at-once",
            "1",
        ]),
    );
    let text = String::from_utf8_lossy(&r.stdout);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), RUNS.len() + 1, "{text}");
    for (line, run) in lines.iter().zip(RUNS) {
        assert!(
            line.starts_with(&format!("{run}\tto run\tabout ")),
            "{line}"
        );
    }
    assert!(
        lines[3].starts_with("# 3 of 3 runs to run, 1 at once on"),
        "{}",
        lines[3]
    );
    assert!(!out.exists(), "--plan wrote {}", out.display());
    std::fs::remove_dir_all(&d).unwrap();
}
