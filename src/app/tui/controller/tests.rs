//! The controller driven through its channels, as the interface drives it.

use super::super::harness::{Harness, noticed, temp_dir};
use super::*;
use shearbox::scene::{Quality, presets};
use shearbox_ui::{ParamValue, RunRequest};

/// A 20 × 8 mm smooth-joint specimen of about 430 particles: genesis and 0.2 mm of
/// shear take about a second.
fn tiny_scene(max_shear_mm: f64) -> Scene {
    let mut s = presets::preset("planar-smooth-joint").unwrap();
    s.name = "tiny".into();
    s.quality = Quality::Draft;
    s.specimen.length_mm = 20.0;
    s.specimen.height_mm = 8.0;
    s.specimen.dmin_mm = Some(0.5);
    s.specimen.dmax_mm = Some(0.75);
    s.test.max_shear_mm = max_shear_mm;
    s
}

#[test]
fn a_run_streams_its_whole_history_to_the_end_and_writes_results_and_exports() {
    let dir = temp_dir("full");
    let mut scene = tiny_scene(0.2);
    scene.output.checkpoint_every_mm = 0.15;
    let mut h = Harness::start(Some(Launch::new(scene, "tiny", dir.clone())));
    let first = h.until("the first message", |_| true);
    assert_eq!(first.status, RunStatus::Preparing { paused: false });
    assert!(first.notice.unwrap().contains("preparing the specimen"));
    let last = h.until("the end", |t| t.status == RunStatus::Finished);
    assert!(noticed(&h, "specimen ready"), "{:?}", h.notices);
    assert!(noticed(&h, "shearing at"), "{:?}", h.notices);
    assert!(last.notice.unwrap().contains("finished: peak τ"));
    assert_eq!(last.progress, 1.0);
    // Every record arrived once, in order, as the engine wrote it.
    let rows = csv::Reader::from_path(dir.join("history.csv"))
        .unwrap()
        .deserialize::<ShearRecord>()
        .collect::<Result<Vec<_>, _>>()
        .unwrap();
    assert!(rows.len() > 5, "{} records", rows.len());
    assert_eq!(h.view.dropped_messages, 0);
    assert_eq!(h.view.history.len(), rows.len());
    assert_eq!(
        h.view.history.last().unwrap().x,
        rows.last().unwrap().shear_disp_mm
    );
    assert_eq!(h.view.tensile_cracks, rows.last().unwrap().cracks_tensile);
    assert!(dir.join("summary.json").exists() && dir.join("scene.toml").exists());
    // The scene's periodic checkpoints end with one of the final state.
    let saved = crate::app::run::read_checkpoint(&dir.join("checkpoint.json")).unwrap();
    assert_eq!(saved.history.len(), rows.len());
    let picture = h.view.particles.as_ref().expect("a picture");
    assert!(picture.upper.len() > 20 && picture.lower.len() > 20);
    assert!(h.view.energy.is_some(), "the ledger is on in the interface");

    h.send(Command::ExportFrame);
    let done = h.until("the export", |t| {
        t.notice.as_ref().is_some_and(|n| n.contains("export"))
    });
    let notice = done.notice.unwrap();
    assert!(notice.starts_with("exported to"), "{notice}");
    // Named by the shear they show, never as the run's final figures.
    for f in [
        "shear_curves_u0.20mm.png",
        "fig22_u0.20mm.png",
        "frame_u0.20mm.png",
    ] {
        assert!(dir.join(f).exists(), "{f} missing: {notice}");
    }
    assert_eq!(
        done.status,
        RunStatus::Finished,
        "a notice keeps the status"
    );
    h.quit();
}

#[test]
fn pause_steps_one_or_n_and_a_checkpoint_saves_that_state() {
    let dir = temp_dir("pause");
    let mut h = Harness::start(Some(Launch::new(tiny_scene(8.0), "tiny", dir.clone())));
    h.until("stepping", |t| t.step > 0 && t.status == RunStatus::Running);
    h.send(Command::Pause);
    let paused = h.until("the pause", |t| t.status == RunStatus::Paused);
    assert_eq!(paused.steps_per_second, 0.0);
    assert!(paused.particles.is_some(), "a pause refreshes the picture");
    // Nothing moves while paused.
    thread::sleep(Duration::from_millis(100));
    while let Ok(t) = h.telemetry.try_recv() {
        assert_eq!(t.step, paused.step);
    }
    h.send(Command::Steps(1));
    let one = h.until("one step", |_| true);
    assert_eq!(one.step, paused.step + 1);
    // N steps: exactly N, however the engine chunks them, then paused and still.
    h.send(Command::Steps(1234));
    let many = h.until("1234 steps", |t| t.step >= one.step + 1234);
    assert_eq!(many.step, one.step + 1234);
    assert_eq!(many.status, RunStatus::Paused);
    thread::sleep(Duration::from_millis(100));
    while let Ok(t) = h.telemetry.try_recv() {
        assert_eq!(t.step, many.step, "nothing moves after the count");
    }
    h.send(Command::Steps(1));
    let two = h.until("another step", |_| true);
    assert_eq!(two.step, many.step + 1);
    assert_eq!(two.status, RunStatus::Paused);

    h.send(Command::SaveCheckpoint);
    let saved = h.until("the checkpoint", |t| t.notice.is_some());
    assert!(saved.notice.unwrap().starts_with("checkpoint written"));
    let test = crate::app::run::read_checkpoint(&dir.join("checkpoint.json")).unwrap();
    assert_eq!(test.sim.steps, two.step);

    // r: on to the history's next record, then still paused, and still.
    let records = h.view.history.len();
    h.send(Command::StepRecord);
    let at = h.until("the next record", |t| {
        t.history_start + t.history.len() > records
    });
    // The message that brings the record is the last: the engine stopped there.
    assert_eq!(at.status, RunStatus::Paused);
    thread::sleep(Duration::from_millis(100));
    while let Ok(t) = h.telemetry.try_recv() {
        assert_eq!(t.step, at.step, "it stopped at the record");
    }
    // One record more (two at most: it stops within 200 steps of the record).
    let more = h.view.history.len() - records;
    assert!((1..=2).contains(&more), "{more} records more");

    h.send(Command::Resume);
    h.until("running again", |t| {
        t.status == RunStatus::Running && t.step > two.step
    });
    h.quit();
}

#[test]
fn quitting_saves_an_unfinished_run_and_opening_its_folder_continues_it() {
    let root = temp_dir("save-on-quit");
    let dir = root.join("tiny");
    let mut h = Harness::start_in(
        Some(Launch::new(tiny_scene(0.6), "tiny", dir.clone())),
        root.clone(),
    );
    h.until("shearing", |t| {
        t.status == RunStatus::Running && t.history_start + t.history.len() > 2
    });
    // Paused first, so the run is surely unfinished when the quit arrives.
    h.send(Command::Pause);
    let paused = h.until("the pause", |t| t.status == RunStatus::Paused);
    h.quit();
    // Saved as batch saves on Ctrl-C: the checkpoint, the results so far.
    let saved = crate::app::run::read_checkpoint(&dir.join("checkpoint.json")).unwrap();
    assert_eq!(saved.sim.steps, paused.step);
    let summary = |d: &Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap()
    };
    assert_eq!(summary(&dir)["finished"], false);
    // The home screen's list says it continues.
    let runs = past::recent_runs(&root);
    let listed = runs.iter().find(|r| r.out_dir == dir).expect("listed");
    assert!(
        listed.date.contains("interrupted: enter continues"),
        "{listed:?}"
    );

    // Opened again: paused at its checkpoint, with its whole history, then to the end.
    let mut h = Harness::start_in(None, root.clone());
    h.send(Command::OpenRun(dir.clone()));
    let t = h.until("the resumed run", |t| {
        t.status == RunStatus::Paused && t.history_start == 0 && !t.history.is_empty()
    });
    assert_eq!(t.history.len(), saved.history.len());
    assert_eq!(t.step, saved.sim.steps);
    assert!(
        noticed(&h, "continues from its checkpoint"),
        "{:?}",
        h.notices
    );
    h.send(Command::Resume);
    h.until("the end", |t| t.status == RunStatus::Finished);
    assert_eq!(summary(&dir)["finished"], true);
    // Opened once finished, from the home list: the interface knows no layout of its own,
    // the past run brings the direct shear one.
    h.send(Command::OpenRun(dir.clone()));
    let t = h.until("the past run", |t| {
        t.history_start == 0 && !t.history.is_empty()
    });
    let max_shear = tiny_scene(0.6).test.max_shear_mm;
    assert_eq!(
        t.layout,
        Some(super::super::scene_form::run_layout(max_shear))
    );
    h.quit();
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn bad_requests_fail_the_run_but_not_the_engine() {
    let mut h = Harness::start(None);
    let mut values = RunRequest {
        preset: None,
        values: super::super::scene_form::form_values(&tiny_scene(1.0)),
    };
    // In range for the form, refused by the scene: Dmax/Dmin above 3.
    values
        .values
        .insert("specimen.dmin_mm", ParamValue::Float(0.1));
    values
        .values
        .insert("specimen.dmax_mm", ParamValue::Float(2.0));
    h.send(Command::StartRun(values));
    let t = h.until("the refusal", |_| true);
    match t.status {
        RunStatus::Failed(why) => assert!(why.contains("specimen.dmax_mm"), "{why}"),
        other => panic!("{other:?}"),
    }
    h.send(Command::OpenRun(temp_dir("nothing-here")));
    let t = h.until("the missing run", |_| true);
    assert!(matches!(t.status, RunStatus::Failed(ref why) if why.contains("history.csv")));
    h.send(Command::SaveCheckpoint);
    let t = h.until("the refused checkpoint", |_| true);
    assert_eq!(t.notice.as_deref(), Some("no run in progress to save"));
    h.quit();
}
