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
    pub reference_seeds: usize,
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
/// reference scatter beside it, and the mean cost of a test.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct VariantRow {
    pub variant: String,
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
    pub residual_error: Option<f64>,
    pub cracks_error: Option<f64>,
    /// The cases the plan gives the variant (compared or not yet).
    pub planned_cases: usize,
    /// Within the study's bar on every case it runs (`within_bar`); empty while undecided.
    pub within_bar: Option<bool>,
}

/// The accuracy a variant must keep on every case (`[frontier]` of the study file): peak
/// strength within `peak` (a fraction) of the reference and peak dilation within
/// `dilation_deg`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bar {
    pub peak: f64,
    pub dilation_deg: f64,
}

impl Bar {
    fn holds(&self, c: &CaseRow) -> bool {
        c.peak_error.is_some_and(|e| e.abs() <= self.peak)
            && c.peak_dilation_error_deg.abs() <= self.dilation_deg
    }
}

/// Whether a variant keeps within the bar on every case it runs: no as soon as one
/// compared case is outside it (more cases cannot bring it back), yes once all
/// `planned_cases` are compared and within it, undecided while some lack runs or
/// references.
pub fn within_bar(cases: &[CaseRow], planned_cases: usize, bar: Bar) -> Option<bool> {
    if cases.iter().any(|c| !bar.holds(c)) {
        Some(false)
    } else if planned_cases > 0 && cases.len() >= planned_cases {
        Some(true)
    } else {
        None
    }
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
/// normal stress; any seeds). A case without reference runs is left out.
pub fn cases(variant: &str, runs: &[&RunResult], reference: &[&RunResult]) -> Vec<CaseRow> {
    let keys = case_keys(runs.iter().map(|r| &r.run));
    let mut out = Vec::new();
    for k in keys {
        let mine: Vec<Numbers> = runs
            .iter()
            .filter(|r| key(r) == k)
            .map(|r| Numbers::of(r))
            .collect();
        let theirs: Vec<Numbers> = reference
            .iter()
            .filter(|r| key(r) == k)
            .map(|r| Numbers::of(r))
            .collect();
        if theirs.is_empty() {
            continue;
        }
        let stat = |set: &[Numbers], f: fn(&Numbers) -> f64| {
            mean_sd(&set.iter().map(f).collect::<Vec<_>>())
        };
        let both = |f: fn(&Numbers) -> f64| (stat(&mine, f), stat(&theirs, f));
        let pct = |sd: Option<f64>, m: f64| sd.and_then(|s| relative(m + s, m));
        let ((peak, _), (rpeak, rpeak_sd)) = both(|n| n.peak_mpa);
        let ((disp, _), (rdisp, rdisp_sd)) = both(|n| n.disp_at_peak_mm);
        let ((dil, _), (rdil, rdil_sd)) = both(|n| n.peak_dilation_deg);
        let ((res, _), (rres, rres_sd)) = both(|n| n.residual_mpa);
        let ((cr, _), (rcr, rcr_sd)) = both(|n| n.cracks);
        let ((work, _), (rwork, _)) = both(|n| n.work);
        let cost = |n: &Numbers| n.seconds + n.genesis_seconds;
        let ((secs, _), (rsecs, _)) = (
            mean_sd(&mine.iter().map(cost).collect::<Vec<_>>()),
            mean_sd(&theirs.iter().map(cost).collect::<Vec<_>>()),
        );
        out.push(CaseRow {
            variant: variant.to_string(),
            profile: k.0.clone(),
            method: k.1.clone(),
            normal_stress_mpa: f64::from_bits(k.2),
            seeds: mine.len(),
            reference_seeds: theirs.len(),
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
    VariantRow {
        variant: name.to_string(),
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
        residual_error: worst(cases.iter().map(|c| c.residual_error)),
        cracks_error: worst(cases.iter().map(|c| c.cracks_error)),
        planned_cases,
        within_bar: within_bar(cases, planned_cases, bar),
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

    #[test]
    fn the_bar_fails_on_one_case_and_holds_only_on_all() {
        let bar = Bar {
            peak: 0.05,
            dilation_deg: 1.0,
        };
        let case = |peak_error: f64, dil: f64| CaseRow {
            peak_error: Some(peak_error),
            peak_dilation_error_deg: dil,
            ..CaseRow::default()
        };
        // Within on both numbers, including the edges: yes only once all cases are in.
        let good = [case(0.05, -1.0), case(-0.021, 0.3)];
        assert_eq!(within_bar(&good, 2, bar), Some(true));
        assert_eq!(within_bar(&good, 4, bar), None);
        assert_eq!(within_bar(&[], 4, bar), None);
        assert_eq!(within_bar(&[], 0, bar), None);
        // One case outside on either number decides, whatever is still missing.
        assert_eq!(within_bar(&[case(0.051, 0.0)], 4, bar), Some(false));
        assert_eq!(within_bar(&[case(0.0, -1.01)], 4, bar), Some(false));
        // A case whose error cannot be formed is not within.
        let unknown = CaseRow {
            peak_error: None,
            ..CaseRow::default()
        };
        assert_eq!(within_bar(&[unknown], 1, bar), Some(false));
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
