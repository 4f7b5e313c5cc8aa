//! Sample genesis after Potyondy & Cundall (2004), as the study applies it (docs/model.md,
//! "Specimen genesis"): fill a vessel of frictionless walls with disks at a target
//! porosity, let them rearrange, scale radii to a small isotropic stress measured in
//! measurement circles, eliminate floaters, then install bonds where disks touch.

pub mod bonding;
pub mod floaters;
pub mod grading;
pub mod placement;
pub mod polygon;
pub mod relax;

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::material::RockMaterial;
use crate::measure::MeasurementCircle;
use crate::state::{Wall, WallSet};
use crate::{Simulation, StepConfig, StepError, TimeStep};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GenesisSpec {
    /// The vessel as open polylines that together close it, each listed so the material
    /// lies on its left (anticlockwise overall), in metres. A rough joint side is one
    /// polyline so its vertices are shared, not doubled.
    pub walls: Vec<Vec<[f64; 2]>>,
    pub dmin_m: f64,
    pub dmax_m: f64,
    /// Target 2D porosity of the packing (Potyondy & Cundall use 0.16).
    pub porosity: f64,
    pub material: RockMaterial,
    /// Target isotropic stress σ0t (Pa): 1% of the UCS in the study.
    pub isotropic_stress_pa: f64,
    /// Accepted |σ0 − σ0t|/σ0t (0.5 in the study).
    pub isotropic_tolerance: f64,
    pub floater_min_contacts: usize,
    pub install_bonds: bool,
    pub seed: u64,
    /// Group tag of every particle made (the block).
    pub group: u16,
    /// Graded resolution: [dmin_m, dmax_m] is the fine range, scaled by the field where
    /// a disk lies (none: uniform).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub size_field: Option<grading::SizeField>,
}

impl GenesisSpec {
    /// The study's defaults for a vessel: porosity 0.16, σ0t = 1% of 27.4 MPa, tolerance
    /// 0.5, floaters need three contacts.
    pub fn new(
        walls: Vec<Vec<[f64; 2]>>,
        dmin_m: f64,
        dmax_m: f64,
        material: RockMaterial,
        seed: u64,
    ) -> Self {
        GenesisSpec {
            walls,
            dmin_m,
            dmax_m,
            porosity: 0.16,
            material,
            isotropic_stress_pa: 0.01 * 27.4e6,
            isotropic_tolerance: 0.5,
            floater_min_contacts: 3,
            install_bonds: true,
            seed,
            group: 0,
            size_field: None,
        }
    }

    /// The largest diameter any disk may be drawn with.
    pub fn largest_diameter_m(&self) -> f64 {
        self.dmax_m * self.size_field.as_ref().map_or(1.0, |f| f.coarse_factor)
    }

    /// Disks the vessel holds at the porosity (`area` its area).
    pub fn particle_count(&self, area: f64) -> usize {
        match &self.size_field {
            None => particle_count(area, self.porosity, self.dmin_m, self.dmax_m),
            Some(f) => {
                grading::particle_count(&self.polygon(), f, self.porosity, self.dmin_m, self.dmax_m)
            }
        }
    }

    /// The closed polygon the walls bound.
    pub fn polygon(&self) -> Vec<[f64; 2]> {
        let mut poly: Vec<[f64; 2]> = Vec::new();
        for w in &self.walls {
            for &v in w {
                if poly.last() != Some(&v) {
                    poly.push(v);
                }
            }
        }
        if poly.len() > 1 && poly.first() == poly.last() {
            poly.pop();
        }
        poly
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GenesisReport {
    pub particles: usize,
    pub porosity: f64,
    pub coordination_number: f64,
    pub floaters_left: usize,
    pub floaters_fixed: usize,
    pub floaters_removed: usize,
    pub isotropic_stress_mpa: f64,
    pub isotropic_target_mpa: f64,
    pub isotropic_iterations: usize,
    pub escaped_removed: usize,
    pub parallel_bonds: usize,
    pub contact_bonds: usize,
    pub steps: u64,
    /// One line per phase: what it reached and the steps it took.
    pub phases: Vec<String>,
}

/// A genesis's work, each block's particles × its steps summed: a two-block genesis steps
/// each block on its own. The same on any machine, where its seconds are not.
pub fn particle_steps(blocks: &[GenesisReport]) -> f64 {
    blocks
        .iter()
        .map(|g| g.steps as f64 * g.particles as f64)
        .sum()
}

#[derive(Debug, Error)]
pub enum GenesisError {
    #[error("genesis: {field} = {value} is invalid: {why}")]
    Invalid {
        field: &'static str,
        value: String,
        why: String,
    },
    #[error("genesis: {0}")]
    Step(#[from] StepError),
}

fn invalid(field: &'static str, value: impl ToString, why: &str) -> GenesisError {
    GenesisError::Invalid {
        field,
        value: crate::labs::limits::tidy(value.to_string()),
        why: why.to_string(),
    }
}

/// The least radius strain of a scaling step while a graded packing is loose (a tenth of
/// a per cent: once its disks touch, about 3 MPa of overshoot at most, which the next step
/// takes back; 40 steps close up to 8% of area).
pub const LOOSE_PACKING_STRAIN: f64 = 1e-3;

/// Mean of D² for diameters uniform in [a, b].
pub fn mean_d2(a: f64, b: f64) -> f64 {
    if (b - a).abs() < 1e-15 * b.abs() {
        a * a
    } else {
        (b.powi(3) - a.powi(3)) / (3.0 * (b - a))
    }
}

/// Particles a vessel of `area` holds at `porosity`.
pub fn particle_count(area: f64, porosity: f64, dmin: f64, dmax: f64) -> usize {
    let mean_area = std::f64::consts::PI * mean_d2(dmin, dmax) / 4.0;
    (area * (1.0 - porosity) / mean_area).round() as usize
}

/// Five circles: the centre of the vessel's box and four around it, each as large as
/// fits inside the vessel (Fig. 11c of the study).
pub fn measurement_circles(poly: &[[f64; 2]], dmax: f64) -> Vec<MeasurementCircle> {
    let (lo, hi) = polygon::bounding_box(poly);
    let (w, h) = (hi[0] - lo[0], hi[1] - lo[1]);
    let c = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
    let r0 = 0.2 * w.min(h);
    let spots = [
        c,
        [c[0] - 0.25 * w, c[1] - 0.25 * h],
        [c[0] + 0.25 * w, c[1] - 0.25 * h],
        [c[0] - 0.25 * w, c[1] + 0.25 * h],
        [c[0] + 0.25 * w, c[1] + 0.25 * h],
    ];
    spots
        .iter()
        .filter(|&&s| polygon::contains(poly, s))
        .map(|&s| {
            let room = polygon::distance_to_boundary(poly, s) - dmax;
            MeasurementCircle {
                centre: s,
                radius: r0.min(room).max(2.0 * dmax),
            }
        })
        .collect()
}

/// Mean isotropic stress over the circles (Pa).
pub fn isotropic_stress(sim: &Simulation, circles: &[MeasurementCircle]) -> f64 {
    if circles.is_empty() {
        return 0.0;
    }
    circles
        .iter()
        .map(|c| c.read(sim).isotropic_stress())
        .sum::<f64>()
        / circles.len() as f64
}

pub fn validate(spec: &GenesisSpec) -> Result<f64, GenesisError> {
    if !(spec.dmin_m.is_finite() && spec.dmin_m > 0.0) {
        return Err(invalid("dmin_m", spec.dmin_m, "must be a positive length"));
    }
    if !(spec.dmax_m.is_finite() && spec.dmax_m >= spec.dmin_m) {
        return Err(invalid("dmax_m", spec.dmax_m, "must be at least dmin_m"));
    }
    if spec.dmax_m > 3.0 * spec.dmin_m {
        return Err(invalid(
            "dmax_m",
            spec.dmax_m,
            "Dmax/Dmin above 3 is outside the tested range [1, 3]",
        ));
    }
    if !(spec.porosity > 0.05 && spec.porosity < 0.5) {
        return Err(invalid(
            "porosity",
            spec.porosity,
            "must lie in (0.05, 0.5)",
        ));
    }
    if !(spec.isotropic_stress_pa.is_finite() && spec.isotropic_stress_pa > 0.0) {
        return Err(invalid(
            "isotropic_stress_pa",
            spec.isotropic_stress_pa,
            "must be positive",
        ));
    }
    if !(spec.isotropic_tolerance > 0.0 && spec.isotropic_tolerance <= 1.0) {
        return Err(invalid(
            "isotropic_tolerance",
            spec.isotropic_tolerance,
            "must lie in (0, 1]",
        ));
    }
    spec.material
        .validate()
        .map_err(|e| invalid("material", &spec.material.name, &e))?;
    let poly = spec.polygon();
    if poly.len() < 3 {
        return Err(invalid(
            "walls",
            poly.len(),
            "a vessel needs at least three corners",
        ));
    }
    if poly.iter().flatten().any(|v| !v.is_finite()) {
        return Err(invalid(
            "walls",
            "non-finite vertex",
            "every vertex must be finite",
        ));
    }
    let area = polygon::signed_area(&poly);
    if area <= 0.0 {
        return Err(invalid(
            "walls",
            format!("area {area:.3e} m²"),
            "list the vessel anticlockwise (material on the left)",
        ));
    }
    if let Some(f) = &spec.size_field {
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        if !(f.coarse_factor.is_finite() && (1.0..=4.0).contains(&f.coarse_factor)) {
            return Err(invalid(
                "size_field.coarse_factor",
                f.coarse_factor,
                "must lie in [1, 4]",
            ));
        }
        if !ok(f.fine_half_width_m) || !ok(f.transition_m) {
            return Err(invalid(
                "size_field",
                format!("{} m, {} m", f.fine_half_width_m, f.transition_m),
                "the fine band and the transition must be lengths ≥ 0",
            ));
        }
        if f.trace.len() < 2 || f.trace.iter().flatten().any(|v| !v.is_finite()) {
            return Err(invalid(
                "size_field.trace",
                f.trace.len(),
                "needs at least two finite points",
            ));
        }
    }
    let n = spec.particle_count(area);
    if n == 0 {
        return Err(invalid(
            "dmin_m",
            spec.dmin_m,
            "the particles are larger than the vessel",
        ));
    }
    if n > 5_000_000 {
        return Err(invalid(
            "dmin_m",
            spec.dmin_m,
            &format!("{n} particles exceed the 5 million this build allows"),
        ));
    }
    Ok(area)
}

/// Runs the whole genesis and returns the bonded sample, still inside its vessel walls.
pub fn generate(spec: &GenesisSpec) -> Result<(Simulation, GenesisReport), GenesisError> {
    let area = validate(spec)?;
    let poly = spec.polygon();
    let mut rng = crate::rng::Rng::stream(spec.seed, "genesis");
    let n = spec.particle_count(area);
    let ball = spec.material.ball();
    let frictionless = crate::state::BallMaterial {
        friction: 0.0,
        rolling_friction: 0.0,
        ..ball
    };
    let particles = match &spec.size_field {
        None => placement::place(
            &poly,
            n,
            spec.dmin_m,
            spec.dmax_m,
            frictionless,
            spec.group,
            &mut rng,
        ),
        Some(field) => placement::place_graded(
            &poly,
            n,
            spec.dmin_m,
            spec.dmax_m,
            field,
            frictionless,
            spec.group,
            &mut rng,
        ),
    };
    // Neighbour searches and caps reach as far as the largest disk.
    let dmax = spec.largest_diameter_m();
    let kw = 1.1 * ball.kn;
    let mut walls = WallSet::default();
    for (k, w) in spec.walls.iter().enumerate() {
        walls.add(Wall::new(
            &format!("vessel-{k}"),
            w.clone(),
            kw,
            kw / spec.material.ball_kn_over_ks,
            0.0,
        ));
    }
    let cfg = StepConfig {
        timestep: TimeStep::Auto { safety: 0.8 },
        damping: 0.7,
        rotation: false,
        ..StepConfig::default()
    };
    let mut sim = Simulation::new(particles, walls, cfg);
    let mut report = GenesisReport {
        isotropic_target_mpa: spec.isotropic_stress_pa / 1e6,
        ..GenesisReport::default()
    };

    let mark = |sim: &Simulation, report: &mut GenesisReport, what: String| {
        report.phases.push(format!("{what} (step {})", sim.steps));
    };
    placement::expand_to_full_size(&mut sim)?;
    let ratio_steps = relax::settle(&mut sim, 1e-3, 30_000)?;
    report.escaped_removed = placement::remove_escaped(&mut sim, &poly);
    mark(
        &sim,
        &mut report,
        format!(
            "{} disks grown to full size and settled in {ratio_steps} steps",
            sim.particles.len()
        ),
    );

    // Floater elimination raises the stress a little; the two phases alternate until
    // both hold (usually one or two rounds).
    let circles = measurement_circles(&poly, dmax);
    let mut sigma = 0.0;
    for round in 0..6 {
        let (s, iters) = relax::reach_isotropic_stress(
            &mut sim,
            &circles,
            spec.isotropic_stress_pa,
            spec.isotropic_tolerance,
            ball.kn / 2.0,
            // A graded packing may come out of its growth loose (`reach_isotropic_stress`).
            spec.size_field.as_ref().map(|_| LOOSE_PACKING_STRAIN),
        )?;
        report.isotropic_iterations += iters;
        mark(
            &sim,
            &mut report,
            format!(
                "isotropic stress {:.4} MPa after {iters} radius scalings",
                s / 1e6
            ),
        );
        let (fixed, left) =
            floaters::eliminate(&mut sim, &poly, dmax, spec.floater_min_contacts, dmax)?;
        report.floaters_fixed += fixed;
        report.floaters_left = left;
        report.escaped_removed += placement::remove_escaped(&mut sim, &poly);
        sigma = isotropic_stress(&sim, &circles);
        mark(
            &sim,
            &mut report,
            format!(
                "{fixed} floaters grown, {left} left; isotropic stress {:.4} MPa",
                sigma / 1e6
            ),
        );
        let stress_ok = ((sigma - spec.isotropic_stress_pa) / spec.isotropic_stress_pa).abs()
            <= spec.isotropic_tolerance;
        if stress_ok && (left == 0 || round >= 3) {
            break;
        }
    }
    // A disk that growth could not wedge in sits alone in a pore far larger than itself:
    // it carries nothing and would only be a loose grain. It goes, and the report says so.
    let stuck = floaters::floaters(&sim, &poly, dmax, spec.floater_min_contacts);
    if !stuck.is_empty() {
        let set: std::collections::BTreeSet<usize> = stuck.iter().copied().collect();
        bonding::remove_particles(&mut sim, |k| set.contains(&k));
        sim.run(1)?;
        report.floaters_removed = set.len();
        report.floaters_left =
            floaters::floaters(&sim, &poly, dmax, spec.floater_min_contacts).len();
        let line = format!(
            "{} unfixable floaters removed, {} left",
            set.len(),
            report.floaters_left
        );
        mark(&sim, &mut report, line);
    }
    report.isotropic_stress_mpa = sigma / 1e6;

    // From here on the balls have their real friction (and rolling resistance, if any).
    for m in sim.particles.materials.iter_mut() {
        m.friction = ball.friction;
        m.rolling_friction = ball.rolling_friction;
    }
    sim.invalidate();
    if spec.install_bonds {
        let (pb, cb) = bonding::install(
            &mut sim,
            &spec.material,
            &mut crate::rng::Rng::stream(spec.seed, "bonds"),
        )?;
        report.parallel_bonds = pb;
        report.contact_bonds = cb;
    }
    sim.config.rotation = true;
    sim.invalidate();
    report.particles = sim.particles.len();
    report.porosity = placement::porosity(&sim, area);
    report.coordination_number = sim.coordination_number();
    report.steps = sim.steps;
    let bonds = report.parallel_bonds + report.contact_bonds;
    mark(&sim, &mut report, format!("{bonds} bonds installed"));
    Ok((sim, report))
}
