//! What a direct shear test will cost before it runs: particles, time step, steps of each
//! phase, and (with a rate measured on this machine) wall time. The same model gives the
//! ETA while it runs, each phase from its own remaining work, re-based on what the run has
//! measured so far (its real time step once the specimen exists, its real rate).
//!
//! How each number is estimated (docs/cost.md has the measurements behind the constants):
//! - particles: the specimen's area at its porosity over the mean disk area, as genesis
//!   fills it (`genesis::particle_count`; within a few per cent of every run measured);
//! - time step: explicit central differences are stable to Δt ∝ R_min √(ρ / k), and with
//!   the 2D springs of this engine k does not depend on R (k_n = 2tE_c for balls, k̄_n·A ∝
//!   Ē_c for bonds): Δt = K · safety · R_min √(ρ / (E_c + λ̄Ē_c)), with K fitted to the
//!   engine's own critical step on bonded Hawkesbury specimens at three particle sizes;
//! - shear: exact, the distance over the velocity plus half the velocity ramp;
//! - consolidation: the servo's settling, counted in its own steps (its gain is set per
//!   step, `labs::servo`), growing slowly with refinement: 5 650 · (0.8 mm / D_min)^0.4,
//!   fitted to the default scene at draft, standard and paper, 1 and 4 MPa (docs/cost.md),
//!   the least certain phase;
//! - genesis: about 63 000 · (0.8 mm / D_min)^0.6 steps of every particle (two-block
//!   genesis runs twice as many steps on half the particles each), fitted to runs at
//!   draft and standard size;
//! - wall time: each phase's particle-steps over its rate, a measured share of the rate
//!   of a dense packing stepped 200 times just before (`packing_rate`).

use super::direct_shear::{DirectShear, Phase, ShearSpec, ramp_duration_s};
use crate::TimeStep;
use crate::material::BondModel;

/// K of the time-step model (dimensionless): the engine's critical step on bonded
/// Hawkesbury specimens is 0.626 R_min √(ρ / (E_c + λ̄Ē_c)) (4.44·10⁻⁸ s at D_min 0.28 mm,
/// 1.26·10⁻⁷ s at 0.8 mm, safety 0.8).
const TIMESTEP_K: f64 = 0.626;

/// Steps of the servo's consolidation at D_min = 0.8 mm, and how they grow with refinement:
/// measured 7 100 and 4 500 at draft (1 and 4 MPa), 9 400 and 6 700 at standard, 14 000 at
/// paper (1 MPa); the model is within 1.3× of each.
const CONSOLIDATION_STEPS_DRAFT: f64 = 5_650.0;
const CONSOLIDATION_GROWTH: f64 = 0.4;

/// Genesis steps of every particle at D_min = 0.8 mm, and how they grow with refinement.
const GENESIS_STEPS_DRAFT: f64 = 63_000.0;
const GENESIS_GROWTH: f64 = 0.6;

/// One phase's work.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PhaseCost {
    pub steps: f64,
    /// Steps × particles stepped: what wall time is proportional to.
    pub particle_steps: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunCost {
    pub particles: usize,
    pub timestep_s: f64,
    pub genesis: PhaseCost,
    pub consolidation: PhaseCost,
    pub shear: PhaseCost,
}

impl RunCost {
    pub fn estimate(spec: &ShearSpec) -> RunCost {
        let particles = particles(&spec.specimen);
        let timestep_s = match spec.timestep {
            TimeStep::Fixed(dt) => dt,
            TimeStep::Auto { safety } => safety * critical_timestep(spec),
            TimeStep::AtMost(dt) => dt.min(0.8 * critical_timestep(spec)),
        };
        RunCost::with_timestep(spec, particles, timestep_s)
    }

    /// The same model on a known particle count and time step (a built specimen's).
    pub fn with_timestep(spec: &ShearSpec, particles: usize, timestep_s: f64) -> RunCost {
        let n = particles as f64;
        let phase = |steps: f64| PhaseCost {
            steps,
            particle_steps: steps * n,
        };
        let refinement = (0.8 / spec.specimen.dmin_mm).max(0.0);
        RunCost {
            particles,
            timestep_s,
            genesis: phase(GENESIS_STEPS_DRAFT * refinement.powf(GENESIS_GROWTH)),
            consolidation: phase(
                (CONSOLIDATION_STEPS_DRAFT * refinement.powf(CONSOLIDATION_GROWTH))
                    .min(spec.consolidation_max_steps as f64),
            ),
            shear: phase(shear_time_s(spec) / timestep_s),
        }
    }

    pub fn steps(&self) -> f64 {
        self.genesis.steps + self.consolidation.steps + self.shear.steps
    }

    pub fn particle_steps(&self) -> f64 {
        self.genesis.particle_steps + self.consolidation.particle_steps + self.shear.particle_steps
    }

    /// Wall time when a dense packing steps at `packing_rate` particle-steps per second
    /// (`packing_rate()`), each phase at its own share of that rate.
    pub fn wall_seconds(&self, packing_rate: f64) -> f64 {
        let r = packing_rate.max(1.0);
        self.genesis.particle_steps / (GENESIS_OVER_PACKING * r)
            + (self.consolidation.particle_steps + self.shear.particle_steps)
                / (BONDED_OVER_PACKING * r)
    }

    /// One line for a terminal: "about 34 000 particles, Δt 4.4e-8 s, 574 k steps;
    /// estimate 1 h 10 min on this machine".
    /// `packing_rate` as `wall_seconds` takes it.
    pub fn describe(&self, packing_rate: Option<f64>) -> String {
        let mut s = format!(
            "about {} particles, Δt {:.2e} s, {} steps (genesis {}, consolidation {}, shear {})",
            thousands(self.particles as f64),
            self.timestep_s,
            thousands(self.steps()),
            thousands(self.genesis.steps),
            thousands(self.consolidation.steps),
            thousands(self.shear.steps),
        );
        if let Some(r) = packing_rate {
            s.push_str(&format!(
                "; estimated {} on this machine (from {:.1} M particle-steps/s measured now; an estimate, the consolidation's length least of all)",
                duration(self.wall_seconds(r)),
                r / 1e6
            ));
        }
        s
    }
}

/// Steps still to run in a test under way, each phase from its own model: consolidation
/// by its estimate (never less than a tenth of it while the servo is still settling, so a
/// long consolidation does not read as finished), the shear exactly.
pub fn remaining_steps(test: &DirectShear, cost: &RunCost) -> f64 {
    match test.phase {
        Phase::Consolidating => {
            let c = cost.consolidation.steps;
            (c - test.consolidation_steps() as f64).max(0.1 * c) + cost.shear.steps
        }
        Phase::Shearing => test.shear_steps_left().unwrap_or(0.0),
        Phase::Finished => 0.0,
    }
}

/// The disks a specimen's genesis will make: its area at its porosity over the mean disk.
pub fn particles(s: &crate::specimens::SpecimenSpec) -> usize {
    let (l, h) = (s.length_mm * 1e-3, s.height_mm * 1e-3);
    let Some(g) = s.grading else {
        return crate::genesis::particle_count(
            l * h,
            s.porosity,
            s.dmin_mm * 1e-3,
            s.dmax_mm * 1e-3,
        );
    };
    // The size field of the genesis over the whole specimen (both blocks together).
    let trace = crate::specimens::trace(&s.profile, s.length_mm, s.height_mm)
        .unwrap_or_else(|_| vec![[0.0, 0.5 * h], [l, 0.5 * h]]);
    let field = crate::genesis::grading::SizeField {
        trace,
        fine_half_width_m: g.fine_band_mm * 1e-3,
        transition_m: g.grading_mm * 1e-3,
        coarse_factor: g.far_field_scale,
    };
    let poly = crate::genesis::polygon::rectangle(0.0, 0.0, l, h);
    crate::genesis::grading::particle_count(
        &poly,
        &field,
        s.porosity,
        s.dmin_mm * 1e-3,
        s.dmax_mm * 1e-3,
    )
}

/// Seconds the shear takes at the scene's velocity, with its ramp.
pub fn shear_time_s(spec: &ShearSpec) -> f64 {
    let v = spec.shear_velocity_m_s.max(1e-12);
    // Over the ramp the box covers half of what it would at full speed.
    spec.max_shear_mm * 1e-3 / v + 0.5 * ramp_duration_s(v)
}

/// The model's critical step (s) for the specimen's smallest disk.
pub fn critical_timestep(spec: &ShearSpec) -> f64 {
    let m = &spec.specimen.material;
    let bond = match &m.bond {
        BondModel::Parallel {
            modulus_gpa,
            radius_multiplier,
            ..
        } => modulus_gpa * radius_multiplier,
        BondModel::Contact { .. } | BondModel::None => 0.0,
    };
    let modulus_pa = (m.ball_modulus_gpa + bond) * 1e9;
    let r_min = 0.5 * spec.specimen.dmin_mm * 1e-3;
    // The test's step, at its inertial (scaled) density.
    TIMESTEP_K * r_min * (m.density_kg_m3 * spec.density_scale / modulus_pa).sqrt()
}

/// Each phase's particle-step rate over a dense unbonded packing's, same engine, machine
/// and moment (`shearbox bench --what cost`, docs/cost.md): the genesis steps unbonded
/// disks as the packing does; the bonded specimen pays for its bonds and smooth joints.
pub const GENESIS_OVER_PACKING: f64 = 1.0;
pub const BONDED_OVER_PACKING: f64 = 0.64;

/// Particle-steps per second of a dense unbonded packing of 4000 disks stepped `steps`
/// times on the current pool's thread count (`bench::engine`; 200 steps take about 0.3 s).
/// None when the stop request (`shearbox::stop`) ended the timing: nothing to estimate
/// from, and the caller has a stop to honour.
pub fn packing_rate(steps: u64) -> Option<f64> {
    let b = crate::bench::engine(4000, rayon::current_num_threads(), steps.max(20)).ok()?;
    Some(1.0 / b.seconds_per_step_per_particle().max(1e-300))
}

/// 34 453 → "34 000"; 574 213 → "574 k"; 1.2e6 → "1.2 M".
pub fn thousands(x: f64) -> String {
    if x >= 1e6 {
        format!("{:.1} M", x / 1e6)
    } else if x >= 1e5 {
        format!("{:.0} k", x / 1e3)
    } else if x >= 1e3 {
        format!("{:.0} 000", (x / 1e3).round())
    } else {
        format!("{x:.0}")
    }
}

/// 75 → "1 min 15 s"; 4000 → "1 h 07 min".
pub fn duration(s: f64) -> String {
    let t = s.max(0.0).round() as u64;
    if t < 60 {
        format!("{t} s")
    } else if t < 3600 {
        format!("{} min {:02} s", t / 60, t % 60)
    } else {
        let m = (t + 30) / 60;
        format!("{} h {:02} min", m / 60, m % 60)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::labs::direct_shear::{MAX_RAMP_SHEAR_M, SHEAR_RAMP_S};
    use crate::scene::{Quality, presets};

    fn spec(preset: &str, quality: Quality, max_shear_mm: f64) -> ShearSpec {
        let mut s = presets::preset(preset).unwrap();
        s.quality = quality;
        s.test.max_shear_mm = max_shear_mm;
        s.resolve(preset).unwrap()
    }

    #[test]
    fn the_model_meets_the_runs_it_was_fitted_to() {
        // Fig. 9 at standard (`shearbox run planar-smooth-joint --quality standard --seed 3
        // --max-shear-mm 1.6`, docs/cost.md): 34 453 particles, Δt 4.4375e-8 s, 118 301
        // genesis, 74 401 consolidation and 191 552 shear steps.
        let c = RunCost::estimate(&spec("planar-smooth-joint", Quality::Standard, 1.6));
        // Genesis fills the area at its porosity, less the floaters it removes: 1%.
        assert!((c.particles as f64 / 34_453.0 - 1.0).abs() < 0.01, "{c:?}");
        // The engine's step is set by the stiffest neighbourhood of the smallest disk, a
        // matter of its packing: 2% here, and 10% over the seeds and sizes measured.
        assert!((c.timestep_s / 4.4375e-8 - 1.0).abs() < 0.02, "{c:?}");
        // The shear is exact but for the step's drift as contacts change: 1%.
        assert!((c.shear.steps / 191_552.0 - 1.0).abs() < 0.01, "{c:?}");
        // Genesis and consolidation are the fitted, uncertain phases: a factor of 1.5.
        let within = |est: f64, real: f64| (est / real).max(real / est) < 1.5;
        assert!(within(c.genesis.steps, 118_301.0), "{c:?}");
        // The consolidation since the servo's fix (b898ee5) and model revision 1, the
        // default scene's `consolidation_steps` (`shearbox run default --batch --quality Q
        // --set test.normal_stress_mpa=SN --set test.max_shear_mm=0.001`, 2026-12-18,
        // session 20): asked within 1.3×, the fit's worst.
        for (q, sn, real) in [
            (Quality::Draft, 1.0, 7_100.0),
            (Quality::Draft, 4.0, 4_500.0),
            (Quality::Standard, 1.0, 9_400.0),
            (Quality::Standard, 4.0, 6_700.0),
            (Quality::Paper, 1.0, 14_000.0),
        ] {
            let mut s = presets::preset("default").unwrap();
            s.quality = q;
            s.test.normal_stress_mpa = sn;
            let e = RunCost::estimate(&s.resolve("default").unwrap());
            let ratio = e.consolidation.steps / real;
            assert!(ratio.max(1.0 / ratio) < 1.3, "{q:?} {sn} MPa: {e:?}");
        }
        // The README's main job at draft, 1 mm (`shearbox bench --what cost`, 2026-12-18):
        // 4 222 disks, Δt 1.2609e-7 s and 19 829 shear steps; the consolidation 7 100
        // steps (session 20; 23 500 before the servo's fix).
        let d = RunCost::estimate(&spec("default", Quality::Draft, 1.0));
        assert!((d.timestep_s / 1.2609e-7 - 1.0).abs() < 0.02, "{d:?}");
        assert!((d.particles as f64 / 4_222.0 - 1.0).abs() < 0.01, "{d:?}");
        assert!((d.shear.steps / 19_829.0 - 1.0).abs() < 0.01, "{d:?}");
        assert!(within(d.consolidation.steps, 7_100.0), "{d:?}");
        // The ETA at the start of the consolidation (its model plus the exact shear)
        // against the steps both runs really had left: within the factor of 1.5 asked of
        // an ETA from its first value.
        for (c, real) in [(&c, 9_400.0 + 191_552.0), (&d, 7_100.0 + 19_829.0)] {
            let first = c.consolidation.steps + c.shear.steps;
            assert!(within(first, real), "{first} against {real}");
        }
    }

    #[test]
    fn the_shear_takes_its_distance_over_its_velocity_plus_half_its_ramp() {
        let s = spec("planar-genesis", Quality::Draft, 2.0);
        let expected = 2.0e-3 / s.shear_velocity_m_s
            + 0.5 * SHEAR_RAMP_S.min(2.0 * MAX_RAMP_SHEAR_M / s.shear_velocity_m_s);
        assert!((shear_time_s(&s) - expected).abs() < 1e-15);
    }

    #[test]
    fn durations_and_counts_read_as_a_person_writes_them() {
        assert_eq!(duration(42.4), "42 s");
        assert_eq!(duration(75.0), "1 min 15 s");
        assert_eq!(duration(119.6), "2 min 00 s");
        assert_eq!(duration(4000.0), "1 h 07 min");
        assert_eq!(thousands(34_453.0), "34 000");
        assert_eq!(thousands(574_213.0), "574 k");
        assert_eq!(thousands(1_234_567.0), "1.2 M");
    }
}
