use shearbox::joints::assembly::{JointMethod, SpecimenSpec};
use shearbox::labs::direct_shear::{DirectShear, NormalLoading, Phase, ShearSpec};
use shearbox::laws::SmoothJointProps;
use shearbox::material::RockMaterial;
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let profile = args.first().cloned().unwrap_or("planar".into());
    let method = match args.get(1).map(|s| s.as_str()).unwrap_or("genesis") {
        "bond-removal" => JointMethod::BondRemoval {
            band_width_mm: 1.2,
            joint_friction: 0.005,
        },
        "smooth-joint" => JointMethod::SmoothJoint,
        _ => JointMethod::Genesis,
    };
    let sn: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let d: f64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(0.8);
    let v: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(0.5);
    let spec = ShearSpec {
        specimen: SpecimenSpec {
            length_mm: 100.0,
            height_mm: 40.0,
            dmin_mm: d,
            dmax_mm: 1.5 * d,
            porosity: 0.16,
            material: RockMaterial::hawkesbury_table1(),
            profile: shearbox::joints::builtin(&profile).unwrap(),
            method,
            smooth_joint: SmoothJointProps::from_mpa_per_mm(200.0, 50.0, 0.78),
            isotropic_stress_pa: 0.274e6,
            seed: 1,
        },
        box_gap_mm: 1.2,
        normal_stress_mpa: sn,
        loading: NormalLoading::Cnl,
        shear_velocity_m_s: v,
        max_shear_mm: 3.0,
        record_every_mm: 0.02,
        damping: 0.7,
        energy: false,
        consolidation_max_steps: 30000, timestep: shearbox::TimeStep::Auto { safety: 0.8 },
    };
    let t = std::time::Instant::now();
    let mut ds = DirectShear::prepare(spec).unwrap();
    if let Ok(d) = std::env::var("DAMP") {
        ds.sim.config.damping = d.parse().unwrap();
    }
    if std::env::var("NOROT").is_ok() {
        ds.sim.config.rotation = false;
        for w in ds.sim.particles.omega.iter_mut() {
            *w = 0.0;
        }
    }
    println!(
        "prepared {} particles in {:.1}s, dt {:.3e}",
        ds.sim.particles.len(),
        t.elapsed().as_secs_f64(),
        ds.sim.dt
    );
    while ds.advance(20000).unwrap() != Phase::Finished {
        let r = ds.history.last().copied().unwrap_or_default();
        diag(&ds);
        balance(&ds);
        println!(
            "{:?} s={:.3} tau={:.3} sn={:.3} dn={:.4} cracks {}/{} step {} {:.0}s",
            ds.phase,
            r.shear_disp_mm,
            r.shear_stress_mpa,
            r.normal_stress_mpa,
            r.normal_disp_mm,
            r.cracks_tensile,
            r.cracks_shear,
            ds.sim.steps,
            t.elapsed().as_secs_f64()
        );
    }
    diag(&ds);
    println!("{:#?}", ds.summary());
    for r in ds.history.iter().step_by(10) {
        println!(
            "{:.3} {:.3} {:.4} {:.3}",
            r.shear_disp_mm, r.shear_stress_mpa, r.normal_disp_mm, r.normal_stress_mpa
        );
    }
}

#[allow(dead_code)]
pub fn diag(ds: &DirectShear) {
    use shearbox::state::Law;
    let cs = &ds.sim.contacts;
    let (mut fnsum, mut fssum, mut n, mut sliding) = (0.0, 0.0, 0, 0);
    let mut lin_cross = 0;
    for e in cs.smooth_joints.iter().filter(|e| e.alive) {
        let c = &cs.contacts[e.contact as usize];
        let (ri, rj) = (
            ds.sim.particles.radius[c.i as usize],
            ds.sim.particles.radius[c.j as usize],
        );
        let p = &ds.sim.config.joints[0];
        let a = p.area(ri, rj);
        let f = p.kn_per_area * a * e.state.un.max(0.0);
        fnsum += f * e.state.normal[1].abs();
        fssum += e.state.fs;
        n += 1;
        if (e.state.fs.abs() - p.friction * f).abs() < 1e-6 * f.max(1e-9) {
            sliding += 1;
        }
    }
    for c in cs.contacts.iter() {
        let g = (
            ds.sim.particles.group[c.i as usize],
            ds.sim.particles.group[c.j as usize],
        );
        if c.law == Law::Linear && g.0 != g.1 {
            lin_cross += 1;
        }
    }
    println!(
        "SJ alive {n}, sliding {sliding}, sum Fn {:.1} N (σn L = {:.1}), sum Fs {:.1}, linear cross-block {lin_cross}",
        fnsum,
        ds.spec.normal_stress_mpa * 1e6 * ds.spec.specimen.length_mm * 1e-3,
        fssum
    );
    for w in &ds.sim.walls.walls {
        println!(
            "  wall {} force {:?} contacts {}",
            w.name, w.force, w.active_contacts
        );
    }
}

#[allow(dead_code)]
pub fn balance(ds: &DirectShear) {
    use shearbox::step::ForceKind;
    let g = &ds.sim.particles.group;
    let mut by = std::collections::BTreeMap::<String, [f64; 2]>::new();
    ds.sim.for_each_force(|v| {
        let on_upper = g[v.on as usize] == 1;
        let from_upper = v.from.map(|f| g[f as usize] == 1);
        let (key, sign) = match (on_upper, from_upper) {
            (true, Some(false)) => (format!("{:?} lower->upper", v.kind), 1.0),
            (false, Some(true)) => (format!("{:?} lower->upper", v.kind), -1.0),
            (true, None) => (format!("wall->upper"), 1.0),
            _ => return,
        };
        let e = by.entry(key).or_insert([0.0; 2]);
        e[0] += sign * v.force[0];
        e[1] += sign * v.force[1];
    });
    let mut net = [0.0; 2];
    for k in 0..ds.sim.particles.len() {
        if g[k] == 1 {
            net[0] += ds.sim.particles.force[k][0];
            net[1] += ds.sim.particles.force[k][1];
        }
    }
    println!("upper block balance: {by:?} net unbalanced {net:?}");
}
