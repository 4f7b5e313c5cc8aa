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
///
/// That estimate holds for a packing in contact. One that carries almost nothing in its
/// circles (below half the target) has gaps to close first, which the estimate, a
/// fraction of a per mille a step, closes only in tens of iterations: a graded packing
/// left loose by its placement took all 40 and still read 0.001 MPa. `loose_strain`, when
/// given, is the least strain of a step in that state; the step after it that overshoots
/// comes back down by the estimate, which holds from above. Uniform packings take `None`
/// and so the radii model revision 1's specimens were grown with.
pub fn reach_isotropic_stress(
    sim: &mut Simulation,
    circles: &[MeasurementCircle],
    target: f64,
    tol: f64,
    pair_kn: f64,
    loose_strain: Option<f64>,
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
        let mut strain = ((target - sigma) / modulus).clamp(-0.01, 0.01);
        if let Some(least) = loose_strain
            && sigma < 0.5 * target
        {
            strain = strain.max(least);
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{BallMaterial, ParticleSet, Wall, WallSet};
    use crate::step::{StepConfig, TimeStep};

    /// A square lattice of 0.15 mm disks in a rigid box, each pair 2% of a radius apart:
    /// the loose state a graded packing can come out of its growth in, with nothing
    /// touching.
    fn loose_lattice() -> (Simulation, Vec<MeasurementCircle>, f64) {
        let r = 1.5e-4;
        let n = 16;
        let spacing = 2.0 * r * 1.01;
        let side = n as f64 * spacing;
        let ball = BallMaterial::from_modulus(2.76e9, 1.5, 0.0, 2205.0);
        let mut p = ParticleSet::default();
        let m = p.add_material(ball);
        for iy in 0..n {
            for ix in 0..n {
                let at = [spacing * (ix as f64 + 0.5), spacing * (iy as f64 + 0.5)];
                p.add(at, r, m, 0);
            }
        }
        let kw = 1.1 * ball.kn;
        let mut walls = WallSet::default();
        let corners = [[0.0, 0.0], [side, 0.0], [side, side], [0.0, side]];
        for k in 0..4 {
            let v = vec![corners[k], corners[(k + 1) % 4]];
            walls.add(Wall::new(&format!("w{k}"), v, kw, kw / 1.5, 0.0));
        }
        let cfg = StepConfig {
            timestep: TimeStep::Auto { safety: 0.8 },
            damping: 0.7,
            rotation: false,
            ..StepConfig::default()
        };
        let circles = vec![MeasurementCircle {
            centre: [0.5 * side, 0.5 * side],
            radius: 0.3 * side,
        }];
        (Simulation::new(p, walls, cfg), circles, ball.kn / 2.0)
    }

    #[test]
    fn a_loose_packing_reaches_its_stress_in_a_few_steps_with_a_least_strain() {
        let target = 0.274e6;
        // The estimate alone grows the radii by about 0.01% a step (σ ≈ 0 against a
        // packing modulus of a few GPa): 40 steps close 0.4% of the 2% gaps, and the
        // packing ends as loose as it began.
        let (mut sim, circles, kn) = loose_lattice();
        let (sigma, iters) =
            reach_isotropic_stress(&mut sim, &circles, target, 0.5, kn, None).unwrap();
        assert_eq!(iters, 40);
        assert!(sigma < 0.5 * target, "{sigma}");
        // With the least strain of 0.1% the gaps close in ten steps and the estimate,
        // which holds once the disks touch, brings it within the tolerance (±50%, the
        // study's) in a few more.
        let (mut sim, circles, kn) = loose_lattice();
        let least = crate::genesis::LOOSE_PACKING_STRAIN;
        let (sigma, iters) =
            reach_isotropic_stress(&mut sim, &circles, target, 0.5, kn, Some(least)).unwrap();
        assert!(iters <= 15, "{iters} steps (12 when written)");
        assert!(((sigma - target) / target).abs() <= 0.5, "{sigma}");
    }
}
