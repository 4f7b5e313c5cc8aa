//! The method contrasts (docs/model.md, "Joint methods" and "Study findings and figures";
//! Figs. 6, 9–10, 13): a planar joint by shear box genesis slides on a plateau at its
//! friction, the one-assembly smooth joint locks past Dmin, bond removal gives a fake
//! cohesion and a bilinear envelope.

use super::{Finding, Group, Verdict, finding, num};

pub(super) fn planar_genesis(g: &Group, out: &mut Vec<Finding>) {
    let phis: Vec<f64> = g
        .rows
        .iter()
        .map(|r| {
            (r.peak_shear_stress_mpa / r.normal_stress_mpa)
                .atan()
                .to_degrees()
        })
        .collect();
    if phis.is_empty() {
        return;
    }
    let phi = phis.iter().sum::<f64>() / phis.len() as f64;
    out.push(finding(
        g.name,
        "planar friction angle 37.81° (model) against 37.62° (laboratory) (within 2°)",
        format!("mean atan(τp/σn) {phi:.2}°"),
        Verdict::of((phi - 37.81).abs() <= 2.0),
    ));
    let drop = g.rows.iter().map(|r| r.post_peak_drop).fold(0.0, f64::max);
    // The dilation over the whole shear, atan(max |v| / u_max): on a planar joint the local
    // slope at the peak is a few microns of jitter over a ±2% window (up to 5° measured on
    // runs that rose 0.016 mm in 3 mm), no measure of riding up.
    let dil = g
        .results
        .iter()
        .filter_map(|res| {
            let u = res
                .history
                .iter()
                .map(|r| r.shear_disp_mm)
                .fold(0.0, f64::max);
            let v = res
                .history
                .iter()
                .map(|r| r.normal_disp_mm.abs())
                .fold(0.0, f64::max);
            (u > 0.0).then(|| (v / u).atan().to_degrees())
        })
        .fold(0.0, f64::max);
    out.push(finding(
        g.name,
        "a flat post-peak plateau and almost no dilation (ours: drop < 10%, dilation over the shear < 2°)",
        format!(
            "largest drop {:.1}%, largest dilation over the shear {dil:.2}°",
            100.0 * drop
        ),
        Verdict::of(drop < 0.10 && dil < 2.0),
    ));
}

/// Figs. 9–10: past Dmin the one-assembly smooth joint locks; shear stress and dilation rise.
pub(super) fn smooth_joint(g: &Group, out: &mut Vec<Finding>) {
    for res in &g.results {
        let dmin = res.run.spec.specimen.dmin_mm;
        let h = &res.history;
        let before: Vec<f64> = h
            .iter()
            .filter(|r| r.shear_disp_mm >= 0.2 * dmin && r.shear_disp_mm <= 0.75 * dmin)
            .map(|r| r.shear_stress_mpa)
            .collect();
        let max_after = h
            .iter()
            .filter(|r| r.shear_disp_mm > dmin)
            .map(|r| r.shear_stress_mpa)
            .fold(f64::NAN, f64::max);
        let dn_before = h
            .iter()
            .filter(|r| r.shear_disp_mm <= 0.75 * dmin)
            .map(|r| r.normal_disp_mm)
            .fold(f64::NAN, f64::max);
        let dn_max = h.iter().map(|r| r.normal_disp_mm).fold(f64::NAN, f64::max);
        if before.is_empty() || !max_after.is_finite() {
            out.push(finding(
                &res.run.name,
                "past Dmin the particles lock: shear stress and dilation rise",
                "the run records too little before or after Dmin".into(),
                Verdict::NotJudged,
            ));
            continue;
        }
        let tau0 = before.iter().sum::<f64>() / before.len() as f64;
        out.push(finding(
            &res.run.name,
            "past Dmin the particles lock: shear stress and dilation rise (ours: τ +10%, dilation + Dmin/10)",
            format!(
                "Dmin {} mm: τ {:.3} MPa before, up to {:.3} after; normal displacement {:.3} mm before, up to {:.3}",
                num(dmin),
                tau0,
                max_after,
                dn_before,
                dn_max
            ),
            Verdict::of(max_after > 1.1 * tau0 && dn_max > dn_before + 0.1 * dmin),
        ));
    }
}

/// Fig. 6: bond removal gives a fake cohesion and a bilinear envelope, even for a planar
/// joint; two findings, as the paper makes them separately.
pub(super) fn bond_removal(g: &Group, out: &mut Vec<Finding>) {
    let (low, high, c) = match g.profile {
        "planar" => ("0.82σn + 0.28", "0.43σn + 0.89", 0.28),
        "sawtooth15" => ("0.96σn + 0.33", "0.58σn + 0.93", 0.33),
        _ => return,
    };
    let e = g.envelope;
    let cohesion = format!(
        "a fake cohesion of {c} MPa at low σn (τ = {low}) (ours: low-σn line's cohesion ≥ 0.1 MPa)"
    );
    let bilinear = format!(
        "a bilinear envelope: τ = {low} at low σn, {high} at high σn (ours: high slope below 0.8 × low slope)"
    );
    match (
        e.low_cohesion_mpa,
        e.low_slope,
        e.high_cohesion_mpa,
        e.high_slope,
    ) {
        (Some(c0), Some(s0), Some(c1), Some(s1)) => {
            out.push(finding(
                g.name,
                &cohesion,
                format!("τ = {s0:.2}σn {c0:+.2} at low σn"),
                Verdict::of(c0 >= 0.1),
            ));
            out.push(finding(
                g.name,
                &bilinear,
                format!(
                    "τ = {s0:.2}σn {c0:+.2} (low), {s1:.2}σn {c1:+.2} (high), crossing at {}",
                    e.bilinear_transition_mpa
                        .map_or("—".into(), |t| format!("{t:.2} MPa"))
                ),
                Verdict::of(s1 < 0.8 * s0),
            ));
        }
        _ => {
            let measured = match (e.line_cohesion_mpa, e.line_slope) {
                (Some(c0), Some(s0)) => {
                    format!("τ = {s0:.2}σn {c0:+.2} (too few σn for two lines)")
                }
                _ => "too few runs".into(),
            };
            out.push(finding(
                g.name,
                &cohesion,
                measured.clone(),
                Verdict::NotJudged,
            ));
            out.push(finding(g.name, &bilinear, measured, Verdict::NotJudged));
        }
    }
}
