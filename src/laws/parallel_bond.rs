//! The parallel bond (Potyondy & Cundall 2004; docs/model.md, "Parallel bond"): a cement
//! patch of half-width R̄, area A = 2R̄t and second moment I = (2/3)R̄³t, in parallel with
//! the contact law. Increments: ΔF̄_n = k̄_n A ΔU_n, ΔF̄_s = −k̄_s A ΔU_s, ΔM̄ = −k̄_n I Δθ.
//! Peak stresses σ̄_max = −F̄_n/A + |M̄|R̄/I (tension positive) and τ̄_max = |F̄_s|/A;
//! reaching the tensile strength breaks it as a tensile crack, otherwise reaching the shear
//! strength as a shear crack. A broken bond carries nothing from that step on.

use super::{Breakage, PairForce, PairKinematics};
use crate::state::ParallelBond;

/// Bond stiffnesses per unit area from the bond modulus: k̄_n = Ē_c/(R_A + R_B).
pub fn stiffness_per_area(ec_bar_pa: f64, kn_over_ks: f64, ri: f64, rj: f64) -> (f64, f64) {
    let kn = ec_bar_pa / (ri + rj);
    (kn, kn / kn_over_ks)
}

/// Peak tensile and shear stresses on the bond's cross-section.
#[inline]
pub fn peak_stresses(b: &ParallelBond) -> (f64, f64) {
    let area = b.area();
    let inertia = b.second_moment();
    let sigma = -b.fn_ / area + b.moment.abs() * b.radius / inertia;
    let tau = b.fs.abs() / area;
    (sigma, tau)
}

/// Advances the bond by one step and returns the force on j (zero once broken).
#[inline]
pub fn force(b: &mut ParallelBond, k: &PairKinematics) -> PairForce {
    if b.broken {
        return PairForce::default();
    }
    let area = b.area();
    let inertia = b.second_moment();
    b.fn_ += -b.kn * area * k.du_normal();
    b.fs -= b.ks * area * k.du_tangent();
    b.moment -= b.kn * inertia * k.dtheta;
    let (sigma, tau) = peak_stresses(b);
    let event = if sigma >= b.tensile_strength {
        Breakage::Tensile
    } else if tau >= b.shear_strength {
        Breakage::Shear
    } else {
        Breakage::None
    };
    if event != Breakage::None {
        // The bond's elastic energy leaves the system as the crack opens.
        let released = strain_energy(b);
        b.broken = true;
        return PairForce {
            event,
            dissipated: released,
            ..PairForce::default()
        };
    }
    let f = [
        b.fn_ * k.n[0] + b.fs * k.t[0],
        b.fn_ * k.n[1] + b.fs * k.t[1],
    ];
    PairForce {
        f,
        mi: -b.moment - k.arm_i * b.fs,
        mj: b.moment - k.arm_j * b.fs,
        dissipated: 0.0,
        event,
    }
}

/// Elastic energy stored in an intact bond.
pub fn strain_energy(b: &ParallelBond) -> f64 {
    if b.broken {
        return 0.0;
    }
    let area = b.area();
    let inertia = b.second_moment();
    0.5 * b.fn_ * b.fn_ / (b.kn * area)
        + 0.5 * b.fs * b.fs / (b.ks * area)
        + 0.5 * b.moment * b.moment / (b.kn * inertia)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two disks of radius 0.1 mm touching on the x axis, bonded with Ē_c = 2.8 GPa and
    /// k̄_n/k̄_s = 1.45 (Table 1), strengths 20 MPa.
    fn bond() -> ParallelBond {
        let r = 1e-4;
        let (kn, ks) = stiffness_per_area(2.8e9, 1.45, r, r);
        ParallelBond {
            i: 0,
            j: 1,
            kn,
            ks,
            radius: r,
            tensile_strength: 20e6,
            shear_strength: 20e6,
            fn_: 0.0,
            fs: 0.0,
            moment: 0.0,
            broken: false,
        }
    }

    /// j moves by `vj`·dt and the pair bends by `dtheta`, split evenly between the two
    /// disks in opposite senses so the bend alone does not shear the contact point.
    fn kin(vj: [f64; 2], dtheta: f64, dt: f64) -> PairKinematics {
        let w = 0.5 * dtheta / dt;
        PairKinematics::new([0.0; 2], [2e-4, 0.0], 1e-4, 1e-4, [0.0; 2], vj, -w, w, dt)
    }

    #[test]
    fn stiffness_per_area_is_modulus_over_radius_sum() {
        let (kn, ks) = stiffness_per_area(2.8e9, 1.45, 1e-4, 1e-4);
        // 2.8e9 / 2e-4 = 1.4e13 Pa/m; k̄_s = 1.4e13 / 1.45.
        assert!((kn - 1.4e13).abs() < 1.0);
        assert!((ks - 1.4e13 / 1.45).abs() < 1.0);
    }

    #[test]
    fn pure_tension_breaks_at_the_tensile_strength() {
        let mut b = bond();
        // k̄_n A = 1.4e13 × 2e-4 = 2.8e9 N/m. Pulling j by 1 nm gives F̄_n = −2.8 N and
        // σ̄ = 2.8 / 2e-4 = 14 kPa: intact, force on j points back to i (−x).
        let f = force(&mut b, &kin([1e-9, 0.0], 0.0, 1.0));
        assert!((b.fn_ + 2.8).abs() < 1e-9);
        assert!((f.f[0] + 2.8).abs() < 1e-9);
        assert!(!b.broken);
        // σ̄ reaches 20 MPa at F̄_n = −4000 N, i.e. a further 1427.57 nm; 1420 nm is short of
        // it, 10 nm more is past it.
        force(&mut b, &kin([1420e-9, 0.0], 0.0, 1.0));
        assert!(!b.broken, "σ = {}", peak_stresses(&b).0);
        let f = force(&mut b, &kin([10e-9, 0.0], 0.0, 1.0));
        assert!(b.broken);
        assert_eq!(f.event, Breakage::Tensile);
        assert_eq!(f.f, [0.0, 0.0]);
        // Broken bonds carry nothing afterwards.
        let f = force(&mut b, &kin([0.0, 1e-6], 0.0, 1.0));
        assert_eq!(f, PairForce::default());
    }

    #[test]
    fn pure_shear_breaks_as_a_shear_crack() {
        let mut b = bond();
        // k̄_s A = 2.8e9/1.45 = 1.931e9 N/m; τ̄ = 20 MPa needs |F̄_s| = 4000 N, i.e.
        // 2.0714 µm of tangential displacement.
        force(&mut b, &kin([0.0, 2.0e-6], 0.0, 1.0));
        assert!(!b.broken);
        assert!((b.fs + 2.0e-6 * 2.8e9 / 1.45).abs() < 1e-6);
        let f = force(&mut b, &kin([0.0, 0.1e-6], 0.0, 1.0));
        assert_eq!(f.event, Breakage::Shear);
    }

    #[test]
    fn bending_breaks_the_tensile_edge() {
        let mut b = bond();
        // k̄_n I = 1.4e13 × (2/3)(1e-4)³ = 9.333 N·m/rad. σ̄ = |M̄| R̄ / I reaches 20 MPa at
        // |M̄| = 20e6 × 6.667e-13 / 1e-4 = 0.13333 N·m, i.e. Δθ = 0.0142857 rad.
        let f = force(&mut b, &kin([0.0; 2], 0.0142, 1.0));
        assert!(!b.broken);
        assert!(b.fs.abs() < 1e-9, "a symmetric bend does not shear");
        assert!((b.moment + 9.3333333 * 0.0142).abs() < 1e-6);
        // The bond resists j's anticlockwise rotation: the moment on j is clockwise, the
        // one on i anticlockwise.
        assert!(f.mj < 0.0 && f.mi > 0.0);
        let f = force(&mut b, &kin([0.0; 2], 0.0001, 1.0));
        assert_eq!(f.event, Breakage::Tensile);
    }

    #[test]
    fn compression_alone_never_breaks_in_tension() {
        let mut b = bond();
        force(&mut b, &kin([-1e-5, 0.0], 0.0, 1.0));
        assert!(b.fn_ > 0.0);
        assert!(!b.broken);
    }
}
