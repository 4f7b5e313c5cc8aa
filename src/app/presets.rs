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
        outln!("# shearbox presets --show {name}\n{text}");
        return Ok(());
    }
    for name in presets::names() {
        let s = presets::preset(&name).expect("listed preset");
        outln!("{name}\t{}", s.description);
    }
    Ok(())
}
