//! A run folder belongs to one run, and a saved state is checked before it is stepped
//! (issue 14): damaged checkpoints of every kind a disk, an editor or a copy produces are
//! refused with what is wrong, never a panic; a folder holding another run is refused
//! unless replaced; a resume never rewinds results. On a tiny specimen (24 × 14 mm,
//! draft disks) that builds in a second.

use std::path::{Path, PathBuf};

use serde_json::Value;
use shearbox::checkpoint;
use shearbox::labs::direct_shear::{DirectShear, Phase};
use shearbox::run_folder::{self, FolderError};
use shearbox::scene::{Quality, presets};

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shearbox-integrity-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn scene() -> shearbox::scene::Scene {
    let mut s = presets::preset("planar-genesis").unwrap();
    s.quality = Quality::Draft;
    s.specimen.length_mm = 24.0;
    s.specimen.height_mm = 14.0;
    s.test.max_shear_mm = 0.05;
    s
}

/// A test some steps into consolidation, saved as the checkpoint of a claimed folder.
fn saved_run(dir: &Path) -> (DirectShear, String) {
    let s = scene();
    let text = toml::to_string(&s).unwrap();
    run_folder::claim(dir, &text, false).unwrap();
    let mut t = DirectShear::prepare(s.resolve("planar-genesis").unwrap()).unwrap();
    t.advance(300).unwrap();
    run_folder::write_checkpoint(dir, &t).unwrap();
    (t, text)
}

/// The checkpoint's state with `damage` applied, written back with a valid checksum, so
/// the state's own check is what must catch it.
fn damaged(dir: &Path, damage: impl FnOnce(&mut Value)) -> Result<(), String> {
    let path = dir.join(run_folder::CHECKPOINT);
    let text = std::fs::read_to_string(&path).unwrap();
    let env: Value = serde_json::from_str(&text).unwrap();
    let mut state = env["state"].clone();
    damage(&mut state);
    let id = env["run_id"].as_str().unwrap().to_string();
    let bad = dir.join("damaged.json");
    std::fs::write(&bad, checkpoint::encode("checkpoint", &id, &state).unwrap()).unwrap();
    run_folder::read_checkpoint_file(&bad, Some(&id))
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
fn every_kind_of_damaged_checkpoint_is_refused_with_its_reason() {
    let dir = temp_dir("damage");
    let (test, _) = saved_run(&dir);
    let (back, notice) = run_folder::read_checkpoint(&dir).unwrap();
    assert!(notice.is_none());
    assert_eq!(back.sim.steps, test.sim.steps);

    // (what is damaged, the damage, words the refusal must contain)
    type Damage = Box<dyn FnOnce(&mut Value)>;
    let cases: Vec<(&str, Damage, &str)> = vec![
        (
            "arrays of inconsistent length",
            Box::new(|s| {
                s["sim"]["particles"]["radius"]
                    .as_array_mut()
                    .unwrap()
                    .pop();
            }),
            "particles.radius has",
        ),
        (
            "a bond index out of range",
            Box::new(|s| s["sim"]["bonds"]["bonds"][0]["j"] = 999_999.into()),
            "bonds.j[0] refers to particle 999999",
        ),
        (
            "a contact index out of range",
            Box::new(|s| s["sim"]["contacts"]["contacts"][0]["i"] = 999_999.into()),
            "contacts.i[0]",
        ),
        (
            "a negative radius",
            Box::new(|s| s["sim"]["particles"]["radius"][3] = (-1e-4).into()),
            "particles.radius[3]",
        ),
        (
            "a zero mass",
            Box::new(|s| s["sim"]["particles"]["mass"][5] = 0.0.into()),
            "particles.mass[5]",
        ),
        (
            "a particle far away",
            Box::new(|s| s["sim"]["particles"]["pos"][7] = serde_json::json!([1e3, 0.0])),
            "particles.pos[7]",
        ),
        (
            "a negative normal stress in the spec",
            Box::new(|s| s["spec"]["normal_stress_mpa"] = (-5.0).into()),
            "normal_stress_mpa",
        ),
        (
            "a shear of 1e308 mm in the spec",
            Box::new(|s| s["spec"]["max_shear_mm"] = 1e308.into()),
            "max_shear_mm",
        ),
        (
            "a rig wall that does not exist",
            Box::new(|s| s["walls"]["top"] = 40.into()),
            "wall 40",
        ),
    ];
    // The bond case needs a bond: a bonded specimen always has some.
    assert!(!test.sim.bonds.bonds.is_empty() && !test.sim.contacts.contacts.is_empty());
    for (what, damage, expect) in cases {
        let e = damaged(&dir, damage).expect_err(what);
        assert!(e.contains(expect), "{what}: {e}");
    }

    // A digit flipped on disk: the checksum catches it before the state is read.
    let path = dir.join(run_folder::CHECKPOINT);
    let text = std::fs::read_to_string(&path).unwrap();
    let k = text.rfind("\"radius\":[").unwrap() + 12;
    let mut bytes = text.into_bytes();
    bytes[k] = if bytes[k] == b'1' { b'2' } else { b'1' };
    std::fs::write(&path, &bytes).unwrap();
    let e = run_folder::read_checkpoint(&dir).err().unwrap().to_string();
    assert!(e.contains("damaged") && e.contains("checksum"), "{e}");

    // Cut short (a full disk).
    std::fs::write(&path, &bytes[..bytes.len() / 2]).unwrap();
    let e = run_folder::read_checkpoint(&dir).err().unwrap().to_string();
    assert!(e.contains("is not a Shearbox checkpoint"), "{e}");

    // The format before checksums, damaged: validated all the same, no panic.
    let mut old: Value = serde_json::to_value(&test).unwrap();
    old["sim"]["bonds"]["bonds"][0]["i"] = 123_456.into();
    std::fs::write(&path, serde_json::to_string(&old).unwrap()).unwrap();
    let e = run_folder::read_checkpoint(&dir).err().unwrap().to_string();
    assert!(e.contains("bonds.i[0]"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_folder_belongs_to_one_run_and_a_resume_never_rewinds_results() {
    let dir = temp_dir("owner");
    let (mut test, text) = saved_run(&dir);

    // Another run's scene is refused, naming what is there and what to do.
    let mut other = scene();
    other.test.normal_stress_mpa = 0.001;
    let other_text = toml::to_string(&other).unwrap();
    let e = run_folder::claim(&dir, &other_text, false).unwrap_err();
    assert!(matches!(e, FolderError::Occupied { .. }));
    assert!(e.to_string().contains("--replace"), "{e}");
    // The same run, unfinished with a checkpoint: refused, pointing at resume.
    let e = run_folder::claim(&dir, &text, false)
        .unwrap_err()
        .to_string();
    assert!(e.contains("shearbox resume"), "{e}");

    // A scene.toml swapped under the checkpoint: the two runs are told apart.
    std::fs::write(dir.join(run_folder::SCENE), &other_text).unwrap();
    let e = run_folder::read_checkpoint(&dir).err().unwrap().to_string();
    assert!(e.contains("mixes two runs"), "{e}");
    std::fs::write(dir.join(run_folder::SCENE), &text).unwrap();

    // Results newer than the checkpoint (a finished run resumed from an early save).
    while test.advance(5_000).unwrap() != Phase::Finished {}
    run_folder::write_shear_results(&dir, &test, "planar-genesis", "draft").unwrap();
    let e = run_folder::read_checkpoint(&dir).err().unwrap().to_string();
    assert!(e.contains("finished") && e.contains("rewind"), "{e}");

    // The same run, finished: it may run again over its own files; another may not.
    run_folder::claim(&dir, &text, false).unwrap();
    run_folder::write_shear_results(&dir, &test, "planar-genesis", "draft").unwrap();
    assert!(run_folder::claim(&dir, &other_text, false).is_err());
    // --replace removes every file of the old run before the new one writes anything.
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    run_folder::claim(&dir, &other_text, true).unwrap();
    let left: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let mut left = left;
    left.sort();
    assert_eq!(left, ["notes.txt", "scene.toml"], "a user's file stays");

    // The workbench's claim moves to a numbered sibling instead of refusing.
    let fresh = run_folder::claim_fresh(&dir, &text).unwrap();
    assert_eq!(
        fresh.file_name().unwrap().to_string_lossy(),
        format!("{}-2", dir.file_name().unwrap().to_string_lossy())
    );
    let _ = std::fs::remove_dir_all(&fresh);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_summary_names_its_run_and_cracks_csv_always_has_its_header() {
    let dir = temp_dir("files");
    let (mut test, text) = saved_run(&dir);
    while test.advance(5_000).unwrap() != Phase::Finished {}
    run_folder::write_shear_results(&dir, &test, "planar-genesis", "draft").unwrap();
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["run_id"], run_folder::run_id(&text));
    assert_eq!(s["schema_version"], run_folder::SUMMARY_SCHEMA_VERSION);
    let cracks = std::fs::read_to_string(dir.join("cracks.csv")).unwrap();
    assert!(
        cracks.starts_with("kind,x_mm,y_mm,angle_deg,length_mm,shear_disp_mm,step,time_s"),
        "{cracks:?}"
    );
    // Energy columns stay empty with the ledger off: a 0.0 would read as measured.
    let history = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    let row = history.lines().nth(1).unwrap();
    assert!(row.ends_with(",,"), "{row}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The driver every test goes through (`folder_run::FolderRun`; here a shear run, as the
/// batch run, the workbench and the study drive it): stopped by its caller it leaves a checkpoint and the results
/// so far (an unfinished summary), continued from that checkpoint it ends with the files of
/// a run that never stopped, to the byte; a finished run keeps its last state only when
/// asked (a scene with checkpoints), otherwise leaves no checkpoint to be refused later.
#[test]
fn a_shear_run_stopped_by_its_driver_continues_to_the_files_of_one_that_never_stopped() {
    use shearbox::folder_run::{Advance, Checkpoints, FolderResults, FolderRun, RunEnd};
    let s = scene();
    let text = toml::to_string(&s).unwrap();
    let outputs = || FolderResults {
        scene: s.name.clone(),
        quality: "draft".into(),
    };
    let fresh = |dir: &Path| {
        run_folder::claim(dir, &text, false).unwrap();
        DirectShear::prepare(s.resolve("planar-genesis").unwrap()).unwrap()
    };
    let summary = |dir: &Path| -> Value {
        serde_json::from_str(&std::fs::read_to_string(dir.join(run_folder::SUMMARY)).unwrap())
            .unwrap()
    };

    let straight = temp_dir("driver-straight");
    let mut run = FolderRun::new(
        fresh(&straight),
        outputs(),
        &straight,
        Checkpoints::by_shear(0.02, true),
    );
    let mut blocks = 0;
    let end = run.run(150, &mut |_, _| {
        blocks += 1;
        true
    });
    assert!(matches!(end, RunEnd::Finished(Ok(_))), "{end:?}");
    assert!(
        blocks > 10,
        "the driver's callback sees every block ({blocks})"
    );
    assert_eq!(summary(&straight)["finished"], true);
    let (last, _) = run_folder::read_checkpoint_file(&straight.join(run_folder::CHECKPOINT), None)
        .expect("a scene with checkpoints keeps the last state");
    assert_eq!(last.phase, Phase::Finished);

    let cut = temp_dir("driver-cut");
    let mut run = FolderRun::new(
        fresh(&cut),
        outputs(),
        &cut,
        Checkpoints::by_shear(0.02, false),
    );
    let end = run.run(150, &mut |t, _| t.shear_disp_mm() < 0.02);
    let RunEnd::Stopped(Ok(_)) = end else {
        panic!("{end:?}")
    };
    assert_eq!(
        summary(&cut)["finished"],
        false,
        "a stopped run is not finished"
    );
    let (resumed, _) = run_folder::read_checkpoint(&cut).unwrap();
    assert!(resumed.shear_disp_mm() >= 0.02);
    let mut run = FolderRun::new(resumed, outputs(), &cut, Checkpoints::by_shear(0.02, false));
    assert!(matches!(
        run.run(150, &mut |_, _| true),
        RunEnd::Finished(Ok(_))
    ));
    assert!(
        !cut.join(run_folder::CHECKPOINT).exists(),
        "a run that keeps no last state leaves no checkpoint"
    );
    for f in [run_folder::HISTORY, run_folder::CRACKS] {
        let read = |d: &Path| std::fs::read(d.join(f)).unwrap();
        assert!(
            read(&straight) == read(&cut),
            "{f} differs after the resume"
        );
    }

    // An output that cannot be written fails the run like a refused step: the results so
    // far are kept, unfinished, and the run is not stepped again.
    struct FailsWhileShearing(FolderResults);
    impl shearbox::folder_run::FolderOutputs<DirectShear> for FailsWhileShearing {
        fn observe(&mut self, test: &DirectShear) -> Result<(), String> {
            match test.phase {
                Phase::Shearing => Err("the disk is full".into()),
                _ => Ok(()),
            }
        }
        fn write_results(&mut self, test: &DirectShear, dir: &Path) -> Result<Vec<String>, String> {
            self.0.write_results(test, dir)
        }
    }
    let failing = temp_dir("driver-failing");
    let mut run = FolderRun::new(
        fresh(&failing),
        FailsWhileShearing(outputs()),
        &failing,
        Checkpoints::by_shear(0.0, false),
    );
    let end = run.run(150, &mut |_, _| true);
    let RunEnd::Failed {
        why,
        written: Ok(_),
    } = end
    else {
        panic!("{end:?}")
    };
    assert_eq!(why, "the disk is full");
    assert!(run.failed());
    assert_eq!(summary(&failing)["finished"], false);
    let steps = run.test.sim.steps;
    assert!(matches!(run.advance(150), Advance::Going { .. }));
    assert_eq!(
        run.test.sim.steps, steps,
        "a failed run is not stepped again"
    );
    for d in [straight, cut, failing] {
        std::fs::remove_dir_all(d).unwrap();
    }
}
