//! Where the rig, not the joint, starts to carry shear. The direct shear rig's side walls
//! end half the box gap beyond the joint's end heights; the upper box travels with the
//! shear and rises with the dilation. A joint that slides up its asperities lifts the box
//! as fast as the lower block's surface rises under the box's left wall, but one that
//! dilates less (asperities worn or sheared off) lets that surface climb past the wall's
//! lower end: the wall then pushes the lower block's first asperity and the measured
//! shear stress jumps. The report flags a run whose peak lies past that point, and gives
//! the peak before it.

use crate::labs::direct_shear::{ShearRecord, ShearSpec};
use crate::laws::smooth_joint::profile_height;
use crate::specimens;

/// The first recorded shear displacement (mm) at which a box wall reaches into the other
/// block, `None` if it never does: the upper-left wall's lower end (lifted by the normal
/// displacement) against the lower block's surface under it, and the lower-right wall's
/// upper end against the upper block's surface (shifted by the shear, lifted likewise).
pub fn box_clash_mm(spec: &ShearSpec, history: &[ShearRecord]) -> Option<f64> {
    let s = &spec.specimen;
    let tr = specimens::trace(&s.profile, s.length_mm, s.height_mm).ok()?;
    let (l, gap) = (s.length_mm * 1e-3, spec.box_gap_mm * 1e-3);
    let (e0, e1) = (tr[0][1], tr[tr.len() - 1][1]);
    let upper_bottom = e0.max(e1) + 0.5 * gap;
    let lower_top = e0.min(e1) - 0.5 * gap;
    history
        .iter()
        .find(|r| {
            let (u, dn) = (r.shear_disp_mm.max(0.0) * 1e-3, r.normal_disp_mm * 1e-3);
            profile_height(&tr, u) > upper_bottom + dn
                || profile_height(&tr, l - u) + dn < lower_top
        })
        .map(|r| r.shear_disp_mm)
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

    /// A straight shear history at a constant dilation rate (mm of rise per mm of shear).
    fn sliding(rate: f64, to_mm: f64) -> Vec<ShearRecord> {
        (0..=(to_mm * 100.0) as usize)
            .map(|k| {
                let u = k as f64 * 0.01;
                ShearRecord {
                    shear_disp_mm: u,
                    normal_disp_mm: rate * u,
                    ..ShearRecord::default()
                }
            })
            .collect()
    }

    #[test]
    fn a_sawtooth_clashes_only_when_it_dilates_less_than_its_teeth_rise() {
        for (angle, expected) in [(15.0f64, 2.24), (35.0, 0.86)] {
            let mut s = presets::preset(&format!("sawtooth{angle}-genesis")).unwrap();
            s.test.max_shear_mm = 5.0;
            let spec = s.resolve("x").unwrap();
            let tan = angle.to_radians().tan();
            // Riding up the teeth lifts the box with the surface under its wall: no clash
            // within the first tooth's half (10 mm).
            assert_eq!(box_clash_mm(&spec, &sliding(tan, 5.0)), None);
            // No dilation at all (teeth sheared flat at once): the surface climbs half the
            // gap after (1.2/2)/tan i, found to the 0.01 mm record.
            let u = box_clash_mm(&spec, &sliding(0.0, 5.0)).unwrap();
            assert!((u - 0.6 / tan).abs() <= 0.011, "{u}");
            assert!((u - expected).abs() <= 0.011, "{u}");
            // Half the teeth's rise: the wall's end falls behind at 0.6 / (tan i / 2).
            let u = box_clash_mm(&spec, &sliding(0.5 * tan, 5.0)).unwrap();
            assert!((u - 1.2 / tan).abs() <= 0.011, "{u}");
        }
        let planar = presets::preset("planar-genesis")
            .unwrap()
            .resolve("x")
            .unwrap();
        assert_eq!(box_clash_mm(&planar, &sliding(0.0, 5.0)), None);
    }
}
