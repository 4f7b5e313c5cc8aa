//! The `ci` study end to end (issue 5): two draft runs of a 15° saw-tooth joint write their
//! folders, the tables, the figures and REPORT.md; a second call runs nothing; a run whose
//! summary.json is gone (as after a kill) is the only one run again, and comes out the same.

use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use shearbox::study::{Plan, RunReport, RunnerOptions, presets, report, run_plan};

use crate::common::scratch_dir as temp_dir;

fn run(plan: &Plan, out: &Path) -> RunReport {
    let stop = AtomicBool::new(false);
    let r = run_plan(plan, out, &RunnerOptions::default(), &stop, &|_| {}).unwrap();
    assert!(r.failed.is_empty(), "{:?}", r.failed);
    r
}

fn is_png(path: &Path) -> bool {
    std::fs::read(path).is_ok_and(|b| b.starts_with(b"\x89PNG\r\n\x1a\n"))
}

#[test]
fn ci_study_runs_writes_its_results_and_resumes_without_rerunning() {
    // The preset's 1.5 mm cut to 0.8: past the peaks of a 15° tooth at draft size (about
    // 0.4 mm), which is what the tables and the report need; the machinery is under test.
    let mut spec = presets::preset("ci").unwrap().unwrap();
    spec.max_shear_mm = 0.8;
    let plan = Plan::new(spec, "ci").unwrap();
    assert_eq!(plan.runs.len(), 2);
    let out = temp_dir("study-ci");

    let t0 = Instant::now();
    let first = run(&plan, &out);
    eprintln!("ci study: {:.1} s", t0.elapsed().as_secs_f64());
    assert_eq!((first.ran, first.already_finished), (2, 0));
    let rep = report::write_report(&plan, &out).unwrap();
    assert!(rep.missing.is_empty() && rep.figures_error.is_none());
    assert_eq!(rep.rows.len(), 2);
    for run in &plan.runs {
        let dir = plan.run_dir(&out, run);
        for f in ["scene.toml", "history.csv", "cracks.csv", "summary.json"] {
            assert!(dir.join(f).is_file(), "{}/{f}", dir.display());
        }
        assert!(!dir.join("checkpoint.json").exists());
    }
    // Every row carries its saw-tooth criteria (Patton and Ladanyi–Archambault), not the
    // others, and a mode.
    for r in &rep.rows {
        assert!(r.peak_shear_stress_mpa > 0.0);
        assert!(r.patton_mpa.is_some() && r.ladanyi_archambault_mpa.is_some());
        assert!(r.barton_choubey_mpa.is_none() && r.coulomb_mpa.is_none());
        assert!(["sliding", "asperity wear", "shearing off"].contains(&r.mode));
        // 0.8 mm of shear stays short of the box clash of a 15° tooth, (1.2/2)/tan 15° mm.
        assert!(r.box_clash_mm.is_none() && !r.peak_past_clash);
    }
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "{csv}");
    assert!(csv.starts_with("run,profile,method,normal_stress_mpa,seed,peak_shear_stress_mpa"));
    let env = std::fs::read_to_string(out.join("envelopes.csv")).unwrap();
    assert!(
        env.lines()
            .nth(1)
            .unwrap()
            .starts_with("sawtooth15-genesis,")
    );
    let md = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    for needle in [
        "# Study `ci`",
        "## The study's findings beside these",
        "sliding below 3 MPa",
        "Patton",
        "## Envelopes",
        "## Runs",
        "sawtooth15-genesis-sn3-seed1",
        "figures/envelope_sawtooth15-genesis.png",
    ] {
        assert!(md.contains(needle), "REPORT.md lacks {needle:?}");
    }
    for fig in ["curves", "envelope", "dilation"] {
        let p = out.join(format!("figures/{fig}_sawtooth15-genesis.png"));
        assert!(is_png(&p), "{}", p.display());
    }

    // Again: everything is finished, nothing runs.
    let t1 = Instant::now();
    let again = run(&plan, &out);
    assert_eq!((again.ran, again.already_finished), (0, 2));
    assert!(t1.elapsed().as_secs_f64() < 2.0);

    // A run killed before its summary was written runs again, alone, to the same result.
    let victim = &plan.runs[1];
    let before = rep.rows[1].clone();
    std::fs::remove_file(plan.run_dir(&out, victim).join("summary.json")).unwrap();
    let partial = run(&plan, &out);
    assert_eq!((partial.ran, partial.already_finished), (1, 1));
    let after = report::write_report(&plan, &out).unwrap();
    let redone = after.rows.iter().find(|r| r.run == victim.name).unwrap();
    assert_eq!(redone.peak_shear_stress_mpa, before.peak_shear_stress_mpa);
    assert_eq!(
        (redone.cracks_tensile, redone.cracks_shear),
        (before.cracks_tensile, before.cracks_shear)
    );
    std::fs::remove_dir_all(&out).unwrap();
}
