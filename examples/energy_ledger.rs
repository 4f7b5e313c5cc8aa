//! Prints the energy ledger of a preset (default: `default`) at draft through consolidation and the
//! first millimetre of shear: each term and the relative balance error, so the error's
//! size at each phase can be explained.
use shearbox::labs::direct_shear::{DirectShear, Phase};
use shearbox::scene::{Quality, presets};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let name = std::env::args().nth(1).unwrap_or_else(|| "default".into());
    let mut scene = presets::preset(&name).ok_or(format!("no preset {name}"))?;
    scene.quality = Quality::Draft;
    scene.test.max_shear_mm = 1.0;
    scene.output.energy = true;
    let spec = scene.resolve(&name)?;
    let mut test = DirectShear::prepare(spec)?;
    println!(
        "phase step kinetic strain friction damping fracture boundary joint_formation initial rel_error"
    );
    loop {
        let phase = test.advance(2_000)?;
        let e = &test.sim.energy;
        println!(
            "{phase:?} {} {:.3e} {:.3e} {:.3e} {:.3e} {:.3e} {:.3e} {:.3e} {:.3e} {:.4}",
            test.sim.steps,
            e.kinetic,
            e.strain,
            e.friction,
            e.damping,
            e.fracture,
            e.boundary,
            e.joint_formation,
            e.initial,
            e.relative_error()
        );
        if phase == Phase::Finished {
            break;
        }
    }
    Ok(())
}
