//! Rolling resistance on the linear contact (docs/model.md, "Rolling resistance"; PFC's
//! `rrlinear`, the elastic–plastic spring of Iwashita & Oda 1998 and Ai et al. 2011, type
//! C without its dashpot). A departure from the study, whose disks roll freely: the
//! rolling moment on j grows as −k_r Δθ with the relative rotation Δθ = θ_j − θ_i, k_r =
//! k_s R̄² (R̄ = R_i R_j / (R_i + R_j)), and is capped at μ_r R̄ F_n, F_n the linear law's
//! normal force; on i it acts opposite. It opposes relative rotation only: two disks
//! turning together feel none.

use super::{PairForce, PairKinematics, coulomb_slip, linear};

/// R̄ = R_i R_j / (R_i + R_j), the rolling radius.
#[inline]
pub fn rolling_radius(ri: f64, rj: f64) -> f64 {
    ri * rj / (ri + rj)
}

/// The rolling stiffness k_r = k_s R̄².
#[inline]
pub fn stiffness(ks: f64, ri: f64, rj: f64) -> f64 {
    let rbar = rolling_radius(ri, rj);
    ks * rbar * rbar
}

/// The linear law (shear force `fs` updated) plus the rolling moment `moment` on j
/// updated and added to the moments; `dissipated` holds both slips' energy.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn force(
    kn: f64,
    ks: f64,
    friction: f64,
    rolling_friction: f64,
    ri: f64,
    rj: f64,
    k: &PairKinematics,
    fs: &mut f64,
    moment: &mut f64,
) -> PairForce {
    let mut r = linear::force(kn, ks, friction, k, fs);
    let kr = stiffness(ks, ri, rj);
    let limit = rolling_friction * rolling_radius(ri, rj) * kn * k.overlap.max(0.0);
    // The same elastic–plastic update as the shear force, with rotation for displacement.
    let (m, dissipated) = coulomb_slip(*moment, *moment - kr * k.dtheta, limit, kr, k.dtheta);
    *moment = m;
    r.mi -= m;
    r.mj += m;
    r.dissipated += dissipated;
    r
}

/// Elastic energy of the linear springs and the rolling spring.
#[inline]
pub fn strain_energy(
    kn: f64,
    ks: f64,
    ri: f64,
    rj: f64,
    overlap: f64,
    fs: f64,
    moment: f64,
) -> f64 {
    linear::strain_energy(kn, ks, overlap, fs) + 0.5 * moment * moment / stiffness(ks, ri, rj)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two unit disks on the x axis overlapping by 1e-3, j turning by `dtheta` relative to
    /// i about the contact point (i turns the other way, so nothing slips tangentially).
    fn kin(dtheta: f64) -> PairKinematics {
        // Equal arms: ω_i arm + ω_j arm = 0 (no slip), ω_j − ω_i = dtheta (dt = 1).
        let w = 0.5 * dtheta;
        PairKinematics::new(
            [0.0, 0.0],
            [2.0 - 1e-3, 0.0],
            1.0,
            1.0,
            [0.0, 0.0],
            [0.0, 0.0],
            -w,
            w,
            1.0,
        )
    }

    #[test]
    fn the_moment_is_elastic_then_capped_at_mu_r_rbar_fn() {
        let (kn, ks, mu_r) = (1e6, 5e5, 0.2);
        let (mut fs, mut m) = (0.0, 0.0);
        // k_r = k_s R̄² = 5e5 × 0.25 = 1.25e5; Δθ = 1e-6 → M_r on j = −0.125.
        let f = force(kn, ks, 0.5, mu_r, 1.0, 1.0, &kin(1e-6), &mut fs, &mut m);
        assert!((m + 0.125).abs() < 1e-12, "{m}");
        assert!((f.mj - m).abs() < 1e-12 && (f.mi + m).abs() < 1e-12);
        assert_eq!(fs, 0.0, "counter-rotating disks do not slip");
        assert_eq!(f.dissipated, 0.0);
        // Cap: μ_r R̄ F_n = 0.2 × 0.5 × 1000 = 100; a large turn slides at it.
        let f = force(kn, ks, 0.5, mu_r, 1.0, 1.0, &kin(1e-2), &mut fs, &mut m);
        assert!((m + 100.0).abs() < 1e-9, "{m}");
        assert!(f.dissipated > 0.0);
        // Turning back unloads elastically from the cap.
        force(kn, ks, 0.5, mu_r, 1.0, 1.0, &kin(-1e-4), &mut fs, &mut m);
        assert!((m - (-100.0 + 12.5)).abs() < 1e-9, "{m}");
    }

    #[test]
    fn no_rolling_friction_is_the_linear_law() {
        let (mut fs, mut m) = (0.0, 0.0);
        let k = kin(1e-3);
        let f = force(1e6, 5e5, 0.5, 0.0, 1.0, 1.0, &k, &mut fs, &mut m);
        let mut fs2 = 0.0;
        let g = linear::force(1e6, 5e5, 0.5, &k, &mut fs2);
        assert_eq!((f.f, f.mi, f.mj), (g.f, g.mi, g.mj));
        assert_eq!(m, 0.0);
    }
}
