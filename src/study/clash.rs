//! Where the rig, not the joint, starts to carry shear. The direct shear rig's side walls
//! end half the box gap beyond the joint's end heights and move only sideways: the upper
//! box's left wall travels with the shear, so once the lower block's surface at the wall
//! rises above the wall's lower end (a saw-tooth whose ends are valleys: after
//! (gap/2)/tan i of shear, 2.2 mm at 15° and 0.9 mm at 35° for the 1.2 mm gap), the wall
//! pushes the lower block's first asperity and the measured shear stress jumps. The
//! report flags a run whose peak lies past that point, and gives the peak before it.

use crate::joints::assembly;
use crate::labs::direct_shear::{ShearRecord, ShearSpec};
use crate::laws::smooth_joint::profile_height;

/// The smallest shear displacement (mm, to 0.01 mm) at which a box wall reaches into the
/// other block, within the test's shear; `None` if it never does. The upper-left wall is
/// checked exactly (it does not rise with the dilation); the lower-right wall as if there
/// were no dilation (dilation only lifts the upper block clear of it).
pub fn box_clash_mm(spec: &ShearSpec) -> Option<f64> {
    let s = &spec.specimen;
    let tr = assembly::trace(&s.profile, s.length_mm, s.height_mm).ok()?;
    let (l, gap) = (s.length_mm * 1e-3, spec.box_gap_mm * 1e-3);
    let (e0, e1) = (tr[0][1], tr[tr.len() - 1][1]);
    let upper_bottom = e0.max(e1) + 0.5 * gap;
    let lower_top = e0.min(e1) - 0.5 * gap;
    let steps = (spec.max_shear_mm / 0.01).ceil() as usize;
    (1..=steps).map(|k| k as f64 * 0.01).find(|&u_mm| {
        let u = u_mm * 1e-3;
        profile_height(&tr, u) > upper_bottom || profile_height(&tr, l - u) < lower_top
    })
}

/// The largest shear stress recorded before `clash_mm`.
pub fn peak_before_mpa(history: &[ShearRecord], clash_mm: f64) -> Option<f64> {
    history
        .iter()
        .filter(|r| r.shear_disp_mm < clash_mm)
        .map(|r| r.shear_stress_mpa)
        .reduce(f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::presets;

    #[test]
    fn a_sawtooth_with_valley_ends_clashes_after_half_the_gap_over_tan_i() {
        for (angle, expected) in [(15.0f64, 2.24), (35.0, 0.86)] {
            let mut s = presets::preset(&format!("sawtooth{angle}-genesis")).unwrap();
            s.test.max_shear_mm = 5.0;
            let spec = s.resolve("x").unwrap();
            let u = box_clash_mm(&spec).unwrap();
            // (1.2/2)/tan i, found to the 0.01 mm step.
            assert!((u - 0.6 / angle.to_radians().tan()).abs() <= 0.011, "{u}");
            assert!((u - expected).abs() <= 0.011, "{u}");
        }
        let planar = presets::preset("planar-genesis")
            .unwrap()
            .resolve("x")
            .unwrap();
        assert_eq!(box_clash_mm(&planar), None);
    }
}
