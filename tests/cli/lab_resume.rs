//! `shearbox lab` continues a test from the checkpoint a stop left in its folder (the lab
//! interface's serde state), ending with exactly the numbers of a test run straight
//! through, and refuses a checkpoint written for other arguments without touching the
//! folder. The checkpoint is made here through the library, at a record's end, as a stop
//! makes it, so the test needs no timing of a signal.

use std::path::PathBuf;
use std::process::Command;

use shearbox::assets::{DEFAULT_MATERIAL, material};
use shearbox::labs::Lab;
use shearbox::labs::common::{SampleSpec, Silent};
use shearbox::labs::lab::{CHECKPOINT, CHECKPOINT_KIND, LabOutcome, LabSpec, LabTest, spec_id};
use shearbox::labs::uniaxial::UniaxialSpec;

const BIN: &str = env!("CARGO_BIN_EXE_shearbox");

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shearbox-lab-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The spec `shearbox lab uniaxial` builds from `ARGS` below.
fn spec(seed: u64) -> LabSpec {
    let mut s = UniaxialSpec::study(material(DEFAULT_MATERIAL).unwrap(), seed);
    s.sample = SampleSpec {
        width_mm: 6.0,
        height_mm: 12.0,
        dmin_mm: 0.4,
        dmax_mm: 0.6,
        porosity: 0.16,
        seed,
    };
    LabSpec::Uniaxial(s)
}

const ARGS: [&str; 11] = [
    "lab",
    "uniaxial",
    "--width-mm",
    "6",
    "--height-mm",
    "12",
    "--dmin-mm",
    "0.4",
    "--dmax-mm",
    "0.6",
    "--seed",
];

/// `shearbox lab uniaxial … --seed 4 --out DIR`: its status and its stderr.
fn lab_seed_4(dir: &std::path::Path) -> (std::process::Output, String) {
    let out = Command::new(BIN)
        .args(ARGS)
        .args(["4", "--out"])
        .arg(dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    (out, err)
}

fn checkpoint_after_records(spec: &LabSpec, records: usize) -> String {
    let mut test = LabTest::prepare(spec).unwrap();
    for _ in 0..records {
        assert!(!test.advance(0).unwrap());
    }
    shearbox::checkpoint::encode(CHECKPOINT_KIND, &spec_id(spec), &test).unwrap()
}

#[test]
fn a_stopped_lab_test_continues_from_its_checkpoint_to_the_straight_numbers() {
    let d = temp_dir("resume");
    let spec = spec(4);
    std::fs::write(d.join(CHECKPOINT), checkpoint_after_records(&spec, 40)).unwrap();
    let (out, err) = lab_seed_4(&d);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("continuing from"), "{err}");
    assert!(
        !d.join(CHECKPOINT).exists(),
        "the finished test removes its checkpoint"
    );
    let LabOutcome::Uniaxial(straight) = spec.run(&mut Silent).unwrap() else {
        unreachable!()
    };
    let mut csv = csv::Writer::from_writer(Vec::new());
    for r in &straight.records {
        csv.serialize(r).unwrap();
    }
    let expected = String::from_utf8(csv.into_inner().unwrap()).unwrap();
    let curve = std::fs::read_to_string(d.join("curve.csv")).unwrap();
    assert_eq!(curve.lines().count(), straight.records.len() + 1);
    // The CSV writer of the run folder and this one agree on every float's text.
    assert_eq!(curve, expected);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["ucs_mpa"].as_f64(), Some(straight.ucs_mpa));
    assert_eq!(summary["steps"].as_u64(), Some(straight.steps));
    let written: LabSpec =
        serde_json::from_str(&std::fs::read_to_string(d.join("spec.json")).unwrap()).unwrap();
    assert_eq!(written, spec);
}

#[test]
fn a_checkpoint_of_other_arguments_is_refused_and_the_folder_left_alone() {
    let d = temp_dir("other");
    let text = checkpoint_after_records(&spec(5), 2);
    std::fs::write(d.join(CHECKPOINT), &text).unwrap();
    let (out, err) = lab_seed_4(&d);
    assert!(!out.status.success());
    assert!(err.contains("checkpoint of another lab test"), "{err}");
    assert!(err.contains(CHECKPOINT), "the file is named: {err}");
    assert_eq!(std::fs::read_to_string(d.join(CHECKPOINT)).unwrap(), text);
    assert!(!d.join("summary.json").exists() && !d.join("curve.csv").exists());
}
