//! docs/outputs.md names exactly what the program writes (issue 17): every column of every
//! CSV and every key of every summary.json, read from files the real binary wrote (a small
//! direct shear run, the three `shearbox lab` tests, a one-run study) and compared with the
//! first cells of the table under the heading that names the file. A column added to a
//! writer and not documented fails here, and so does one documented and no longer written.
//! The normal deformability test's curve (written only inside `calibrate-joint`, far too
//! slow for a test) is checked through the library's own writer.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_shearbox");

fn doc() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/outputs.md");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shearbox-outdoc-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Runs the binary on one thread (the tests run side by side) and insists on success.
fn shearbox(args: &[&str]) {
    let out = Command::new(BIN)
        .args(args)
        .args(["--threads", "1"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "shearbox {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The rows of the table under the heading whose text (without `#` and backticks) is
/// `heading`, each as its cells without backticks; the header row and the rule are left
/// out. The section ends at the next heading and holds one table (prose may surround it).
fn table(doc: &str, heading: &str) -> Vec<Vec<String>> {
    let mut lines = doc.lines();
    let found = lines.by_ref().any(|l| {
        l.starts_with('#') && l.trim_start_matches('#').trim().replace('`', "") == heading
    });
    assert!(found, "docs/outputs.md has no heading `{heading}`");
    let (mut rows, mut started, mut ended) = (Vec::new(), false, false);
    for l in lines.take_while(|l| !l.starts_with('#')).map(str::trim) {
        if !l.starts_with('|') {
            ended |= started;
            continue;
        }
        assert!(!ended, "`{heading}`: a second table in the section");
        if !started {
            // The header row.
            started = true;
            continue;
        }
        let cells: Vec<String> = l
            .trim_matches('|')
            .split('|')
            .map(|c| c.trim().replace('`', ""))
            .collect();
        if !cells.iter().all(|c| c.chars().all(|ch| "-: ".contains(ch))) {
            rows.push(cells);
        }
    }
    assert!(!rows.is_empty(), "`{heading}`: no table rows");
    rows
}

/// The names the table under `heading` documents (its first column), each once.
fn documented(doc: &str, heading: &str) -> Vec<String> {
    let names: Vec<String> = table(doc, heading)
        .into_iter()
        .map(|r| r[0].clone())
        .collect();
    let mut seen = BTreeSet::new();
    for n in &names {
        assert!(seen.insert(n), "`{heading}` documents {n} twice");
    }
    names
}

/// Written and documented must be the same set of names.
fn assert_documented(doc: &str, heading: &str, written: &[String]) {
    let documented: BTreeSet<String> = documented(doc, heading).into_iter().collect();
    let written: BTreeSet<String> = written.iter().cloned().collect();
    let undocumented: Vec<_> = written.difference(&documented).collect();
    let unwritten: Vec<_> = documented.difference(&written).collect();
    assert!(
        undocumented.is_empty() && unwritten.is_empty(),
        "docs/outputs.md, `{heading}`: written but not documented {undocumented:?}; documented but not written {unwritten:?}"
    );
}

fn csv_header(path: &Path) -> Vec<String> {
    let text = read(path);
    let first = text.lines().next().unwrap_or_default();
    assert!(!first.is_empty(), "{} has no header", path.display());
    first.split(',').map(str::to_string).collect()
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&read(path)).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn keys(v: &serde_json::Value) -> Vec<String> {
    v.as_object()
        .unwrap_or_else(|| panic!("not a JSON object: {v}"))
        .keys()
        .cloned()
        .collect()
}

/// The summary's top-level keys against `heading`, its genesis report(s) (an object, or a
/// list of them) against the genesis table, and its `schema_version` against the version
/// the schema table gives for `label`.
fn check_summary(doc: &str, path: &Path, heading: &str, label: &str) {
    let s = json(path);
    assert_documented(doc, heading, &keys(&s));
    let reports: Vec<&serde_json::Value> = match s.get("genesis") {
        Some(serde_json::Value::Array(a)) => a.iter().collect(),
        Some(g) => vec![g],
        None => Vec::new(),
    };
    for g in reports {
        assert_documented(doc, "genesis reports in summary.json", &keys(g));
    }
    let versions = table(doc, "Schema versions");
    let row = versions
        .iter()
        .find(|r| r[0] == label)
        .unwrap_or_else(|| panic!("the schema table has no row `{label}`"));
    let stated: u64 = row[1]
        .parse()
        .unwrap_or_else(|_| panic!("schema table, `{label}`: {} is not a version", row[1]));
    assert_eq!(
        s["schema_version"].as_u64(),
        Some(stated),
        "{}: schema_version against docs/outputs.md's {stated} for `{label}`",
        path.display()
    );
}

/// A small, coarse saw-tooth run: seconds of genesis, 0.3 mm of shear.
fn direct_shear(doc: &str) {
    let d = temp_dir("shear");
    let scene = d.join("scene.toml");
    std::fs::write(
        &scene,
        "name = \"outputs\"\nquality = \"draft\"\n[specimen]\nlength_mm = 40.0\nheight_mm = 16.0\n\
         [joint]\nprofile = \"sawtooth25\"\nmethod = \"genesis\"\n[test]\nnormal_stress_mpa = 2.0\n\
         max_shear_mm = 0.3\n",
    )
    .unwrap();
    let out = d.join("out");
    shearbox(&[
        "run",
        scene.to_str().unwrap(),
        "--batch",
        "--quiet",
        "--no-figures",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_documented(doc, "history.csv", &csv_header(&out.join("history.csv")));
    assert_documented(doc, "cracks.csv", &csv_header(&out.join("cracks.csv")));
    check_summary(
        doc,
        &out.join("summary.json"),
        "summary.json of a direct shear run",
        "summary.json of a direct shear run",
    );
    std::fs::remove_dir_all(&d).unwrap();
}

/// One laboratory test on a sample of a few hundred coarse disks (a few seconds).
fn lab(doc: &str, test: &str, title: &str, sample: &[&str]) {
    let d = temp_dir(test);
    let mut args = vec!["lab", test, "--out", d.to_str().unwrap()];
    args.extend_from_slice(sample);
    args.extend_from_slice(&["--dmin-mm", "0.8", "--dmax-mm", "1.2"]);
    shearbox(&args);
    assert_documented(
        doc,
        &format!("curve.csv of the {title} test"),
        &csv_header(&d.join("curve.csv")),
    );
    let heading = format!("summary.json of the {title} test");
    check_summary(doc, &d.join("summary.json"), &heading, &heading);
    std::fs::remove_dir_all(&d).unwrap();
}

/// A study of one small planar run: its tables, and its run folder's files, which are a
/// direct shear run's.
fn study(doc: &str) {
    let d = temp_dir("study");
    let spec = d.join("outputs.toml");
    std::fs::write(
        &spec,
        "name = \"outputs\"\nquality = \"draft\"\nprofiles = [\"planar\"]\nmethods = [\"bond-removal\"]\n\
         normal_stresses_mpa = [1.0]\nmax_shear_mm = 0.3\ncheckpoint_every_mm = 0.0\nfigures = false\n\
         [specimen]\nlength_mm = 30.0\nheight_mm = 12.0\n",
    )
    .unwrap();
    let out = d.join("out");
    shearbox(&[
        "study",
        spec.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    for (file, heading) in [
        ("results.csv", "results.csv of a study"),
        ("envelopes.csv", "envelopes.csv of a study"),
        ("findings.csv", "findings.csv of a study"),
    ] {
        assert_documented(doc, heading, &csv_header(&out.join(file)));
    }
    let run = out.join("runs/planar-bond-removal-sn1-seed1");
    assert_documented(doc, "history.csv", &csv_header(&run.join("history.csv")));
    assert_documented(doc, "cracks.csv", &csv_header(&run.join("cracks.csv")));
    check_summary(
        doc,
        &run.join("summary.json"),
        "summary.json of a direct shear run",
        "summary.json of a direct shear run",
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn every_written_column_and_key_is_documented_and_every_documented_one_written() {
    let doc = doc();
    std::thread::scope(|s| {
        let doc = &doc;
        let jobs = [
            s.spawn(move || direct_shear(doc)),
            s.spawn(move || study(doc)),
            s.spawn(move || {
                lab(
                    doc,
                    "uniaxial",
                    "uniaxial",
                    &["--width-mm", "10", "--height-mm", "20"],
                );
                lab(doc, "brazilian", "Brazilian", &["--width-mm", "12"]);
                lab(
                    doc,
                    "biaxial",
                    "biaxial",
                    &["--width-mm", "10", "--height-mm", "20"],
                );
            }),
        ];
        for j in jobs {
            if let Err(e) = j.join() {
                std::panic::resume_unwind(e);
            }
        }
    });
}

#[test]
fn the_normal_deformability_curve_is_documented() {
    let d = temp_dir("normal");
    let path = d.join("curve.csv");
    // The writer `calibrate-joint` uses for each iteration's normal test; with no rows
    // it writes the header alone.
    shearbox::output::write_csv::<shearbox::labs::normal_deformability::NormalRecord>(&path, &[])
        .unwrap();
    assert_documented(
        &doc(),
        "curve.csv of the normal deformability test",
        &csv_header(&path),
    );
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn the_table_reader_takes_first_cells_under_the_named_heading_only() {
    let md = "# Top\n\n## `a.csv`\n\nProse.\n\n| column | unit | meaning |\n|---|---|---|\n\
              | `x_mm` | mm | one |\n| y | – | two |\n\n## b.csv\n\n| key | meaning |\n|---|---|\n| z | three |\n";
    assert_eq!(documented(md, "a.csv"), ["x_mm", "y"]);
    assert_eq!(documented(md, "b.csv"), ["z"]);
    assert!(std::panic::catch_unwind(|| documented(md, "c.csv")).is_err());
}
