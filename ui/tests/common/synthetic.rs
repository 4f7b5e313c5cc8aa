//! A fake direct shear test: a plausible τ–u curve with a peak and softening, dilation
//! after an initial contraction, cracks that start before the peak and multiply after it,
//! and a particle picture whose upper block slides with the shear displacement. It is
//! deterministic so that screens drawn from it can be compared with snapshots.

use shearbox_ui::{
    EnergyBalance, HistoryPoint, ParticleClass, ParticlePicture, ParticlePoint, Readout, RunStatus,
    Telemetry,
};

pub const MAX_SHEAR_DISP_MM: f64 = 4.0;
pub const PEAK_MPA: f64 = 2.4;
pub const PEAK_AT_MM: f64 = 0.8;
const RESIDUAL_MPA: f64 = 1.6;
const NORMAL_STRESS_MPA: f64 = 1.0;
const SHEAR_VELOCITY_M_S: f64 = 0.1;
const STEPS_PER_MM: f64 = 2500.0;

/// The recorded state at shear displacement `x` mm.
pub fn history_point(x: f64) -> HistoryPoint {
    let tau = if x < PEAK_AT_MM {
        let r = 1.0 - x / PEAK_AT_MM;
        PEAK_MPA * (1.0 - r * r)
    } else {
        RESIDUAL_MPA + (PEAK_MPA - RESIDUAL_MPA) * (-(x - PEAK_AT_MM) / 0.6).exp()
    };
    let normal = if x < 0.3 {
        -0.01 * x
    } else {
        -0.003 + 0.12 * (1.0 - (-(x - 0.3)).exp())
    };
    HistoryPoint {
        x,
        y1: tau,
        y2: normal,
        level: NORMAL_STRESS_MPA,
    }
}

/// Cumulative (tensile, shear) crack counts: a few before the peak, many after it.
pub fn cracks(x: f64) -> (u64, u64) {
    let damage = if x < 0.5 * PEAK_AT_MM {
        0.0
    } else {
        (x - 0.5 * PEAK_AT_MM) / (MAX_SHEAR_DISP_MM - 0.5 * PEAK_AT_MM)
    };
    let tensile = (60.0 * damage.sqrt()) as u64;
    (tensile, tensile / 3)
}

/// Particles near the joint (±8 mm of a planar joint at y = 0, 100 mm long) on a
/// staggered 2 mm grid; cracks sit along the joint at scattered positions.
pub fn picture(x: f64) -> ParticlePicture {
    let mut points = Vec::new();
    let spacing = 2.0;
    for row in -4..4 {
        let y = (row as f64 + 0.5) * spacing;
        let upper = y > 0.0;
        let offset = if row % 2 == 0 { 0.0 } else { spacing / 2.0 };
        let shift = if upper { x } else { 0.0 };
        for col in 0..50 {
            let px = col as f64 * spacing + offset + shift;
            if px <= 100.0 {
                points.push(ParticlePoint {
                    x_mm: px,
                    y_mm: y,
                    class: if upper {
                        ParticleClass::UpperBlock
                    } else {
                        ParticleClass::LowerBlock
                    },
                });
            }
        }
    }
    let (tensile, shear) = cracks(x);
    for k in 0..(tensile + shear) {
        let class = if k < tensile {
            ParticleClass::TensileCrack
        } else {
            ParticleClass::ShearCrack
        };
        points.push(ParticlePoint {
            x_mm: (k as f64 * 37.0) % 100.0,
            y_mm: ((k % 5) as f64 - 2.0) * 0.4,
            class,
        });
    }
    ParticlePicture {
        x_range_mm: [0.0, 100.0],
        y_range_mm: [-8.0, 8.0],
        points,
    }
}

/// Message `m` of a run recorded as `total` points sent `per_message` at a time; every
/// fifth message carries a picture. The last message of the run says `Finished`.
pub fn message(m: usize, total: usize, per_message: usize) -> Telemetry {
    let start = m * per_message;
    let end = ((m + 1) * per_message).min(total);
    let x_of = |i: usize| MAX_SHEAR_DISP_MM * i as f64 / (total - 1) as f64;
    let history: Vec<HistoryPoint> = (start..end).map(|i| history_point(x_of(i))).collect();
    let x = x_of(end.saturating_sub(1));
    let (tensile, shear) = cracks(x);
    let progress = x / MAX_SHEAR_DISP_MM;
    let work = 0.05 * x * PEAK_MPA;
    Telemetry {
        history_start: start,
        history,
        tensile_cracks: tensile,
        shear_cracks: shear,
        steps_per_second: 12_500.0,
        sim_time_s: x * 1e-3 / SHEAR_VELOCITY_M_S,
        step: (x * STEPS_PER_MM) as u64,
        progress,
        eta_s: Some((1.0 - progress) * 90.0),
        energy: Some(EnergyBalance {
            kinetic_j: 1.0e-4 * work,
            strain_j: 0.3 * work,
            friction_j: 0.6 * work,
            damping_j: 0.096 * work,
            boundary_work_j: work,
            fracture_j: 1.0e-3 * work,
            joint_formation_j: 0.0,
            relative_error: 0.004,
        }),
        particles: m.is_multiple_of(5).then(|| picture(x)),
        status: if end == total {
            RunStatus::Finished
        } else {
            RunStatus::Running
        },
        ..Default::default()
    }
}

pub const UCS_MPA: f64 = 27.4;
pub const STRAIN_AT_PEAK_PCT: f64 = 0.7;
pub const MAX_STRAIN_PCT: f64 = 1.0;

/// A fake uniaxial compression test: axial stress (MPa) against axial strain (%), linear,
/// then bending over to the peak and dropping after it.
pub fn stress_strain(strain_pct: f64) -> HistoryPoint {
    let r = strain_pct / STRAIN_AT_PEAK_PCT;
    let stress = if r <= 1.0 {
        UCS_MPA * r * (2.0 - r)
    } else {
        UCS_MPA * (1.0 - 1.5 * (r - 1.0) * (r - 1.0)).max(0.3)
    };
    HistoryPoint {
        x: strain_pct,
        y1: stress,
        y2: 0.0,
        level: 0.0,
    }
}

/// A 10 × 20 mm specimen of staggered dots, cracks appearing along a diagonal band.
pub fn specimen_picture(cracks: u64) -> ParticlePicture {
    let mut points = Vec::new();
    for row in 0..40 {
        for col in 0..20 {
            points.push(ParticlePoint {
                x_mm: col as f64 * 0.5 + if row % 2 == 0 { 0.0 } else { 0.25 },
                y_mm: row as f64 * 0.5,
                class: ParticleClass::LowerBlock,
            });
        }
    }
    for k in 0..cracks {
        let t = (k as f64 * 0.37) % 1.0;
        points.push(ParticlePoint {
            x_mm: 1.0 + 8.0 * t,
            y_mm: 2.0 + 16.0 * t,
            class: if k % 4 == 3 {
                ParticleClass::ShearCrack
            } else {
                ParticleClass::TensileCrack
            },
        });
    }
    ParticlePicture {
        x_range_mm: [0.0, 10.0],
        y_range_mm: [0.0, 20.0],
        points,
    }
}

/// Message `m` of a compression test of `total` points; the last one is `Finished` and
/// carries the result.
pub fn compression_message(m: usize, total: usize, per_message: usize) -> Telemetry {
    let start = m * per_message;
    let end = ((m + 1) * per_message).min(total);
    let strain_of = |i: usize| MAX_STRAIN_PCT * i as f64 / (total - 1) as f64;
    let history: Vec<HistoryPoint> = (start..end).map(|i| stress_strain(strain_of(i))).collect();
    let strain = strain_of(end.saturating_sub(1));
    let cracks = (200.0 * (strain / MAX_STRAIN_PCT).powi(3)) as u64;
    let finished = end == total;
    Telemetry {
        history_start: start,
        history,
        tensile_cracks: cracks - cracks / 4,
        shear_cracks: cracks / 4,
        steps_per_second: 8000.0,
        sim_time_s: strain * 1e-2 * 0.04 / 0.1,
        step: (strain * 20_000.0) as u64,
        progress: strain / MAX_STRAIN_PCT,
        eta_s: Some((1.0 - strain / MAX_STRAIN_PCT) * 40.0),
        particles: m.is_multiple_of(5).then(|| specimen_picture(cracks)),
        status: if finished {
            RunStatus::Finished
        } else {
            RunStatus::Running
        },
        result: finished.then(|| {
            vec![
                Readout::new("UCS", format!("{UCS_MPA:.2} MPa")),
                Readout::new("E", "4.20 GPa"),
                Readout::new("ν", "0.200"),
            ]
        }),
        ..Default::default()
    }
}
