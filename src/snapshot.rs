//! Engine state → `render`'s draw list (docs/model.md, "Study findings and figures"; Figs.
//! 5, 10 and 22): particles by block, force chains between centres with width ∝ force,
//! intact parallel bonds, cracks (red tensile, blue shear), smooth-joint contacts as short
//! green segments along the joint, and the rig's walls. World units become millimetres,
//! y up.
//!
//! One pass per list and no allocation per particle, so a 150 000-particle sample makes a
//! frame in milliseconds; a zoomed view keeps only what reaches into its window, which
//! keeps the draw lists of an animation small.

use shearbox_render::{
    Color, Crack as DrawnCrack, CrackKind as DrawnKind, CrackShape, Disk, DiskFill, ForceChain,
    ModelFrame, PointMm, Segment, ViewWindow,
};

use crate::Simulation;
use crate::labs::direct_shear::DirectShear;
use crate::specimens::{LOWER, UPPER};
use crate::state::{CrackKind, Law, ParticleSet, pair_key};
use crate::step::{ForceKind, ForceView};

/// Which part of the model a frame shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FrameView {
    /// Everything: particles and walls.
    Whole,
    /// The joint and `half_height_mm` above its highest and below its lowest point,
    /// across the trace and the specimen's particles (the sheared upper block included):
    /// the band where the study's asperities slide, wear and shear off.
    JointBand { half_height_mm: f64 },
}

/// How particles are filled. Both keep the blocks apart; greyscale prints in black and
/// white with the coloured cracks and joints still standing out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Colouring {
    ByBlock,
    Greyscale,
}

/// Where a crack is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CrackPlacement {
    /// At the present contact point of its two particles, across their present centre
    /// line: a crack stays on the material it broke, as the upper block slides on.
    FollowParticles,
    /// Where and how it was recorded when the bond broke.
    AsRecorded,
}

/// What a frame contains.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameOptions {
    pub view: FrameView,
    pub force_chains: bool,
    pub bonds: bool,
    pub smooth_joints: bool,
    pub cracks: bool,
    pub crack_placement: CrackPlacement,
    /// Only cracks that broke at or after this step (0: all of them).
    pub cracks_from_step: u64,
    pub walls: bool,
    pub colouring: Colouring,
    pub title: Option<String>,
}

impl Default for FrameOptions {
    /// The study's Fig. 10 layers: force chains, cracks and smooth joints over the
    /// particles; bonds off, as at full sample size they are a grey carpet.
    fn default() -> Self {
        FrameOptions {
            view: FrameView::Whole,
            force_chains: true,
            bonds: false,
            smooth_joints: true,
            cracks: true,
            crack_placement: CrackPlacement::FollowParticles,
            cracks_from_step: 0,
            walls: true,
            colouring: Colouring::ByBlock,
            title: None,
        }
    }
}

/// Block fills: sandstone below, pale blue above, as the render palette's first two.
const BLOCK_COLOURS: [Color; 2] = [Color::rgb(232, 214, 170), Color::rgb(190, 206, 228)];
const BLOCK_GREYS: [Color; 2] = [Color::rgb(200, 200, 200), Color::rgb(232, 232, 232)];

const MM_PER_M: f64 = 1e3;

fn mm(p: [f64; 2]) -> PointMm {
    [p[0] * MM_PER_M, p[1] * MM_PER_M]
}

/// Legend names of the blocks, by group index.
fn group_names(max_group: u16) -> Vec<String> {
    (0..=max_group)
        .map(|g| match g {
            LOWER => "Lower block".to_string(),
            UPPER => "Upper block".to_string(),
            g => format!("Group {g}"),
        })
        .collect()
}

/// The world window of a joint-band view: the trace's height range widened by
/// `half_height_mm`, across the trace and every particle held in the specimen (touching
/// another, bonded, or against a wall), so the sheared upper block is in view but a
/// particle that left the box does not stretch the window.
pub fn joint_band_window(
    sim: &Simulation,
    trace_m: &[[f64; 2]],
    half_height_mm: f64,
) -> ViewWindow {
    let h = half_height_mm.abs();
    let p = &sim.particles;
    let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY);
    for q in trace_m {
        x0 = x0.min(q[0]);
        x1 = x1.max(q[0]);
        y0 = y0.min(q[1]);
        y1 = y1.max(q[1]);
    }
    let mut held = vec![false; p.len()];
    let touching = sim.contacts.contacts.iter().filter(|c| c.law != Law::Open);
    let bonded = sim.bonds.bonds.iter().filter(|b| !b.broken);
    for (i, j) in touching
        .map(|c| (c.i, c.j))
        .chain(bonded.map(|b| (b.i, b.j)))
    {
        held[i as usize] = true;
        held[j as usize] = true;
    }
    for w in sim.wall_contacts.iter().filter(|w| w.touching) {
        held[w.ball as usize] = true;
    }
    for ((q, r), _) in p.pos.iter().zip(&p.radius).zip(&held).filter(|(_, h)| **h) {
        x0 = x0.min(q[0] - r);
        x1 = x1.max(q[0] + r);
    }
    if !(x0.is_finite() && x1.is_finite()) {
        return ViewWindow::new(0.0, -h, 1.0, h);
    }
    if !(y0.is_finite() && y1.is_finite()) {
        (y0, y1) = (0.0, 0.0);
    }
    ViewWindow::new(
        x0 * MM_PER_M,
        y0 * MM_PER_M - h,
        x1 * MM_PER_M,
        y1 * MM_PER_M + h,
    )
}

/// A window grown by `m` millimetres, for keeping primitives that reach into the view.
#[derive(Clone, Copy)]
struct Keep(Option<ViewWindow>);

impl Keep {
    fn point(&self, p: PointMm, reach: f64) -> bool {
        self.0.is_none_or(|w| {
            p[0] + reach >= w.x_min_mm
                && p[0] - reach <= w.x_max_mm
                && p[1] + reach >= w.y_min_mm
                && p[1] - reach <= w.y_max_mm
        })
    }

    fn segment(&self, a: PointMm, b: PointMm) -> bool {
        self.0.is_none_or(|w| {
            a[0].max(b[0]) >= w.x_min_mm
                && a[0].min(b[0]) <= w.x_max_mm
                && a[1].max(b[1]) >= w.y_min_mm
                && a[1].min(b[1]) <= w.y_max_mm
        })
    }
}

/// The frame of a simulation's present state. `trace_m` is the joint trace in metres
/// (only the joint-band view uses it).
pub fn model_frame(sim: &Simulation, trace_m: &[[f64; 2]], opts: &FrameOptions) -> ModelFrame {
    let p = &sim.particles;
    let view = match opts.view {
        FrameView::Whole => None,
        FrameView::JointBand { half_height_mm } => {
            Some(joint_band_window(sim, trace_m, half_height_mm))
        }
    };
    let keep = Keep(view);
    let max_group = p.group.iter().copied().max().unwrap_or(UPPER).max(UPPER);
    let mut frame = ModelFrame {
        title: opts.title.clone(),
        view,
        group_names: group_names(max_group),
        group_colors: match opts.colouring {
            Colouring::ByBlock => BLOCK_COLOURS.to_vec(),
            Colouring::Greyscale => BLOCK_GREYS.to_vec(),
        },
        ..ModelFrame::default()
    };
    // With groups beyond the two blocks, the render palette colours them all.
    if max_group > UPPER && opts.colouring == Colouring::ByBlock {
        frame.group_colors.clear();
    }
    frame.disks = disks(p, keep);
    if opts.force_chains {
        frame.forces = force_chains(sim, keep);
    }
    if opts.bonds {
        frame.bonds = sim
            .bonds
            .bonds
            .iter()
            .filter(|b| !b.broken)
            .map(|b| Segment {
                a: mm(p.pos[b.i as usize]),
                b: mm(p.pos[b.j as usize]),
            })
            .filter(|s| keep.segment(s.a, s.b))
            .collect();
    }
    if opts.smooth_joints {
        frame.smooth_joints = smooth_joints(sim, keep);
    }
    if opts.cracks {
        frame.cracks = cracks(sim, opts.crack_placement, opts.cracks_from_step, keep);
    }
    if opts.walls {
        frame.walls = walls(sim, keep);
    }
    frame
}

/// The frame of a direct shear test, titled with its normal stress and shear
/// displacement unless the options carry a title. Its cracks are those of the shear
/// phase, as the test's history counts them (bonds broken while the specimen was made and
/// consolidated are left out), unless the options start them later still.
pub fn shear_frame(test: &DirectShear, opts: &FrameOptions) -> ModelFrame {
    let mut opts = opts.clone();
    if let Some(first) = test.history.first() {
        opts.cracks_from_step = opts.cracks_from_step.max(first.step);
    }
    let mut frame = model_frame(&test.sim, &test.trace, &opts);
    if frame.title.is_none() {
        frame.title = Some(format!(
            "σ_{{n}} = {} MPa, u = {:.2} mm",
            test.spec.normal_stress_mpa,
            test.shear_disp_mm().max(0.0)
        ));
    }
    frame
}

fn disks(p: &ParticleSet, keep: Keep) -> Vec<Disk> {
    let mut out = Vec::with_capacity(p.len());
    for ((&q, &r), &g) in p.pos.iter().zip(&p.radius).zip(&p.group) {
        let (centre, radius_mm) = (mm(q), r * MM_PER_M);
        if keep.point(centre, radius_mm) {
            out.push(Disk {
                centre,
                radius_mm,
                fill: DiskFill::Group(u32::from(g)),
            });
        }
    }
    out
}

/// One chain per particle pair: a bonded pair's contact force and bond force are summed,
/// as the pair transmits both. Its width is the total force's magnitude, its sign that of
/// the total's component along the centre line (compression positive, as in PFC2D).
fn force_chains(sim: &Simulation, keep: Keep) -> Vec<ForceChain> {
    let mut pairs: Vec<(u64, [f64; 2], [f64; 2])> =
        Vec::with_capacity(sim.contacts.len() + sim.bonds.len());
    sim.for_each_force(|v: ForceView| {
        let Some(from) = v.from else { return };
        if v.kind == ForceKind::Wall || from == v.on {
            return;
        }
        // The force on the pair's higher index, so both lists add up the same way round.
        let (i, j, f) = if from < v.on {
            (from, v.on, v.force)
        } else {
            (v.on, from, [-v.force[0], -v.force[1]])
        };
        let p = &sim.particles.pos;
        let (a, b) = (p[i as usize], p[j as usize]);
        pairs.push((pair_key(i, j), f, [b[0] - a[0], b[1] - a[1]]));
    });
    // Contacts and bonds each come sorted by pair key: the stable sort merges two runs in
    // linear time, and stays right if either list ever is not sorted.
    pairs.sort_by_key(|e| e.0);
    let p = &sim.particles.pos;
    let mut out = Vec::with_capacity(pairs.len());
    let mut k = 0;
    while k < pairs.len() {
        let (key, mut f, d) = pairs[k];
        k += 1;
        while k < pairs.len() && pairs[k].0 == key {
            f[0] += pairs[k].1[0];
            f[1] += pairs[k].1[1];
            k += 1;
        }
        let (i, j) = ((key >> 32) as usize, (key & 0xffff_ffff) as usize);
        let (a, b) = (mm(p[i]), mm(p[j]));
        if !keep.segment(a, b) {
            continue;
        }
        let magnitude = f[0].hypot(f[1]);
        let along = f[0] * d[0] + f[1] * d[1];
        out.push(ForceChain {
            a,
            b,
            force_n: if along < 0.0 { -magnitude } else { magnitude },
        });
    }
    out
}

/// The contact point of a pair (the middle of the overlap on the centre line) and the
/// unit normal from i to j.
fn contact_point(p: &ParticleSet, i: usize, j: usize) -> ([f64; 2], [f64; 2]) {
    let (pi, pj) = (p.pos[i], p.pos[j]);
    let d = [pj[0] - pi[0], pj[1] - pi[1]];
    let dist = d[0].hypot(d[1]).max(1e-300);
    let n = [d[0] / dist, d[1] / dist];
    let arm = p.radius[i] - 0.5 * (p.radius[i] + p.radius[j] - dist);
    ([pi[0] + n[0] * arm, pi[1] + n[1] * arm], n)
}

/// Smooth-joint contacts, each a segment along its joint plane (perpendicular to the
/// stored joint normal) as wide as the joint's cross-section 2R̄ (docs/model.md, "Smooth
/// joint").
fn smooth_joints(sim: &Simulation, keep: Keep) -> Vec<Segment> {
    let p = &sim.particles;
    let cs = &sim.contacts;
    let mut out = Vec::with_capacity(cs.smooth_joints.len());
    for c in cs.contacts.iter().filter(|c| c.law == Law::SmoothJoint) {
        let Some(s) = cs.smooth_joint(c) else {
            continue;
        };
        let (i, j) = (c.i as usize, c.j as usize);
        let (centre, _) = contact_point(p, i, j);
        let lambda = sim
            .config
            .joints
            .get(usize::from(s.joint))
            .map_or(1.0, |j| j.radius_multiplier);
        let [a, b] = crate::laws::smooth_joint::plane_segment(
            centre,
            p.radius[i],
            p.radius[j],
            s.normal,
            lambda,
        );
        let (a, b) = (mm(a), mm(b));
        if keep.segment(a, b) {
            out.push(Segment { a, b });
        }
    }
    out
}

fn cracks(
    sim: &Simulation,
    placement: CrackPlacement,
    from_step: u64,
    keep: Keep,
) -> Vec<DrawnCrack> {
    let log = &sim.cracks.cracks;
    if log.is_empty() {
        return Vec::new();
    }
    let p = &sim.particles;
    // Stable id → present index.
    let index_of: Vec<u32> = match placement {
        CrackPlacement::AsRecorded => Vec::new(),
        CrackPlacement::FollowParticles => p.index_of_ids(),
    };
    let find = |id: u32| {
        index_of
            .get(id as usize)
            .copied()
            .filter(|&k| k != u32::MAX)
            .map(|k| k as usize)
    };
    let mut out = Vec::with_capacity(log.len());
    for c in log.iter().filter(|c| c.step >= from_step) {
        let kind = match c.kind {
            CrackKind::Tensile => DrawnKind::Tensile,
            CrackKind::Shear => DrawnKind::Shear,
        };
        let (position, angle) = match (find(c.particles[0]), find(c.particles[1])) {
            (Some(i), Some(j)) if i != j => {
                let (q, n) = contact_point(p, i, j);
                (q, n[0].atan2(-n[1]))
            }
            _ => (c.position, c.angle),
        };
        let drawn = DrawnCrack {
            kind,
            shape: CrackShape::Across {
                centre: mm(position),
                angle_rad: angle,
                length_mm: c.length * MM_PER_M,
            },
        };
        let (a, b) = drawn.endpoints();
        if keep.segment(a, b) {
            out.push(drawn);
        }
    }
    out
}

fn walls(sim: &Simulation, keep: Keep) -> Vec<Segment> {
    let mut out = Vec::new();
    for w in &sim.walls.walls {
        for s in w.vertices.windows(2) {
            let (a, b) = (mm(s[0]), mm(s[1]));
            if keep.segment(a, b) {
                out.push(Segment { a, b });
            }
        }
    }
    out
}
