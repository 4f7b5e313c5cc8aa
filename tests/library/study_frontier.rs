//! A study of variants against a reference (the speed–accuracy frontier, docs/frontier.md):
//! a variant with the reference's own settings comes out with no error at all, another's
//! errors are its seed means against the reference's, case by case, and a variant that
//! would change the sweep, or a reference that is not there, is refused before any run.

use std::path::Path;
use std::sync::atomic::AtomicBool;

use shearbox::study::{Plan, RunnerOptions, StudySpec, report, run_plan};

use crate::common::scratch_dir;

/// Draft particles in the CI study's 60 × 24 mm specimen, 0.5 mm of a 15° saw-tooth (to
/// about its peak at this size): the machinery is under test, not the physics.
fn spec_text(name: &str, extra: &str) -> String {
    format!(
        r#"
name = "{name}"
quality = "draft"
profiles = ["sawtooth15"]
methods = ["genesis"]
normal_stresses_mpa = [1.0]
seeds = [1]
max_shear_mm = 0.5
checkpoint_every_mm = 0.0
figures = true
[specimen]
length_mm = 60.0
height_mm = 24.0
{extra}
"#
    )
}

fn run(plan: &Plan, out: &Path) {
    let stop = AtomicBool::new(false);
    let r = run_plan(plan, out, &RunnerOptions::default(), &stop, &|_| {}).unwrap();
    assert!(r.failed.is_empty(), "{:?}", r.failed);
}

fn plan(text: &str) -> Plan {
    Plan::new(StudySpec::parse(text, "test.toml").unwrap(), "test.toml").unwrap()
}

#[test]
fn each_variant_is_measured_case_by_case_against_the_reference_study() {
    let base = scratch_dir("frontier");
    let reference_dir = base.join("reference");
    let reference = plan(&spec_text("ref", ""));
    run(&reference, &reference_dir);
    std::fs::write(
        reference_dir.join("study.toml"),
        toml::to_string(&reference.spec).unwrap(),
    )
    .unwrap();
    report::write_report(&reference, &reference_dir).unwrap();

    let variants = format!(
        r#"
[[variants]]
name = "same"
[[variants]]
name = "fast"
set = ["test.shear_velocity_m_s = 2.0"]
[frontier]
reference_study = "{}"
"#,
        reference_dir.display()
    );
    let frontier = plan(&spec_text("fr", &variants));
    assert_eq!(frontier.runs.len(), 2);
    assert_eq!(frontier.runs[0].name, "sawtooth15-genesis-sn1-seed1-same");
    assert_eq!(frontier.runs[1].spec.shear_velocity_m_s, 2.0);
    let out = base.join("frontier");
    run(&frontier, &out);
    let rep = report::write_report(&frontier, &out).unwrap();
    assert_eq!(rep.frontier.len(), 2);
    // The reference's own settings, the same seed: the same numbers to the bit, so every
    // error is exactly zero (determinism, not a tolerance).
    let same = &rep.frontier[0];
    assert_eq!(same.cases, 1);
    assert_eq!(same.peak_error, Some(0.0));
    assert_eq!(same.peak_dilation_error_deg, Some(0.0));
    assert_eq!(same.disp_at_peak_error_mm, Some(0.0));
    assert_eq!(same.dilation_at_reference_peak_error_deg, Some(0.0));
    // Zero error on its one planned case: within the default bar (5%, 1°), decided; how
    // sure is unknown, as one reference seed measures no scatter.
    assert_eq!((same.planned_cases, same.within_bar), (1, Some(true)));
    assert_eq!(
        same.bar_certainty,
        Some(shearbox::study::frontier_bar::Certainty::ScatterUnknown)
    );
    // Both variants change only the test, so each mounts the specimen the reference ran
    // (its own study's copy, built again to the bit) and is compared with that run.
    let cases = std::fs::read_to_string(out.join("frontier-cases.csv")).unwrap();
    assert_eq!(cases.matches(",same_specimens,").count(), 2, "{cases}");
    // The fast variant's errors are its summary's numbers against the reference run's.
    let read = |dir: &Path| -> shearbox::labs::direct_shear::ShearSummary {
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
    };
    let r = read(&reference.run_dir(&reference_dir, &reference.runs[0]));
    let f = read(&frontier.run_dir(&out, &frontier.runs[1]));
    let fast = &rep.frontier[1];
    let expect = (f.peak_shear_stress_mpa - r.peak_shear_stress_mpa) / r.peak_shear_stress_mpa;
    assert!((fast.peak_error.unwrap() - expect).abs() < 1e-9, "{fast:?}");
    assert_eq!(
        fast.peak_dilation_error_deg,
        Some(f.peak_dilation_deg - r.peak_dilation_deg)
    );
    assert!(
        f.peak_shear_stress_mpa != r.peak_shear_stress_mpa,
        "a 20× faster shear changed nothing"
    );
    // A test's cost includes its specimen's genesis, timed where it was built.
    assert!(f.genesis_seconds > 0.0 && r.genesis_seconds > 0.0);
    assert!(fast.seconds_per_test > fast.genesis_seconds && fast.genesis_seconds > 0.0);
    // The speed-up is of work, the particle-steps of the test and of its genesis, which a
    // slower machine or a busier session does not change: the two summaries' works,
    // exactly. Both mounted the same genesis, so a 20× faster shear needs less.
    let work = |s: &shearbox::labs::direct_shear::ShearSummary| {
        s.particles as f64 * s.steps as f64 + s.genesis_particle_steps.expect("genesis work")
    };
    assert_eq!(fast.speedup, Some(work(&r) / work(&f)), "{fast:?}");
    assert!(fast.speedup.unwrap() > 1.0 && f.steps < r.steps, "{fast:?}");
    // Its minutes are that work at the report's one rate, the fastest the reference ran at.
    // With one reference run, that is its own rate (to rounding: a product and a quotient).
    let rate = fast.particle_steps_per_test / fast.seconds_at_rate.unwrap();
    let own = r.particles as f64 * r.steps as f64 / r.wall_seconds;
    assert!((rate - own).abs() < 1e-12 * own, "{rate} against {own}");
    assert!((fast.reference_seconds_at_rate.unwrap() * rate - work(&r)).abs() < 1e-12 * work(&r));
    // One seed: no scatter to show.
    assert_eq!(fast.reference_peak_scatter, None);
    for name in [
        "REPORT.md",
        "frontier.csv",
        "frontier-cases.csv",
        "frontier.md",
        "results.csv",
    ] {
        assert!(out.join(name).is_file(), "{name}");
    }
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    assert!(csv.starts_with("run,variant,profile"), "{csv}");
    #[cfg(feature = "figures")]
    for name in ["frontier_peak.png", "frontier_dilation.svg"] {
        assert!(out.join("figures").join(name).is_file(), "{name}");
    }
    let md = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    assert!(
        md.contains("| fast |") && md.contains("study `ref`"),
        "{md}"
    );
    // The bar's verdict follows the fast variant's own errors, and the report names the
    // cheapest variant within it.
    let fast_within = fast.peak_error.unwrap().abs() <= 0.05
        && fast.peak_dilation_error_deg.unwrap().abs() <= 1.0;
    assert_eq!(fast.within_bar, Some(fast_within), "{fast:?}");
    let cheapest = if fast_within { "fast" } else { "same" };
    let table = std::fs::read_to_string(out.join("frontier.md")).unwrap();
    assert!(
        table.contains("within the bar |")
            && table.contains(&format!("The cheapest within it: `{cheapest}`")),
        "{table}"
    );
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_variant_that_would_change_the_sweep_or_a_missing_reference_is_refused_by_name() {
    let bad = |extra: &str| {
        let text = spec_text("fr", extra);
        match StudySpec::parse(&text, "test.toml") {
            Err(e) => e.to_string(),
            Ok(spec) => Plan::new(spec, "test.toml").err().unwrap().to_string(),
        }
    };
    let e = bad("[[variants]]\nname = \"x\"\nset = [\"test.normal_stress_mpa = 2\"]");
    assert!(
        e.contains("variants.x.set[0]") && e.contains("test.normal_stress_mpa"),
        "{e}"
    );
    let e = bad("[[variants]]\nname = \"x\"\nset = [\"test.damping = 2\"]");
    assert!(
        e.contains("variants.x") && e.contains("test.damping"),
        "{e}"
    );
    let e = bad("[[variants]]\nname = \"x\"\nset = [\"test.no_such = 1\"]");
    assert!(e.contains("no such field"), "{e}");
    let e = bad("[[variants]]\nname = \"a-b\"");
    assert!(e.contains("variants[0].name"), "{e}");
    let e = bad("[[variants]]\nname = \"x\"\n[frontier]\nreference_variant = \"y\"");
    assert!(
        e.contains("frontier.reference_variant") && e.contains("x"),
        "{e}"
    );
    let e = bad("[frontier]\nreference_variant = \"y\"");
    assert!(e.contains("list at least one [[variants]]"), "{e}");
    let e = bad(
        "[[variants]]\nname = \"x\"\n[frontier]\nreference_variant = \"x\"\npeak_tolerance_pct = 0",
    );
    assert!(
        e.contains("frontier.peak_tolerance_pct") && e.contains("(0, 100]"),
        "{e}"
    );
    let e = bad(
        "[[variants]]\nname = \"x\"\n[frontier]\nreference_variant = \"x\"\ndilation_tolerance_deg = nan",
    );
    assert!(e.contains("frontier.dilation_tolerance_deg"), "{e}");
    // A reference folder that holds no study is named when the report is made.
    let out = scratch_dir("frontier-missing");
    let p = plan(&spec_text(
        "fr",
        "[[variants]]\nname = \"x\"\n[frontier]\nreference_study = \"/nonexistent/ref\"",
    ));
    let e = report::write_report(&p, &out).err().unwrap().to_string();
    assert!(e.contains("/nonexistent/ref/study.toml"), "{e}");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn a_reference_run_of_another_scene_is_not_compared() {
    // The reference's study file now asks for another damping than its run had (as when
    // the scenes' defaults change under a finished reference): the report refuses it.
    let base = scratch_dir("frontier-stale");
    let reference_dir = base.join("reference");
    let reference = plan(&spec_text("ref", ""));
    run(&reference, &reference_dir);
    let mut changed = reference.spec.clone();
    changed.test.damping = Some(0.5);
    std::fs::write(
        reference_dir.join("study.toml"),
        toml::to_string(&changed).unwrap(),
    )
    .unwrap();
    let extra = format!(
        "[[variants]]\nname = \"x\"\n[frontier]\nreference_study = \"{}\"",
        reference_dir.display()
    );
    let p = plan(&spec_text("fr", &extra));
    let e = report::write_report(&p, &base.join("fr"))
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("another scene"), "{e}");
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_variant_runs_only_the_cases_it_names() {
    // A costly setting measured on the cases that answer its question: the plan holds
    // those runs and no others, in the sweep's order, and counts them so.
    let text = r#"
name = "fr"
quality = "draft"
profiles = ["sawtooth15", "jrc10-12"]
methods = ["genesis"]
normal_stresses_mpa = [4.0, 1.0]
seeds = [1, 2]
max_shear_mm = 0.5
[[variants]]
name = "all"
[[variants]]
name = "slow"
cases = [{ profile = "jrc10-12", normal_stress_mpa = 4.0 }]
set = ["test.shear_velocity_m_s = 0.05"]
[[variants]]
name = "two"
cases = [
    { profile = "jrc10-12", normal_stress_mpa = 1.0 },
    { profile = "sawtooth15", normal_stress_mpa = 1.0 },
]
"#;
    let spec = StudySpec::parse(text, "test.toml").unwrap();
    assert_eq!(spec.run_count(), 8 + 2 + 4);
    let p = Plan::new(spec, "test.toml").unwrap();
    let names: Vec<&str> = p.runs.iter().map(|r| r.name.as_str()).collect();
    assert_eq!(names.len(), 14);
    assert_eq!(
        names[8..],
        [
            "jrc10-12-genesis-sn4-seed1-slow",
            "jrc10-12-genesis-sn4-seed2-slow",
            "sawtooth15-genesis-sn1-seed1-two",
            "sawtooth15-genesis-sn1-seed2-two",
            "jrc10-12-genesis-sn1-seed1-two",
            "jrc10-12-genesis-sn1-seed2-two",
        ]
    );
    assert_eq!(names[0], "sawtooth15-genesis-sn4-seed1-all");
    // A case outside the sweep is refused by name, with the sweep's own list.
    let bad = |extra: &str| {
        let t = format!("{text}{extra}");
        StudySpec::parse(&t, "test.toml")
            .and_then(|s| Plan::new(s, "test.toml"))
            .err()
            .unwrap()
            .to_string()
    };
    let case = |c: &str| bad(&format!("[[variants]]\nname = \"x\"\ncases = [{c}]\n"));
    let e = case("{ profile = \"sawtooth25\", normal_stress_mpa = 1.0 }");
    assert!(
        e.contains("variants.x.cases[0].profile")
            && e.contains("sawtooth25")
            && e.contains("sawtooth15, jrc10-12"),
        "{e}"
    );
    let e = case("{ profile = \"jrc10-12\", normal_stress_mpa = 2.0 }");
    assert!(
        e.contains("variants.x.cases[0].normal_stress_mpa") && e.contains("4, 1 MPa"),
        "{e}"
    );
    let twice = "{ profile = \"jrc10-12\", normal_stress_mpa = 1.0 }";
    let e = case(&format!("{twice}, {twice}"));
    assert!(
        e.contains("variants.x.cases[1]") && e.contains("twice"),
        "{e}"
    );
    let e = case("{ profile = \"jrc10-12\", sigma = 1.0 }");
    assert!(e.contains("sigma"), "{e}");
}

#[test]
fn a_study_of_several_seeds_reports_each_case_s_mean_and_sample_deviation() {
    let out = scratch_dir("scatter");
    let text = spec_text("two-seeds", "").replace("seeds = [1]", "seeds = [1, 2]");
    let p = plan(&text);
    assert_eq!(p.runs.len(), 2);
    run(&p, &out);
    report::write_report(&p, &out).unwrap();
    let read = |k: usize| -> shearbox::labs::direct_shear::ShearSummary {
        let dir = p.run_dir(&out, &p.runs[k]);
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
    };
    let (a, b) = (read(0).peak_shear_stress_mpa, read(1).peak_shear_stress_mpa);
    assert!(a != b, "two seeds, two specimens: the same peak {a}");
    // Two values: mean (a + b)/2, sample SD |a − b|/√2.
    let csv = std::fs::read_to_string(out.join("scatter.csv")).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| -> f64 {
        let k = head.iter().position(|h| *h == name).unwrap();
        row[k].parse().unwrap()
    };
    assert_eq!(col("seeds"), 2.0);
    assert!((col("peak_shear_stress_mpa") - 0.5 * (a + b)).abs() < 1e-12);
    let sd = (a - b).abs() / 2f64.sqrt();
    assert!((col("peak_shear_stress_sd_mpa") - sd).abs() < 1e-12 * sd.max(1.0));
    // Each seed's dilation read at the two seeds' mean displacement at peak, by the peak
    // dilation's window, then their mean: the summary's own definitions, recomputed here.
    let at_mean = col("shear_disp_at_peak_mm");
    let dilation_there = |k: usize| {
        let dir = p.run_dir(&out, &p.runs[k]);
        let h = shearbox::study::run_files::read_history(&dir).unwrap();
        let c = shearbox::labs::direct_shear::curve_points(&h);
        shearbox::measure::shear_curve::dilation_at_deg(&c, at_mean, &Default::default()).unwrap()
    };
    let (da, db) = (dilation_there(0), dilation_there(1));
    assert!((col("dilation_at_mean_peak_deg") - 0.5 * (da + db)).abs() < 1e-9);
    let dsd = (da - db).abs() / 2f64.sqrt();
    assert!((col("dilation_at_mean_peak_sd_deg") - dsd).abs() < 1e-9 * dsd.max(1.0));
    let md = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    assert!(
        md.contains("## Seed scatter") && md.contains("sawtooth15-genesis at 1 MPa | 2 |"),
        "{md}"
    );
    // One seed: no scatter to report, and no file of it.
    let one = scratch_dir("scatter-one");
    let p1 = plan(&spec_text("one-seed", ""));
    run(&p1, &one);
    report::write_report(&p1, &one).unwrap();
    assert!(!one.join("scatter.csv").exists());
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_dir_all(&one);
}

/// The plan of the embedded `shearbox study frontier`.
fn embedded_frontier() -> Plan {
    let spec = shearbox::study::presets::preset("frontier")
        .unwrap()
        .unwrap();
    Plan::new(spec, "frontier").unwrap()
}

#[test]
fn the_frontier_preset_s_paper_variant_runs_the_study_s_genesis_size_with_fast_s_settings() {
    // The embedded frontier: `paper_fast` is `fast` with the study's genesis particle size
    // at the joint, and keeps the reference's record interval, like every variant.
    let p = embedded_frontier();
    let of = |variant: &str| -> Vec<&shearbox::study::PlannedRun> {
        p.runs.iter().filter(|r| r.variant == variant).collect()
    };
    let (paper, fast) = (of("paper_fast"), of("fast"));
    // The candidate `fast` runs the references' three seeds; its paper twin the one.
    assert_eq!((paper.len(), fast.len()), (4, 12));
    assert_eq!(p.runs.len(), 78);
    let fast: Vec<_> = fast.into_iter().filter(|r| r.seed == 1).collect();
    for (a, b) in paper.iter().zip(&fast) {
        let (sa, sb) = (&a.spec, &b.spec);
        assert_eq!(
            (sa.specimen.dmin_mm, sa.specimen.dmax_mm),
            (0.14, 0.21),
            "{}",
            a.name
        );
        assert_eq!((sb.specimen.dmin_mm, sb.specimen.dmax_mm), (0.28, 0.42));
        let scale = |s: &shearbox::labs::direct_shear::ShearSpec| {
            s.specimen.grading.map(|g| g.far_field_scale)
        };
        assert_eq!((scale(sa), scale(sb)), (Some(2.0), Some(2.0)));
        assert_eq!(sa.shear_velocity_m_s, sb.shear_velocity_m_s);
        assert_eq!(sa.density_scale, sb.density_scale);
        assert_eq!(sa.record_every_mm, 0.01);
        assert_eq!(sa.record_every_mm, sb.record_every_mm);
        assert_eq!(sa.normal_stress_mpa, sb.normal_stress_mpa);
    }
}

#[test]
fn a_candidate_variant_runs_its_own_seeds_and_they_start_before_later_variants() {
    // The study's one seed for every variant but the candidate, which runs three: its
    // runs are planned and counted so, and start variant by variant (the plan lists them
    // cheapest first), each variant seed by seed.
    let text = r#"
name = "fr"
quality = "draft"
profiles = ["sawtooth15", "jrc10-12"]
methods = ["genesis"]
normal_stresses_mpa = [1.0]
seeds = [1]
max_shear_mm = 0.5
[[variants]]
name = "cheap"
seeds = [1, 2, 3]
[[variants]]
name = "costly"
set = ["test.shear_velocity_m_s = 0.05"]
"#;
    let spec = StudySpec::parse(text, "test.toml").unwrap();
    assert_eq!(spec.run_count(), 2 * 3 + 2);
    let p = Plan::new(spec, "test.toml").unwrap();
    assert_eq!(p.runs.len(), 8);
    let order: Vec<String> = shearbox::study::runner::run_order(&p, p.runs.iter().collect(), 1)
        .iter()
        .map(|r| r.name.clone())
        .collect();
    assert_eq!(
        order,
        [
            "sawtooth15-genesis-sn1-seed1-cheap",
            "jrc10-12-genesis-sn1-seed1-cheap",
            "sawtooth15-genesis-sn1-seed2-cheap",
            "jrc10-12-genesis-sn1-seed2-cheap",
            "sawtooth15-genesis-sn1-seed3-cheap",
            "jrc10-12-genesis-sn1-seed3-cheap",
            "sawtooth15-genesis-sn1-seed1-costly",
            "jrc10-12-genesis-sn1-seed1-costly",
        ]
    );
    // Each run's scene has its own seed.
    assert_eq!(p.runs[2].seed, 3);
    assert_eq!(p.runs[2].scene.seed, 3);
    // A seed listed twice is refused by name.
    let e = StudySpec::parse(
        &text.replace("seeds = [1, 2, 3]", "seeds = [1, 2, 1]"),
        "test.toml",
    )
    .and_then(|s| Plan::new(s, "test.toml"))
    .err()
    .unwrap()
    .to_string();
    assert!(
        e.contains("variants.cheap.seeds[2]") && e.contains("twice"),
        "{e}"
    );
}

#[test]
fn a_preset_variant_runs_the_preset_as_a_user_gets_it_and_sets_nothing() {
    // The embedded frontier's `preset_draft` and `v0.2` are the draft and standard presets:
    // each run's lab is the one `shearbox run SCENE --quality Q --normal-stress S --seed N`
    // resolves, none of the study's 0.1 m/s and 0.01 mm records (which every knob keeps).
    let p = embedded_frontier();
    for (variant, quality, runs) in [
        ("preset_draft", shearbox::scene::Quality::Draft, 12),
        ("v0.2", shearbox::scene::Quality::Standard, 4),
    ] {
        let mine: Vec<_> = p.runs.iter().filter(|r| r.variant == variant).collect();
        assert_eq!(mine.len(), runs, "{variant}");
        for r in mine {
            let mut user =
                shearbox::scene::presets::preset(&format!("{}-{}", r.profile, r.method)).unwrap();
            user.quality = quality;
            user.seed = r.seed;
            user.test.normal_stress_mpa = r.normal_stress_mpa;
            user.test.max_shear_mm = 5.0;
            let lab = user.resolve("user").unwrap();
            assert_eq!(r.spec, lab, "{}", r.name);
            assert_eq!(lab.shear_velocity_m_s, quality.shear_velocity_m_s());
            assert_eq!(lab.record_every_mm, quality.record_every_mm());
        }
    }
    // A knob keeps the study's settings: `draft` is draft particles at 0.1 m/s.
    let knob = p.runs.iter().find(|r| r.variant == "draft").unwrap();
    assert_eq!(knob.spec.shear_velocity_m_s, 0.1);
}

#[test]
fn a_preset_variant_that_sets_a_field_or_repeats_a_preset_is_refused_by_name() {
    let refused = |variants: &str| {
        let text = spec_text("fr", variants);
        StudySpec::parse(&text, "fr.toml").unwrap_err().to_string()
    };
    let e =
        refused("[[variants]]\nname = \"d\"\npreset = \"draft\"\nset = [\"test.damping = 0.5\"]\n");
    assert!(
        e.contains("variants.d.set") && e.contains("must be empty"),
        "{e}"
    );
    let e = refused(
        "[[variants]]\nname = \"a\"\npreset = \"standard\"\n[[variants]]\nname = \"b\"\npreset = \"standard\"\n",
    );
    assert!(
        e.contains("variants.b.preset") && e.contains("variant a"),
        "{e}"
    );
    // An unknown preset is the parser's error, naming the field and the allowed values.
    let text = spec_text("fr", "[[variants]]\nname = \"x\"\npreset = \"fine\"\n");
    let e = StudySpec::parse(&text, "fr.toml").unwrap_err().to_string();
    assert!(e.contains("fine") && e.contains("draft"), "{e}");
}
