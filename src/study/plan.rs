//! The plan of a study: one run per profile × method × normal stress × seed, in the order
//! the file lists them, each with a stable folder name under `DIR/runs/` (the folder is
//! how a resumed study recognises a run it already has) and a fully resolved scene.

use std::path::{Path, PathBuf};

use super::StudyError;
use super::spec::StudySpec;
use crate::labs::direct_shear::ShearSpec;
use crate::scene::{OutputSection, Quality, Scene, presets};

#[derive(Clone, Debug, PartialEq)]
pub struct PlannedRun {
    /// Folder name under `DIR/runs/`, e.g. `sawtooth15-genesis-sn0.5-seed1`.
    pub name: String,
    pub profile: String,
    pub method: String,
    pub normal_stress_mpa: f64,
    pub seed: u64,
    /// The study variant this run belongs to ("" in a study without variants).
    pub variant: String,
    pub scene: Scene,
    /// The lab spec the scene resolves to (checked when the plan was made).
    pub spec: ShearSpec,
}

#[derive(Clone, Debug)]
pub struct Plan {
    pub spec: StudySpec,
    /// The study file's name, for messages.
    pub file: String,
    pub runs: Vec<PlannedRun>,
}

/// `<profile>-<method>-sn<σn>-seed<seed>`; σn as Rust prints it (shortest round trip:
/// 0.5, 1, 2.25), so the name is the same on every machine and every version.
pub fn run_name(profile: &str, method: &str, normal_stress_mpa: f64, seed: u64) -> String {
    format!("{profile}-{method}-sn{normal_stress_mpa}-seed{seed}")
}

/// The (profile, method) group a run's envelope belongs to, e.g. `sawtooth15-genesis`.
pub fn group_name(profile: &str, method: &str) -> String {
    format!("{profile}-{method}")
}

impl Plan {
    /// Validates the study and builds and resolves every run's scene, so a bad override
    /// is reported before anything runs.
    pub fn new(spec: StudySpec, file: &str) -> Result<Plan, StudyError> {
        spec.validate(file)?;
        let mut runs = Vec::with_capacity(spec.run_count());
        // A study without variants is one unnamed variant whose runs keep their old names.
        let none = [None];
        let variants: Vec<Option<&super::variants::Variant>> = if spec.variants.is_empty() {
            none.to_vec()
        } else {
            spec.variants.iter().map(Some).collect()
        };
        for variant in variants {
            for profile in &spec.profiles {
                for method in &spec.methods {
                    for &sn in &spec.normal_stresses_mpa {
                        if variant.is_some_and(|v| !v.runs_case(profile, sn)) {
                            continue;
                        }
                        let seeds = variant.map_or(&spec.seeds[..], |v| v.seeds(&spec.seeds));
                        for &seed in seeds {
                            // A preset variant's run is the scene as `shearbox run SCENE
                            // --quality Q` gives it, none of the study's settings: its
                            // error and cost are what a user of the preset gets.
                            let mut scene = match variant.and_then(|v| v.preset) {
                                Some(q) => swept_scene(&spec, profile, method, sn, seed, q),
                                None => scene_for(&spec, profile, method, sn, seed),
                            };
                            let mut name = run_name(profile, method, sn, seed);
                            // A variant's value out of range names the variant.
                            let mut source = file.to_string();
                            if let Some(v) = variant {
                                source = format!("{file}: variants.{}", v.name);
                                v.apply(&mut scene, file)?;
                                name = format!("{name}-{}", v.name);
                                scene.name = name.clone();
                                scene.description =
                                    format!("{}, variant {}", scene.description, v.name);
                            }
                            let lab = scene.resolve(&source)?;
                            runs.push(PlannedRun {
                                name,
                                profile: profile.clone(),
                                method: method.clone(),
                                normal_stress_mpa: sn,
                                seed,
                                variant: variant.map(|v| v.name.clone()).unwrap_or_default(),
                                scene,
                                spec: lab,
                            });
                        }
                    }
                }
            }
        }
        Ok(Plan {
            spec,
            file: file.to_string(),
            runs,
        })
    }

    pub fn run_dir(&self, out: &Path, run: &PlannedRun) -> PathBuf {
        out.join("runs").join(&run.name)
    }

    /// The (profile, method) groups in plan order.
    pub fn groups(&self) -> Vec<(String, String)> {
        let mut g: Vec<(String, String)> = Vec::new();
        for r in &self.runs {
            if !g.iter().any(|(p, m)| *p == r.profile && *m == r.method) {
                g.push((r.profile.clone(), r.method.clone()));
            }
        }
        g
    }
}

/// The embedded `<profile>-<method>` scene at `quality` with the study's sweep (σn, seed,
/// shear) and outputs, none of its settings.
fn swept_scene(
    spec: &StudySpec,
    profile: &str,
    method: &str,
    sn: f64,
    seed: u64,
    quality: Quality,
) -> Scene {
    let mut s = presets::preset(&group_name(profile, method))
        .expect("profiles and methods are checked against the preset lists");
    s.name = run_name(profile, method, sn, seed);
    s.description = format!(
        "study {}: {profile}, {method}, CNL σn = {sn} MPa, seed {seed}",
        spec.name
    );
    s.seed = seed;
    s.quality = quality;
    s.test.normal_stress_mpa = sn;
    s.test.max_shear_mm = spec.max_shear_mm;
    s.output = OutputSection {
        checkpoint_every_mm: spec.checkpoint_every_mm,
        ..OutputSection::default()
    };
    s
}

/// The embedded `<profile>-<method>` scene with the study's settings and overrides.
fn scene_for(spec: &StudySpec, profile: &str, method: &str, sn: f64, seed: u64) -> Scene {
    let mut s = swept_scene(spec, profile, method, sn, seed, spec.quality());
    // `set` for plain fields; an optional field keeps the scene's value unless overridden.
    let (sp, o) = (&mut s.specimen, &spec.specimen);
    set(&mut sp.length_mm, o.length_mm);
    set(&mut sp.height_mm, o.height_mm);
    sp.dmin_mm = o.dmin_mm.or(sp.dmin_mm);
    sp.dmax_mm = o.dmax_mm.or(sp.dmax_mm);
    set(&mut sp.porosity, o.porosity);
    set(&mut sp.material, o.material.clone());
    set(&mut sp.isotropic_stress_mpa, o.isotropic_stress_mpa);
    let (t, o) = (&mut s.test, &spec.test);
    set(&mut t.loading, o.loading);
    set(&mut t.cns_stiffness_mpa_per_mm, o.cns_stiffness_mpa_per_mm);
    t.shear_velocity_m_s = o.shear_velocity_m_s.or(t.shear_velocity_m_s);
    t.record_every_mm = o.record_every_mm.or(t.record_every_mm);
    set(&mut t.box_gap_mm, o.box_gap_mm);
    set(&mut t.damping, o.damping);
    set(&mut t.consolidation_max_steps, o.consolidation_max_steps);
    t.timestep_s = o.timestep_s.or(t.timestep_s);
    set(&mut t.timestep_safety, o.timestep_safety);
    set(&mut t.reduce_timestep, o.reduce_timestep);
    let (j, o) = (&mut s.joint, &spec.joint);
    j.band_width_mm = o.band_width_mm.or(j.band_width_mm);
    set(&mut j.joint_friction, o.joint_friction);
    j.sj_normal_stiffness_mpa_per_mm = o
        .sj_normal_stiffness_mpa_per_mm
        .or(j.sj_normal_stiffness_mpa_per_mm);
    j.sj_shear_stiffness_mpa_per_mm = o
        .sj_shear_stiffness_mpa_per_mm
        .or(j.sj_shear_stiffness_mpa_per_mm);
    j.sj_friction = o.sj_friction.or(j.sj_friction);
    set(&mut j.sj_spin, o.sj_spin);
    s
}

fn set<T>(field: &mut T, value: Option<T>) {
    if let Some(v) = value {
        *field = v;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_stable_and_plain() {
        assert_eq!(
            run_name("sawtooth15", "genesis", 0.5, 1),
            "sawtooth15-genesis-sn0.5-seed1"
        );
        assert_eq!(
            run_name("jrc0-2", "genesis", 3.0, 7),
            "jrc0-2-genesis-sn3-seed7"
        );
        assert_eq!(
            run_name("planar", "bond-removal", 2.25, 1),
            "planar-bond-removal-sn2.25-seed1"
        );
    }
}
