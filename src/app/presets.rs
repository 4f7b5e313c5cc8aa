//! `shearbox presets`: one embedded scene per line, the name first.

use anyhow::Result;
use shearbox::scene::presets;

pub fn run() -> Result<()> {
    for name in presets::names() {
        let s = presets::preset(&name).expect("listed preset");
        outln!("{name}\t{}", s.description);
    }
    Ok(())
}
