//! Every number and path a command takes, checked before any work, in the flag's own unit,
//! and named once: "--ucs-mpa -1: must lie in (0, 1000] MPa". The ranges are the
//! library's (`labs::limits`), so a flag and the spec it fills agree.

use std::path::Path;

use anyhow::{Result, bail};
use shearbox::labs::limits::{self, Range, show};

use super::cli::{BenchArgs, CalibrateArgs, CalibrateJointArgs, LabArgs};

pub fn num(flag: &str, v: f64, range: Range) -> Result<()> {
    if let Err(why) = range.check(v) {
        bail!("{flag} {}: {why}", show(v));
    }
    Ok(())
}

pub fn opt(flag: &str, v: Option<f64>, range: Range) -> Result<()> {
    v.map_or(Ok(()), |v| num(flag, v, range))
}

pub fn count(flag: &str, v: u64, lo: u64, hi: u64) -> Result<()> {
    if !(lo..=hi).contains(&v) {
        bail!("{flag} {v}: must lie in [{lo}, {hi}]");
    }
    Ok(())
}

/// `--threads`: absent means all cores; 0 is not a count of threads.
pub fn threads(v: Option<usize>) -> Result<()> {
    v.map_or(Ok(()), |t| count("--threads", t as u64, 1, 1024))
}

/// A folder the command will write into: created if missing, and proved writable by
/// writing and removing a probe, so a test of an hour does not fail at its last line.
pub fn out_dir(flag: &str, dir: &Path) -> Result<()> {
    if dir.exists() && !dir.is_dir() {
        bail!(
            "{flag} {}: is a file, not a folder; give a folder for the results",
            dir.display()
        );
    }
    if let Err(e) = std::fs::create_dir_all(dir) {
        bail!("{flag} {}: cannot create the folder: {e}", dir.display());
    }
    let probe = dir.join(format!(".shearbox-write-probe-{}", std::process::id()));
    if let Err(e) = std::fs::write(&probe, b"") {
        bail!("{flag} {}: cannot write in the folder: {e}", dir.display());
    }
    let _ = std::fs::remove_file(probe);
    Ok(())
}

/// A file the command will write at its end: its folder must exist (or be creatable) and
/// take a file, and the path must not be a folder.
pub fn out_file(flag: &str, file: &Path) -> Result<()> {
    if file.is_dir() {
        bail!(
            "{flag} {}: is a folder; give a file name, e.g. {}",
            file.display(),
            file.join("material.toml").display()
        );
    }
    let parent = match file.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    out_dir(flag, parent).map_err(|e| {
        anyhow::anyhow!(
            "{flag} {}: its folder {} cannot take the file ({e})",
            file.display(),
            parent.display()
        )
    })
}

/// Dmin and Dmax of a generated sample: the lab schema's own check
/// (`labs::fields::check_particle_sizes`: each in range, a band the packing can fill),
/// its message naming the flag.
fn particle_sizes(dmin: Option<f64>, dmax: Option<f64>, defaults: (f64, f64)) -> Result<()> {
    let (a, b) = (dmin.unwrap_or(defaults.0), dmax.unwrap_or(defaults.1));
    match shearbox::labs::fields::check_particle_sizes(a, b) {
        Ok(()) => Ok(()),
        Err(shearbox::labs::LabError::Invalid { field, value, why }) => {
            let flag = if field == "dmin_mm" {
                "--dmin-mm"
            } else {
                "--dmax-mm"
            };
            bail!("{flag} {value}: {why}")
        }
        Err(e) => Err(e.into()),
    }
}

impl LabArgs {
    pub fn validate(&self) -> Result<()> {
        opt("--width-mm", self.width_mm, limits::SAMPLE_SIDE_MM)?;
        opt("--height-mm", self.height_mm, limits::SAMPLE_SIDE_MM)?;
        particle_sizes(self.dmin_mm, self.dmax_mm, (0.28, 0.42))?;
        num(
            "--confining-mpa",
            self.confining_mpa,
            limits::CONFINING_STRESS_MPA,
        )?;
        out_dir("--out", &self.out)
    }
}

fn rock_targets(ucs: f64, e: f64) -> Result<()> {
    num("--ucs-mpa", ucs, limits::UCS_MPA)?;
    num("--e-gpa", e, limits::YOUNGS_MODULUS_GPA)
}

impl CalibrateArgs {
    pub fn validate(&self) -> Result<()> {
        rock_targets(self.ucs_mpa, self.e_gpa)?;
        num("--poisson", self.poisson, limits::POISSON_RATIO)?;
        count("--seeds", self.seeds, 1, 1000)?;
        count("--max-iterations", self.max_iterations as u64, 1, 100)?;
        count("--check-seeds", self.check_seeds, 1, 1000)?;
        if self
            .check_first_seed
            .checked_add(self.check_seeds)
            .is_none()
        {
            bail!(
                "--check-first-seed {}: the {} check seeds from it pass the largest seed ({}); must be at most {}",
                self.check_first_seed,
                self.check_seeds,
                u64::MAX,
                u64::MAX - self.check_seeds
            );
        }
        for (flag, v) in [
            ("--width-mm", self.width_mm),
            ("--height-mm", self.height_mm),
            ("--check-width-mm", self.check_width_mm),
            ("--check-height-mm", self.check_height_mm),
        ] {
            num(flag, v, limits::SAMPLE_SIDE_MM)?;
        }
        out_file("--out", &self.out)
    }
}

impl CalibrateJointArgs {
    pub fn validate(&self) -> Result<()> {
        num(
            "--normal-stiffness",
            self.normal_stiffness,
            limits::SJ_STIFFNESS_MPA_PER_MM,
        )?;
        num(
            "--shear-stiffness",
            self.shear_stiffness,
            limits::SJ_STIFFNESS_MPA_PER_MM,
        )?;
        num(
            "--friction-angle",
            self.friction_angle,
            limits::FRICTION_ANGLE_DEG,
        )?;
        // The friction angle is a cohesionless envelope through the origin: one stress
        // defines it, more fit it.
        if self.normal_stresses.is_empty() {
            bail!("--normal-stresses: give at least one, e.g. 1,2,3,5");
        }
        for &s in &self.normal_stresses {
            num("--normal-stresses", s, limits::NORMAL_STRESS_MPA)?;
        }
        num(
            "--normal-velocity",
            self.normal_velocity,
            limits::PLATEN_VELOCITY_M_S,
        )?;
        num("--max-shear-mm", self.max_shear_mm, limits::MAX_SHEAR_MM)?;
        num(
            "--checkpoint-every-mm",
            self.checkpoint_every_mm,
            limits::CHECKPOINT_EVERY_MM,
        )?;
        if let Some(w) = &self.work {
            out_dir("--work", w)?;
        }
        rock_targets(self.ucs_mpa, self.e_gpa)?;
        count("--max-iterations", self.max_iterations as u64, 1, 100)?;
        opt(
            "--start-normal-stiffness",
            self.start_normal_stiffness,
            limits::SJ_STIFFNESS_MPA_PER_MM,
        )?;
        opt(
            "--start-shear-stiffness",
            self.start_shear_stiffness,
            limits::SJ_STIFFNESS_MPA_PER_MM,
        )?;
        // μj = 0 would make the calibration's tan φ scaling stall at zero.
        opt(
            "--start-friction",
            self.start_friction,
            Range::above(0.0, limits::FRICTION.hi, ""),
        )?;
        out_file("--out", &self.out)
    }
}

/// The packings `bench` builds: a few hundred disks are too few to time, five million is
/// the engine's limit.
pub const BENCH_SIZES: (u64, u64) = (100, 5_000_000);

impl BenchArgs {
    pub fn validate(&self) -> Result<()> {
        if self.sizes.is_empty() {
            bail!("--sizes: give at least one particle count, e.g. 10000,40000");
        }
        for &n in &self.sizes {
            count("--sizes", n as u64, BENCH_SIZES.0, BENCH_SIZES.1)?;
        }
        if self.thread_counts.is_empty() {
            bail!("--thread-counts: give at least one thread count, e.g. 1,2");
        }
        for &t in &self.thread_counts {
            count("--thread-counts", t as u64, 1, 1024)?;
        }
        count("--work", self.work, 1, 1_000_000_000_000)?;
        count("--rounds", self.rounds as u64, 1, 100)?;
        if !(self.rolling_friction.is_finite() && (0.0..=1.0).contains(&self.rolling_friction)) {
            bail!(
                "--rolling-friction {}: must lie in [0, 1]",
                show(self.rolling_friction)
            );
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_is_not_an_output_folder_and_a_folder_is_not_an_output_file() {
        let d = std::env::temp_dir().join(format!("shearbox-flags-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let f = d.join("afile");
        std::fs::write(&f, b"x").unwrap();
        let e = out_dir("--out", &f).unwrap_err().to_string();
        assert!(e.contains("--out") && e.contains("is a file"), "{e}");
        let e = out_file("--out", &d).unwrap_err().to_string();
        assert!(e.contains("is a folder"), "{e}");
        out_dir("--out", &d.join("new")).unwrap();
        out_file("--out", &d.join("new").join("m.toml")).unwrap();
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn numbers_are_named_with_the_flag_and_shown_short() {
        let e = num("--ucs-mpa", 1e308, limits::UCS_MPA)
            .unwrap_err()
            .to_string();
        assert_eq!(e, "--ucs-mpa 1e308: must lie in (0, 1000] MPa");
        assert!(num("--e-gpa", f64::NAN, limits::YOUNGS_MODULUS_GPA).is_err());
        assert!(count("--seeds", 0, 1, 1000).is_err());
        assert!(threads(Some(0)).is_err() && threads(None).is_ok());
        let e = particle_sizes(Some(1e308), None, (0.28, 0.42))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("--dmin-mm 1e308"), "{e}");
    }
}
