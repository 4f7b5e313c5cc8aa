//! Runs of a study that share a specimen (one genesis, several normal stresses) give the
//! numbers a run with a genesis of its own gives, and a stored specimen loads back
//! exactly. Equality is exact: reuse is a copy, never an approximation.

use std::sync::atomic::AtomicBool;

use shearbox::labs::direct_shear::{DirectShear, Phase};
use shearbox::study::specimens::{self, SpecimenStore};
use shearbox::study::{Plan, RunnerOptions, presets, run_plan};

use crate::common::scratch_dir as temp_dir;

/// The `ci` study cut to 0.4 mm of shear: sharing is about the specimen, not the curve.
fn ci_plan() -> Plan {
    let mut spec = presets::preset("ci").unwrap().unwrap();
    spec.max_shear_mm = 0.4;
    Plan::new(spec, "ci").unwrap()
}

#[test]
fn a_shared_specimen_gives_the_numbers_of_a_genesis_of_its_own() {
    let plan = ci_plan();
    // Two normal stresses, one profile and seed: one specimen for both runs.
    assert_eq!(plan.runs.len(), 2);
    let key = |k: usize| specimens::key(&plan.runs[k].spec.specimen);
    assert_eq!(key(0), key(1));

    let out = temp_dir("shared-specimen");
    let never = AtomicBool::new(false);
    // One worker takes the runs in plan order, so the first builds the specimen and the
    // second mounts the copy (with two, either may build it).
    let one_worker = RunnerOptions {
        threads: 1,
        ..RunnerOptions::default()
    };
    let r = run_plan(&plan, &out, &one_worker, &never, &|_| {}).unwrap();
    assert!(r.failed.is_empty(), "{:?}", r.failed);
    assert_eq!(r.ran, 2);
    assert_eq!((r.specimens_built, r.specimens_loaded), (1, 0), "{r:?}");
    assert!(
        !out.join(specimens::DIR).exists(),
        "a finished study clears its specimens"
    );

    // The run that mounted the copy must match a run that builds its own, to the last
    // digit of every history row (the first run built its own: there is nothing to compare).
    for run in &plan.runs[1..] {
        let mut alone = DirectShear::prepare(run.spec.clone()).unwrap();
        while alone.advance(20_000).unwrap() != Phase::Finished {}
        let path = out.join(format!("alone-{}.csv", run.name));
        shearbox::output::write_csv(&path, &alone.history).unwrap();
        let shared = std::fs::read(plan.run_dir(&out, run).join("history.csv")).unwrap();
        assert!(
            std::fs::read(&path).unwrap() == shared,
            "{}: the shared-specimen history differs from a run built alone",
            run.name
        );
    }
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn a_stored_specimen_loads_back_exactly_and_a_damaged_file_is_rebuilt() {
    let plan = ci_plan();
    let spec = &plan.runs[0].spec;
    let dir = temp_dir("specimen-store");
    let store = SpecimenStore::new(&dir);
    let built = store.get(&spec.specimen).unwrap();
    // Asked again, the same store hands out a copy without building.
    let _again = store.get(&spec.specimen).unwrap();
    assert_eq!(store.counts(), (1, 0));
    // A store told how many runs need the specimen lets it go after the last of them;
    // a later request reads the file rather than building again.
    let counted = SpecimenStore::new(&dir);
    counted.expect(&spec.specimen);
    counted.expect(&spec.specimen);
    let _ = counted.get(&spec.specimen).unwrap();
    let _ = counted.get(&spec.specimen).unwrap();
    assert_eq!(counted.counts(), (0, 1), "kept for its second run");
    let _ = counted.get(&spec.specimen).unwrap();
    assert_eq!(counted.counts(), (0, 2), "released after its last run");
    let file = dir
        .join(specimens::DIR)
        .join(format!("{}.json", specimens::key(&spec.specimen)));
    assert!(file.is_file());

    // A new store (a restarted study) reads the file instead of building again.
    let restarted = SpecimenStore::new(&dir);
    let loaded = restarted.get(&spec.specimen).unwrap();
    assert_eq!(restarted.counts(), (0, 1));
    let json = |s: &shearbox::specimens::Specimen| serde_json::to_string(s).unwrap();
    let original = json(&built);
    assert!(original == json(&loaded), "the stored specimen differs");

    // Mounted and stepped, the two stay identical (nothing was lost in the file).
    let mut a = DirectShear::mount(spec.clone(), built).unwrap();
    let mut b = DirectShear::mount(spec.clone(), loaded).unwrap();
    a.advance(3000).unwrap();
    b.advance(3000).unwrap();
    assert!(serde_json::to_string(&a.sim).unwrap() == serde_json::to_string(&b.sim).unwrap());

    // A truncated file (a crash mid-write cannot make one, a full disk elsewhere might)
    // is not trusted: the specimen is built again and the file rewritten whole.
    let text = std::fs::read_to_string(&file).unwrap();
    std::fs::write(&file, &text[..text.len() / 2]).unwrap();
    let after_damage = SpecimenStore::new(&dir);
    let rebuilt = after_damage.get(&spec.specimen).unwrap();
    assert_eq!(after_damage.counts(), (1, 0));
    assert!(json(&rebuilt) == original);
    // Rewritten whole: a fresh store reads it back instead of building again.
    let reread = SpecimenStore::new(&dir);
    assert!(json(&reread.get(&spec.specimen).unwrap()) == original);
    assert_eq!(reread.counts(), (0, 1));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn pending_runs_start_seed_by_seed_and_a_specimens_runs_stay_together() {
    // The reference study's shape: two profiles, two stresses, three seeds. No run is
    // made; the order is the plan's, rearranged.
    let text = r#"
name = "order"
quality = "draft"
profiles = ["jrc10-12", "sawtooth25"]
methods = ["genesis"]
normal_stresses_mpa = [4.0, 1.0]
seeds = [1, 2, 3]
max_shear_mm = 0.5
"#;
    let spec = shearbox::study::StudySpec::parse(text, "order.toml").unwrap();
    let plan = Plan::new(spec, "order.toml").unwrap();
    let names = |workers: usize, skip: usize| -> Vec<String> {
        let pending = plan.runs.iter().skip(skip).collect();
        shearbox::study::runner::run_order(&plan, pending, workers)
            .iter()
            .map(|r| r.name.clone())
            .collect()
    };
    // As a multi-session study continues after the three 4 MPa JRC runs: every case's
    // first seed before any second one, each profile's two stresses side by side.
    let one = names(1, 3);
    assert_eq!(
        one[..3],
        [
            "jrc10-12-genesis-sn1-seed1",
            "sawtooth25-genesis-sn4-seed1",
            "sawtooth25-genesis-sn1-seed1",
        ]
    );
    assert_eq!(one.len(), 9);
    let seed_of = |n: &str| n.rsplit("seed").next().unwrap().parse::<u64>().unwrap();
    assert!(
        one.windows(2).all(|w| seed_of(&w[0]) <= seed_of(&w[1])),
        "{one:?}"
    );
    // With two workers each specimen's first run goes first (seed by seed), so the
    // workers build different specimens side by side.
    let two = names(2, 0);
    let firsts: Vec<&str> = two[..6].iter().map(String::as_str).collect();
    assert_eq!(
        firsts,
        [
            "jrc10-12-genesis-sn4-seed1",
            "sawtooth25-genesis-sn4-seed1",
            "jrc10-12-genesis-sn4-seed2",
            "sawtooth25-genesis-sn4-seed2",
            "jrc10-12-genesis-sn4-seed3",
            "sawtooth25-genesis-sn4-seed3",
        ]
    );
    assert_eq!(two[6], "jrc10-12-genesis-sn1-seed1");
}
