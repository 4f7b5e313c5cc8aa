//! Cycling to equilibrium, and the uniform radius scaling that brings the packing to the
//! target isotropic stress (Potyondy & Cundall 2004, §3.1 step 3).

use super::isotropic_stress;
use crate::measure::MeasurementCircle;
use crate::{Simulation, StepError};

/// Mean unbalanced force over mean contact force: PFC's measure of static equilibrium.
pub fn unbalanced_ratio(sim: &Simulation) -> f64 {
    let n = sim.particles.len();
    if n == 0 {
        return 0.0;
    }
    let unbalanced: f64 = sim
        .particles
        .force
        .iter()
        .zip(&sim.particles.inv_mass)
        .filter(|(_, im)| **im > 0.0)
        .map(|(f, _)| (f[0] * f[0] + f[1] * f[1]).sqrt())
        .sum::<f64>()
        / n as f64;
    let (mut sum, mut count) = (0.0, 0usize);
    sim.for_each_force(|v| {
        sum += (v.force[0] * v.force[0] + v.force[1] * v.force[1]).sqrt();
        count += 1;
    });
    if count == 0 || sum == 0.0 {
        // Nothing touches: a gas is in equilibrium only when it is at rest.
        return if unbalanced == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
    }
    unbalanced / (sum / count as f64)
}

/// Steps until the unbalanced-force ratio falls below `tol` (checked every 50 steps) or
/// `max_steps` pass. Returns the steps taken.
pub fn settle(sim: &mut Simulation, tol: f64, max_steps: u64) -> Result<u64, StepError> {
    let mut taken = 0;
    while taken < max_steps {
        sim.run(50)?;
        taken += 50;
        if unbalanced_ratio(sim) < tol {
            break;
        }
    }
    Ok(taken)
}

/// Scales all radii uniformly until the mean isotropic stress in the circles is within
/// `tol` (relative) of `target`. The radius change per iteration follows from the stress a
/// packing of contact stiffness k_n builds per unit of relative overlap, σ ≈ Z(1−n)k_n ε/π
/// in 2D, so it converges in a few iterations from either side. Returns the stress reached
/// and the iterations used.
pub fn reach_isotropic_stress(
    sim: &mut Simulation,
    circles: &[MeasurementCircle],
    target: f64,
    tol: f64,
    pair_kn: f64,
) -> Result<(f64, usize), StepError> {
    let mut sigma = isotropic_stress(sim, circles);
    for iter in 0..40 {
        if ((sigma - target) / target).abs() <= tol {
            return Ok((sigma, iter));
        }
        let z = sim.coordination_number().max(3.0);
        let porosity = 0.16;
        let modulus = z * (1.0 - porosity) * pair_kn / std::f64::consts::PI;
        // Aim at the target; never more than 1% of a radius per iteration.
        let strain = ((target - sigma) / modulus).clamp(-0.01, 0.01);
        for k in 0..sim.particles.len() {
            let r = sim.particles.radius[k] * (1.0 + strain);
            sim.particles.set_radius(k, r);
        }
        sim.invalidate();
        settle(sim, 1e-3, 10_000)?;
        sigma = isotropic_stress(sim, circles);
    }
    Ok((sigma, 40))
}
