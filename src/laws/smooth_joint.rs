//! The smooth-joint model (docs/model.md, "Smooth joint"; Bahaaddini et al. 2013 eqs.
//! 10–16): a slip surface of fixed orientation at a contact. Relative displacement is split
//! along the joint normal and tangent; F_n = k̄_nj A U_n, F_s' = F_s − k̄_sj A ΔU_s, capped
//! at μ_j F_n. The contact lives while the two circles overlap, so disks slide through
//! each other along the joint instead of riding over one another.
//!
//! U_n is accumulated from the translations of the two disks along n̂_j (disk spin moves
//! no surface towards the joint). Where it starts depends on how the joint was made:
//! - a joint cut through one assembly (bond removal's cousin, the study's method 2) has
//!   no surfaces, only the packing at the moment the joint was installed or the contact
//!   formed: U_n starts at zero then, as in PFC;
//! - the two blocks of shear box genesis each had their joint face shaped flat on the
//!   profile by a vessel wall, so U_n is the interpenetration of those faces,
//!   R_i + R_j − (x_j − x_i)·n̂_j (zero for two disks that both touch the profile). Starting
//!   such contacts at zero would drop the load of every pair that slides apart and make a
//!   block under constant normal load sink without end as it slides.

use serde::{Deserialize, Serialize};

use super::{PairForce, PairKinematics, coulomb_slip};
use crate::state::THICKNESS_M;
use crate::state::contacts::SmoothJointState;

/// Smooth-joint properties: stiffnesses per unit area (Pa/m), friction coefficient, and
/// the radius multiplier λ̄ of the joint cross-section R̄ = λ̄ min(R_A, R_B).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SmoothJointProps {
    pub kn_per_area: f64,
    pub ks_per_area: f64,
    pub friction: f64,
    pub radius_multiplier: f64,
    /// Whether the disks' spin enters the joint: slip measured at the contact point with
    /// ω × r terms, and the joint force applying a moment about each centre (PFC's
    /// contact-point convention). Off (the default), the joint is a slip surface between
    /// the two blocks' translations only: with spin, the shear force at the contact point
    /// rolls the surface disks against their bonds, and a planar joint then mobilises
    /// only about half of μ_j, far from the study's 37.81° for μ_j = 0.78 (measured with
    /// `examples/shear_demo.rs`: τ/σn ≈ 0.45–0.55 with spin against 0.69 without, at
    /// 0.8–1.2 mm particles).
    #[serde(default)]
    pub spin: bool,
}

impl SmoothJointProps {
    /// From the study's units: MPa/mm stiffnesses (Table 3: 200 and 50 MPa/mm).
    pub fn from_mpa_per_mm(kn: f64, ks: f64, friction: f64) -> Self {
        SmoothJointProps {
            kn_per_area: kn * 1e9,
            ks_per_area: ks * 1e9,
            friction,
            radius_multiplier: 1.0,
            spin: false,
        }
    }

    pub fn area(&self, ri: f64, rj: f64) -> f64 {
        2.0 * self.radius_multiplier * ri.min(rj) * THICKNESS_M
    }
}

/// Updates the joint state and returns the force on j, applied at the contact point.
#[inline]
pub fn force(
    props: &SmoothJointProps,
    ri: f64,
    rj: f64,
    k: &PairKinematics,
    s: &mut SmoothJointState,
) -> PairForce {
    let area = props.area(ri, rj);
    let m = s.normal;
    let tm = [-m[1], m[0]];
    if s.geometric {
        s.un = surface_overlap(ri, rj, k, m);
    } else {
        s.un -= k.du[0] * m[0] + k.du[1] * m[1];
    }
    let du_s = k.du[0] * tm[0] + k.du[1] * tm[1];
    if s.un <= 0.0 {
        s.fs = 0.0;
        return PairForce::default();
    }
    if s.preload < 0.0 {
        s.preload = s.un;
    }
    let ksa = props.ks_per_area * area;
    let fn_ = props.kn_per_area * area * loaded_un(s);
    if fn_ <= 0.0 {
        s.fs = 0.0;
        return PairForce::default();
    }
    let (fs_new, dissipated) =
        coulomb_slip(s.fs, s.fs - ksa * du_s, props.friction * fn_, ksa, du_s);
    s.fs = fs_new;
    let f = [fn_ * m[0] + fs_new * tm[0], fn_ * m[1] + fs_new * tm[1]];
    let mut out = PairForce::at_contact(k, f);
    out.dissipated = dissipated;
    out
}

/// A new joint contact of shaped faces (`geometric`) starts with the surfaces already
/// interpenetrating by U_n > 0, so its force would jump from zero to k̄n·A·U_n at the step
/// the circles start to overlap, and pairs at the edge of overlap would chatter on and
/// off, pumping kinetic energy into a sample that should settle. Its
/// preload (the U_n it formed with) is therefore let in linearly over this many periods of
/// the pair's own normal oscillation (any approach after formation carries k̄n·A at once,
/// see [`loaded_un`]), 2π√(m*/(k̄n A)): slow enough that the pair takes the preload
/// quasi-statically, and a transient bounded in time, after which the law is exactly the
/// declared one. (Until this change the fade followed the circles' overlap over a tenth of
/// the smaller radius; since a joint contact lives only while the circles overlap, most
/// loaded contacts sat inside that ramp for good and the joint carried about half of
/// k̄n·A·U_n; see docs/model.md, "Smooth joint".)
pub const FORMATION_PERIODS: f64 = 2.0;

/// A joint contact of shaped faces forms when the circles start to overlap and ends only
/// once they are apart by this share of the smaller radius. Its force does not vanish at
/// the circles' edge (U_n is the faces' interpenetration, positive there), so a contact
/// ended exactly where it began would switch on and off as a loaded pair trembles about
/// that edge, each time fading in a preload from nothing; in a draft planar joint at
/// 3 MPa the sample then never came to rest (consolidation ran 180 000 steps, against
/// 16 000 with the old overlap ramp). The band is a twentieth of the radius, well inside
/// the neighbour skin (a fifth of the mean radius), so the contact stays listed.
pub const HOLD_GAP: f64 = 0.05;

/// The part of U_n that carries force: all of it once formed; while forming, the
/// interpenetration the faces met with (`preload`) only by the share the fade has reached,
/// and every approach since then in full. A fade of the whole stiffness instead would let
/// a pair that keeps approaching sink deep into the soft new contact and be thrown apart
/// when its stiffness catches up (a disk left a draft saw-tooth at 4 m/s that way).
#[inline]
pub fn loaded_un(s: &SmoothJointState) -> f64 {
    s.un - (1.0 - s.formation) * s.preload.max(0.0)
}

/// Advances a forming contact's fade by one step `dt`; `mi`, `mj` are the two masses.
#[inline]
pub fn advance_formation(
    props: &SmoothJointProps,
    ri: f64,
    rj: f64,
    mi: f64,
    mj: f64,
    dt: f64,
    s: &mut SmoothJointState,
) {
    if s.formation >= 1.0 {
        return;
    }
    let k = props.kn_per_area * props.area(ri, rj);
    let reduced = mi * mj / (mi + mj);
    let period = 2.0 * std::f64::consts::PI * (reduced / k).sqrt();
    let rate = dt / (FORMATION_PERIODS * period);
    s.formation = if rate.is_finite() && rate > 0.0 {
        (s.formation + rate).min(1.0)
    } else {
        1.0
    };
}

/// The elastic energy a forming contact's fade let in over one step, from its state
/// before the step (`before`) and after it (`after`); `k` = k̄n·A. The fade is a numerical
/// device, not a boundary, so the energy ledger books it on its own line
/// (`EnergyLedger::joint_formation`). It is what the springs' energy gained beyond the work
/// of their normal force over the step's approach, that work taken by the trapezoid rule as
/// velocity Verlet does; for a formed contact (constant stiffness, linear law) the two are
/// equal to rounding, so nothing is booked once the fade is over.
#[inline]
pub fn formation_energy(k: f64, before: &SmoothJointState, after: &SmoothJointState) -> f64 {
    if before.formation >= 1.0 {
        return 0.0;
    }
    let force = |s: &SmoothJointState| {
        if s.un <= 0.0 {
            0.0
        } else {
            k * loaded_un(s).max(0.0)
        }
    };
    let work = 0.5 * (force(before) + force(after)) * (after.un - before.un);
    normal_energy(k, after) - normal_energy(k, before) - work
}

/// ½·k·U², U the loaded part of the normal overlap (`loaded_un`); `k` = k̄n·A.
#[inline]
fn normal_energy(k: f64, s: &SmoothJointState) -> f64 {
    if s.un <= 0.0 {
        return 0.0;
    }
    let u = loaded_un(s).max(0.0);
    0.5 * k * u * u
}

/// R_i + R_j − (x_j − x_i)·m, from the pair geometry.
#[inline]
pub fn surface_overlap(ri: f64, rj: f64, k: &PairKinematics, m: [f64; 2]) -> f64 {
    ri + rj - k.dist * (k.n[0] * m[0] + k.n[1] * m[1])
}

/// Elastic energy of the joint springs, with the normal stiffness as the formation fade
/// has it now, so a new contact's energy starts at zero as its force does.
pub fn strain_energy(props: &SmoothJointProps, ri: f64, rj: f64, s: &SmoothJointState) -> f64 {
    if s.un <= 0.0 {
        return 0.0;
    }
    let area = props.area(ri, rj);
    let ks = props.ks_per_area * area;
    normal_energy(props.kn_per_area * area, s) + 0.5 * s.fs * s.fs / ks
}

/// Which new contacts become smooth joints. Evaluated once, when a pair starts to touch
/// (PFC checks new contacts as they form): that timing is what makes the joint-plane
/// method lock up beyond Dmin (docs/model.md, "Joint methods", method 2), and what the
/// block-interface rule of shear box genesis avoids.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum JointRule {
    /// Contacts whose two centres lie on opposite sides of a plane through `point` with
    /// unit normal `normal` (pointing into surface 2).
    Plane {
        point: [f64; 2],
        normal: [f64; 2],
        joint: u16,
    },
    /// Contacts whose two centres lie on opposite sides of a joint trace y(x) (x
    /// increasing), oriented along the trace under the contact point (see
    /// [`profile_orientation`] for `window`): the smooth joint of one assembly, planar or
    /// rough.
    Trace {
        profile: Vec<[f64; 2]>,
        joint: u16,
        #[serde(default)]
        window: f64,
    },
    /// Every contact between a particle of group `upper` and one of group `lower`, oriented
    /// along `profile` (x increasing, attached to the lower block) under the contact point.
    BlockInterface {
        upper: u16,
        lower: u16,
        profile: Vec<[f64; 2]>,
        joint: u16,
        #[serde(default)]
        window: f64,
    },
}

impl JointRule {
    /// The smooth-joint state a new contact between i and j gets, if this rule applies.
    pub fn assign(
        &self,
        pi: [f64; 2],
        pj: [f64; 2],
        gi: u16,
        gj: u16,
        contact_point: [f64; 2],
    ) -> Option<SmoothJointState> {
        let (normal_up, j_on_top) = match self {
            JointRule::Plane { point, normal, .. } => {
                let si = (pi[0] - point[0]) * normal[0] + (pi[1] - point[1]) * normal[1];
                let sj = (pj[0] - point[0]) * normal[0] + (pj[1] - point[1]) * normal[1];
                if (si >= 0.0) == (sj >= 0.0) {
                    return None;
                }
                (*normal, sj >= 0.0)
            }
            JointRule::Trace {
                profile, window, ..
            } => {
                let si = pi[1] - profile_height(profile, pi[0]);
                let sj = pj[1] - profile_height(profile, pj[0]);
                if (si >= 0.0) == (sj >= 0.0) {
                    return None;
                }
                (
                    profile_orientation(profile, contact_point[0], *window),
                    sj >= 0.0,
                )
            }
            JointRule::BlockInterface {
                upper,
                lower,
                profile,
                window,
                ..
            } => {
                let j_on_top = if gi == *lower && gj == *upper {
                    true
                } else if gi == *upper && gj == *lower {
                    false
                } else {
                    return None;
                };
                (
                    profile_orientation(profile, contact_point[0], *window),
                    j_on_top,
                )
            }
        };
        let joint = match self {
            JointRule::Plane { joint, .. }
            | JointRule::Trace { joint, .. }
            | JointRule::BlockInterface { joint, .. } => *joint,
        };
        let geometric = matches!(self, JointRule::BlockInterface { .. });
        let normal = if j_on_top {
            normal_up
        } else {
            [-normal_up[0], -normal_up[1]]
        };
        Some(SmoothJointState {
            joint,
            normal,
            un: 0.0,
            fs: 0.0,
            geometric,
            // Shaped faces meet already interpenetrating: fade in (see FORMATION_PERIODS).
            // A joint cut through one assembly starts at U_n = 0 and needs no fade.
            formation: if geometric { 0.0 } else { 1.0 },
            preload: if geometric { -1.0 } else { 0.0 },
        })
    }
}

/// The drawn extent of a smooth joint of disks of radii `ri`, `rj` at contact point `c`: a
/// segment along the plane of unit normal `normal`, as wide as the joint's cross-section
/// 2λ·min(R_i, R_j) (docs/model.md, "Smooth joint"). For the model frames and the VTK
/// files alike.
pub fn plane_segment(
    c: [f64; 2],
    ri: f64,
    rj: f64,
    normal: [f64; 2],
    radius_multiplier: f64,
) -> [[f64; 2]; 2] {
    let half = radius_multiplier * ri.min(rj);
    let t = [-normal[1], normal[0]];
    [
        [c[0] - half * t[0], c[1] - half * t[1]],
        [c[0] + half * t[0], c[1] + half * t[1]],
    ]
}

/// Height of the profile at `x` (linear between points, flat beyond the ends; 0 for no
/// profile, a plane through the origin), by the crate's one polyline (`crate::polyline`).
pub fn profile_height(profile: &[[f64; 2]], x: f64) -> f64 {
    if profile.is_empty() {
        return 0.0;
    }
    crate::polyline::height_at(profile, x)
}

/// Upward unit normal of the joint under abscissa `x`: of the profile segment under `x`
/// when `window` is 0, else of the chord between the profile's heights at x ± window/2
/// (cut at the profile's ends).
///
/// Why a window: a disk much larger than the profile's sampling cannot follow its finest
/// bumps (the block faces built of such disks do not have them), yet a smooth joint
/// oriented by one fine segment would still make the disk climb them, adding roughness no
/// particle carries and no crack can shear off. Over the disk's own size the joint takes
/// the roughness the particles can resolve.
pub fn profile_orientation(profile: &[[f64; 2]], x: f64, window: f64) -> [f64; 2] {
    if window <= 0.0 || profile.len() < 2 {
        return profile_normal(profile, x);
    }
    let (x0, x1) = (profile[0][0], profile[profile.len() - 1][0]);
    let a = (x - 0.5 * window).max(x0);
    let b = (x + 0.5 * window).min(x1);
    // A window squeezed to nothing at an end of the profile: its end segment.
    if b - a < 1e-3 * window {
        return profile_normal(profile, x);
    }
    let (dx, dy) = (
        b - a,
        profile_height(profile, b) - profile_height(profile, a),
    );
    let len = (dx * dx + dy * dy).sqrt();
    [-dy / len, dx / len]
}

/// Upward unit normal of the profile segment under abscissa `x` (the end segments extend
/// beyond the profile's ends).
pub fn profile_normal(profile: &[[f64; 2]], x: f64) -> [f64; 2] {
    crate::polyline::segment_normal(profile, x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plane_rule_needs_opposite_sides_and_orients_towards_j() {
        let rule = JointRule::Plane {
            point: [0.0, 0.0],
            normal: [0.0, 1.0],
            joint: 0,
        };
        assert!(
            rule.assign([0.0, 1.0], [1.0, 2.0], 0, 0, [0.5, 1.5])
                .is_none()
        );
        let s = rule
            .assign([0.0, -1.0], [0.0, 1.0], 0, 0, [0.0, 0.0])
            .unwrap();
        assert_eq!(s.normal, [0.0, 1.0]);
        let s = rule
            .assign([0.0, 1.0], [0.0, -1.0], 0, 0, [0.0, 0.0])
            .unwrap();
        assert_eq!(s.normal, [0.0, -1.0]);
    }

    /// Upper block 1 on lower block 0 along a 45° tooth rising from x = 0 to 1, then
    /// falling to 2.
    fn tooth_rule(window: f64) -> JointRule {
        JointRule::BlockInterface {
            upper: 1,
            lower: 0,
            profile: vec![[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]],
            joint: 0,
            window,
        }
    }

    #[test]
    fn block_rule_takes_the_segment_under_the_contact() {
        let rule = tooth_rule(0.0);
        let s = rule
            .assign([0.5, 0.0], [0.5, 1.0], 0, 1, [0.5, 0.5])
            .unwrap();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!((s.normal[0] + h).abs() < 1e-12 && (s.normal[1] - h).abs() < 1e-12);
        let s = rule
            .assign([1.5, 1.0], [1.5, 0.0], 1, 0, [1.5, 0.5])
            .unwrap();
        assert!((s.normal[0] + h).abs() < 1e-12 && (s.normal[1] + h).abs() < 1e-12);
        assert!(rule.assign([0.0; 2], [1.0; 2], 0, 0, [0.5; 2]).is_none());
    }

    #[test]
    fn a_window_takes_the_chord_over_its_width() {
        // A 0.5-sampled zigzag of ±0.1 around a 10% ramp: each segment is steep
        // (slope 0.1 ± 0.4) but any chord over whole periods has the ramp's slope.
        let profile: Vec<[f64; 2]> = (0..=40)
            .map(|k| {
                let x = 0.5 * k as f64;
                let bump = if k % 2 == 0 { 0.1 } else { -0.1 };
                [x, 0.1 * x + bump]
            })
            .collect();
        let ramp = [-0.1 / 1.01f64.sqrt(), 1.0 / 1.01f64.sqrt()];
        // x = 5 is a crest (even k): a window of 2 spans from crest to crest.
        let n = profile_orientation(&profile, 5.0, 2.0);
        assert!((n[0] - ramp[0]).abs() < 1e-12 && (n[1] - ramp[1]).abs() < 1e-12);
        // Window 0: the segment under x, slope 0.1 − 0.4 on [5, 5.5].
        let seg = profile_orientation(&profile, 5.2, 0.0);
        assert_eq!(seg, profile_normal(&profile, 5.2));
        assert!((seg[0] / seg[1] - 0.3).abs() < 1e-12);
        // At an end the window is cut to the profile: from x = 0 (crest) to 1 (crest).
        let end = profile_orientation(&profile, 0.0, 2.0);
        assert!((end[0] - ramp[0]).abs() < 1e-12);
        // Beyond the end the cut window is empty: the end segment.
        assert_eq!(
            profile_orientation(&profile, 30.0, 2.0),
            profile_normal(&profile, 30.0)
        );
    }

    #[test]
    fn block_rule_with_a_window_orients_by_the_chord() {
        // A window of 2 centred on the crest spans the whole tooth, whose chord is flat.
        let rule = tooth_rule(2.0);
        let s = rule
            .assign([1.0, 0.5], [1.0, 1.5], 0, 1, [1.0, 1.0])
            .unwrap();
        assert!(s.normal[0].abs() < 1e-12 && (s.normal[1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn sliding_along_the_joint_caps_at_mu_fn_and_separation_frees_it() {
        let props = SmoothJointProps::from_mpa_per_mm(200.0, 50.0, 0.78);
        let mut s = SmoothJointState {
            joint: 0,
            normal: [0.0, 1.0],
            un: 0.0,
            fs: 0.0,
            geometric: true,
            formation: 1.0,
            preload: 0.0,
        };
        // j above i, sheared sideways by 0.1 mm in one step.
        let k = PairKinematics::new(
            [0.0, 0.0],
            [0.0, 0.19e-3],
            1e-4,
            1e-4,
            [0.0, 0.0],
            [0.1, -1e-3],
            0.0,
            0.0,
            1e-3,
        );
        let f = force(&props, 1e-4, 1e-4, &k, &mut s);
        let area = 2.0e-4;
        // Centres 0.19 mm apart along the joint normal, radii 0.1 mm: the surfaces
        // interpenetrate by U_n = 0.2 − 0.19 = 0.01 mm, so k̄_n A U_n = 200e9 × 2e-4 × 1e-5
        // = 400 N.
        let fn_ = 200e9 * area * 1e-5;
        assert!((s.un - 1e-5).abs() < 1e-15);
        assert!((f.f[1] - fn_).abs() < 1e-9);
        assert!(
            (f.f[0] + 0.78 * fn_).abs() < 1e-9,
            "slides at μF_n against +x motion"
        );
        // Surfaces pulled apart: no force, no memory of shear.
        let k = PairKinematics::new(
            [0.0, 0.0],
            [0.0, 0.21e-3],
            1e-4,
            1e-4,
            [0.0, 0.0],
            [0.0, 2e-3],
            0.0,
            0.0,
            1e-3,
        );
        let f = force(&props, 1e-4, 1e-4, &k, &mut s);
        assert_eq!(f.f, [0.0, 0.0]);
        assert_eq!(s.fs, 0.0);
    }

    /// A pair of 0.15 mm disks, j above i, their faces interpenetrating by `un` (m).
    fn loaded_pair(un: f64, dx: f64) -> PairKinematics {
        let r = 1.5e-4;
        PairKinematics::new(
            [0.0, 0.0],
            [dx, 2.0 * r - un],
            r,
            r,
            [0.0, 0.0],
            [0.0, 0.0],
            0.0,
            0.0,
            1e-7,
        )
    }

    #[test]
    fn a_formed_joint_has_exactly_its_declared_normal_and_shear_stiffness() {
        // The study's Table 3 joint on two 0.15 mm disks; the fade is run to its end by the
        // engine's own rule. The steady law is linear, so the secant over any two loads is
        // k̄n·A; 1e-9 relative leaves room only for rounding (forces ~1e2 N, differences
        // of 1e-15 m in U_n).
        let props = SmoothJointProps::from_mpa_per_mm(200.0, 50.0, 0.78);
        let r = 1.5e-4;
        let area = props.area(r, r);
        let mass = 2650.0 * std::f64::consts::PI * r * r * THICKNESS_M;
        let mut s = rule_state();
        let dt = 1e-8;
        let period = 2.0 * std::f64::consts::PI * (0.5 * mass / (props.kn_per_area * area)).sqrt();
        let steps = (FORMATION_PERIODS * period / dt).ceil() as usize;
        for k in 0..steps {
            assert!(s.formation < 1.0, "formed after {k} of {steps} steps");
            advance_formation(&props, r, r, mass, mass, dt, &mut s);
        }
        assert_eq!(s.formation, 1.0, "the fade is bounded in time");
        let fn_at =
            |un: f64, s: &mut SmoothJointState| force(&props, r, r, &loaded_pair(un, 0.0), s).f[1];
        let (u1, u2) = (2e-6, 7e-6);
        let k = (fn_at(u2, &mut s) - fn_at(u1, &mut s)) / (u2 - u1);
        let declared = props.kn_per_area * area;
        assert!((k / declared - 1.0).abs() < 1e-9, "{k} vs {declared}");
        // Steady, whatever the circles' overlap: a pair offset sideways by 0.05 mm, its
        // circles overlapping by 3 µm (a fiftieth of the radius, where the old fade held
        // the force at a fifth), carries the same k̄n·A·U_n.
        let f_offset = force(&props, r, r, &loaded_pair(u2, 5e-5), &mut s).f[1];
        assert!(
            (f_offset / (declared * u2) - 1.0).abs() < 1e-9,
            "{f_offset}"
        );
        // Shear below the slip limit: k̄s·A per unit tangential displacement. Move j by
        // 0.1 µm along the joint in one step (the kinematics carry it as du).
        let mut k_shear = loaded_pair(u2, 0.0);
        k_shear.du = [1e-7, 0.0];
        let fs = force(&props, r, r, &k_shear, &mut s).f[0];
        let ks = props.ks_per_area * area;
        assert!(
            (fs / (-ks * 1e-7) - 1.0).abs() < 1e-9,
            "{fs} vs {}",
            -ks * 1e-7
        );
    }

    #[test]
    fn a_new_geometric_joint_starts_unloaded_and_a_cut_joint_at_full_stiffness() {
        let s = rule_state();
        assert_eq!(s.formation, 0.0);
        let props = SmoothJointProps::from_mpa_per_mm(200.0, 50.0, 0.78);
        let mut s2 = s;
        assert_eq!(
            force(&props, 1.5e-4, 1.5e-4, &loaded_pair(5e-6, 0.0), &mut s2).f,
            [0.0, 0.0]
        );
        let cut = JointRule::Plane {
            point: [0.0, 1e-4],
            normal: [0.0, 1.0],
            joint: 0,
        };
        let s = cut
            .assign([0.0, 0.0], [0.0, 2e-4], 0, 0, [0.0, 1e-4])
            .unwrap();
        assert_eq!(s.formation, 1.0);
    }

    /// The state a block-interface rule gives j (group 1, above) against i (group 0).
    fn rule_state() -> SmoothJointState {
        let rule = JointRule::BlockInterface {
            upper: 1,
            lower: 0,
            profile: vec![[-1.0, 1.5e-4], [1.0, 1.5e-4]],
            joint: 0,
            window: 0.0,
        };
        rule.assign([0.0, 0.0], [0.0, 2.9e-4], 0, 1, [0.0, 1.45e-4])
            .unwrap()
    }
}
