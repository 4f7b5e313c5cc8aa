//! The engine at the precision it has: collisions, oblique impacts with friction and spin,
//! local damping and the automatic time step against closed-form results, with every
//! tolerance derived from the error of explicit central differences (docs/engine-tests.md
//! gives the derivations and the measured errors).
//!
//! Notation: ω the normal contact frequency, T = π/ω the contact duration, Δt the step,
//! x = (ω Δt)². Entering or leaving a contact part-way through a step is the only error
//! of the scheme for a linear spring: inside the contact it conserves ½ m v₋·v₊ + ½ k δ²
//! exactly (v₋, v₊ the half-step velocities either side of a sample). A contact that
//! begins a fraction σ of a step before its first sample and ends σ′ of a step after its
//! last one therefore has, exactly,
//!     e² = (1 − x σ(1−σ)) / (1 − x σ′(1−σ′)),                                   (K)
//! so |e − 1| ≤ x/8 to leading order, whatever the phase; its duration is the scheme's
//! period π/ω̃, ω̃ Δt = 2 asin(ω Δt / 2), short by x/24.

use std::f64::consts::PI;

use shearbox::state::{BallMaterial, ParticleSet, Wall, WallSet};
use shearbox::{Simulation, StepConfig, TimeStep};

const KN: f64 = 1.0e6;
const R: f64 = 1.0e-3;
const RHO: f64 = 2650.0;

fn disk_mass() -> f64 {
    RHO * PI * R * R * shearbox::state::THICKNESS_M
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Target {
    /// A fixed floor with the ball's own stiffnesses: k = k_n/2, m* = m, ω² = k_n/(2m).
    Wall,
    /// An identical disk coming the other way: k = k_n/2, m* = m/2, ω² = k_n/m.
    Disk,
}

impl Target {
    fn omega_n(self) -> f64 {
        match self {
            Target::Wall => (KN / 2.0 / disk_mass()).sqrt(),
            Target::Disk => (KN / disk_mass()).sqrt(),
        }
    }
}

/// One impact of disk 0: normal speed `vn` towards the target, tangential speed `vt`.
#[derive(Clone, Copy, Debug)]
struct Shot {
    target: Target,
    vn: f64,
    vt: f64,
    ks_over_kn: f64,
    friction: f64,
    damping: f64,
    rotation: bool,
    timestep: TimeStep,
    /// Initial gap closed before contact, in steps of `gap_dt` (0: touching at t = 0, so
    /// the contact starts exactly on a step).
    gap_steps: f64,
    gap_dt: f64,
}

impl Shot {
    fn head_on(target: Target, steps_per_contact: f64) -> Shot {
        let dt = PI / target.omega_n() / steps_per_contact;
        Shot {
            target,
            vn: 0.1,
            vt: 0.0,
            ks_over_kn: 1.0,
            friction: 0.0,
            damping: 0.0,
            rotation: false,
            timestep: TimeStep::Fixed(dt),
            gap_steps: 0.0,
            gap_dt: dt,
        }
    }

    /// Oblique: rotation on, started touching. `vn` is small so that the contact geometry
    /// hardly changes during the impact (see `SLOW`).
    fn oblique(target: Target, psi: f64, ks_over_kn: f64, steps_per_contact: f64) -> Shot {
        let dt = PI / target.omega_n() / steps_per_contact;
        Shot {
            target,
            vn: SLOW,
            vt: psi * SLOW,
            ks_over_kn,
            friction: MU,
            damping: 0.0,
            rotation: true,
            timestep: TimeStep::Fixed(dt),
            gap_steps: 0.0,
            gap_dt: dt,
        }
    }
}

/// What one impact did, disk 0's velocities in the frame of the first contact: `vn`
/// along the normal away from the target, `vt` along the initial tangential motion.
#[derive(Clone, Copy, Debug)]
struct Outcome {
    dt: f64,
    /// Interpolated start and end of the overlap, and the first and last samples inside.
    t_in: f64,
    t_out: f64,
    t_first: f64,
    t_last: f64,
    vn: f64,
    vt: f64,
    omega: f64,
    /// Impulses on disk 0 in the contact's own frame at each step: normal (away from the
    /// target) and tangential (along the initial tangential motion).
    jn: f64,
    jt: f64,
    friction: f64,
    /// Times at which the contact point's tangential velocity changed sign in contact.
    vc_zeros: [f64; 4],
    vc_zero_count: usize,
}

impl Outcome {
    fn duration(&self) -> f64 {
        self.t_out - self.t_in
    }
    fn restitution(&self, vn0: f64) -> f64 {
        self.vn / vn0
    }
    /// Fractions of a step spent in contact before the first and after the last sample.
    fn phases(&self) -> (f64, f64) {
        (
            (self.t_first - self.t_in) / self.dt,
            (self.t_out - self.t_last) / self.dt,
        )
    }
    /// Tangential velocity of disk 0's contact point (rigid arm R), along `vt`.
    fn vc(&self) -> f64 {
        self.vt + self.omega * R
    }
}

fn impact(s: &Shot) -> Outcome {
    let mut p = ParticleSet::default();
    let mat = p.add_material(BallMaterial {
        kn: KN,
        ks: KN * s.ks_over_kn,
        friction: s.friction,
        density: RHO,
        rolling_friction: 0.0,
    });
    let gap = s.gap_steps * s.vn * s.gap_dt;
    let mut walls = WallSet::default();
    // Away-from-target normal `u` and tangent `tau` = (u_y, −u_x) of disk 0 at first
    // contact; positions go back from the contact configuration by the time it takes to
    // close the gap, so the line of centres is exactly the normal when contact begins.
    let (u, tau) = match s.target {
        Target::Wall => ([0.0, 1.0], [1.0, 0.0]),
        Target::Disk => ([-1.0, 0.0], [0.0, 1.0]),
    };
    let back = gap / s.vn * s.vt;
    let v0 = [-s.vn * u[0] + s.vt * tau[0], -s.vn * u[1] + s.vt * tau[1]];
    match s.target {
        Target::Wall => {
            p.add([-back, R + gap], R, mat, 0);
            walls.add(Wall::new(
                "floor",
                vec![[-0.01, 0.0], [0.01, 0.0]],
                KN,
                KN * s.ks_over_kn,
                s.friction,
            ));
        }
        Target::Disk => {
            p.add([-R - gap, -back], R, mat, 0);
            p.add([R + gap, back], R, mat, 0);
            p.vel[1] = [-v0[0], -v0[1]];
        }
    }
    p.vel[0] = v0;
    let cfg = StepConfig {
        timestep: s.timestep,
        damping: s.damping,
        rotation: s.rotation,
        energy: true,
        // Never re-sort: disk 0 stays index 0 (and the contact's i).
        resort_every: 0,
        ..StepConfig::default()
    };
    let mut sim = Simulation::new(p, walls, cfg);
    let target = s.target;
    let geometry = move |sim: &Simulation| -> (f64, [f64; 2]) {
        let a = sim.particles.pos[0];
        match target {
            Target::Wall => (R - a[1], [0.0, 1.0]),
            Target::Disk => {
                let b = sim.particles.pos[1];
                let d = [a[0] - b[0], a[1] - b[1]];
                let dist = (d[0] * d[0] + d[1] * d[1]).sqrt();
                (2.0 * R - dist, [d[0] / dist, d[1] / dist])
            }
        }
    };
    let vc = |sim: &Simulation| {
        let v = sim.particles.vel[0];
        v[0] * tau[0] + v[1] * tau[1] + sim.particles.omega[0] * R
    };
    let (mut prev, mut normal) = geometry(&sim);
    let mut t_prev = sim.time;
    let mut vc_prev = vc(&sim);
    let mut o = Outcome {
        dt: 0.0,
        t_in: f64::NAN,
        t_out: f64::NAN,
        t_first: f64::NAN,
        t_last: f64::NAN,
        vn: 0.0,
        vt: 0.0,
        omega: 0.0,
        jn: 0.0,
        jt: 0.0,
        friction: 0.0,
        vc_zeros: [f64::NAN; 4],
        vc_zero_count: 0,
    };
    for _ in 0..10_000_000u64 {
        sim.step().unwrap();
        let dt = sim.dt;
        // The forces of this step were evaluated at the positions it started from.
        let (un, tn) = (normal, [normal[1], -normal[0]]);
        sim.for_each_force(|f| {
            let sign = match (f.from, f.on) {
                (_, 0) => 1.0,
                (Some(0), _) => -1.0,
                _ => 0.0,
            };
            let fx = [sign * f.force[0], sign * f.force[1]];
            o.jn += (fx[0] * un[0] + fx[1] * un[1]) * dt;
            o.jt += (fx[0] * tn[0] + fx[1] * tn[1]) * dt;
        });
        let (d, n) = geometry(&sim);
        if d > 0.0 {
            let w = vc(&sim);
            // Velocities live at half steps.
            if w * vc_prev < 0.0 && o.vc_zero_count < 4 {
                let t = sim.time - 0.5 * dt - dt * w / (w - vc_prev);
                o.vc_zeros[o.vc_zero_count] = t;
                o.vc_zero_count += 1;
            }
            vc_prev = w;
        }
        if prev <= 0.0 && d > 0.0 && o.t_in.is_nan() {
            // Free flight before the first sample inside: the path is straight.
            o.t_in = t_prev + (sim.time - t_prev) * (-prev) / (d - prev);
            o.t_first = sim.time;
        }
        if d > 0.0 {
            o.t_last = sim.time;
        }
        if prev > 0.0 && d <= 0.0 {
            // The velocity of this step is the final one: straight again.
            o.t_out = t_prev + (sim.time - t_prev) * prev / (prev - d);
            break;
        }
        prev = d;
        normal = n;
        t_prev = sim.time;
    }
    assert!(o.t_out.is_finite(), "no separation: {s:?}");
    let v = sim.particles.vel[0];
    o.dt = sim.dt;
    o.vn = v[0] * u[0] + v[1] * u[1];
    o.vt = v[0] * tau[0] + v[1] * tau[1];
    o.omega = sim.particles.omega[0];
    o.friction = sim.energy.friction;
    o
}

/// g(σ) = σ(1−σ), the energy defect of a contact entered or left σ of a step early.
fn kink(s: f64) -> f64 {
    s * (1.0 - s)
}

/// Restitution of formula (K) for the measured entry and exit phases.
fn scheme_restitution(o: &Outcome, omega: f64) -> f64 {
    let x = (omega * o.dt).powi(2);
    let (s_in, s_out) = o.phases();
    ((1.0 - x * kink(s_in)) / (1.0 - x * kink(s_out))).sqrt()
}

// ---------------------------------------------------------------------------------------
// 1. Head-on collisions.

/// Steps per contact: not an integer, because with a whole number of steps the exit
/// phase mirrors the entry phase (σ′ = 1 − σ), formula (K) gives e = 1 exactly and the
/// kink error would be hidden. x = (π/150.5)² = 4.4e-4: |e − 1| ≤ x/8 = 5.4e-5 and the
/// period is short by x/24 = 1.8e-5, both inside the 1e-4 asked of the engine.
const HEAD_ON_STEPS: f64 = 150.5;

fn check_head_on(target: Target) {
    let omega = target.omega_n();
    let duration = PI / omega;
    let mut worst_e: f64 = 0.0;
    let mut worst_t: f64 = 0.0;
    let mut worst_td: f64 = 0.0;
    for k in 0..8 {
        let mut shot = Shot::head_on(target, HEAD_ON_STEPS);
        shot.gap_steps = (k as f64 + 0.5) / 8.0 * 3.0;
        let o = impact(&shot);
        let x = (omega * o.dt).powi(2);
        let e = o.restitution(shot.vn);
        let t = o.duration() / duration;
        worst_e = worst_e.max((e - 1.0).abs());
        worst_t = worst_t.max((t - 1.0).abs());
        // Against the analytic values, at the accuracy asked.
        assert!((t - 1.0).abs() < 1e-4, "{target:?}: duration ratio {t}");
        assert!((e - 1.0).abs() < 1e-4, "{target:?}: restitution {e}");
        // Against the scheme's own error, which is what the 1e-4 rests on: the phase
        // envelope x/8 (plus x² for the next order) and the discrete period π/ω̃. The
        // interpolated crossings sit on straight segments, but the sinusoid inside is
        // entered off its zero by O(x Δt): 0.1 x Δt/T bounds that in the duration.
        assert!(
            (e - 1.0).abs() <= x / 8.0 + x * x,
            "{target:?}: e − 1 = {:e}",
            e - 1.0
        );
        let discrete = (omega * o.dt / 2.0) / (omega * o.dt / 2.0).asin();
        worst_td = worst_td.max((t - discrete).abs());
        assert!(
            (t - discrete).abs() < 0.1 * x / HEAD_ON_STEPS,
            "{target:?}: duration ratio {t} vs the scheme's {discrete}"
        );
        // And exactly formula (K): the kink is the whole error.
        let ek = scheme_restitution(&o, omega);
        assert!((e - ek).abs() < 1e-12, "{target:?}: {e} vs (K) {ek}");
    }
    eprintln!(
        "head-on {target:?}: worst |e − 1| {worst_e:.2e}, worst |T/T₀ − 1| {worst_t:.2e}, \
         worst |T/T₀ − the scheme's| {worst_td:.2e} ({HEAD_ON_STEPS} steps per contact)"
    );
}

#[test]
fn head_on_disk_disk_collision_lasts_pi_root_m_over_k_and_is_elastic_to_1e_4() {
    check_head_on(Target::Disk);
}

#[test]
fn head_on_disk_wall_collision_lasts_pi_root_m_over_k_and_is_elastic_to_1e_4() {
    check_head_on(Target::Wall);
}

// ---------------------------------------------------------------------------------------
// 2. Oblique impacts with friction and spin (Chung & Ooi 2011, tests 6 and 7).
//
// ψ = v_t/v_n at incidence (no initial spin). Sign conventions of the engine: spin is
// anticlockwise-positive, and in the frames used here (disk moving +x onto a floor, or
// disk 0 moving +x, +y onto disk 1) friction turns the disk clockwise, so
// ω′ = −μ(1+e) v_n m R / I in gross slip (the formula with +μ assumes the opposite sense).
// The contact-point velocity is v_c = v_t + ω R. For both targets the normal and the
// tangential stiffness act on the same effective masses per disk (m and m/3 on a wall, m/2
// and m/6 relative, for a pair), so every formula below holds for both:
//   gross slip:  v_t′ = v_t − μ(1+e)v_n,  ω′R = −2μ(1+e)v_n,  v_c′ = v_c − 3μ(1+e)v_n;
//   stick:       v_c(t) = v_c0 cos(ω_t t), ω_t/ω_n = √(3 k_s/k_n);
//   the tangential spring sticks at first iff ψ ≤ μ k_n/k_s, and stays sliding to the
//   end iff ψ ≥ μ(3(1+e) − k_n/k_s) (the spring unloads slower than μF_n falls until the
//   contact-point velocity is below −μ Ḟ_n/k_s; Ḟ_n = −k_n v_n at separation).

const MU: f64 = 0.3;

/// Normal speed of the oblique shots (m/s). The closed forms hold for a contact whose
/// geometry does not change during the impact. In the engine the lever arm is R − δ/2
/// (δ/R ≤ v_n/(ω_n R) ≈ 1e-8 here) and a pair's line of centres turns by the relative
/// tangential travel over 2R (`turn`, ≤ 1.5e-7 here); both vanish with v_n.
const SLOW: f64 = 1.0e-7;

/// The angle a pair's normal turns through during a contact at incidence ψ: relative
/// tangential speed 2ψv_n (at most) for T = π/ω_n, over R_i + R_j = 2R. Zero on a wall.
fn turn(target: Target, psi: f64, vn: f64) -> f64 {
    match target {
        Target::Wall => 0.0,
        Target::Disk => 2.0 * psi * vn * (PI / target.omega_n()) / (2.0 * R),
    }
}

/// The fraction of the spin a lever arm R − δ/2 loses against R: the moment impulse is
/// μ∫(R − δ/2)F_n dt with δ = δ_max sin(ω_n t), F_n ∝ δ, i.e. μ R J_n (1 − π δ_max/(8R)).
fn lever(target: Target, vn: f64) -> f64 {
    let approach = match target {
        Target::Wall => vn,
        Target::Disk => 2.0 * vn,
    };
    PI / 8.0 * approach / target.omega_n() / R
}

/// Gross slip: the tangential force is μ F_n at every step, in the contact's own frame,
/// to rounding (1e-12). The normal restitution carries the scheme's kink error, at most
/// x/8 = 3e-7 at 2000.5 steps per contact. Given the measured e, the exit velocities are
/// the closed form's up to the geometry of the impact: the engine's lever arm R − δ/2
/// takes (π/8) δ_max/R off the spin (`lever`), and a pair's exit velocity seen in the
/// frame of first contact mixes v_t into v_n by the normal's turn θ, bounded by 2ψθ of
/// v_n (plus 1e-9 for rounding).
#[test]
fn oblique_impact_in_gross_slip_takes_mu_times_the_normal_impulse() {
    for target in [Target::Wall, Target::Disk] {
        for psi in [2.0, 3.0, 5.0] {
            let shot = Shot::oblique(target, psi, 1.0, 2000.5);
            let o = impact(&shot);
            let vn = shot.vn;
            let x = (target.omega_n() * o.dt).powi(2);
            let geometry = 2.0 * psi * turn(target, psi, vn) + 1e-9;
            let e = o.restitution(vn);
            assert!(
                (e - 1.0).abs() < x / 8.0 + geometry,
                "{target:?} ψ {psi}: e − 1 = {:e}",
                e - 1.0
            );
            let coulomb = -o.jt / (MU * o.jn);
            assert!(
                (coulomb - 1.0).abs() < 1e-12,
                "{target:?} ψ {psi}: J_t/(μ J_n) = {coulomb}"
            );
            // Against the closed form with e = 1 (the analytic value) and with the
            // measured e (what the Coulomb law alone must give).
            let lever = lever(target, vn);
            let err = |e: f64, lever: f64| {
                let vt = psi * vn - MU * (1.0 + e) * vn;
                let w = -2.0 * MU * (1.0 + e) * (vn / R) * (1.0 - lever);
                ((o.vt - vt) / vn, (o.omega - w) * R / vn)
            };
            let (dvt, dw) = err(1.0, 0.0);
            let (dvt_e, dw_e) = err(e, lever);
            eprintln!(
                "gross slip {target:?} ψ {psi}: e − 1 {:.1e}; vs e = 1: Δv_t′/v_n {dvt:.1e}, \
                 Δω′R/v_n {dw:.1e}; vs measured e: {dvt_e:.1e}, {dw_e:.1e}",
                e - 1.0
            );
            // With e = 1 and the rigid arm the error is μ(e − 1) and 2μ(e − 1 − 2 lever).
            assert!(
                dvt.abs() < MU * x / 8.0 + geometry,
                "{target:?} ψ {psi}: {dvt:e}"
            );
            let spin_tol = 2.0 * MU * (x / 8.0 + 2.0 * lever) + geometry;
            assert!(dw.abs() < spin_tol, "{target:?} ψ {psi}: {dw:e}");
            assert!(
                dvt_e.abs() < geometry,
                "{target:?} ψ {psi}: v_t′ off by {dvt_e:e} v_n"
            );
            assert!(
                dw_e.abs() < geometry,
                "{target:?} ψ {psi}: ω′ off by {dw_e:e} v_n/R"
            );
            // The contact point still slides forwards at exit: v_c′ = v_c0 − 3μ(1+e)v_n
            // (the spin's part short by the lever).
            let vc = (psi - MU * (1.0 + e) * (3.0 - 2.0 * lever)) * vn;
            assert!(
                ((o.vc() - vc) / vn).abs() < 3.0 * geometry,
                "{target:?} ψ {psi}"
            );
            assert!(o.friction > 0.0);
        }
    }
}

/// k_s = 3 k_n makes ω_t = 3 ω_n: the stick force m_t v_c0 ω_t sin(3 ω_n t) vanishes with
/// F_n at separation, and its ratio to F_n, (ψ k_s/k_n)·|3 − 4 sin²(ω_n t)|/3, is largest
/// at the first touch, so a contact with ψ < μ k_n/k_s = 0.1 sticks throughout and
/// v_c′ = v_c0 cos(3π) = −v_c0. With k_s = k_n no such regime exists (next test).
/// The contact starts on a step (gap 0): the shear spring's first increment is the whole
/// step, so its clock starts at the last sample before the touch, and a touch inside a
/// step would shift the oscillation by up to one step, an error of order ω_t Δt.
#[test]
fn oblique_impact_with_a_stiff_shear_spring_sticks_and_reverses_the_contact_point() {
    let steps = 2000.5;
    for target in [Target::Wall, Target::Disk] {
        let omega_t = 3.0 * target.omega_n();
        for psi in [0.02, 0.05, 0.095] {
            let shot = Shot::oblique(target, psi, 3.0, steps);
            let o = impact(&shot);
            let vc0 = psi * shot.vn;
            // Not one step slid.
            assert_eq!(
                o.friction, 0.0,
                "{target:?} ψ {psi}: friction {:e}",
                o.friction
            );
            let ratio = o.vc() / vc0;
            // The scheme's error: (ω_t Δt)² = (3π/2000.5)² = 2.2e-5 in the oscillation
            // bounds it; half of that is the bound (measured: docs/engine-tests.md).
            assert!(
                (ratio + 1.0).abs() < 1e-5,
                "{target:?} ψ {psi}: v_c′/v_c0 {ratio}"
            );
            // The shear spring's frequency, from the zeros of v_c(t) in contact at
            // (k + ½)π/ω_t: the scheme's frequency is high by (ω_t Δt)²/24 = 9.2e-7, so
            // the zeros come early by that; 2e-6 for the analytic frequency, and 1e-7
            // against the scheme's (a straight line through two half-step samples
            // astride a zero of a sinusoid misses it by O((ω_t Δt)³) of a step).
            assert_eq!(
                o.vc_zero_count, 3,
                "{target:?} ψ {psi}: zeros {:?}",
                o.vc_zeros
            );
            let early = (omega_t * o.dt).powi(2) / 24.0;
            for k in 0..3 {
                let expected = (k as f64 + 0.5) * PI / omega_t;
                let got = (o.vc_zeros[k] - o.t_in) / expected;
                assert!(
                    (got - 1.0).abs() < 2e-6,
                    "{target:?} ψ {psi}: zero {k} at {got}"
                );
                assert!(
                    (got - 1.0 + early).abs() < 1e-7,
                    "{target:?} ψ {psi}: zero {k} at {got} vs the scheme's {}",
                    1.0 - early
                );
            }
            eprintln!(
                "stick {target:?} ψ {psi}: v_c′/v_c0 + 1 = {:.1e}, zeros at {:?} × π/(2ω_t)",
                ratio + 1.0,
                o.vc_zeros[..3]
                    .iter()
                    .map(|t| format!("{:.7}", (t - o.t_in) * omega_t / (PI / 2.0)))
                    .collect::<Vec<_>>()
            );
        }
        // Just above the boundary ψ = μ k_n/k_s the first steps slide.
        let o = impact(&Shot::oblique(target, 0.105, 3.0, steps));
        assert!(
            o.friction > 0.0,
            "{target:?}: ψ 0.105 should slip at the start"
        );
    }
}

/// The end-slip window of the smallest ψ is the last 0.1% of the contact, where the
/// overlap is 4e-3 of its peak: at `SLOW` the overlap's rounding (ulp(R) ≈ 2e-19 m)
/// would show in the residual; at 1e-6 m/s neither rounding nor the geometry (∝ v) moves
/// it by more than 2% (docs/engine-tests.md).
const END_SLIP_VN: f64 = 1.0e-6;

/// With k_s = k_n, ω_t T = √3 π and the stick force at separation, m_t v_c0 ω_t
/// sin(√3π), is not zero while F_n is: every contact slides at its end, for a time
/// τ* = |F_T|/(μ k_n v_n) ∝ ψ, replacing the stick force F_T by μF_n falling to zero.
/// That costs a tangential impulse F_T²/(2 μ k_n v_n), so
///     v_c′/v_c0 = cos(√3π) + sin(√3π)|sin(√3π)| (k_s/k_n) ψ/(2μ) + O(ψ²):
/// the stick solution v_c0 cos(ω_t T) is the limit ψ → 0, reached linearly. The residual
/// after removing the linear term must fall by 4 per halving of ψ (3.5–4.5 allowed): a
/// wrong limit would leave it constant, a wrong slope would make it fall by 2.
#[test]
fn oblique_impact_with_equal_stiffnesses_slides_at_the_end_and_tends_to_stick_linearly() {
    let wt = 3f64.sqrt() * PI;
    let slope = wt.sin() * wt.sin().abs() / (2.0 * MU);
    for target in [Target::Wall, Target::Disk] {
        // The sliding end lasts 0.46 ψ T: 20000.5 steps per contact give it 23 steps at
        // the smallest ψ.
        let residuals: Vec<f64> = [0.01, 0.005, 0.0025]
            .iter()
            .map(|&psi| {
                let mut shot = Shot::oblique(target, psi, 1.0, 20000.5);
                (shot.vn, shot.vt) = (END_SLIP_VN, psi * END_SLIP_VN);
                let o = impact(&shot);
                assert!(o.friction > 0.0, "{target:?} ψ {psi}: the end must slide");
                let ratio = o.vc() / (psi * END_SLIP_VN);
                let r = ratio - wt.cos() - slope * psi;
                eprintln!(
                    "equal stiffnesses {target:?} ψ {psi}: v_c′/v_c0 {ratio:.7} \
                     (stick limit {:.7}), residual {r:.2e}",
                    wt.cos()
                );
                r
            })
            .collect();
        for w in residuals.windows(2) {
            let fall = w[0] / w[1];
            assert!(
                (3.5..4.5).contains(&fall),
                "{target:?}: residuals {residuals:?}"
            );
        }
        // At ψ = 0.0025 the O(ψ²) residual (about 2ψ², docs/engine-tests.md) leaves the
        // corrected result within 1e-4 of the stick value.
        assert!(
            residuals[2].abs() < 1e-4,
            "{target:?}: residuals {residuals:?}"
        );
    }
}

/// The three regimes in one sweep. The tangential impulse over μ times the normal one
/// grows monotonically with ψ (Chung & Ooi's normalised tangential force), equals the
/// stick value 2 m_t v_c0/(μ J_n) = ψ/(3μ) below ψ = μ k_n/k_s (k_s = 3k_n only), and is
/// 1 from ψ = μ(3(1+e) − k_n/k_s) up: 1.5 for k_s = k_n, 1.7 for k_s = 3k_n, both below
/// the rigid-body boundary 3μ(1+e) = 1.8 because the compliant spring keeps sliding
/// while it unloads.
#[test]
fn oblique_impact_regimes_change_where_the_linear_law_says_and_monotonically() {
    for target in [Target::Wall, Target::Disk] {
        for ks in [1.0, 3.0] {
            let boundary = MU * (3.0 * 2.0 - 1.0 / ks);
            let mut psis = vec![0.02, 0.05, 0.08, 0.12, 0.2, 0.35, 0.5, 0.75, 1.0, 1.25];
            psis.extend([0.97 * boundary, 1.03 * boundary, 2.5]);
            let mut last = 0.0;
            let mut row = String::new();
            for &psi in &psis {
                let o = impact(&Shot::oblique(target, psi, ks, 2000.5));
                let f = -o.jt / (MU * o.jn);
                row += &format!(" {psi:.3}:{f:.5}");
                assert!(
                    f >= last - 1e-9,
                    "{target:?} k_s/k_n {ks}: not monotone at ψ {psi}"
                );
                last = f;
                if psi >= boundary {
                    assert!((f - 1.0).abs() < 1e-12, "{target:?} {ks} ψ {psi}: {f}");
                } else {
                    // 3% inside the boundary the end sticks measurably.
                    assert!(f < 1.0 - 1e-4, "{target:?} {ks} ψ {psi}: {f} should be < 1");
                }
                if ks == 3.0 && psi < MU / ks {
                    let stick = psi / (3.0 * MU);
                    assert!((f / stick - 1.0).abs() < 1e-5, "{target:?} ψ {psi}: {f}");
                    assert_eq!(o.friction, 0.0);
                } else {
                    assert!(o.friction > 0.0, "{target:?} {ks} ψ {psi} should slide");
                }
            }
            eprintln!("J_t/(μJ_n) {target:?} k_s/k_n {ks}:{row}");
        }
    }
}

// ---------------------------------------------------------------------------------------
// 3. Local damping.

/// F − α|F| sign(v) stiffens the approach to k(1+α) and softens the rebound to k(1−α),
/// so e = √((1−α)/(1+α)) (exact in the continuous limit for a disk on a fixed wall, and
/// for a symmetric pair, where each disk's net force is the contact force). The scheme
/// adds three kinks to formula (K): the entry with x₁ = (1+α)x, the exit with
/// x₂ = (1−α)x, and the switch at the step where v changes sign, which uses the
/// approach's stiffness for the fraction of that step after the turn:
///     −(1+α)x/8 ≤ e/e₀ − 1 ≤ x [α(1+α)/(1−α) + (1−α)/8]
/// to leading order (docs/engine-tests.md). At 1000.37 steps per undamped contact
/// (x = 9.9e-6) that is 3.9e-5 at α = 0.7: inside 1e-4.
#[test]
fn local_damping_gives_restitution_root_of_one_minus_over_one_plus_alpha() {
    for target in [Target::Wall, Target::Disk] {
        for alpha in [0.1f64, 0.3, 0.7] {
            let e0 = ((1.0 - alpha) / (1.0 + alpha)).sqrt();
            let (mut lo, mut hi) = (f64::MAX, f64::MIN);
            for k in 0..8 {
                let mut shot = Shot::head_on(target, 1000.37);
                shot.damping = alpha;
                shot.gap_steps = (k as f64 + 0.5) / 8.0;
                let o = impact(&shot);
                let x = (target.omega_n() * o.dt).powi(2);
                let rel = o.restitution(shot.vn) / e0 - 1.0;
                lo = lo.min(rel);
                hi = hi.max(rel);
                let upper = x * (alpha * (1.0 + alpha) / (1.0 - alpha) + (1.0 - alpha) / 8.0);
                let lower = -x * (1.0 + alpha) / 8.0;
                assert!(
                    rel <= upper + 1e-9 && rel >= lower - 1e-9,
                    "{target:?} α {alpha}: e/e₀ − 1 = {rel:e} outside [{lower:e}, {upper:e}]"
                );
                assert!(rel.abs() < 1e-4, "{target:?} α {alpha}: e/e₀ − 1 = {rel:e}");
            }
            eprintln!("damping {target:?} α {alpha}: e/e₀ − 1 in [{lo:.2e}, {hi:.2e}]");
        }
    }
}

/// A damping frame averaged over τ (`DampingFrame::y_averaged_over_s`, the rising block's
/// frame in the shear rig). A free disk thrown up at 2V under gravity g, its frame a
/// distant wall rising at V from t = 0: while the disk outruns the frame the damping adds
/// α·mg to its weight, after it subtracts it, so v(T) = 2V − g(1−α)T − 2gα·t_c with t_c the
/// time the disk's velocity meets the frame's. The frame is V(1 − e^(−t/τ)) (instantly V
/// for τ = 0), so t_c solves 2V − g(1+α)t = V(1 − e^(−t/τ)). The scheme decides the sign
/// once a step, so t_c is found to within a step (asserted to two).
#[test]
fn an_averaged_damping_frame_turns_the_drag_where_the_velocity_meets_its_running_mean() {
    use shearbox::step::DampingFrame;
    let (g, alpha, v_frame, dt, steps) = (10.0, 0.7, 0.1, 1e-5, 2000);
    let total = steps as f64 * dt;
    for tau in [0.0, 2e-3, 2e-2] {
        let mut p = ParticleSet::default();
        let mat = p.add_material(BallMaterial {
            kn: KN,
            ks: KN,
            friction: 0.5,
            density: RHO,
            rolling_friction: 0.0,
        });
        p.add([0.0, 0.0], R, mat, 0);
        p.vel[0] = [0.0, 2.0 * v_frame];
        let mut walls = WallSet::default();
        // A metre away: it never touches the disk, it only carries the frame.
        let mut wall = Wall::new("frame", vec![[1.0, 1.0], [1.1, 1.0]], KN, KN, 0.5);
        wall.velocity = [0.0, v_frame];
        walls.add(wall);
        let cfg = StepConfig {
            timestep: TimeStep::Fixed(dt),
            damping: alpha,
            gravity: Some([0.0, -g]),
            rotation: false,
            resort_every: 0,
            damping_frame_walls: vec![DampingFrame {
                x_from_wall: None,
                y_from_wall: Some(0),
                y_averaged_over_s: tau,
            }],
            ..StepConfig::default()
        };
        let mut sim = Simulation::new(p, walls, cfg);
        for _ in 0..steps {
            sim.step().unwrap();
        }
        assert!(sim.contacts.is_empty() && sim.wall_contacts.is_empty());
        let v = sim.particles.vel[0][1];
        let measured = (2.0 * v_frame - g * (1.0 - alpha) * total - v) / (2.0 * g * alpha);
        let frame = |t: f64| {
            if tau == 0.0 {
                v_frame
            } else {
                v_frame * (1.0 - (-t / tau).exp())
            }
        };
        let (mut lo, mut hi) = (0.0, 2.0 * v_frame / (g * (1.0 + alpha)));
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if 2.0 * v_frame - g * (1.0 + alpha) * mid > frame(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        eprintln!("τ {tau:e} s: the drag turns at {measured:.6e} s, expected {lo:.6e} s");
        assert!(
            (measured - lo).abs() < 2.0 * dt,
            "τ {tau}: turned at {measured} s, expected {lo} s"
        );
    }
}

// ---------------------------------------------------------------------------------------
// 4. The automatic time step.

/// An isolated pair under `TimeStep::Auto`: Δt = safety × √(m/k_n) without rotation
/// (the particle's own stiffness floors the estimate) and safety × √(I/(k_s R²)) =
/// safety × √(m/(2k_s)) with it, so ω Δt = safety or safety/√2 and a collision takes
/// π/safety or √2 π/safety steps (3.9 or 5.6 at 0.8). The restitution is formula (K)
/// exactly, whatever the step: e² ∈ [1 − x/4, 1/(1 − x/4)], a scatter with the phase
/// (not a systematic loss) whose envelope falls with the square of the safety factor.
/// Averaged over the phase it is a gain: with σ and σ′ both uniform, the mean of (K)'s
/// e² is 1 + x²(E[g²] − E[g(σ)g(σ′)]) + O(x³) ≥ 1 (Cauchy–Schwarz), at most
/// 1 + x²/30 + x³/140 + …: the source of the heating of packings at large steps.
#[test]
fn auto_step_restitution_of_an_isolated_pair_scatters_within_the_quadratic_envelope() {
    let m = disk_mass();
    let omega = Target::Disk.omega_n();
    let phases = 256;
    for rotation in [false, true] {
        let mut worst_by_safety = Vec::new();
        for safety in [0.8, 0.4, 0.2, 0.1] {
            let dt = if rotation {
                safety * (m / (2.0 * KN)).sqrt()
            } else {
                safety * (m / KN).sqrt()
            };
            let x = (omega * dt).powi(2);
            let mut worst: f64 = 0.0;
            let (mut lo, mut hi) = (f64::MAX, f64::MIN);
            let mut gain = 0.0;
            for k in 0..phases {
                let mut shot = Shot::head_on(Target::Disk, 1.0);
                shot.rotation = rotation;
                shot.timestep = TimeStep::Auto { safety };
                shot.gap_dt = dt;
                shot.gap_steps = (k as f64 + 0.5) / phases as f64;
                let o = impact(&shot);
                assert!((o.dt / dt - 1.0).abs() < 1e-12, "Δt {} vs {dt}", o.dt);
                let e = o.restitution(shot.vn);
                let ek = scheme_restitution(&o, omega);
                assert!((e - ek).abs() < 1e-12, "safety {safety}: e {e} vs (K) {ek}");
                assert!(
                    e * e >= 1.0 - x / 4.0 - 1e-12 && e * e <= 1.0 / (1.0 - x / 4.0) + 1e-12,
                    "safety {safety}: e {e} outside the envelope of x = {x}"
                );
                worst = worst.max((e - 1.0).abs());
                lo = lo.min(e);
                hi = hi.max(e);
                gain += (e * e - 1.0) / phases as f64;
            }
            eprintln!(
                "auto pair rotation {rotation} safety {safety}: {:.2} steps per collision, \
                 e in [{lo:.5}, {hi:.5}], worst |e − 1| {worst:.2e} (x/8 = {:.2e}), \
                 phase-mean e² − 1 = {gain:.2e} = {:.4} x²",
                PI / (omega * dt),
                x / 8.0,
                gain / (x * x)
            );
            // The midpoint rule over 256 phases of a function with kinks errs by about
            // x/(8·256²) < 1e-6 x: far below the mean gain at these steps.
            assert!(
                gain > 0.0 && gain <= x * x / 30.0 + x.powi(3) / 100.0,
                "safety {safety}: phase-mean e² − 1 = {gain:e}, x = {x}"
            );
            worst_by_safety.push(worst);
        }
        // Faster than first order overall (×8 would be first order, ×64 quadratic; the
        // measured ratios, docs/engine-tests.md, depend on where the exit phase falls).
        let w = &worst_by_safety;
        assert!(
            w.windows(2).all(|p| p[1] < p[0]),
            "rotation {rotation}: {w:?}"
        );
        assert!(w[0] / w[3] > 24.0, "rotation {rotation}: {w:?}");
    }
}

/// 400 disks of radius 1.00–1.02 R on a hexagonal lattice of pitch 2R in a box of walls:
/// every disk touches its neighbours (coordination ≈ 5.5), random velocities of 0.1 m/s
/// share the energy with the overlaps' strain.
fn dense_packing(friction: f64, safety: f64) -> Simulation {
    let mut p = ParticleSet::default();
    let mat = p.add_material(BallMaterial {
        kn: KN,
        ks: KN,
        friction,
        density: RHO,
        rolling_friction: 0.0,
    });
    let mut rng = shearbox::rng::Rng::new(7);
    let (nx, ny) = (20, 20);
    let pitch_y = 3f64.sqrt() * R;
    for iy in 0..ny {
        for ix in 0..nx {
            let shift = if iy % 2 == 1 { R } else { 0.0 };
            let c = [R + 2.0 * R * ix as f64 + shift, R + pitch_y * iy as f64];
            let k = p.add(c, R * rng.uniform_in(1.0, 1.02), mat, 0);
            p.vel[k] = [rng.uniform_in(-0.1, 0.1), rng.uniform_in(-0.1, 0.1)];
        }
    }
    let w = 2.0 * R * nx as f64 + R;
    let h = pitch_y * (ny - 1) as f64 + 2.0 * R;
    let mut walls = WallSet::default();
    let corners = [[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]];
    for k in 0..4 {
        let (a, b) = (corners[k], corners[(k + 1) % 4]);
        walls.add(Wall::new(
            &format!("side-{k}"),
            vec![a, b],
            KN,
            KN,
            friction,
        ));
    }
    let cfg = StepConfig {
        timestep: TimeStep::Auto { safety },
        energy: true,
        ..StepConfig::default()
    };
    Simulation::new(p, walls, cfg)
}

fn sci(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|w| format!("{w:.2e}")).collect();
    parts.join(" ")
}

/// Largest |balance error| / initial energy over each quarter of `steps` steps.
fn ledger_drift(sim: &mut Simulation, steps: u64) -> [f64; 4] {
    sim.step().unwrap();
    let e0 = sim.energy.initial;
    assert!(e0 > 0.0);
    let mut worst = [0.0f64; 4];
    for k in 0..steps {
        sim.step().unwrap();
        let q = (4 * k / steps) as usize;
        worst[q] = worst[q].max((sim.energy.balance_error() / e0).abs());
    }
    worst
}

/// Undamped and frictionless, kinetic plus strain energy should be held. What the scheme
/// loses or gains comes from contacts that open and close inside a step, formula (K) per
/// event: zero-mean at first order in x, but a gain at second order (the phase average of
/// (1 − x g(σ))/(1 − x g(σ′)) exceeds 1), so at the default step (safety 0.8, rotation on,
/// ω Δt up to ≈ 0.8 for the stiffest contacts) a packing heats slowly and steadily. The
/// bound is 1.7 times the measurement over 20 000 steps (docs/engine-tests.md).
#[test]
fn dense_packing_energy_drift_under_the_default_automatic_step_is_bounded() {
    let mut sim = dense_packing(0.0, 0.8);
    let worst = ledger_drift(&mut sim, 20_000);
    eprintln!(
        "dense packing, frictionless, safety 0.8: Δt {:.3e} s, coordination {:.2}, worst \
         |ΔE|/E₀ per quarter {}",
        sim.dt,
        sim.coordination_number(),
        sci(&worst)
    );
    assert!(sim.coordination_number() > 4.0, "not a dense packing");
    assert!(worst.iter().all(|&w| w < 2e-2), "energy drift {worst:?}");
}

/// At half the step the second-order heating is 16 times weaker and the error no longer
/// grows over 20 000 steps; the bound is 2.5 times the measurement (docs/engine-tests.md).
#[test]
fn dense_packing_energy_is_held_to_1e_3_at_half_the_default_step() {
    let mut sim = dense_packing(0.0, 0.4);
    let worst = ledger_drift(&mut sim, 20_000);
    eprintln!(
        "dense packing, frictionless, safety 0.4: worst |ΔE|/E₀ per quarter {}",
        sci(&worst)
    );
    assert!(worst.iter().all(|&w| w < 1e-3), "energy drift {worst:?}");
}

/// The same packing with μ = 0.3 at the default step: friction takes a fifth of the
/// energy and the packing locks; the ledger (kinetic + strain + friction − initial) must
/// still balance. The slip work is booked with the mean force over each slipping step,
/// so the ledger is exact to the order of the scheme (its error falls quadratically with
/// the step); the bound is 3 times the measurement (docs/engine-tests.md).
#[test]
fn dense_frictional_packing_balances_its_energy_ledger_under_the_automatic_step() {
    let mut sim = dense_packing(MU, 0.8);
    let worst = ledger_drift(&mut sim, 20_000);
    let e = sim.energy;
    eprintln!(
        "dense packing, μ = 0.3: friction {:.3} E₀, worst |balance|/E₀ per quarter \
         {}",
        e.friction / e.initial,
        sci(&worst)
    );
    assert!(
        e.friction > 0.1 * e.initial,
        "friction took {:e}",
        e.friction
    );
    assert!(worst.iter().all(|&w| w < 3e-4), "balance error {worst:?}");
}

/// The frictional packing above with rolling resistance (μ_r = 0.3, `laws::rolling`):
/// every touching pair is a rolling contact, its spring's energy in the strain and its
/// slip in the friction; the ledger balances as tightly as without it. The bound is 3
/// times the measurement (docs/engine-tests.md).
#[test]
fn dense_packing_with_rolling_resistance_balances_its_energy_ledger() {
    let mut sim = dense_packing(MU, 0.8);
    sim.particles.materials[0].rolling_friction = 0.3;
    sim.invalidate();
    let worst = ledger_drift(&mut sim, 20_000);
    let e = sim.energy;
    let rolling = sim.contacts.rolling.iter().filter(|e| e.alive).count();
    eprintln!(
        "dense packing, μ = 0.3, μ_r = 0.3: {rolling} rolling contacts, friction {:.3} E₀, \
         worst |balance|/E₀ per quarter {}",
        e.friction / e.initial,
        sci(&worst)
    );
    assert!(
        rolling as f64 > 0.9 * sim.contacts.touching() as f64,
        "{rolling} of {} touching pairs roll-resist",
        sim.contacts.touching()
    );
    assert!(
        e.friction > 0.1 * e.initial,
        "friction took {:e}",
        e.friction
    );
    assert!(worst.iter().all(|&w| w < 5e-4), "balance error {worst:?}");
}
