//! Gather and integrate: each particle sums its pair forces in a fixed order (see
//! `PairIndex`), adds walls and gravity, applies local non-viscous damping and advances by
//! explicit central differences (velocities at half steps, positions at whole steps).

use rayon::prelude::*;

use super::forces::PairOut;
use super::pair_index::{ChunkIndex, PairIndex};
use crate::state::ParticleSet;

pub struct IntegrateInputs<'a> {
    pub contacts: &'a PairIndex,
    pub contact_out: &'a [PairOut],
    pub bonds: &'a PairIndex,
    pub bond_out: &'a [PairOut],
    pub ext_f: &'a [[f64; 2]],
    pub ext_m: &'a [f64],
    pub pos_ref: &'a [[f64; 2]],
    pub dt: f64,
    pub damping: f64,
    pub gravity: Option<[f64; 2]>,
    pub rotation: bool,
    pub energy: bool,
    pub damping_frames: &'a [[f64; 2]],
}

#[derive(Clone, Copy, Debug, Default)]
pub struct IntegrateSums {
    /// Largest squared displacement since the last neighbour rebuild.
    pub max_disp2: f64,
    /// ½ m v(t−Δt/2)·v(t+Δt/2): the kinetic energy that makes leapfrog's energy balance
    /// exact for linear springs.
    pub kinetic: f64,
    pub damping_work: f64,
    /// Work of the damping forces on the motion of their frames (see `StepConfig`).
    pub frame_work: f64,
    pub gravity_work: f64,
    /// First particle whose new state is not finite, if any.
    pub non_finite: Option<usize>,
}

impl IntegrateSums {
    fn add(mut self, o: IntegrateSums) -> Self {
        self.max_disp2 = self.max_disp2.max(o.max_disp2);
        self.kinetic += o.kinetic;
        self.damping_work += o.damping_work;
        self.frame_work += o.frame_work;
        self.gravity_work += o.gravity_work;
        self.non_finite = self.non_finite.or(o.non_finite);
        self
    }
}

#[inline(always)]
fn damped(f: f64, v: f64, alpha: f64) -> f64 {
    // F − α|F| sign(v); sign(0) = 0 so a particle at rest feels no damping. Without
    // branches: the sign of a jiggling particle's velocity is a coin toss, and three
    // mispredicted branches per particle cost more than the rest of its update. The
    // product by ±1 or 0 is exact, so this is bit-identical to the branching form.
    // The sign as a choice between ±1 (copied from v) and 0: four instructions against
    // the conversions of two comparisons; the same three values.
    let sign = if v == 0.0 || v.is_nan() {
        0.0
    } else {
        1.0f64.copysign(v)
    };
    f - alpha * f.abs() * sign
}

/// Adds to the force and moment of particle `k` of a chunk the terms of its pairs in
/// `index`, in pair order (as `i`, then as `j`), whatever the chunking: the sum's order is
/// fixed, so its bits are.
#[inline(always)]
fn gather(index: &ChunkIndex, out: &[PairOut], k: usize, f: &mut [f64; 2], m: &mut f64) {
    for o in &out[index.as_i(k)] {
        f[0] -= o.f[0];
        f[1] -= o.f[1];
        *m += o.mi;
    }
    for &cj in index.as_j(k) {
        let o = &out[cj as usize];
        f[0] += o.f[0];
        f[1] += o.f[1];
        *m += o.mj;
    }
}

pub fn run(p: &mut ParticleSet, inp: &IntegrateInputs) -> IntegrateSums {
    let ParticleSet {
        pos,
        vel,
        omega,
        force,
        moment,
        inv_mass,
        inv_inertia,
        mass,
        group,
        ..
    } = p;
    let group = &*group;
    let (inv_mass, inv_inertia, mass) = (&*inv_mass, &*inv_inertia, &*mass);
    let chunk = super::parallel::chunk();
    type Chunk<'a> = (
        usize,
        (
            (
                ((&'a mut [[f64; 2]], &'a mut [[f64; 2]]), &'a mut [f64]),
                &'a mut [[f64; 2]],
            ),
            &'a mut [f64],
        ),
    );
    let n = pos.len();
    let fixed = Fixed {
        inv_mass,
        inv_inertia,
        mass,
        group,
    };
    let work = |(c, ((((xs, vs), ws), fs), ms)): Chunk| {
        integrate_chunk(c * chunk, xs, vs, ws, fs, ms, &fixed, inp)
    };
    let parts: Vec<IntegrateSums> = if super::parallel::serial(n) {
        pos.chunks_mut(chunk)
            .zip(vel.chunks_mut(chunk))
            .zip(omega.chunks_mut(chunk))
            .zip(force.chunks_mut(chunk))
            .zip(moment.chunks_mut(chunk))
            .enumerate()
            .map(work)
            .collect()
    } else {
        pos.par_chunks_mut(chunk)
            .zip(vel.par_chunks_mut(chunk))
            .zip(omega.par_chunks_mut(chunk))
            .zip(force.par_chunks_mut(chunk))
            .zip(moment.par_chunks_mut(chunk))
            .with_min_len(super::parallel::min_chunks_per_task())
            .enumerate()
            .map(work)
            .collect()
    };
    parts
        .into_iter()
        .fold(IntegrateSums::default(), IntegrateSums::add)
}

/// The particles' arrays a step reads and does not change.
struct Fixed<'a> {
    inv_mass: &'a [f64],
    inv_inertia: &'a [f64],
    mass: &'a [f64],
    group: &'a [u16],
}

super::simd::hot_loop! {
/// The particles of one chunk, the first of which is particle `base`.
#[allow(clippy::too_many_arguments)]
fn integrate_chunk(
    base: usize,
    xs: &mut [[f64; 2]],
    vs: &mut [[f64; 2]],
    ws: &mut [f64],
    fs: &mut [[f64; 2]],
    ms: &mut [f64],
    fixed: &Fixed,
    inp: &IntegrateInputs,
) -> IntegrateSums {
    let Fixed {
        inv_mass,
        inv_inertia,
        mass,
        group,
    } = *fixed;
    let has_bonds = !inp.bond_out.is_empty();
    // Every per-particle array cut to the chunk, as `forces::Motion` cuts a pair's: the
    // loop's index is then in range of each by its own bound, and the loads below need no
    // check each.
    let len = xs.len();
    let own = base..base + len;
    let (vs, ws, fs, ms) = (&mut vs[..len], &mut ws[..len], &mut fs[..len], &mut ms[..len]);
    let (ext_f, ext_m, pos_ref) = (
        &inp.ext_f[own.clone()],
        &inp.ext_m[own.clone()],
        &inp.pos_ref[own.clone()],
    );
    let (inv_mass, inv_inertia, mass, group) = (
        &inv_mass[own.clone()],
        &inv_inertia[own.clone()],
        &mass[own.clone()],
        &group[own],
    );
    let contacts = inp.contacts.chunk(base, len);
    let bonds = has_bonds.then(|| inp.bonds.chunk(base, len));
    let mut s = IntegrateSums::default();
    for k in 0..len {
        let q = base + k;
        let mut f = ext_f[k];
        let mut m = ext_m[k];
        gather(&contacts, inp.contact_out, k, &mut f, &mut m);
        if let Some(bonds) = &bonds {
            gather(bonds, inp.bond_out, k, &mut f, &mut m);
        }
        if let Some(g) = inp.gravity {
            f[0] += mass[k] * g[0];
            f[1] += mass[k] * g[1];
        }
        fs[k] = f;
        ms[k] = m;
        let im = inv_mass[k];
        let v_old = vs[k];
        let frame = if inp.damping > 0.0 {
            inp.damping_frames
                .get(group[k] as usize)
                .copied()
                .unwrap_or([0.0; 2])
        } else {
            [0.0; 2]
        };
        let fd = if inp.damping > 0.0 {
            [
                damped(f[0], v_old[0] - frame[0], inp.damping),
                damped(f[1], v_old[1] - frame[1], inp.damping),
            ]
        } else {
            f
        };
        let v_new = [
            v_old[0] + fd[0] * im * inp.dt,
            v_old[1] + fd[1] * im * inp.dt,
        ];
        vs[k] = v_new;
        let x = &mut xs[k];
        x[0] += v_new[0] * inp.dt;
        x[1] += v_new[1] * inp.dt;
        let r = pos_ref[k];
        let d2 = (x[0] - r[0]).powi(2) + (x[1] - r[1]).powi(2);
        s.max_disp2 = s.max_disp2.max(d2);
        if !(x[0].is_finite() && x[1].is_finite() && v_new[0].is_finite() && v_new[1].is_finite())
            && s.non_finite.is_none()
        {
            s.non_finite = Some(q);
        }
        let (mut w_new, mut w_old, mut md) = (0.0, 0.0, 0.0);
        if inp.rotation {
            w_old = ws[k];
            md = if inp.damping > 0.0 {
                damped(m, w_old, inp.damping)
            } else {
                m
            };
            w_new = w_old + md * inv_inertia[k] * inp.dt;
            ws[k] = w_new;
            if !w_new.is_finite() && s.non_finite.is_none() {
                s.non_finite = Some(q);
            }
        }
        if inp.energy && im > 0.0 {
            let vm = [0.5 * (v_old[0] + v_new[0]), 0.5 * (v_old[1] + v_new[1])];
            s.kinetic += 0.5 / im * (v_old[0] * v_new[0] + v_old[1] * v_new[1]);
            // The damping force dissipates on the velocity relative to its frame;
            // on the frame's own motion it exchanges work with whatever drives
            // the frame (the shear box), which the ledger books as boundary work.
            let d = [fd[0] - f[0], fd[1] - f[1]];
            s.damping_work += (d[0] * (vm[0] - frame[0]) + d[1] * (vm[1] - frame[1])) * inp.dt;
            s.frame_work += (d[0] * frame[0] + d[1] * frame[1]) * inp.dt;
            if let Some(g) = inp.gravity {
                s.gravity_work += mass[k] * (g[0] * vm[0] + g[1] * vm[1]) * inp.dt;
            }
            if inp.rotation && inv_inertia[k] > 0.0 {
                s.kinetic += 0.5 / inv_inertia[k] * w_old * w_new;
                s.damping_work += (md - m) * 0.5 * (w_old + w_new) * inp.dt;
            }
        }
    }
    s
}
}

#[cfg(test)]
mod tests {
    use super::damped;

    #[test]
    fn branchless_damping_is_bit_identical_to_the_branching_rule() {
        let branching = |f: f64, v: f64, a: f64| {
            if v > 0.0 {
                f - a * f.abs()
            } else if v < 0.0 {
                f + a * f.abs()
            } else {
                f
            }
        };
        let values = [0.0, -0.0, 1e-300, -3.7, 2.5e6, -1e-12, 0.1, 7.0 / 3.0];
        for &f in &values {
            // A velocity that is not a number has no sign either (the step stops on it).
            for &v in values.iter().chain(&[f64::NAN]) {
                for a in [0.0, 0.3, 0.7, 1.0] {
                    let (x, y) = (damped(f, v, a), branching(f, v, a));
                    assert_eq!(x.to_bits(), y.to_bits(), "f {f} v {v} α {a}: {x} vs {y}");
                }
            }
        }
    }
}
