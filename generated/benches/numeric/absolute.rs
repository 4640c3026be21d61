//! Absolute convention (the paper's eqs. 11–65): a revolute joint sets its
//! group's orientation `R_i = Rot(a_i, q_i)` about a ground-fixed axis, so
//! `ω_i = a_i q̇_i`, `α_i = a_i q̈_i`, and `q_i` rotates only the segments of
//! group `i` (its link and connector vectors, from pivot `i` to pivot `i + 1`).
//!
//! The partial velocity of a point of group `k` with respect to `q̇_i` is
//! `a_i × L_i` (`L_i` the world vector pivot `i` → pivot `i + 1`) for `i < k`
//! and `a_k × (x − p_k)` for `i = k`, so the projected Newton–Euler equations
//! (Kane / d'Alembert: `τ = Σ J_vᵀ m (a − g) + J_ωᵀ (I α + ω × I ω)`) reduce
//! to one forward sweep of pivot accelerations and one backward sweep of the
//! force carried beyond each group:
//!
//! `τ_i = J_i q̈_i + a_i · (h_i × ä_i) + a_i · (L_i × F_{>i})`,
//!
//! with `J_i = a_iᵀ Ī_i a_i` (inertia about the pivot, constant because
//! `R_i a_i = a_i`), `h_i` the first moment about the pivot, `ä_i` the pivot's
//! acceleration minus `g`, and `F_{>i}` the d'Alembert force of the groups
//! beyond. The mass matrix is `M_ii = J_i + m_{>i} |a_i × L_i|²` (constant) and
//! `M_ij = (a_i × L_i) · (a_j × H_j)` for `i < j`, `H_j = h_j + m_{>j} L_j`.
//! Serial chains of groups only (asserted).

use super::{Chain, Kinematics, Numeric, PointAt, Rot, Terms, GROUND};
use nalgebra::{SMatrix, SVector, Vector3};

type V3 = Vector3<f64>;

/// Numeric reference for an absolute-convention serial layout.
pub(crate) struct Absolute<const N: usize, const P: usize, const F: usize, const C: usize> {
    c: Chain<N, P, F, C>,
    /// Pivot of group 0, ground frame.
    base: V3,
    /// Pivot `i` → pivot `i + 1`, group `i` frame (zero for the last group).
    link: [V3; N],
    /// `a_i × L_i`, group frame.
    a_link: [V3; N],
    /// `a_i × H_i`, group frame.
    a_h: [V3; N],
    /// `a_iᵀ Ī_i a_i`.
    axial: [f64; N],
    /// Constant diagonal of M.
    diagonal: [f64; N],
    /// `H_i = h_i + m_{>i} L_i`, group frame.
    h_beyond: [V3; N],
}

impl<const N: usize, const P: usize, const F: usize, const C: usize> Absolute<N, P, F, C> {
    pub(crate) fn new(c: Chain<N, P, F, C>) -> Self {
        for i in 0..N {
            assert_eq!(c.parent[i], if i == 0 { GROUND } else { i - 1 }, "a serial chain of groups");
        }
        let base = c.origin[0];
        let link: [V3; N] = std::array::from_fn(|i| if i + 1 < N { c.origin[i + 1] } else { V3::zeros() });
        let beyond: [f64; N] = std::array::from_fn(|i| c.mass[i + 1..].iter().sum());
        let h_beyond: [V3; N] = std::array::from_fn(|i| c.moment[i] + link[i] * beyond[i]);
        let axial: [f64; N] = std::array::from_fn(|i| {
            let a = c.axis[i].vector();
            a.dot(&(c.inertia[i] * a))
        });
        let a_link: [V3; N] = std::array::from_fn(|i| c.axis[i].cross(&link[i]));
        let a_h = std::array::from_fn(|i| c.axis[i].cross(&h_beyond[i]));
        let diagonal = std::array::from_fn(|i| axial[i] + beyond[i] * a_link[i].norm_squared());
        Absolute { c, base, link, a_link, a_h, axial, diagonal, h_beyond }
    }

    /// Columns `a_i × L_i` before the end point's group, `a_k × (x_E − p_k)` at
    /// it; the end body's angular velocity is `a_k q̇_k`.
    pub(crate) fn end_jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        let c = &self.c;
        let mut j = SMatrix::<f64, 6, N>::zeros();
        let Some(g) = c.points[c.end].group() else { return j };
        for i in 0..g {
            let col = c.axis[i].rotation(q[i]).apply(&self.a_link[i]);
            j.fixed_view_mut::<3, 1>(0, i).copy_from(&col);
        }
        let o = c.points[c.end].offset();
        let r = c.axis[g].rotation(q[g]).apply(&o);
        j.fixed_view_mut::<3, 1>(0, g).copy_from(&c.axis[g].cross(&r));
        j.fixed_view_mut::<3, 1>(3, g).copy_from(&c.axis[g].vector());
        j
    }

    /// [`Self::end_jacobian`] from precomputed rotations.
    #[inline(always)]
    fn end_jacobian_with(&self, e: &[Rot; N]) -> SMatrix<f64, 6, N> {
        let c = &self.c;
        let mut j = SMatrix::<f64, 6, N>::zeros();
        let Some(g) = c.points[c.end].group() else { return j };
        for (i, (ei, al)) in e.iter().zip(&self.a_link).take(g).enumerate() {
            j.fixed_view_mut::<3, 1>(0, i).copy_from(&ei.apply(al));
        }
        let r = e[g].apply(&c.points[c.end].offset());
        j.fixed_view_mut::<3, 1>(0, g).copy_from(&c.axis[g].cross(&r));
        j.fixed_view_mut::<3, 1>(3, g).copy_from(&c.axis[g].vector());
        j
    }

    /// `g_i = a_i · (g × R_i H_i)`.
    pub(crate) fn gravity_torque(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        let g = self.c.gravity;
        SVector::from_fn(|i, _| {
            let hw = self.c.axis[i].rotation(q[i]).apply(&self.h_beyond[i]);
            self.c.axis[i].dot(&g.cross(&hw))
        })
    }

    /// M, C q̇, g and the end Jacobian, the rotations computed once.
    pub(crate) fn dynamics_terms(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> Terms<N> {
        let e = self.rotations(q);
        let z = SVector::zeros();
        let g = self.c.gravity;
        Terms {
            mass_matrix: self.mass_matrix_with(&e),
            coriolis: self.pass::<true, false, false, true, false, false>(&e, qd, &z, &[V3::zeros(); F]),
            gravity: SVector::from_fn(|i, _| self.c.axis[i].dot(&g.cross(&e[i].apply(&self.h_beyond[i])))),
            end_jacobian: self.end_jacobian_with(&e),
        }
    }
}

impl<const N: usize, const P: usize, const F: usize, const C: usize> Numeric<N, P, F> for Absolute<N, P, F, C> {
    #[inline(always)]
    fn rotations(&self, q: &SVector<f64, N>) -> [Rot; N] {
        std::array::from_fn(|i| self.c.axis[i].rotation(q[i]))
    }

    #[inline(always)]
    fn fk<const V: bool, const A: bool>(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> Kinematics<P> {
        let c = &self.c;
        let e = self.rotations(q);
        let mut pos = [V3::zeros(); N];
        let mut vel = [V3::zeros(); N];
        let mut acc = [V3::zeros(); N];
        let (mut x, mut v, mut a) = (self.base, V3::zeros(), V3::zeros());
        for i in 0..N {
            pos[i] = x;
            vel[i] = v;
            acc[i] = a;
            if i + 1 < N {
                let l = e[i].apply(&self.link[i]);
                x += l;
                let al = c.axis[i].cross(&l);
                if V {
                    v += al * qd[i];
                }
                if A {
                    a += al * qdd[i] + c.axis[i].cross(&al) * (qd[i] * qd[i]);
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
                    let r = e[g].apply(&o);
                    out.position[k] = pos[g] + r;
                    let ar = c.axis[g].cross(&r);
                    if V {
                        out.velocity[k] = vel[g] + ar * qd[g];
                    }
                    if A {
                        out.acceleration[k] = acc[g] + ar * qdd[g] + c.axis[g].cross(&ar) * (qd[g] * qd[g]);
                    }
                }
            }
        }
        out
    }

    /// One projected Newton–Euler pass; the flags as in the serial RNEA.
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
        let mut tau = SVector::<f64, N>::zeros();
        let mut force = [V3::zeros(); N];
        let mut lw = [V3::zeros(); N];
        let mut pivot_vel = [V3::zeros(); N];
        let mut acc = if GRAV { -c.gravity } else { V3::zeros() };
        let mut vel = V3::zeros();
        for i in 0..N {
            let a = &c.axis[i];
            let qd2 = qd[i] * qd[i];
            if INERTIAL {
                let hw = e[i].apply(&c.moment[i]);
                let mut fi = acc * c.mass[i];
                let ah = a.cross(&hw);
                if ACC {
                    fi += ah * qdd[i];
                }
                if VEL {
                    fi += a.cross(&ah) * qd2;
                }
                force[i] = fi;
                let mut t = a.dot(&hw.cross(&acc));
                if ACC {
                    t += self.axial[i] * qdd[i];
                }
                tau[i] = t;
            }
            if SKIN {
                pivot_vel[i] = vel;
            }
            if i + 1 < N {
                let l = e[i].apply(&self.link[i]);
                lw[i] = l;
                let al = a.cross(&l);
                if ACC {
                    acc += al * qdd[i];
                }
                if VEL {
                    acc += a.cross(&al) * qd2;
                }
                if SKIN {
                    vel += al * qd[i];
                }
            }
        }
        if SKIN {
            for s in &c.contacts {
                if let Some(g) = s.at.group() {
                    let r = e[g].apply(&s.at.offset());
                    let ar = c.axis[g].cross(&r);
                    let fs = s.force(&(pivot_vel[g] + ar * qd[g]));
                    force[g] += fs;
                    tau[g] += ar.dot(&fs);
                }
            }
        }
        if EXT {
            for (at, fx) in c.interaction.iter().zip(forces) {
                if let Some(g) = at.group() {
                    let r = e[g].apply(&at.offset());
                    force[g] -= fx;
                    tau[g] -= c.axis[g].cross(&r).dot(fx);
                }
            }
        }
        let mut beyond = V3::zeros();
        for i in (0..N).rev() {
            tau[i] += c.axis[i].dot(&lw[i].cross(&beyond));
            beyond += force[i];
        }
        tau
    }

    #[inline(always)]
    fn mass_matrix_with(&self, e: &[Rot; N]) -> SMatrix<f64, N, N> {
        let u: [V3; N] = std::array::from_fn(|i| e[i].apply(&self.a_link[i]));
        let v: [V3; N] = std::array::from_fn(|j| e[j].apply(&self.a_h[j]));
        let mut m = SMatrix::<f64, N, N>::zeros();
        for j in 0..N {
            m[(j, j)] = self.diagonal[j];
            for i in 0..j {
                let x = u[i].dot(&v[j]);
                m[(i, j)] = x;
                m[(j, i)] = x;
            }
        }
        m
    }

    #[inline(always)]
    fn joint_friction(&self, qd: &SVector<f64, N>) -> SVector<f64, N> {
        SVector::from_fn(|i, _| self.c.friction[i].torque(qd[i]))
    }
}
