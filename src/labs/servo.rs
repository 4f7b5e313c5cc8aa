//! PFC's wall servo (docs/model.md, "Servo walls"): the wall velocity is
//! u = G(σ_measured − σ_target), G = α A / (k_n N_c Δt), α ≈ 0.5, so that one step's
//! correction would remove about half of the stress error through the N_c contacts of
//! stiffness k_n the wall is pushing.
//!
//! A purely proportional servo lags a wall that must keep moving: following a joint that
//! dilates at v needs a standing error v/G, 5% of 1 MPa for a draft saw-tooth test. An
//! integral term with a time constant of a few thousand steps removes that offset without
//! disturbing the fast proportional response.

use serde::{Deserialize, Serialize};

use crate::Simulation;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Servo {
    pub wall: usize,
    /// Unit normal pointing from the wall into the material it loads.
    pub into_material: [f64; 2],
    /// Loaded length × thickness (m²).
    pub area_m2: f64,
    pub target_pa: f64,
    pub alpha: f64,
    /// Speed limit (m/s), so a wall that lost contact approaches without a jump.
    pub max_speed: f64,
    /// Velocity added along the wall (e.g. the shear box's motion), m/s.
    pub carry: [f64; 2],
    /// Integral time constant in steps (0: proportional only).
    #[serde(default)]
    pub integral_steps: f64,
    /// ∫ error dt (Pa·s), the integral term's memory.
    #[serde(default)]
    pub integral_pa_s: f64,
}

impl Servo {
    /// Stress the particles exert on the wall along its normal (Pa, compression positive).
    pub fn measured_pa(&self, sim: &Simulation) -> f64 {
        let f = sim.walls.walls[self.wall].force;
        -(f[0] * self.into_material[0] + f[1] * self.into_material[1]) / self.area_m2
    }

    /// Sets the wall's velocity for the next step: `carry` plus the servo's speed.
    pub fn update(&mut self, sim: &mut Simulation) {
        let speed = self.normal_speed(sim);
        let w = &mut sim.walls.walls[self.wall];
        w.velocity = [
            self.carry[0] + speed * self.into_material[0],
            self.carry[1] + speed * self.into_material[1],
        ];
    }

    /// The servo's speed into the material for the next step (m/s; negative: retreat),
    /// advancing its integral term; the caller writes the wall's velocity.
    pub fn normal_speed(&mut self, sim: &Simulation) -> f64 {
        let w = &sim.walls.walls[self.wall];
        let ball_kn = sim
            .particles
            .materials
            .iter()
            .map(|m| m.kn)
            .fold(0.0, f64::max);
        let kn = crate::laws::linear::series(ball_kn, w.kn);
        let nc = w.active_contacts.max(1) as f64;
        let gain = self.alpha * self.area_m2 / (kn * nc * sim.dt.max(1e-300));
        let error = self.measured_pa(sim) - self.target_pa;
        let dt = sim.dt.max(1e-300);
        let mut drive = error;
        if self.integral_steps > 0.0 {
            let ti = self.integral_steps * dt;
            // Anti-windup: the integral never asks for more than the speed limit.
            let limit = self.max_speed / gain.max(1e-300) * ti;
            self.integral_pa_s = (self.integral_pa_s + error * dt).clamp(-limit, limit);
            drive += self.integral_pa_s / ti;
        }
        // Too much stress: retreat against the normal; too little: advance.
        (-gain * drive).clamp(-self.max_speed, self.max_speed)
    }
}
