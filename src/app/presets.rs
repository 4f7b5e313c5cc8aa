//! `shearbox presets`: one embedded scene per line, the name first; `--show NAME` one of
//! them (or a scene file) as the complete TOML scene it is, every default filled in, to
//! copy and edit.

use anyhow::{Context, Result};
use shearbox::scene::{Scene, presets};

use super::cli::PresetsArgs;

pub fn run(args: PresetsArgs) -> Result<()> {
    if let Some(name) = &args.show {
        let scene = Scene::load(name)?;
        // Checked as a run would check it, so what is printed is a scene that runs.
        scene.resolve(name)?;
        let text = toml::to_string(&scene).context("the scene as TOML")?;
        let dmin = scene.joint_dmin_mm();
        let c = shearbox::scene::joint_defaults::nearest(dmin);
        let (kn, ks, mu) = scene.joint.smooth_joint_values(dmin);
        outln!(
            "# shearbox presets --show {name}\n# joint.sj_* left out take the smooth-joint calibration nearest the joint's particle size (Dmin {dmin} mm: the one at {} mm, {}): k̄n {kn} MPa/mm, k̄s {ks} MPa/mm, μj {mu}\n{text}",
            c.dmin_mm,
            c.source
        );
        return Ok(());
    }
    for name in presets::names() {
        let s = presets::preset(&name).expect("listed preset");
        outln!("{name}\t{}", s.description);
    }
    Ok(())
}
