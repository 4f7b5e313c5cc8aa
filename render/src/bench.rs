//! A synthetic whole-sample frame and a timing harness for it, public so that the main
//! binary's `shearbox bench` can report rendering cost next to the engine's step cost.
//!
//! The scene is shaped like the study's direct-shear sample (docs/model.md, "Direct shear
//! rig"): a dense random packing in 100 mm × 40 mm with a saw-tooth joint at mid-height, two
//! force chains per particle, a few thousand cracks near the joint and the shear-box walls.

use std::f64::consts::PI;
use std::time::Instant;

use serde::Serialize;

use crate::error::Result;
use crate::frame::{Crack, CrackKind, Disk, DiskFill, ForceChain, ModelFrame, Segment, ViewWindow};

/// Sample size of the synthetic scene, millimetres.
const SAMPLE_W_MM: f64 = 100.0;
const SAMPLE_H_MM: f64 = 40.0;

/// Timings of `bench_frame`, in milliseconds and bytes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchReport {
    pub particles: usize,
    pub force_chains: usize,
    pub cracks: usize,
    pub width: u32,
    pub height: u32,
    pub repetitions: usize,
    /// Rasterising the frame (layout, all layers, legend), median over the repetitions.
    pub render_median_ms: f64,
    pub render_min_ms: f64,
    pub render_max_ms: f64,
    /// Encoding the rendered image as PNG, once.
    pub png_encode_ms: f64,
    pub png_bytes: usize,
    /// The canvas itself (RGBA8), the dominant allocation of a render.
    pub canvas_bytes: usize,
    /// Growth of resident memory during the renders (peak RSS minus RSS before), from
    /// /proc/self/status; `None` where that is not available.
    pub peak_rss_growth_bytes: Option<u64>,
}

/// SplitMix64: tiny, seeded, and the same on every platform.
struct SplitMix(u64);

impl SplitMix {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    fn normal(&mut self) -> f64 {
        let u = self.unit().max(1e-300);
        (-2.0 * u.ln()).sqrt() * (2.0 * PI * self.unit()).cos()
    }
}

/// Height of the synthetic saw-tooth joint (15° teeth, 10 mm wavelength) at `x_mm`.
fn joint_y(x_mm: f64) -> f64 {
    let wavelength = 10.0;
    let amplitude = 0.5 * wavelength * (15f64).to_radians().tan() / 2.0 * 2.0;
    let phase = (x_mm / wavelength).rem_euclid(1.0);
    let tri = if phase < 0.5 { phase } else { 1.0 - phase };
    SAMPLE_H_MM / 2.0 + amplitude * (2.0 * tri - 0.5)
}

/// A whole-sample frame with about `particles` disks, two force chains each, cracks along
/// the joint (one per 50 particles, at least one) and walls. Same seed, same frame.
pub fn synthetic_frame(particles: usize, seed: u64) -> ModelFrame {
    let mut rng = SplitMix(seed);
    let n = particles.max(1);
    let cell = (SAMPLE_W_MM * SAMPLE_H_MM / n as f64).sqrt();
    let cols = ((SAMPLE_W_MM / cell).round() as usize).max(1);
    let rows = n.div_ceil(cols);
    let dy = SAMPLE_H_MM / rows as f64;
    let dx = SAMPLE_W_MM / cols as f64;
    let mut disks = Vec::with_capacity(n);
    for k in 0..n {
        let (row, col) = (k / cols, k % cols);
        let shift = if row % 2 == 1 { 0.5 } else { 0.0 };
        let x = (col as f64 + 0.25 + 0.5 * shift + 0.5 * rng.unit()) * dx;
        let y = (row as f64 + 0.3 + 0.4 * rng.unit()) * dy;
        let radius_mm = 0.5 * dx.min(dy) * (0.8 + 0.2 * rng.unit());
        let group = u32::from(y > joint_y(x));
        disks.push(Disk {
            centre: [x, y],
            radius_mm,
            fill: DiskFill::Group(group),
        });
    }
    let mut forces = Vec::with_capacity(2 * n);
    for k in 0..n {
        let (row, col) = (k / cols, k % cols);
        let right = (col + 1 < cols && k + 1 < n).then_some(k + 1);
        let up = (row + 1 < rows && k + cols < n).then_some(k + cols);
        for other in [right, up].into_iter().flatten() {
            let magnitude = (0.5 * rng.normal()).exp();
            let force_n = if rng.unit() < 0.08 {
                -0.4 * magnitude
            } else {
                magnitude
            };
            forces.push(ForceChain {
                a: disks[k].centre,
                b: disks[other].centre,
                force_n,
            });
        }
    }
    let n_cracks = (n / 50).max(1);
    let mut cracks = Vec::with_capacity(n_cracks);
    for _ in 0..n_cracks {
        let x = SAMPLE_W_MM * rng.unit();
        let y = joint_y(x) + 2.0 * rng.normal() * cell;
        let kind = if rng.unit() < 0.65 {
            CrackKind::Tensile
        } else {
            CrackKind::Shear
        };
        let normal_angle = PI * rng.unit();
        cracks.push(Crack::across_contact(
            kind,
            [x, y],
            [normal_angle.cos(), normal_angle.sin()],
            1.6 * cell,
        ));
    }
    let mut smooth_joints = Vec::new();
    let steps = cols.max(2);
    for i in 0..steps {
        let (x0, x1) = (
            SAMPLE_W_MM * i as f64 / steps as f64,
            SAMPLE_W_MM * (i + 1) as f64 / steps as f64,
        );
        let xm = 0.5 * (x0 + x1);
        let (ym, slope) = (joint_y(xm), (joint_y(x1) - joint_y(x0)) / (x1 - x0));
        let h = 0.35 * (x1 - x0);
        smooth_joints.push(Segment {
            a: [xm - h, ym - h * slope],
            b: [xm + h, ym + h * slope],
        });
    }
    let (w, h, gap) = (SAMPLE_W_MM, SAMPLE_H_MM, 0.5);
    let walls = [
        ([0.0, 0.0], [w, 0.0]),
        ([0.0, 0.0], [0.0, h / 2.0 - gap]),
        ([w, 0.0], [w, h / 2.0 - gap]),
        ([0.0, h / 2.0 + gap], [0.0, h]),
        ([w, h / 2.0 + gap], [w, h]),
        ([0.0, h], [w, h]),
    ]
    .into_iter()
    .map(|(a, b)| Segment { a, b })
    .collect();
    ModelFrame {
        title: Some(format!("Synthetic sample, {n} particles")),
        view: Some(ViewWindow::new(
            -1.0,
            -1.0,
            SAMPLE_W_MM + 1.0,
            SAMPLE_H_MM + 1.0,
        )),
        disks,
        group_names: vec!["lower block".into(), "upper block".into()],
        forces,
        cracks,
        smooth_joints,
        walls,
        ..Default::default()
    }
}

/// Reads a "VmRSS:"-style line of /proc/self/status, in bytes.
fn proc_status_bytes(key: &str) -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with(key))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

fn median(sorted: &[f64]) -> f64 {
    let n = sorted.len();
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

/// Renders `synthetic_frame(particles)` at `width` × `height` `repetitions` times (after one
/// warm-up) on the calling thread and reports the timings.
pub fn bench_frame(
    particles: usize,
    width: u32,
    height: u32,
    repetitions: usize,
) -> Result<BenchReport> {
    let frame = synthetic_frame(particles, 2013);
    let repetitions = repetitions.max(1);
    let warm = frame.render(width, height)?;
    drop(warm);
    // Reset the peak-RSS counter (Linux ≥ 4.0) so the peak below belongs to the renders.
    let _ = std::fs::write("/proc/self/clear_refs", "5");
    let rss_before = proc_status_bytes("VmRSS:");
    let mut times = Vec::with_capacity(repetitions);
    let mut last = None;
    for _ in 0..repetitions {
        drop(last.take()); // free the previous image first, as a caller looping over frames would
        let t0 = Instant::now();
        let image = frame.render(width, height)?;
        times.push(t0.elapsed().as_secs_f64() * 1e3);
        last = Some(image);
    }
    let peak = proc_status_bytes("VmHWM:");
    let image = match last {
        Some(i) => i,
        None => frame.render(width, height)?,
    };
    let t0 = Instant::now();
    let png = image.to_png()?;
    let png_encode_ms = t0.elapsed().as_secs_f64() * 1e3;
    times.sort_by(f64::total_cmp);
    Ok(BenchReport {
        particles: frame.disks.len(),
        force_chains: frame.forces.len(),
        cracks: frame.cracks.len(),
        width,
        height,
        repetitions,
        render_median_ms: median(&times),
        render_min_ms: times[0],
        render_max_ms: times[times.len() - 1],
        png_encode_ms,
        png_bytes: png.len(),
        canvas_bytes: 4 * width as usize * height as usize,
        peak_rss_growth_bytes: match (peak, rss_before) {
            (Some(p), Some(b)) => Some(p.saturating_sub(b)),
            _ => None,
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn synthetic_frame_has_the_requested_size_and_is_reproducible() {
        let a = synthetic_frame(2000, 7);
        assert_eq!(a.disks.len(), 2000);
        assert!(
            a.forces.len() > 3800 && a.forces.len() <= 4000,
            "{}",
            a.forces.len()
        );
        assert_eq!(a.cracks.len(), 40);
        assert_eq!(a, synthetic_frame(2000, 7));
        assert!(
            a.disks
                .iter()
                .all(|d| d.centre[0] > 0.0 && d.centre[0] < 100.0)
        );
    }
}
