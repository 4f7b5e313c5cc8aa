//! A measurement circle. Stress is the average of the particles' stress over the circle
//! (PFC2D): σ = (1 − n)/ΣV_p · Σ_p Σ_c (x_c − x_p) ⊗ F_c, over the particles whose centres
//! lie inside, with the porosity n of the circle correcting for the void between them.
//! Signs here are the rock mechanics ones: compression positive.

use serde::{Deserialize, Serialize};

use crate::Simulation;
use crate::state::THICKNESS_M;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MeasurementCircle {
    pub centre: [f64; 2],
    pub radius: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CircleReading {
    /// Stress tensor [σxx, σyy, σxy] (Pa, compression positive).
    pub stress: [f64; 3],
    /// Velocity gradient fitted to the particles inside: [∂vx/∂x, ∂vy/∂y, ½(∂vx/∂y + ∂vy/∂x)] (1/s).
    pub strain_rate: [f64; 3],
    pub porosity: f64,
    /// Mean number of force-carrying contacts (including bonds) per particle inside.
    pub coordination: f64,
    pub particles: usize,
}

impl CircleReading {
    /// The isotropic stress σ0 = (σ11 + σ22)/2 of Potyondy & Cundall's genesis.
    pub fn isotropic_stress(&self) -> f64 {
        0.5 * (self.stress[0] + self.stress[1])
    }
}

/// Area of the intersection of two circles of radii `r1`, `r2` with centres `d` apart.
pub fn lens_area(r1: f64, r2: f64, d: f64) -> f64 {
    use std::f64::consts::PI;
    if d >= r1 + r2 {
        return 0.0;
    }
    if d <= (r1 - r2).abs() {
        let r = r1.min(r2);
        return PI * r * r;
    }
    let a1 = ((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1))
        .clamp(-1.0, 1.0)
        .acos();
    let a2 = ((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2))
        .clamp(-1.0, 1.0)
        .acos();
    let k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
    r1 * r1 * a1 + r2 * r2 * a2 - 0.5 * k.max(0.0).sqrt()
}

impl MeasurementCircle {
    pub fn contains(&self, p: [f64; 2]) -> bool {
        let (dx, dy) = (p[0] - self.centre[0], p[1] - self.centre[1]);
        dx * dx + dy * dy <= self.radius * self.radius
    }

    /// Reads the circle from the forces of the last step.
    pub fn read(&self, sim: &Simulation) -> CircleReading {
        let p = &sim.particles;
        let inside: Vec<bool> = p.pos.iter().map(|&x| self.contains(x)).collect();
        let n_in = inside.iter().filter(|&&b| b).count();
        // Porosity from the disks' areas clipped to the circle.
        let solid: f64 = (0..p.len())
            .map(|k| {
                let (dx, dy) = (p.pos[k][0] - self.centre[0], p.pos[k][1] - self.centre[1]);
                lens_area(self.radius, p.radius[k], (dx * dx + dy * dy).sqrt())
            })
            .sum();
        let area = std::f64::consts::PI * self.radius * self.radius;
        let porosity = (1.0 - solid / area).clamp(0.0, 1.0);
        let volume: f64 = (0..p.len())
            .filter(|&k| inside[k])
            .map(|k| std::f64::consts::PI * p.radius[k] * p.radius[k] * THICKNESS_M)
            .sum();
        let mut sum = [0.0; 4]; // xx, xy, yx, yy of Σ (x_c − x_p) ⊗ F_c
        let mut contacts = 0usize;
        let mut add = |k: usize, point: [f64; 2], f: [f64; 2]| {
            let r = [point[0] - p.pos[k][0], point[1] - p.pos[k][1]];
            sum[0] += r[0] * f[0];
            sum[1] += r[0] * f[1];
            sum[2] += r[1] * f[0];
            sum[3] += r[1] * f[1];
        };
        sim.for_each_force(|v| {
            let on = v.on as usize;
            if inside[on] {
                add(on, v.point, v.force);
                contacts += 1;
            }
            if let Some(from) = v.from {
                let from = from as usize;
                if inside[from] {
                    add(from, v.point, [-v.force[0], -v.force[1]]);
                    contacts += 1;
                }
            }
        });
        let stress = if volume > 0.0 {
            // A particle squeezed from both sides has (x_c − x_p)·F < 0: the minus sign
            // makes compression positive.
            let s = -(1.0 - porosity) / (volume / THICKNESS_M) / THICKNESS_M;
            [s * sum[0], s * sum[3], s * 0.5 * (sum[1] + sum[2])]
        } else {
            [0.0; 3]
        };
        CircleReading {
            stress,
            strain_rate: self.strain_rate(sim, &inside),
            porosity,
            coordination: if n_in > 0 {
                contacts as f64 / n_in as f64
            } else {
                0.0
            },
            particles: n_in,
        }
    }

    /// Least-squares velocity gradient of the particles inside: v = v̄ + L (x − x̄).
    fn strain_rate(&self, sim: &Simulation, inside: &[bool]) -> [f64; 3] {
        let p = &sim.particles;
        let ks: Vec<usize> = (0..p.len()).filter(|&k| inside[k]).collect();
        if ks.len() < 3 {
            return [0.0; 3];
        }
        let m = ks.len() as f64;
        let mean = |f: &dyn Fn(usize) -> f64| ks.iter().map(|&k| f(k)).sum::<f64>() / m;
        let (xm, ym) = (mean(&|k| p.pos[k][0]), mean(&|k| p.pos[k][1]));
        let (uxm, uym) = (mean(&|k| p.vel[k][0]), mean(&|k| p.vel[k][1]));
        let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
        let (mut bxx, mut bxy, mut byx, mut byy) = (0.0, 0.0, 0.0, 0.0);
        for &k in &ks {
            let (dx, dy) = (p.pos[k][0] - xm, p.pos[k][1] - ym);
            let (du, dv) = (p.vel[k][0] - uxm, p.vel[k][1] - uym);
            sxx += dx * dx;
            sxy += dx * dy;
            syy += dy * dy;
            bxx += du * dx;
            bxy += du * dy;
            byx += dv * dx;
            byy += dv * dy;
        }
        let det = sxx * syy - sxy * sxy;
        if det.abs() < 1e-300 {
            return [0.0; 3];
        }
        // L = B S⁻¹ with S the position covariance.
        let (i00, i01, i11) = (syy / det, -sxy / det, sxx / det);
        let l00 = bxx * i00 + bxy * i01;
        let l01 = bxx * i01 + bxy * i11;
        let l10 = byx * i00 + byy * i01;
        let l11 = byx * i01 + byy * i11;
        [l00, l11, 0.5 * (l01 + l10)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lens_area_limits() {
        use std::f64::consts::PI;
        assert_eq!(lens_area(1.0, 1.0, 2.5), 0.0);
        assert!((lens_area(2.0, 1.0, 0.5) - PI).abs() < 1e-12);
        // Two unit circles one radius apart: 2π/3 − √3/2.
        let expected = 2.0 * PI / 3.0 - 3f64.sqrt() / 2.0;
        assert!((lens_area(1.0, 1.0, 1.0) - expected).abs() < 1e-12);
    }
}
