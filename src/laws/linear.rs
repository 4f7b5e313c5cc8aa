//! The linear contact model with Coulomb friction (docs/model.md, "Linear contact";
//! PFC2D): normal force k_n·overlap, no tension; shear force incremental, −k_s Δu_s,
//! capped at μ F_n.

use super::{PairForce, PairKinematics, coulomb_slip};

/// Updates the stored shear force `fs` and returns the force on j.
#[inline]
pub fn force(kn: f64, ks: f64, friction: f64, k: &PairKinematics, fs: &mut f64) -> PairForce {
    let fn_ = kn * k.overlap;
    let du_t = k.du_tangent();
    let (fs_new, dissipated) = coulomb_slip(*fs, *fs - ks * du_t, friction * fn_, ks, du_t);
    *fs = fs_new;
    let f = [
        fn_ * k.n[0] + fs_new * k.t[0],
        fn_ * k.n[1] + fs_new * k.t[1],
    ];
    PairForce {
        f,
        mi: -k.arm_i * fs_new,
        mj: -k.arm_j * fs_new,
        dissipated,
        event: super::Breakage::None,
    }
}

/// Elastic energy stored in a linear contact.
#[inline]
pub fn strain_energy(kn: f64, ks: f64, overlap: f64, fs: f64) -> f64 {
    let fn_ = kn * overlap.max(0.0);
    0.5 * fn_ * fn_ / kn + 0.5 * fs * fs / ks
}

/// Ball stiffnesses in series, the PFC2D rule for a ball–ball or ball–wall contact.
#[inline]
pub fn series(ka: f64, kb: f64) -> f64 {
    if ka + kb > 0.0 {
        ka * kb / (ka + kb)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kin(overlap: f64, du_t: f64) -> PairKinematics {
        // Two unit disks on the x axis, j to the right of i, j moving up by du_t.
        PairKinematics::new(
            [0.0, 0.0],
            [2.0 - overlap, 0.0],
            1.0,
            1.0,
            [0.0, 0.0],
            [0.0, du_t],
            0.0,
            0.0,
            1.0,
        )
    }

    #[test]
    fn normal_force_is_stiffness_times_overlap_along_the_normal() {
        let mut fs = 0.0;
        let f = force(1e6, 5e5, 0.5, &kin(1e-3, 0.0), &mut fs);
        // F_n = 1e6 × 1e-3 = 1000 N pushing j to +x.
        assert!((f.f[0] - 1000.0).abs() < 1e-9);
        assert_eq!(f.f[1], 0.0);
    }

    #[test]
    fn shear_force_is_elastic_then_slides_at_mu_fn() {
        let mut fs = 0.0;
        // du_t = 1e-4: elastic trial −k_s du = −50 N, below μF_n = 500 N.
        let f = force(1e6, 5e5, 0.5, &kin(1e-3, 1e-4), &mut fs);
        assert!((fs + 50.0).abs() < 1e-9);
        assert!((f.f[1] + 50.0).abs() < 1e-9);
        // Moment on i: −arm_i × f_s = −(1 − 5e-4)(−50) > 0 (anticlockwise), as friction
        // on i points up at its right-hand side.
        assert!(f.mi > 0.0 && (f.mi - 0.9995 * 50.0).abs() < 1e-9);
        // A large step slides: |f_s| = μF_n = 500 N, with dissipation > 0.
        let f = force(1e6, 5e5, 0.5, &kin(1e-3, 1e-2), &mut fs);
        assert!((fs + 500.0).abs() < 1e-9);
        assert!(f.dissipated > 0.0);
    }

    #[test]
    fn no_tension() {
        let mut fs = 0.0;
        let f = force(1e6, 5e5, 0.5, &kin(0.0, 0.0), &mut fs);
        assert_eq!(f.f, [0.0, 0.0]);
    }
}
