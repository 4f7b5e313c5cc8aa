//! Where the load crosses the joint as a direct shear test goes on: the share of the normal
//! and shear force carried by smooth-joint contacts, ordinary contacts and bonds between
//! the blocks, with the particles that have lost every bond. The measurement behind
//! docs/studies/fig9.md (the study's Fig. 9: interlocking past Dmin in method 2).
//!
//! `cargo run --release --example joint_load_share -- PRESET QUALITY SEED MAX_SHEAR_MM EVERY_MM [DIR [SJ_KN [LxH [MATERIAL [nospin]]]]]`
//! (defaults: planar-smooth-joint draft 3 1.6 0.05); SJ_KN overrides the smooth joint's
//! normal stiffness (MPa/mm; the study's is 200; `-` keeps the scene's), LxH the
//! specimen's length and height in mm (e.g. `50x20`, a quarter of the study's disks),
//! MATERIAL the rock (an embedded name or a material file; `-` keeps the scene's), `nospin`
//! stops every disk's rotation from the start of the shear (no rolling at all). With DIR, a checkpoint is kept there
//! at every line and the same command continues from it (a standard-size run outlasts a
//! session); the lines are appended to DIR/joint_load.txt, and a last `# finished` line
//! says the run is complete.

use std::io::Write;

use shearbox::labs::direct_shear::{DirectShear, Phase};
use shearbox::measure::joint_load::joint_load;
use shearbox::run_folder;
use shearbox::scene::{Quality, presets};
use shearbox::specimens::{LOWER, UPPER};

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let arg = |k: usize, d: &str| a.get(k).cloned().unwrap_or_else(|| d.to_string());
    let preset = arg(0, "planar-smooth-joint");
    let mut scene = presets::preset(&preset).expect("a preset name");
    scene.quality = Quality::parse(&arg(1, "draft")).expect("draft, standard or paper");
    scene.seed = arg(2, "3").parse().expect("a seed");
    scene.test.max_shear_mm = arg(3, "1.6").parse().expect("mm");
    let every: f64 = arg(4, "0.05").parse().expect("mm");
    if let Some(kn) = a.get(6).filter(|k| *k != "-") {
        scene.joint.sj_normal_stiffness_mpa_per_mm = Some(kn.parse().expect("MPa/mm"));
    }
    if let Some(size) = a.get(7) {
        let (l, h) = size.split_once('x').expect("LxH, e.g. 50x20");
        scene.specimen.length_mm = l.parse().expect("a length in mm");
        scene.specimen.height_mm = h.parse().expect("a height in mm");
    }
    if let Some(m) = a.get(8).filter(|m| *m != "-") {
        scene.specimen.material = m.clone();
    }
    let spec = scene.resolve(&preset).expect("the scene resolves");
    let (l_m, t_m) = (spec.specimen.length_mm * 1e-3, 1.0);
    let dir = a.get(5).map(std::path::PathBuf::from);
    let mut log: Box<dyn Write> = match &dir {
        Some(d) => Box::new(
            std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open({
                    std::fs::create_dir_all(d).expect("the folder");
                    d.join("joint_load.txt")
                })
                .expect("joint_load.txt"),
        ),
        None => Box::new(std::io::stdout()),
    };
    let resumed = dir.as_ref().and_then(|d| {
        run_folder::claim(d, &scene.run_toml().unwrap(), false).ok()?;
        run_folder::read_checkpoint(d).ok().map(|(t, _)| t)
    });
    if resumed.as_ref().is_some_and(|t| t.phase == Phase::Finished) {
        eprintln!("this run has finished: its lines are in joint_load.txt");
        return;
    }
    let fresh = resumed.is_none();
    let mut test = match resumed {
        Some(t) => t,
        None => DirectShear::prepare(spec).expect("the specimen builds"),
    };
    let mut next = if fresh {
        0.0
    } else {
        shearbox::labs::direct_shear::next_checkpoint_mm(test.shear_disp_mm(), every)
    };
    if !fresh {
        eprintln!("continuing at {:.3} mm", test.shear_disp_mm());
    } else {
        writeln!(log,
        "# {preset}, {} quality, seed {}: stresses in MPa over the joint length; shares of the vertical force on the upper block",
        scene.quality.name(),
        scene.seed
    )
    .unwrap();
        writeln!(
        log,
        "# u_mm tau sigma_n dn_mm | SJ_n SJ_tau share | LIN_n LIN_tau LIN_contacts share | BOND_n | cracks loose_particles"
    )
    .unwrap();
    }
    // `nospin`: the disks stop turning once the shear starts, the limit of a rolling
    // resistance without bound: what the lock-ups would do if freed disks could not roll.
    let no_spin = a.get(9).is_some_and(|v| v == "nospin");
    loop {
        if no_spin && test.phase == Phase::Shearing && test.sim.config.rotation {
            test.sim.config.rotation = false;
            test.sim.particles.omega.iter_mut().for_each(|w| *w = 0.0);
        }
        let phase = test.advance(500).expect("the test steps");
        let u = test.shear_disp_mm();
        if phase == Phase::Shearing && u >= next || phase == Phase::Finished {
            next += every;
            let j = joint_load(&test.sim, UPPER, LOWER);
            let mpa = |f: f64| f / (l_m * t_m) / 1e6;
            let total = j.smooth_joint.fy + j.linear.fy + j.bonded.fy;
            let share = |f: f64| if total != 0.0 { f / total } else { 0.0 };
            let mut bonds = vec![0u32; test.sim.particles.len()];
            for b in test.sim.bonds.bonds.iter().filter(|b| !b.broken) {
                bonds[b.i as usize] += 1;
                bonds[b.j as usize] += 1;
            }
            let loose = bonds.iter().filter(|&&n| n == 0).count();
            let last = test.history.last().copied().unwrap_or_default();
            writeln!(
                log,
                "{u:.3} {:.3} {:.3} {:.4} | {:.3} {:.3} {:.3} | {:.3} {:.3} {} {:.3} | {:.3} | {} {loose}",
                last.shear_stress_mpa,
                last.normal_stress_mpa,
                last.normal_disp_mm,
                mpa(j.smooth_joint.fy),
                mpa(-j.smooth_joint.fx),
                share(j.smooth_joint.fy),
                mpa(j.linear.fy),
                mpa(-j.linear.fx),
                j.linear.contacts,
                share(j.linear.fy),
                mpa(j.bonded.fy),
                last.cracks_tensile + last.cracks_shear,
            )
            .unwrap();
            log.flush().unwrap();
            if let Some(d) = &dir {
                run_folder::write_checkpoint(d, &test).expect("the checkpoint");
            }
        }
        if phase == Phase::Finished {
            // What a script checks before running this again (scripts/long_runs.sh).
            writeln!(log, "# finished at {u:.3} mm").unwrap();
            break;
        }
    }
}
