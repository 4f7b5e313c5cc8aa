//! The speed–accuracy frontier: each variant of a study measured against a reference, case
//! by case (profile, method, normal stress; the mean over seeds), beside the reference's
//! own seed scatter and the wall time a test costs. docs/frontier.md says how to read it.
//!
//! A case's error is the variant's seed mean against the reference's: relative for peak
//! strength, residual strength and crack count, absolute for the displacement at the peak
//! (mm) and the peak dilation angle (degrees). A variant's row keeps the worst case of
//! each, signed. A test costs its own wall time plus its specimen's genesis, as a user
//! running that one test pays both.
//!
//! Wall times come from whatever machine and load each run met: the same reference run
//! took 2 h 7 min in one session and 36 min in the next. So a test's cost is also counted
//! as work, its particle-steps and its genesis's (`work`); the speed-up is the ratio of
//! works, which no machine changes, and the minutes a report shows are that work at one
//! rate, the fastest the reference ran at (`fastest_rate`).

use serde::Serialize;

use super::frontier_bar::{Bar, Certainty, within_bar};
use super::plan::PlannedRun;
use super::results::RunResult;

/// The numbers a case is compared by, for one run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Numbers {
    pub peak_mpa: f64,
    pub disp_at_peak_mm: f64,
    pub peak_dilation_deg: f64,
    pub residual_mpa: f64,
    pub cracks: f64,
    pub seconds: f64,
    pub genesis_seconds: f64,
    pub particles: f64,
    /// Particle-steps of the test, the genesis's included (`work`).
    pub work: f64,
    /// Particle-steps per wall second of the test's own stepping (None without a time).
    pub rate: Option<f64>,
}

impl Numbers {
    pub fn of(r: &RunResult) -> Numbers {
        let s = &r.summary;
        Numbers {
            peak_mpa: s.peak_shear_stress_mpa,
            disp_at_peak_mm: s.shear_disp_at_peak_mm,
            peak_dilation_deg: s.peak_dilation_deg,
            residual_mpa: s.residual_shear_stress_mpa,
            cracks: (s.cracks_tensile + s.cracks_shear) as f64,
            seconds: s.wall_seconds,
            genesis_seconds: s.genesis_seconds,
            particles: s.particles as f64,
            work: work(
                s.particles,
                s.steps,
                s.wall_seconds,
                s.genesis_seconds,
                s.genesis_particle_steps,
            ),
            rate: rate(s.particles, s.steps, s.wall_seconds),
        }
    }
}

/// Particle-steps per wall second of a run's stepping.
fn rate(particles: usize, steps: u64, wall_seconds: f64) -> Option<f64> {
    let ps = particles as f64 * steps as f64;
    (wall_seconds > 0.0 && ps > 0.0).then(|| ps / wall_seconds)
}

/// A test's work in particle-steps: its own and its genesis's, counted
/// (`genesis_particle_steps`, kept since session 29) or, for an older summary, its
/// genesis's wall time at the rate the test stepped at: the genesis ran on the same
/// machine, as far as the two met the same load. A run without a time and without the
/// count counts its own steps alone.
pub fn work(
    particles: usize,
    steps: u64,
    wall_seconds: f64,
    genesis_seconds: f64,
    genesis_particle_steps: Option<f64>,
) -> f64 {
    let ps = particles as f64 * steps as f64;
    let genesis = genesis_particle_steps
        .or_else(|| rate(particles, steps, wall_seconds).map(|r| genesis_seconds.max(0.0) * r));
    ps + genesis.unwrap_or(0.0)
}

/// The fastest of the runs' stepping rates (particle-steps per wall second): the one rate
/// at which a report turns every test's work into minutes. The report takes it over the
/// reference's runs, which are all one size and setting, so the fastest is the one that
/// met the least other load: the nearest to the machine alone.
pub fn fastest_rate<'a>(runs: impl Iterator<Item = &'a RunResult>) -> Option<f64> {
    runs.filter_map(|r| Numbers::of(r).rate).reduce(f64::max)
}

/// Mean and sample standard deviation (None below two values).
pub(super) fn mean_sd(values: &[f64]) -> (f64, Option<f64>) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let sd = (values.len() > 1)
        .then(|| (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt());
    (mean, sd)
}

fn relative(model: f64, reference: f64) -> Option<f64> {
    (reference.abs() > 1e-12).then(|| (model - reference) / reference)
}

/// One case of one variant against the reference. Relative errors and scatters are
/// fractions (docs/outputs.md, "Conventions"); the Markdown shows them in %.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct CaseRow {
    pub variant: String,
    pub profile: String,
    pub method: String,
    pub normal_stress_mpa: f64,
    pub seeds: usize,
    /// The reference's seeds of the case, all of them (its scatter is over these).
    pub reference_seeds: usize,
    /// What the variant's runs are compared with (`Comparison`); the reference's numbers
    /// of the row are the means over those runs.
    pub compared_with: Comparison,
    /// Standard errors of the peak error (a fraction) and the dilation error (°), where a
    /// scatter was measured for the comparison (`cases`).
    pub peak_error_se: Option<f64>,
    pub peak_dilation_error_se_deg: Option<f64>,
    pub peak_shear_stress_mpa: f64,
    pub reference_peak_shear_stress_mpa: f64,
    pub reference_peak_scatter: Option<f64>,
    pub peak_error: Option<f64>,
    pub shear_disp_at_peak_mm: f64,
    pub reference_shear_disp_at_peak_mm: f64,
    pub reference_disp_scatter_mm: Option<f64>,
    pub disp_at_peak_error_mm: f64,
    pub peak_dilation_deg: f64,
    pub reference_peak_dilation_deg: f64,
    pub reference_dilation_scatter_deg: Option<f64>,
    pub peak_dilation_error_deg: f64,
    /// The variant's dilation angle read where the reference's peak is (its curve's own
    /// error, apart from where its peak fell; `dilation_at_reference_peak`), less the
    /// reference's peak dilation.
    pub dilation_at_reference_peak_error_deg: Option<f64>,
    pub residual_shear_stress_mpa: f64,
    pub reference_residual_shear_stress_mpa: f64,
    pub reference_residual_scatter: Option<f64>,
    pub residual_error: Option<f64>,
    pub cracks: f64,
    pub reference_cracks: f64,
    pub reference_cracks_scatter: Option<f64>,
    pub cracks_error: Option<f64>,
    pub particles: f64,
    /// Mean over the case's seeds of the test's work, its genesis's included (`work`).
    pub particle_steps_per_test: f64,
    pub reference_particle_steps_per_test: f64,
    /// Mean over the case's seeds of the test's wall time plus its genesis (s), as run.
    pub seconds_per_test: f64,
    /// The genesis's share of it (s).
    pub genesis_seconds: f64,
    pub reference_seconds_per_test: f64,
}

/// One variant over all its cases: the worst case of each error (signed), the largest
/// reference scatter beside it, and the mean cost of a test. Read back from `frontier.csv`
/// too (`frontier_presets`): a column a table lacks (one written before it) is its default.
#[derive(Clone, Debug, Default, PartialEq, Serialize, serde::Deserialize)]
#[serde(default)]
pub struct VariantRow {
    pub variant: String,
    /// The quality preset the variant is (`Variant::preset`), "" for a knob.
    pub preset: String,
    pub description: String,
    /// Cases compared (with runs on both sides) and runs finished.
    pub cases: usize,
    pub runs: usize,
    pub particles: f64,
    /// Mean work of a test over the cases, its genesis's included (`work`).
    pub particle_steps_per_test: f64,
    pub reference_particle_steps_per_test: f64,
    /// That work at the report's one rate (`fastest_rate`), in seconds: the time axis.
    pub seconds_at_rate: Option<f64>,
    pub reference_seconds_at_rate: Option<f64>,
    /// Wall seconds per test as run (genesis included), on whatever machine each ran.
    pub seconds_per_test: f64,
    pub genesis_seconds: f64,
    /// The reference's over the same cases.
    pub reference_seconds_per_test: f64,
    /// The reference's work per test over this variant's.
    pub speedup: Option<f64>,
    pub peak_error: Option<f64>,
    pub reference_peak_scatter: Option<f64>,
    pub disp_at_peak_error_mm: Option<f64>,
    pub peak_dilation_error_deg: Option<f64>,
    pub reference_dilation_scatter_deg: Option<f64>,
    pub dilation_at_reference_peak_error_deg: Option<f64>,
    pub residual_error: Option<f64>,
    pub cracks_error: Option<f64>,
    /// The cases the plan gives the variant (compared or not yet).
    pub planned_cases: usize,
    /// Within the study's bar on every case it runs (`within_bar`); empty while undecided.
    pub within_bar: Option<bool>,
    /// How sure that verdict is (`frontier_bar::Certainty`); empty while undecided.
    pub bar_certainty: Option<Certainty>,
}

/// What a case compares the variant's runs with. A variant that changes only the test
/// (velocity, density scaling, damping, step, tolerance) mounts the very specimens the
/// reference ran, seed for seed, so its runs are compared with those runs alone: the
/// specimens' scatter cancels and the error is the setting's own. A variant with other
/// specimens (particle size, grading) is compared with the mean of all the reference's
/// seeds, and its error holds the seed scatter.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Comparison {
    SameSpecimens,
    #[default]
    SeedMeans,
}

/// The same specimen: the same seed and specimen settings, and the same genesis reports
/// (porosity, coordination, bonds and steps to the bit), which a deterministic genesis
/// repeats exactly and a genesis changed between the sessions that ran the two would not.
fn same_specimen(a: &RunResult, b: &RunResult) -> bool {
    a.run.seed == b.run.seed
        && a.run.spec.specimen == b.run.spec.specimen
        && a.summary.particles == b.summary.particles
        && !a.genesis.is_empty()
        && a.genesis == b.genesis
}

/// A case: profile, method and normal stress (its bits, so it compares exactly).
pub(super) type CaseKey = (String, String, u64);

/// The case of a planned run.
pub(super) fn case_key(run: &PlannedRun) -> CaseKey {
    (
        run.profile.clone(),
        run.method.clone(),
        run.normal_stress_mpa.to_bits(),
    )
}

fn key(r: &RunResult) -> CaseKey {
    case_key(&r.run)
}

/// The distinct cases of `runs`, in the order their first run appears.
pub(super) fn case_keys<'a>(runs: impl Iterator<Item = &'a PlannedRun>) -> Vec<CaseKey> {
    let mut keys = Vec::new();
    for r in runs {
        let k = case_key(r);
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    keys
}

/// Compares `variant`'s runs case by case with `reference`'s (same profile, method and
/// normal stress): with the reference's runs on the same specimens where every run of the
/// case has one, else with all its seeds (`Comparison`). A case without reference runs is
/// left out.
///
/// The standard error of an error: over seed means, the reference's seed SD σ times
/// √(1/n + 1/n_ref), the variant's own scatter taken to be the reference's (one variant
/// seed cannot measure it); over the same specimens, the sample SD of the pairs'
/// differences over √pairs, and with a single pair its bound σ·√(2/n): two runs of one
/// specimen differ by less than two of different seeds for any positive correlation
/// between them, which one specimen under two settings has. Unknown without σ.
pub fn cases(variant: &str, runs: &[&RunResult], reference: &[&RunResult]) -> Vec<CaseRow> {
    let keys = case_keys(runs.iter().map(|r| &r.run));
    let mut out = Vec::new();
    for k in keys {
        let mine_runs: Vec<&RunResult> = runs.iter().copied().filter(|r| key(r) == k).collect();
        let all: Vec<&RunResult> = reference.iter().copied().filter(|r| key(r) == k).collect();
        if all.is_empty() {
            continue;
        }
        let pairs: Option<Vec<&RunResult>> = mine_runs
            .iter()
            .map(|m| all.iter().copied().find(|r| same_specimen(m, r)))
            .collect();
        let compared_with = if pairs.is_some() {
            Comparison::SameSpecimens
        } else {
            Comparison::SeedMeans
        };
        let numbers =
            |set: &[&RunResult]| -> Vec<Numbers> { set.iter().map(|r| Numbers::of(r)).collect() };
        let mine = numbers(&mine_runs);
        let theirs = numbers(pairs.as_deref().unwrap_or(&all));
        let everyone = numbers(&all);
        let stat = |set: &[Numbers], f: fn(&Numbers) -> f64| {
            mean_sd(&set.iter().map(f).collect::<Vec<_>>())
        };
        // The compared means, and the reference's own seed scatter over all its seeds.
        let both =
            |f: fn(&Numbers) -> f64| (stat(&mine, f).0, stat(&theirs, f).0, stat(&everyone, f).1);
        let pct = |sd: Option<f64>, m: f64| sd.and_then(|s| relative(m + s, m));
        let se = |f: fn(&Numbers) -> f64, seed_sd: Option<f64>| -> Option<f64> {
            match compared_with {
                Comparison::SameSpecimens => {
                    let d: Vec<f64> = mine.iter().zip(&theirs).map(|(a, b)| f(a) - f(b)).collect();
                    let n = d.len() as f64;
                    mean_sd(&d)
                        .1
                        .map(|sd| sd / n.sqrt())
                        .or_else(|| seed_sd.map(|sd| sd * (2.0 / n).sqrt()))
                }
                Comparison::SeedMeans => seed_sd
                    .map(|sd| sd * (1.0 / mine.len() as f64 + 1.0 / everyone.len() as f64).sqrt()),
            }
        };
        // Each variant run's curve at its compared reference's peak: its pair's, or the
        // seed mean's displacement at the peak.
        let mean_up = stat(&theirs, |n| n.disp_at_peak_mm).0;
        let at_their_peak: Option<Vec<f64>> = mine_runs
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let up = match &pairs {
                    Some(p) => p[i].summary.shear_disp_at_peak_mm,
                    None => mean_up,
                };
                dilation_at_reference_peak(m, up)
            })
            .collect();
        let (peak, rpeak, rpeak_sd) = both(|n| n.peak_mpa);
        let (disp, rdisp, rdisp_sd) = both(|n| n.disp_at_peak_mm);
        let (dil, rdil, rdil_sd) = both(|n| n.peak_dilation_deg);
        let (res, rres, rres_sd) = both(|n| n.residual_mpa);
        let (cr, rcr, rcr_sd) = both(|n| n.cracks);
        let (work, rwork, _) = both(|n| n.work);
        let (secs, rsecs, _) = both(|n| n.seconds + n.genesis_seconds);
        out.push(CaseRow {
            variant: variant.to_string(),
            profile: k.0.clone(),
            method: k.1.clone(),
            normal_stress_mpa: f64::from_bits(k.2),
            seeds: mine.len(),
            reference_seeds: everyone.len(),
            compared_with,
            peak_error_se: se(|n| n.peak_mpa, rpeak_sd).map(|s| s / rpeak.abs()),
            peak_dilation_error_se_deg: se(|n| n.peak_dilation_deg, rdil_sd),
            peak_shear_stress_mpa: peak,
            reference_peak_shear_stress_mpa: rpeak,
            reference_peak_scatter: pct(rpeak_sd, rpeak),
            peak_error: relative(peak, rpeak),
            shear_disp_at_peak_mm: disp,
            reference_shear_disp_at_peak_mm: rdisp,
            reference_disp_scatter_mm: rdisp_sd,
            disp_at_peak_error_mm: disp - rdisp,
            peak_dilation_deg: dil,
            reference_peak_dilation_deg: rdil,
            reference_dilation_scatter_deg: rdil_sd,
            peak_dilation_error_deg: dil - rdil,
            dilation_at_reference_peak_error_deg: at_their_peak
                .map(|v| mean_sd(&v).0 - rdil)
                .filter(|e| e.is_finite()),
            residual_shear_stress_mpa: res,
            reference_residual_shear_stress_mpa: rres,
            reference_residual_scatter: pct(rres_sd, rres),
            residual_error: relative(res, rres),
            cracks: cr,
            reference_cracks: rcr,
            reference_cracks_scatter: pct(rcr_sd, rcr),
            cracks_error: relative(cr, rcr),
            particles: stat(&mine, |n| n.particles).0,
            particle_steps_per_test: work,
            reference_particle_steps_per_test: rwork,
            seconds_per_test: secs,
            genesis_seconds: stat(&mine, |n| n.genesis_seconds).0,
            reference_seconds_per_test: rsecs,
        });
    }
    out
}

/// A run's dilation angle at shear displacement `up`, by the peak dilation's window
/// (`shear_curve::dilation_at_deg`). Where a flat-topped curve's peak falls is a matter of
/// per cent wiggles, and the dilation rate climbs through the peak region (JRC 10–12 at
/// 1 MPa, about 6° a mm): a setting that moves the peak 0.2 mm earlier reads a degree
/// less of peak dilation though its curve is the reference's. None without a history.
pub(super) fn dilation_at_reference_peak(r: &RunResult, up: f64) -> Option<f64> {
    let c = crate::labs::direct_shear::curve_points(&r.history);
    crate::measure::shear_curve::dilation_at_deg(&c, up, &Default::default())
}

/// The value of largest magnitude, sign kept.
fn worst(values: impl Iterator<Item = Option<f64>>) -> Option<f64> {
    values
        .flatten()
        .filter(|v| v.is_finite())
        .fold(None, |w: Option<f64>, v| match w {
            Some(b) if b.abs() >= v.abs() => Some(b),
            _ => Some(v),
        })
}

fn largest(values: impl Iterator<Item = Option<f64>>) -> Option<f64> {
    values.flatten().filter(|v| v.is_finite()).reduce(f64::max)
}

/// A variant's row from its cases (`runs`: its finished runs; `rate`: the report's one
/// rate, `fastest_rate`, which turns work into time).
pub fn variant_row(
    name: &str,
    description: &str,
    runs: usize,
    cases: &[CaseRow],
    planned_cases: usize,
    bar: Bar,
    rate: Option<f64>,
) -> VariantRow {
    let n = cases.len() as f64;
    let mean = |f: fn(&CaseRow) -> f64| {
        if cases.is_empty() {
            0.0
        } else {
            cases.iter().map(f).sum::<f64>() / n
        }
    };
    let seconds = mean(|c| c.seconds_per_test);
    let reference = mean(|c| c.reference_seconds_per_test);
    let work = mean(|c| c.particle_steps_per_test);
    let reference_work = mean(|c| c.reference_particle_steps_per_test);
    let at_rate = |w: f64| rate.filter(|_| !cases.is_empty()).map(|r| w / r);
    let verdict = within_bar(cases, planned_cases, bar);
    VariantRow {
        variant: name.to_string(),
        preset: String::new(),
        description: description.to_string(),
        cases: cases.len(),
        runs,
        particles: mean(|c| c.particles),
        particle_steps_per_test: work,
        reference_particle_steps_per_test: reference_work,
        seconds_at_rate: at_rate(work),
        reference_seconds_at_rate: at_rate(reference_work),
        seconds_per_test: seconds,
        genesis_seconds: mean(|c| c.genesis_seconds),
        reference_seconds_per_test: reference,
        speedup: (work > 0.0 && !cases.is_empty()).then(|| reference_work / work),
        peak_error: worst(cases.iter().map(|c| c.peak_error)),
        reference_peak_scatter: largest(cases.iter().map(|c| c.reference_peak_scatter)),
        disp_at_peak_error_mm: worst(cases.iter().map(|c| Some(c.disp_at_peak_error_mm))),
        peak_dilation_error_deg: worst(cases.iter().map(|c| Some(c.peak_dilation_error_deg))),
        reference_dilation_scatter_deg: largest(
            cases.iter().map(|c| c.reference_dilation_scatter_deg),
        ),
        dilation_at_reference_peak_error_deg: worst(
            cases.iter().map(|c| c.dilation_at_reference_peak_error_deg),
        ),
        residual_error: worst(cases.iter().map(|c| c.residual_error)),
        cracks_error: worst(cases.iter().map(|c| c.cracks_error)),
        planned_cases,
        within_bar: verdict.map(|v| v.within),
        bar_certainty: verdict.map(|v| v.certainty),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scatter_is_the_sample_deviation_and_the_worst_error_keeps_its_sign() {
        // 1, 2, 3: mean 2, sample SD 1.
        let (m, sd) = mean_sd(&[1.0, 2.0, 3.0]);
        assert_eq!((m, sd), (2.0, Some(1.0)));
        assert_eq!(mean_sd(&[4.0]).1, None);
        assert_eq!(worst([Some(3.0), Some(-5.0), None].into_iter()), Some(-5.0));
        assert_eq!(worst(std::iter::empty()), None);
        assert_eq!(
            relative(1.1, 1.0).map(|e| (e * 1e9).round() / 1e9),
            Some(0.1)
        );
        assert_eq!(relative(1.0, 0.0), None);
    }

    /// Runs of a small plan with the numbers a test gives them: no physics, the
    /// comparison's arithmetic is under test.
    fn runs_of(variants: &str) -> Vec<PlannedRun> {
        let text = format!(
            "name = \"t\"\nquality = \"draft\"\nprofiles = [\"sawtooth15\"]\nmethods = [\"genesis\"]\nnormal_stresses_mpa = [1.0]\nseeds = [1, 2]\nmax_shear_mm = 0.5\n{variants}"
        );
        let spec = crate::study::StudySpec::parse(&text, "t.toml").unwrap();
        crate::study::Plan::new(spec, "t.toml").unwrap().runs
    }

    fn result(run: &PlannedRun, peak: f64, dilation: f64, genesis_steps: u64) -> RunResult {
        RunResult {
            run: run.clone(),
            summary: crate::labs::direct_shear::ShearSummary {
                peak_shear_stress_mpa: peak,
                peak_dilation_deg: dilation,
                particles: 100,
                ..Default::default()
            },
            history: Vec::new(),
            genesis: vec![crate::genesis::GenesisReport {
                steps: genesis_steps,
                ..Default::default()
            }],
        }
    }

    #[test]
    fn a_test_only_variant_is_compared_on_its_own_specimens_and_others_on_seed_means() {
        let plan = runs_of(
            "[[variants]]\nname = \"ref\"\n[[variants]]\nname = \"slow\"\nset = [\"test.shear_velocity_m_s = 0.05\"]\n[[variants]]\nname = \"fine\"\nset = [\"specimen.dmin_mm = 0.7\"]",
        );
        let run = |variant: &str, seed: u64| {
            plan.iter()
                .find(|r| r.variant == variant && r.seed == seed)
                .unwrap()
        };
        // The reference: seeds 1 and 2, peaks 1.0 and 1.2 MPa, dilations 10° and 11°
        // (sample SDs 0.1414 MPa and 0.7071°).
        let reference = [
            result(run("ref", 1), 1.0, 10.0, 7),
            result(run("ref", 2), 1.2, 11.0, 8),
        ];
        let reference: Vec<&RunResult> = reference.iter().collect();
        // A slower shear on the same two specimens: +0.05 MPa on each, +0.5° and +1.5°.
        let slow = [
            result(run("slow", 1), 1.05, 10.5, 7),
            result(run("slow", 2), 1.25, 12.5, 8),
        ];
        let c = &cases("slow", &slow.iter().collect::<Vec<_>>(), &reference)[0];
        assert_eq!(c.compared_with, Comparison::SameSpecimens);
        assert!((c.peak_error.unwrap() - 0.05 / 1.1).abs() < 1e-12, "{c:?}");
        // The pairs' differences: peak 0.05 twice (SD 0, so SE 0), dilation 0.5 and 1.5
        // (SD 0.7071, SE 0.7071/√2 = 0.5).
        assert!(c.peak_error_se.unwrap().abs() < 1e-12, "{c:?}");
        assert!(
            (c.peak_dilation_error_se_deg.unwrap() - 0.5).abs() < 1e-12,
            "{c:?}"
        );
        assert!((c.peak_dilation_error_deg - 1.0).abs() < 1e-12);
        // One pair: the bound σ·√2 from the reference's seed SD.
        let one = [result(run("slow", 1), 1.05, 10.5, 7)];
        let c = &cases("slow", &one.iter().collect::<Vec<_>>(), &reference)[0];
        assert_eq!(c.compared_with, Comparison::SameSpecimens);
        assert!(
            (c.reference_peak_dilation_deg - 10.0).abs() < 1e-12,
            "{c:?}"
        );
        let sd = 0.5f64.sqrt();
        assert!((c.peak_dilation_error_se_deg.unwrap() - sd * 2f64.sqrt()).abs() < 1e-12);
        // A genesis that differs (another build, another count of steps) is no pair.
        let other = [result(run("slow", 1), 1.05, 10.5, 9)];
        let c = &cases("slow", &other.iter().collect::<Vec<_>>(), &reference)[0];
        assert_eq!(c.compared_with, Comparison::SeedMeans);
        // Other particles, other specimens: against the mean of both seeds, SE σ·√(1 + 1/2).
        let fine = [result(run("fine", 1), 1.1, 12.0, 7)];
        let c = &cases("fine", &fine.iter().collect::<Vec<_>>(), &reference)[0];
        assert_eq!(c.compared_with, Comparison::SeedMeans);
        assert!((c.peak_dilation_error_deg - 1.5).abs() < 1e-12);
        let se = sd * 1.5f64.sqrt();
        assert!(
            (c.peak_dilation_error_se_deg.unwrap() - se).abs() < 1e-12,
            "{c:?}"
        );
        // And against a reference of one seed there is no scatter to bound it by.
        let c = &cases("fine", &fine.iter().collect::<Vec<_>>(), &reference[..1])[0];
        assert_eq!(c.peak_dilation_error_se_deg, None);
    }

    #[test]
    fn a_genesis_counts_as_work_at_its_run_s_own_rate() {
        // 1 000 disks, 10 000 steps in 100 s: 10⁵ particle-steps/s, so a 20 s genesis is
        // 2·10⁶ more; the same run on a machine twice as fast has the same work.
        assert_eq!(work(1000, 10_000, 100.0, 20.0, None), 1.2e7);
        assert_eq!(work(1000, 10_000, 50.0, 10.0, None), 1.2e7);
        assert_eq!(work(1000, 10_000, 0.0, 20.0, None), 1e7);
        assert_eq!(rate(1000, 10_000, 0.0), None);
    }
}
