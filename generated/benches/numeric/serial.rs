//! Serial convention (URDF): `R_i = R_parent · Rot(a_i, q_i)`.
//!
//! - Kinematics: one world-frame recursion over the moving groups (rotation,
//!   pivot position, angular and linear velocity and acceleration), then each
//!   named point from its group.
//! - Inverse dynamics: the textbook recursive Newton–Euler algorithm in body
//!   frames (Luh–Walker–Paul; Featherstone's RNEA with the 10 inertial
//!   parameters `m, m c, Ī` about each body origin), gravity as a base
//!   acceleration `−g`.
//! - Mass matrix: the composite-rigid-body algorithm in body frames.
//! - Forward dynamics: CRBA, the bias torques by RNEA with `q̈ = 0`, and a
//!   fixed-size Cholesky solve.

use super::{Chain, Kinematics, Numeric, PointAt, Rot, Terms, GROUND};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

type V3 = Vector3<f64>;

/// Numeric reference for a serial layout with `N` coordinates, `P` named
/// points, `F` interaction points and `C` skin contacts.
pub(crate) struct Serial<const N: usize, const P: usize, const F: usize, const C: usize> {
    c: Chain<N, P, F, C>,
    /// Groups on the path from the ground to the end point's group.
    on_end_path: [bool; N],
}

impl<const N: usize, const P: usize, const F: usize, const C: usize> Serial<N, P, F, C> {
    pub(crate) fn new(c: Chain<N, P, F, C>) -> Self {
        let mut on_end_path = [false; N];
        let mut g = c.points[c.end].group().unwrap_or(GROUND);
        while g != GROUND {
            on_end_path[g] = true;
            g = c.parent[g];
        }
        Serial { c, on_end_path }
    }

    /// Geometric Jacobian of the end point: `[z_i × (p_E − p_i); z_i]`.
    pub(crate) fn end_jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        self.end_jacobian_with(&self.rotations(q))
    }

    #[inline(always)]
    fn end_jacobian_with(&self, rots: &[Rot; N]) -> SMatrix<f64, 6, N> {
        let c = &self.c;
        let mut rot = [Matrix3::identity(); N];
        let mut pos = [V3::zeros(); N];
        let mut z = [V3::zeros(); N];
        for i in 0..N {
            let e = rots[i];
            let p = c.parent[i];
            if p == GROUND {
                rot[i] = e.matrix();
                pos[i] = c.origin[i];
                z[i] = c.axis[i].vector();
            } else {
                let rp = rot[p];
                rot[i] = e.right_of(&rp);
                pos[i] = pos[p] + rp * c.origin[i];
                z[i] = c.axis[i].rotated_by(&rp);
            }
        }
        let end = match c.points[c.end] {
            PointAt::Ground(x) => x,
            PointAt::Pivot(g) => pos[g],
            PointAt::Offset(g, o) => pos[g] + rot[g] * o,
        };
        let mut j = SMatrix::<f64, 6, N>::zeros();
        for i in 0..N {
            if self.on_end_path[i] {
                let lin = z[i].cross(&(end - pos[i]));
                j.fixed_view_mut::<3, 1>(0, i).copy_from(&lin);
                j.fixed_view_mut::<3, 1>(3, i).copy_from(&z[i]);
            }
        }
        j
    }

    /// `g(q)`: RNEA with `q̇ = q̈ = 0`.
    pub(crate) fn gravity_torque(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        let z = SVector::zeros();
        self.pass::<false, false, true, true, false, false>(&self.rotations(q), &z, &z, &[V3::zeros(); F])
    }

    /// M, C q̇, g and the end Jacobian, the rotations computed once.
    pub(crate) fn dynamics_terms(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> Terms<N> {
        let e = self.rotations(q);
        let z = SVector::zeros();
        let nf = [V3::zeros(); F];
        Terms {
            mass_matrix: self.mass_matrix_with(&e),
            coriolis: self.pass::<true, false, false, true, false, false>(&e, qd, &z, &nf),
            gravity: self.pass::<false, false, true, true, false, false>(&e, &z, &z, &nf),
            end_jacobian: self.end_jacobian_with(&e),
        }
    }
}

impl<const N: usize, const P: usize, const F: usize, const C: usize> Numeric<N, P, F> for Serial<N, P, F, C> {
    #[inline(always)]
    fn rotations(&self, q: &SVector<f64, N>) -> [Rot; N] {
        std::array::from_fn(|i| self.c.axis[i].rotation(q[i]))
    }

    /// World-frame forward kinematics of every group (`V`: velocities, `A`:
    /// accelerations), then of every named point.
    #[inline(always)]
    fn fk<const V: bool, const A: bool>(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> Kinematics<P> {
        let c = &self.c;
        let mut rot = [Matrix3::identity(); N];
        let mut pos = [V3::zeros(); N];
        let mut w = [V3::zeros(); N];
        let mut vel = [V3::zeros(); N];
        let mut al = [V3::zeros(); N];
        let mut acc = [V3::zeros(); N];
        for i in 0..N {
            let e = c.axis[i].rotation(q[i]);
            let p = c.parent[i];
            if p == GROUND {
                rot[i] = e.matrix();
                pos[i] = c.origin[i];
                let z = c.axis[i].vector();
                if V || A {
                    w[i] = z * qd[i];
                }
                if A {
                    al[i] = z * qdd[i];
                }
            } else {
                let rp = rot[p];
                let off = rp * c.origin[i];
                rot[i] = e.right_of(&rp);
                pos[i] = pos[p] + off;
                let z = c.axis[i].rotated_by(&rp);
                if V || A {
                    let wp = w[p];
                    let zqd = z * qd[i];
                    w[i] = wp + zqd;
                    if V {
                        vel[i] = vel[p] + wp.cross(&off);
                    }
                    if A {
                        al[i] = al[p] + z * qdd[i] + wp.cross(&zqd);
                        acc[i] = acc[p] + al[p].cross(&off) + wp.cross(&wp.cross(&off));
                    }
                }
            }
        }
        let mut out =
            Kinematics { position: [V3::zeros(); P], velocity: [V3::zeros(); P], acceleration: [V3::zeros(); P] };
        for (k, at) in c.points.iter().enumerate() {
            match *at {
                PointAt::Ground(x) => out.position[k] = x,
                PointAt::Pivot(g) => {
                    out.position[k] = pos[g];
                    if V {
                        out.velocity[k] = vel[g];
                    }
                    if A {
                        out.acceleration[k] = acc[g];
                    }
                }
                PointAt::Offset(g, o) => {
                    let r = rot[g] * o;
                    out.position[k] = pos[g] + r;
                    if V {
                        out.velocity[k] = vel[g] + w[g].cross(&r);
                    }
                    if A {
                        out.acceleration[k] = acc[g] + al[g].cross(&r) + w[g].cross(&w[g].cross(&r));
                    }
                }
            }
        }
        out
    }

    /// One RNEA pass in body frames. `VEL`: velocity terms; `ACC`: `q̈` terms;
    /// `GRAV`: gravity; `INERTIAL`: the bodies' inertial forces (off for a
    /// pass that only maps applied forces); `SKIN`: skin friction at the
    /// contacts; `EXT`: `−forces` at the interaction points (needs world rotations).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn pass<
        const VEL: bool,
        const ACC: bool,
        const GRAV: bool,
        const INERTIAL: bool,
        const SKIN: bool,
        const EXT: bool,
    >(
        &self,
        e: &[Rot; N],
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
        forces: &[V3; F],
    ) -> SVector<f64, N> {
        let c = &self.c;
        let mut w = [V3::zeros(); N];
        let mut al = [V3::zeros(); N];
        let mut acc = [V3::zeros(); N];
        let mut vel = [V3::zeros(); N];
        let mut rw = [Matrix3::identity(); N];
        let mut f = [V3::zeros(); N];
        let mut n = [V3::zeros(); N];
        for i in 0..N {
            let p = c.parent[i];
            let a = &c.axis[i];
            let r = &c.origin[i];
            let (wp, alp, accp, vp) = if p == GROUND {
                let g0 = if GRAV { -c.gravity } else { V3::zeros() };
                (V3::zeros(), V3::zeros(), g0, V3::zeros())
            } else {
                (w[p], al[p], acc[p], vel[p])
            };
            // Parent origin's motion carried to this pivot, parent frame, then rotated.
            let mut acc_here = accp;
            if p != GROUND {
                if ACC || VEL {
                    acc_here += alp.cross(r);
                }
                if VEL {
                    acc_here += wp.cross(&wp.cross(r));
                }
            }
            acc[i] = e[i].apply_t(&acc_here);
            if VEL {
                let wl = e[i].apply_t(&wp);
                let zqd = a.scaled(qd[i]);
                w[i] = wl + zqd;
                al[i] = if ACC { e[i].apply_t(&alp) + a.scaled(qdd[i]) } else { e[i].apply_t(&alp) } + wl.cross(&zqd);
                if SKIN {
                    vel[i] = e[i].apply_t(&(vp + wp.cross(r)));
                }
            } else if ACC {
                al[i] = e[i].apply_t(&alp) + a.scaled(qdd[i]);
            }
            if EXT {
                rw[i] = if p == GROUND { e[i].matrix() } else { e[i].right_of(&rw[p]) };
            }
            if INERTIAL {
                let (m, h, ib) = (c.mass[i], &c.moment[i], &c.inertia[i]);
                let mut fi = acc[i] * m;
                let mut ni = h.cross(&acc[i]);
                if VEL || ACC {
                    fi += al[i].cross(h);
                    ni += ib * al[i];
                }
                if VEL {
                    fi += w[i].cross(&w[i].cross(h));
                    ni += w[i].cross(&(ib * w[i]));
                }
                f[i] = fi;
                n[i] = ni;
            }
        }
        if SKIN {
            for s in &c.contacts {
                if let Some(g) = s.at.group() {
                    let o = s.at.offset();
                    let fs = s.force(&(vel[g] + w[g].cross(&o)));
                    f[g] += fs;
                    n[g] += o.cross(&fs);
                }
            }
        }
        if EXT {
            for (at, force) in c.interaction.iter().zip(forces) {
                if let Some(g) = at.group() {
                    let fb = rw[g].tr_mul(force);
                    f[g] -= fb;
                    n[g] -= at.offset().cross(&fb);
                }
            }
        }
        let mut tau = SVector::<f64, N>::zeros();
        for i in (0..N).rev() {
            tau[i] = c.axis[i].dot(&n[i]);
            let p = c.parent[i];
            if p != GROUND {
                let fp = e[i].apply(&f[i]);
                f[p] += fp;
                n[p] += e[i].apply(&n[i]) + c.origin[i].cross(&fp);
            }
        }
        tau
    }

    /// The composite-rigid-body algorithm.
    #[inline(always)]
    fn mass_matrix_with(&self, e: &[Rot; N]) -> SMatrix<f64, N, N> {
        let c = &self.c;
        let mut m = c.mass;
        let mut h = c.moment;
        let mut ib = c.inertia;
        for i in (0..N).rev() {
            let p = c.parent[i];
            if p != GROUND {
                let r = &c.origin[i];
                let hr = e[i].apply(&h[i]);
                let ir = e[i].congruence(&ib[i]);
                let rh = r.dot(&hr);
                let rr = r.norm_squared();
                let rhm = hr * r.transpose();
                ib[p] += ir + Matrix3::from_diagonal_element(2.0 * rh + m[i] * rr)
                    - rhm
                    - rhm.transpose()
                    - (r * r.transpose()) * m[i];
                h[p] += hr + r * m[i];
                m[p] += m[i];
            }
        }
        let mut out = SMatrix::<f64, N, N>::zeros();
        for i in 0..N {
            let a = &c.axis[i];
            let mut f = a.cross(&h[i]);
            let mut n = a.rotated_by(&ib[i]);
            out[(i, i)] = a.dot(&n);
            let mut j = i;
            while c.parent[j] != GROUND {
                let fe = e[j].apply(&f);
                n = e[j].apply(&n) + c.origin[j].cross(&fe);
                f = fe;
                j = c.parent[j];
                let mij = c.axis[j].dot(&n);
                out[(i, j)] = mij;
                out[(j, i)] = mij;
            }
        }
        out
    }

    #[inline(always)]
    fn joint_friction(&self, qd: &SVector<f64, N>) -> SVector<f64, N> {
        SVector::from_fn(|i, _| self.c.friction[i].torque(qd[i]))
    }
}
