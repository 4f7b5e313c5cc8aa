//! The embedded presets written out as scene files in `assets/scenes/`, so a user can copy
//! one and edit it. The files are generated from the presets and checked against them:
//! `SHEARBOX_REGEN_SCENES=1 cargo test --release --test library scene_files` rewrites them.

use shearbox::scene::{Scene, presets};

fn text(name: &str) -> String {
    let s = presets::preset(name).unwrap();
    format!(
        "# Shearbox scene `{name}`: {}\n# Generated from the embedded preset (`shearbox run {name}` runs the same scene).\n{}",
        s.description,
        toml::to_string(&s).unwrap()
    )
}

#[test]
fn scene_files_equal_the_presets() {
    let dir = std::path::Path::new("assets/scenes");
    let regen = std::env::var("SHEARBOX_REGEN_SCENES").is_ok();
    for name in presets::names() {
        let path = dir.join(format!("{name}.toml"));
        let want = text(&name);
        if regen {
            std::fs::create_dir_all(dir).unwrap();
            std::fs::write(&path, &want).unwrap();
        }
        let got = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e} (regenerate with SHEARBOX_REGEN_SCENES=1)",
                path.display()
            )
        });
        assert_eq!(
            got,
            want,
            "{} is stale: regenerate with SHEARBOX_REGEN_SCENES=1",
            path.display()
        );
        let parsed = Scene::parse(&got, &path.display().to_string()).unwrap();
        assert_eq!(parsed, presets::preset(&name).unwrap());
    }
}
