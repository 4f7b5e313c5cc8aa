//! The files read back with an XML parser: counts that agree, the numbers of the state,
//! empty sets as valid files, and no NaN ever written.

use std::collections::HashMap;

use super::*;
use crate::laws::{JointRule, SmoothJointProps};
use crate::state::cracks::BondKind;
use crate::state::{BallMaterial, Crack, CrackKind, Law, ParallelBond, ParticleSet, Wall, WallSet};
use crate::{StepConfig, TimeStep};

const R: f64 = 5e-4;

/// Disks 0 and 1 of the lower block side by side, pressed 1 µm into each other and
/// bonded; disk 2 of the upper block on disk 0 across a horizontal smooth joint; a floor
/// wall; one crack in the log. One step, so the forces are there.
fn three_disks() -> Simulation {
    let mut p = ParticleSet::default();
    let m = p.add_material(BallMaterial {
        kn: 1e8,
        ks: 1e8,
        friction: 0.5,
        density: 2650.0,
        rolling_friction: 0.0,
    });
    p.add([0.0, 0.0], R, m, 0);
    p.add([2.0 * R - 1e-6, 0.0], R, m, 0);
    p.add([0.0, 2.0 * R - 2e-6], R, m, 1);
    let mut walls = WallSet::default();
    walls.add(Wall::new(
        "floor",
        vec![[-0.01, -2.0 * R], [0.01, -2.0 * R]],
        1e8,
        1e8,
        0.0,
    ));
    let config = StepConfig {
        timestep: TimeStep::Fixed(1e-8),
        joints: vec![SmoothJointProps::from_mpa_per_mm(200.0, 50.0, 0.78)],
        joint_rules: vec![JointRule::BlockInterface {
            upper: 1,
            lower: 0,
            profile: vec![[-1.0, R], [1.0, R]],
            joint: 0,
            window: 0.0,
        }],
        ..StepConfig::default()
    };
    let mut sim = Simulation::new(p, walls, config);
    sim.bonds_mut().bonds.push(ParallelBond {
        i: 0,
        j: 1,
        kn: 1e13,
        ks: 1e13,
        radius: R,
        tensile_strength: 1e7,
        shear_strength: 1e7,
        fn_: 0.0,
        fs: 0.0,
        moment: 0.0,
        broken: false,
    });
    sim.cracks.push(Crack {
        kind: CrackKind::Shear,
        bond: BondKind::Parallel,
        position: [1e-3, 2e-3],
        angle: 0.25,
        length: 2.0 * R,
        particles: [0, 1],
        step: 7,
        time: 7e-8,
        load: 0.125,
    });
    sim.step().unwrap();
    sim
}

/// One file read back: its counts checked against each other, its arrays by name.
struct Read {
    points: usize,
    cells: usize,
    coords: Vec<f64>,
    point_data: HashMap<String, (usize, Vec<f64>)>,
    cell_data: HashMap<String, (usize, Vec<f64>)>,
}

fn numbers(node: roxmltree::Node) -> Vec<f64> {
    node.text()
        .unwrap_or("")
        .split_whitespace()
        .map(|w| w.parse::<f64>().unwrap_or_else(|e| panic!("{w}: {e}")))
        .collect()
}

fn read(text: &str) -> Read {
    let doc = roxmltree::Document::parse(text).expect("well-formed XML");
    let root = doc.root_element();
    assert_eq!(root.attribute("type"), Some("PolyData"));
    let piece = root
        .descendants()
        .find(|n| n.has_tag_name("Piece"))
        .unwrap();
    let count = |a: &str| piece.attribute(a).unwrap().parse::<usize>().unwrap();
    let points = count("NumberOfPoints");
    let (verts, lines) = (count("NumberOfVerts"), count("NumberOfLines"));
    assert!(verts == 0 || lines == 0, "one kind of cell a file");
    let cells = verts + lines;
    let arrays = |tag: &str, tuples: usize| {
        let mut out = HashMap::new();
        for sec in piece.children().filter(|n| n.has_tag_name(tag)) {
            for a in sec.children().filter(|n| n.has_tag_name("DataArray")) {
                let comps: usize = a
                    .attribute("NumberOfComponents")
                    .map_or(1, |c| c.parse().unwrap());
                let v = numbers(a);
                let name = a.attribute("Name").unwrap().to_string();
                assert_eq!(v.len(), comps * tuples, "{tag} {name}");
                assert!(v.iter().all(|x| x.is_finite()), "{name}");
                out.insert(name, (comps, v));
            }
        }
        out
    };
    let pts = piece.children().find(|n| n.has_tag_name("Points")).unwrap();
    let coords = numbers(
        pts.children()
            .find(|n| n.has_tag_name("DataArray"))
            .unwrap(),
    );
    assert_eq!(coords.len(), 3 * points);
    let topo = piece
        .children()
        .find(|n| n.has_tag_name("Verts") || n.has_tag_name("Lines"))
        .unwrap();
    let get = |name: &str| {
        numbers(
            topo.children()
                .find(|n| n.attribute("Name") == Some(name))
                .unwrap(),
        )
    };
    let (conn, offsets) = (get("connectivity"), get("offsets"));
    assert_eq!(offsets.len(), cells);
    assert_eq!(offsets.last().copied().unwrap_or(0.0) as usize, conn.len());
    assert!(conn.iter().all(|&k| (k as usize) < points));
    Read {
        points,
        cells,
        coords,
        point_data: arrays("PointData", points),
        cell_data: arrays("CellData", cells),
    }
}

fn files(sim: &Simulation) -> HashMap<&'static str, Read> {
    let frame = Frame::new(sim, 0.5).unwrap();
    Kind::ALL
        .iter()
        .map(|&k| (k.stem(), read(&frame.file(k).unwrap())))
        .collect()
}

#[test]
fn every_file_of_a_small_model_reads_back_with_the_state_in_it() {
    let sim = three_disks();
    let f = files(&sim);
    let p = &f["particles"];
    assert_eq!((p.points, p.cells), (3, 3));
    assert_eq!(
        p.coords[3..6],
        [sim.particles.pos[1][0], sim.particles.pos[1][1], 0.0]
    );
    assert_eq!(p.point_data["radius_m"].1, sim.particles.radius);
    assert_eq!(p.point_data["velocity_m_s"].0, 3);
    assert_eq!(p.point_data["block"].1, [0.0, 0.0, 1.0]);
    assert_eq!(p.point_data["bond_count"].1, [1.0, 1.0, 0.0]);
    assert_eq!(p.point_data["contact_count"].1, [2.0, 1.0, 1.0]);
    assert_eq!(p.point_data["stress_pa"].0, 9);

    let b = &f["bonds"];
    assert_eq!((b.points, b.cells), (2, 1));
    assert_eq!(b.cell_data["kind"].1, [0.0]);
    assert_eq!(b.cell_data["normal_force_n"].1, [sim.bonds.bonds[0].fn_]);

    let c = &f["contacts"];
    assert_eq!(c.cells, 2);
    let mut laws = c.cell_data["law"].1.clone();
    laws.sort_by(f64::total_cmp);
    assert_eq!(
        laws,
        [Law::Linear as i32 as f64, Law::SmoothJoint as i32 as f64]
    );
    assert!(
        c.cell_data["normal_force_n"].1.iter().all(|&x| x > 0.0),
        "both pressed"
    );

    let j = &f["joints"];
    assert_eq!((j.points, j.cells), (2, 1));
    assert_eq!(j.cell_data["joint_normal"].1, [0.0, 1.0, 0.0]);
    // Along the horizontal joint plane, through the contact point above disk 0.
    assert_eq!(j.coords[1], j.coords[4]);
    let ends = [j.coords[0].min(j.coords[3]), j.coords[0].max(j.coords[3])];
    assert!(
        (ends[0] + R).abs() < 1e-9 && (ends[1] - R).abs() < 1e-9,
        "{:?}",
        j.coords
    );

    let k = &f["cracks"];
    assert_eq!((k.points, k.cells), (1, 1));
    assert_eq!(k.coords, [1e-3, 2e-3, 0.0]);
    assert_eq!(k.point_data["type"].1, [1.0]);
    assert_eq!(k.point_data["step"].1, [7.0]);
    assert_eq!(k.point_data["orientation_rad"].1, [0.25]);

    let w = &f["walls"];
    assert_eq!((w.points, w.cells), (2, 1));
    assert_eq!(w.cell_data["force_n"].0, 3);
}

#[test]
fn a_particle_stress_is_its_contact_force_times_its_arm_over_its_area() {
    let sim = three_disks();
    let f = files(&sim);
    let c = &f["contacts"];
    // Disk 1 has one contact, with disk 0 along +x: σxx = F_n·arm/(πR²), compression
    // positive, and nothing else.
    let linear = (c.cell_data["law"].1.iter())
        .position(|&l| l == Law::Linear as i32 as f64)
        .unwrap();
    let fn_ = c.cell_data["normal_force_n"].1[linear];
    let overlap = c.cell_data["overlap_m"].1[linear];
    let arm = R - 0.5 * overlap;
    let stress = &f["particles"].point_data["stress_pa"].1[9..18];
    let expected = fn_ * arm / (std::f64::consts::PI * R * R);
    assert!(
        (stress[0] / expected - 1.0).abs() < 1e-9,
        "{stress:?} vs {expected}"
    );
    assert!(stress[1].abs() < 1e-6 * expected && stress[4].abs() < 1e-6 * expected);
}

#[test]
fn empty_sets_are_valid_files_of_no_points() {
    let sim = Simulation::new(
        ParticleSet::default(),
        WallSet::default(),
        StepConfig::default(),
    );
    for (stem, r) in files(&sim) {
        assert_eq!((r.points, r.cells), (0, 0), "{stem}");
    }
}

#[test]
fn a_non_finite_number_is_refused_and_nothing_of_the_frame_is_written() {
    let mut sim = three_disks();
    sim.particles.omega[2] = f64::NAN;
    let frame = Frame::new(&sim, 0.5).unwrap();
    let e = frame.file(Kind::Particles).unwrap_err();
    assert!(
        matches!(&e, VtkError::NonFinite { array, tuple: 2, value } if array == "spin_rad_s" && value.is_nan()),
        "{e}"
    );
    assert!(e.to_string().contains("spin_rad_s of item 2 is NaN"), "{e}");
    let dir = std::env::temp_dir().join(format!("shearbox-vtk-nan-{}", std::process::id()));
    let err = write_frame(&dir, &sim, 0.5).unwrap_err().to_string();
    assert!(err.contains("particles_0.500mm.vtp"), "{err}");
    assert!(!dir.join(FOLDER).exists(), "no file of a refused frame");
    assert!(Frame::new(&sim, f64::INFINITY).is_err());
}

#[test]
fn a_state_without_its_last_forces_is_refused_rather_than_written_as_unloaded() {
    // A copy rebuilds its scratch at its first step: until then it has no forces.
    let copy = three_disks().clone();
    let e = Frame::new(&copy, 0.0).err().unwrap();
    assert!(matches!(e, VtkError::NoForces { contacts: 2, .. }), "{e}");
}

#[test]
fn the_series_lists_every_frame_in_order_and_a_resume_drops_those_past_its_checkpoint() {
    let dir = std::env::temp_dir().join(format!("shearbox-vtk-series-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let sim = three_disks();
    let mut s = Series::new(&dir);
    for u in [0.0, 0.1, 0.2] {
        let written = s.write(&sim, u).unwrap();
        assert_eq!(written.len(), 12, "six files and six collections");
    }
    let pvd = std::fs::read_to_string(dir.join("vtk/contacts.pvd")).unwrap();
    let doc = roxmltree::Document::parse(&pvd).unwrap();
    let sets: Vec<(f64, &str)> = doc
        .descendants()
        .filter(|n| n.has_tag_name("DataSet"))
        .map(|n| {
            (
                n.attribute("timestep").unwrap().parse().unwrap(),
                n.attribute("file").unwrap(),
            )
        })
        .collect();
    assert_eq!(
        sets,
        [
            (0.0, "contacts_0.000mm.vtp"),
            (0.1, "contacts_0.100mm.vtp"),
            (0.2, "contacts_0.200mm.vtp")
        ]
    );
    for (_, file) in &sets {
        assert!(dir.join("vtk").join(file).exists());
    }
    // Rounding to the same name replaces the earlier frame, on disk and in the list.
    s.write(&sim, 0.2000001).unwrap();
    assert_eq!(s.frames_mm(), [0.0, 0.1, 0.2000001]);
    let resumed = Series::resume(&dir, 0.15).unwrap();
    assert_eq!(resumed.frames_mm(), [0.0, 0.1]);
    let walls = std::fs::read_to_string(dir.join("vtk/walls.pvd")).unwrap();
    assert_eq!(walls.matches("<DataSet").count(), 2);
    std::fs::remove_dir_all(&dir).unwrap();
}
