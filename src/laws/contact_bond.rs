//! The contact bond (PFC2D): a bond of vanishing size at the contact point. While intact
//! the linear springs carry tension and never slip; it breaks when the tensile normal
//! force reaches the normal strength or the shear force reaches the shear strength, and
//! the contact then carries on as a frictional linear contact (its stiffness survives).

use super::{Breakage, PairForce, PairKinematics};
use crate::state::contacts::ContactBondState;

/// Returns the force on j and, when the bond breaks, the shear force the frictional
/// contact inherits.
#[inline]
pub fn force(kn: f64, ks: f64, k: &PairKinematics, s: &mut ContactBondState) -> PairForce {
    let fn_ = kn * k.overlap;
    s.fs -= ks * k.du_tangent();
    let event = if -fn_ >= s.tensile_strength_n {
        Breakage::Tensile
    } else if s.fs.abs() >= s.shear_strength_n {
        Breakage::Shear
    } else {
        Breakage::None
    };
    if event != Breakage::None {
        return PairForce {
            event,
            ..PairForce::default()
        };
    }
    let f = [fn_ * k.n[0] + s.fs * k.t[0], fn_ * k.n[1] + s.fs * k.t[1]];
    PairForce {
        f,
        mi: -k.arm_i * s.fs,
        mj: -k.arm_j * s.fs,
        dissipated: 0.0,
        event,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn carries_tension_until_the_normal_strength() {
        let mut s = ContactBondState {
            fs: 0.0,
            tensile_strength_n: 10.0,
            shear_strength_n: 10.0,
        };
        // Gap of 5 µm with k_n = 1e6 N/m: 5 N of tension, below 10 N.
        let k = PairKinematics::new(
            [0.0; 2],
            [2.005e-3, 0.0],
            1e-3,
            1e-3,
            [0.0; 2],
            [0.0; 2],
            0.0,
            0.0,
            1.0,
        );
        let f = force(1e6, 1e6, &k, &mut s);
        assert!((f.f[0] + 5.0).abs() < 1e-9, "pulls j back towards i");
        let k = PairKinematics::new(
            [0.0; 2],
            [2.011e-3, 0.0],
            1e-3,
            1e-3,
            [0.0; 2],
            [0.0; 2],
            0.0,
            0.0,
            1.0,
        );
        assert_eq!(force(1e6, 1e6, &k, &mut s).event, Breakage::Tensile);
    }
}
