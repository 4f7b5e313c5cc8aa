//! Nothing lost on quit: a direct shear test still under way when the workbench quits is
//! saved as batch saves it on Ctrl-C (a checkpoint and the results so far), and its folder,
//! opened again from the home screen, continues from that checkpoint.

use std::path::Path;

use shearbox::labs::direct_shear::DirectShear;
use shearbox::scene::Scene;

/// The interrupted run in `dir`, if it is one: a checkpoint that belongs to the folder's
/// scene and is newer than its results (`run_folder::read_checkpoint` refuses anything
/// else, and then the folder opens as a past run).
pub fn interrupted(dir: &Path) -> Option<(DirectShear, Scene)> {
    if !dir.join(shearbox::run_folder::CHECKPOINT).exists() {
        return None;
    }
    let (test, _) = shearbox::run_folder::read_checkpoint(dir).ok()?;
    let path = dir.join(shearbox::run_folder::SCENE);
    let text = std::fs::read_to_string(&path).ok()?;
    let scene = Scene::parse(&text, &path.display().to_string()).ok()?;
    Some((test, scene))
}
