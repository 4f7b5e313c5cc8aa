//! Engine state → model frame, checked on a real sheared specimen: every particle drawn,
//! one force chain per loaded pair, cracks at their pixels in their colours, smooth joints
//! on the joint, and a joint-band view around the trace.

use std::collections::BTreeSet;

use crate::common::{MAX_SHEAR_MM, finished, out_dir};
use shearbox::labs::direct_shear::DirectShear;
use shearbox::snapshot::{
    Colouring, CrackPlacement, FrameOptions, FrameView, model_frame, shear_frame,
};
use shearbox::state::{CrackKind, Law};
use shearbox_render::{Color, CrackShape, DiskFill, Image, ModelFrame};

fn mm(p: [f64; 2]) -> [f64; 2] {
    [p[0] * 1e3, p[1] * 1e3]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn crack_centre(c: &shearbox_render::Crack) -> [f64; 2] {
    match c.shape {
        CrackShape::Across { centre, .. } => centre,
        CrackShape::Between { a, b } => [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])],
    }
}

/// Whether some pixel within `r` of (x, y) satisfies `f`.
fn near(img: &Image, x: f64, y: f64, r: i64, f: impl Fn(Color) -> bool) -> bool {
    let (cx, cy) = (x.floor() as i64, y.floor() as i64);
    (-r..=r).any(|dy| {
        (-r..=r).any(|dx| {
            let (px, py) = (cx + dx, cy + dy);
            px >= 0 && py >= 0 && img.pixel(px as u32, py as u32).is_some_and(&f)
        })
    })
}

fn red(c: Color) -> bool {
    c.r > 170 && c.g < 90 && c.b < 90
}

fn blue(c: Color) -> bool {
    c.b > 170 && c.r < 90 && c.g < 120
}

fn check_whole_frame(test: &DirectShear) {
    let sim = &test.sim;
    let frame = model_frame(sim, &test.trace, &FrameOptions::default());

    assert_eq!(
        frame.disks.len(),
        sim.particles.len(),
        "one disk per particle"
    );
    for (k, d) in frame.disks.iter().enumerate() {
        assert_eq!(d.centre, mm(sim.particles.pos[k]));
        assert!((d.radius_mm - sim.particles.radius[k] * 1e3).abs() < 1e-12);
        assert_eq!(d.fill, DiskFill::Group(u32::from(sim.particles.group[k])));
    }
    assert_eq!(frame.group_names, ["Lower block", "Upper block"]);

    // One chain per pair that touches or is bonded, a bonded contact counted once.
    let mut pairs: BTreeSet<(u32, u32)> = sim
        .contacts
        .contacts
        .iter()
        .filter(|c| c.law != Law::Open)
        .map(|c| (c.i.min(c.j), c.i.max(c.j)))
        .collect();
    let touching = pairs.len();
    assert_eq!(touching, sim.contacts.touching());
    pairs.extend(
        sim.bonds
            .bonds
            .iter()
            .filter(|b| !b.broken)
            .map(|b| (b.i.min(b.j), b.i.max(b.j))),
    );
    assert!(touching > 100, "a packed specimen has many contacts");
    assert_eq!(frame.forces.len(), pairs.len(), "force chains");
    let centres: BTreeSet<(u64, u64)> = frame
        .disks
        .iter()
        .map(|d| (d.centre[0].to_bits(), d.centre[1].to_bits()))
        .collect();
    for f in &frame.forces {
        for end in [f.a, f.b] {
            assert!(centres.contains(&(end[0].to_bits(), end[1].to_bits())));
        }
        assert!(f.force_n.is_finite());
    }
    let compressed = frame.forces.iter().filter(|f| f.force_n > 0.0).count();
    assert!(
        compressed > frame.forces.len() / 2,
        "a specimen under 3 MPa is mostly in compression"
    );

    // Smooth joints: one per smooth-joint contact, each on the joint between the blocks.
    let sj = sim.contacts.count(Law::SmoothJoint);
    assert!(sj > 0, "the blocks touch across the joint");
    assert_eq!(frame.smooth_joints.len(), sj);
    let dmax_mm = test.spec.specimen.dmax_mm;
    for s in &frame.smooth_joints {
        let mid = [0.5 * (s.a[0] + s.b[0]), 0.5 * (s.a[1] + s.b[1])];
        let to_trace = test
            .trace
            .iter()
            .map(|p| dist(mm(*p), mid))
            .fold(f64::INFINITY, f64::min);
        assert!(
            to_trace < 2.0 * dmax_mm + 2.0,
            "smooth joint {mid:?} far from the trace"
        );
        assert!(dist(s.a, s.b) > 0.0 && dist(s.a, s.b) <= dmax_mm + 1e-9);
    }

    assert_eq!(
        frame.walls.len(),
        sim.walls.len(),
        "the rig's six straight walls"
    );
    assert!(frame.bonds.is_empty(), "bonds are off by default");
    let with_bonds = model_frame(
        sim,
        &test.trace,
        &FrameOptions {
            bonds: true,
            ..FrameOptions::default()
        },
    );
    assert_eq!(with_bonds.bonds.len(), sim.intact_bonds());
}

fn check_cracks(test: &DirectShear) {
    let sim = &test.sim;
    let log = &sim.cracks.cracks;
    assert!(
        sim.cracks.tensile > 0 && sim.cracks.shear > 0,
        "{:?}",
        sim.cracks
    );

    let recorded = model_frame(
        sim,
        &test.trace,
        &FrameOptions {
            crack_placement: CrackPlacement::AsRecorded,
            ..FrameOptions::default()
        },
    );
    assert_eq!(recorded.cracks.len(), log.len());
    for (drawn, c) in recorded.cracks.iter().zip(log) {
        assert_eq!(crack_centre(drawn), mm(c.position));
    }

    // Following the particles moves a crack at most by the block's travel.
    let frame = model_frame(sim, &test.trace, &FrameOptions::default());
    assert_eq!(frame.cracks.len(), log.len());
    for (drawn, c) in frame.cracks.iter().zip(log) {
        let moved = dist(crack_centre(drawn), mm(c.position));
        assert!(
            moved <= MAX_SHEAR_MM + test.spec.specimen.dmax_mm,
            "moved {moved} mm"
        );
        let kind_matches = matches!(
            (drawn.kind, c.kind),
            (shearbox_render::CrackKind::Tensile, CrackKind::Tensile)
                | (shearbox_render::CrackKind::Shear, CrackKind::Shear)
        );
        assert!(kind_matches);
    }

    // Each crack shows in its colour at its pixel (cracks are drawn on top of everything).
    let (w, h) = (1400, 700);
    let img = frame.render(w, h).unwrap();
    let layout = frame.layout(w, h).unwrap();
    let dir = out_dir("figures-snapshot");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("whole.png"), img.to_png().unwrap()).unwrap();
    for drawn in &frame.cracks {
        let [x, y] = layout.transform.to_px(crack_centre(drawn));
        assert!(layout.model_area.contains(x as f32, y as f32));
        let other_close = frame.cracks.iter().any(|o| {
            o.kind != drawn.kind
                && dist(crack_centre(o), crack_centre(drawn)) * layout.transform.px_per_mm < 8.0
        });
        if other_close {
            continue;
        }
        let wanted = match drawn.kind {
            shearbox_render::CrackKind::Tensile => red,
            shearbox_render::CrackKind::Shear => blue,
        };
        assert!(
            near(&img, x, y, 1, wanted),
            "{:?} crack at pixel ({x:.0}, {y:.0})",
            drawn.kind
        );
    }
}

fn check_joint_band(test: &DirectShear) {
    let sim = &test.sim;
    let half = 1.5;
    let opts = FrameOptions {
        view: FrameView::JointBand {
            half_height_mm: half,
        },
        colouring: Colouring::Greyscale,
        ..FrameOptions::default()
    };
    let band = model_frame(sim, &test.trace, &opts);
    let v = band.view.expect("a joint-band frame sets its window");
    let ys = test.trace.iter().map(|p| p[1] * 1e3);
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    assert!((v.y_min_mm - (lo - half)).abs() < 1e-9 && (v.y_max_mm - (hi + half)).abs() < 1e-9);
    // Across the specimen and the upper block's travel, however far a loose particle went.
    let (length, dmax) = (test.spec.specimen.length_mm, test.spec.specimen.dmax_mm);
    assert!(
        v.x_min_mm >= -dmax && v.x_max_mm <= length + MAX_SHEAR_MM + dmax,
        "{v:?}"
    );
    for p in &test.trace {
        let [x, y] = mm(*p);
        assert!(x >= v.x_min_mm && x <= v.x_max_mm && y >= v.y_min_mm && y <= v.y_max_mm);
    }
    // Exactly the particles that reach into the window are kept.
    let reaching = sim
        .particles
        .pos
        .iter()
        .zip(&sim.particles.radius)
        .filter(|(p, r)| {
            let ([x, y], r) = (mm(**p), **r * 1e3);
            y + r >= v.y_min_mm && y - r <= v.y_max_mm && x + r >= v.x_min_mm && x - r <= v.x_max_mm
        })
        .count();
    assert_eq!(band.disks.len(), reaching);
    assert!(
        reaching < sim.particles.len(),
        "the band leaves the far particles out"
    );
    assert_eq!(
        band.smooth_joints.len(),
        sim.contacts.count(Law::SmoothJoint)
    );
    assert_eq!(band.group_colors.len(), 2);
    assert!(
        band.group_colors.iter().all(|c| c.r == c.g && c.g == c.b),
        "greys"
    );

    // The trace lies inside the model area on screen.
    let layout = band.layout(1400, 400).unwrap();
    for p in &test.trace {
        let [x, y] = layout.transform.to_px(mm(*p));
        assert!(
            layout.model_area.contains(x as f32, y as f32),
            "trace point off screen"
        );
    }
    let dir = out_dir("figures-band");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("band.png"), band.render_png(1400, 400).unwrap()).unwrap();
}

fn check_deterministic(test: &DirectShear) {
    let opts = FrameOptions {
        title: Some("σ_{n} = 3 MPa".into()),
        ..FrameOptions::default()
    };
    let a: ModelFrame = model_frame(&test.sim, &test.trace, &opts);
    let b = model_frame(&test.sim, &test.trace, &opts);
    assert_eq!(a, b);
    assert_eq!(
        a.render_png(800, 400).unwrap(),
        b.render_png(800, 400).unwrap()
    );
    let titled = shear_frame(test, &FrameOptions::default());
    // A test's frame shows the cracks its history counts: those of the shear phase.
    let last = test.history.last().unwrap();
    let tensile = titled
        .cracks
        .iter()
        .filter(|c| c.kind == shearbox_render::CrackKind::Tensile)
        .count() as u64;
    assert_eq!(tensile, last.cracks_tensile);
    assert_eq!(titled.cracks.len() as u64 - tensile, last.cracks_shear);
    let title = titled.title.unwrap();
    assert!(
        title.contains("u = 0.4") && title.contains("3 MPa"),
        "{title}"
    );
}

#[test]
fn frames_of_a_sheared_specimen() {
    let test = finished();
    check_whole_frame(&test);
    check_cracks(&test);
    check_joint_band(&test);
    check_deterministic(&test);
}
