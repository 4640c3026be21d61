//! Fast numeric references for the runtime benchmark: textbook recursive
//! algorithms over nalgebra fixed-size types, written for speed (no allocation
//! in the timed path, per-robot data precomputed once from the [`Layout`] at a
//! size preset, fixed joints lumped into the moving body that carries them, as
//! Pinocchio's URDF parser does, and joint rotations about ±x, ±y, ±z
//! specialized). They read only the layout's data — never the symbolic model,
//! programs or emitted code — so agreement with the emitted functions is an
//! outside check and the timing comparison is of equal work.
//!
//! - [`serial`]: serial convention (URDF): body-frame RNEA, CRBA, world-frame
//!   forward kinematics, geometric Jacobian, CRBA + Cholesky forward dynamics.
//! - [`absolute`]: the paper's absolute convention (each revolute joint sets
//!   its body's orientation about a ground-fixed axis): a recursive projected
//!   Newton–Euler pass, an O(n²) composite mass matrix, forward kinematics.

pub(crate) mod absolute;
pub(crate) mod serial;

use modelgen::layout::{JointKind, Layout};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Parent index of a group attached to the ground.
pub(crate) const GROUND: usize = usize::MAX;

/// A revolute joint's axis: one of ±x, ±y, ±z (the sign folded into `sin`),
/// or a general unit vector (Rodrigues' formula).
#[derive(Debug, Clone, Copy)]
pub(crate) enum Axis {
    /// `sign · e_k`.
    Aligned { k: usize, sign: f64 },
    /// Any unit vector.
    General(Vector3<f64>),
}

impl Axis {
    fn new(a: &Vector3<f64>) -> Axis {
        for k in 0..3 {
            let others = (0..3).filter(|&i| i != k).all(|i| a[i] == 0.0);
            if others && (a[k] == 1.0 || a[k] == -1.0) {
                return Axis::Aligned { k, sign: a[k] };
            }
        }
        Axis::General(*a)
    }

    /// The unit vector.
    #[inline(always)]
    pub(crate) fn vector(&self) -> Vector3<f64> {
        match *self {
            Axis::Aligned { k, sign } => {
                let mut v = Vector3::zeros();
                v[k] = sign;
                v
            }
            Axis::General(a) => a,
        }
    }

    /// `x · a`.
    #[inline(always)]
    pub(crate) fn scaled(&self, x: f64) -> Vector3<f64> {
        match *self {
            Axis::Aligned { k, sign } => {
                let mut v = Vector3::zeros();
                v[k] = sign * x;
                v
            }
            Axis::General(a) => a * x,
        }
    }

    /// `a · v`.
    #[inline(always)]
    pub(crate) fn dot(&self, v: &Vector3<f64>) -> f64 {
        match *self {
            Axis::Aligned { k, sign } => sign * v[k],
            Axis::General(a) => a.dot(v),
        }
    }

    /// `a × v`.
    #[inline(always)]
    pub(crate) fn cross(&self, v: &Vector3<f64>) -> Vector3<f64> {
        match *self {
            Axis::Aligned { k, sign } => match k {
                0 => Vector3::new(0.0, -sign * v.z, sign * v.y),
                1 => Vector3::new(sign * v.z, 0.0, -sign * v.x),
                _ => Vector3::new(-sign * v.y, sign * v.x, 0.0),
            },
            Axis::General(a) => a.cross(v),
        }
    }

    /// `R a` for a rotation matrix `R` (a column of `R` when aligned).
    #[inline(always)]
    pub(crate) fn rotated_by(&self, r: &Matrix3<f64>) -> Vector3<f64> {
        match *self {
            Axis::Aligned { k, sign } => r.column(k) * sign,
            Axis::General(a) => r * a,
        }
    }

    /// The rotation by angle `q` about this axis.
    #[inline(always)]
    pub(crate) fn rotation(&self, q: f64) -> Rot {
        let (s, c) = q.sin_cos();
        match *self {
            Axis::Aligned { k, sign } => Rot { k, s: sign * s, c, general: None },
            Axis::General(a) => Rot { k: 3, s, c, general: Some(a) },
        }
    }
}

/// A rotation `E = Rot(axis, q)`, applied without forming a matrix.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Rot {
    k: usize,
    s: f64,
    c: f64,
    general: Option<Vector3<f64>>,
}

impl Rot {
    /// `E v`.
    #[inline(always)]
    pub(crate) fn apply(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let (s, c) = (self.s, self.c);
        match self.k {
            0 => Vector3::new(v.x, c * v.y - s * v.z, s * v.y + c * v.z),
            1 => Vector3::new(c * v.x + s * v.z, v.y, c * v.z - s * v.x),
            2 => Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z),
            _ => {
                let a = self.general.unwrap_or_default();
                v * c + a.cross(v) * s + a * ((1.0 - c) * a.dot(v))
            }
        }
    }

    /// `Eᵀ v`.
    #[inline(always)]
    pub(crate) fn apply_t(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let (s, c) = (self.s, self.c);
        match self.k {
            0 => Vector3::new(v.x, c * v.y + s * v.z, c * v.z - s * v.y),
            1 => Vector3::new(c * v.x - s * v.z, v.y, c * v.z + s * v.x),
            2 => Vector3::new(c * v.x + s * v.y, c * v.y - s * v.x, v.z),
            _ => {
                let a = self.general.unwrap_or_default();
                v * c - a.cross(v) * s + a * ((1.0 - c) * a.dot(v))
            }
        }
    }

    /// `R E` (two columns of `R` mixed when aligned).
    #[inline(always)]
    pub(crate) fn right_of(&self, r: &Matrix3<f64>) -> Matrix3<f64> {
        let (s, c) = (self.s, self.c);
        let mut out = *r;
        let (i, j) = match self.k {
            0 => (1, 2),
            1 => (2, 0),
            2 => (0, 1),
            _ => return r * self.matrix(),
        };
        // Rot_k has columns e_i → c e_i + s e_j, e_j → −s e_i + c e_j.
        for row in 0..3 {
            let (a, b) = (r[(row, i)], r[(row, j)]);
            out[(row, i)] = c * a + s * b;
            out[(row, j)] = c * b - s * a;
        }
        out
    }

    /// `E` as a matrix.
    pub(crate) fn matrix(&self) -> Matrix3<f64> {
        Matrix3::from_columns(&[self.apply(&Vector3::x()), self.apply(&Vector3::y()), self.apply(&Vector3::z())])
    }

    /// `E S Eᵀ` for a symmetric `S`.
    #[inline(always)]
    pub(crate) fn congruence(&self, m: &Matrix3<f64>) -> Matrix3<f64> {
        let (s, c) = (self.s, self.c);
        let (i, j) = match self.k {
            0 => (1, 2),
            1 => (2, 0),
            2 => (0, 1),
            _ => {
                let e = self.matrix();
                return e * m * e.transpose();
            }
        };
        let k = 3 - i - j;
        // Rows/columns i and j mix as (i, j) → (c i − s j, s i + c j); k is unchanged.
        let (mii, mjj, mij) = (m[(i, i)], m[(j, j)], m[(i, j)]);
        let (mik, mjk) = (m[(i, k)], m[(j, k)]);
        let (cc, ss, cs) = (c * c, s * s, c * s);
        let mut out = *m;
        out[(i, i)] = cc * mii - 2.0 * cs * mij + ss * mjj;
        out[(j, j)] = ss * mii + 2.0 * cs * mij + cc * mjj;
        let oij = cs * (mii - mjj) + (cc - ss) * mij;
        out[(i, j)] = oij;
        out[(j, i)] = oij;
        let oik = c * mik - s * mjk;
        let ojk = s * mik + c * mjk;
        out[(i, k)] = oik;
        out[(k, i)] = oik;
        out[(j, k)] = ojk;
        out[(k, j)] = ojk;
        out
    }
}

/// Where a named point sits: on the ground, at a group's pivot, or offset
/// from it (group frame).
#[derive(Debug, Clone, Copy)]
pub(crate) enum PointAt {
    /// Fixed in the ground frame.
    Ground(Vector3<f64>),
    /// At the pivot of the group.
    Pivot(usize),
    /// At `offset` from the group's pivot, group frame.
    Offset(usize, Vector3<f64>),
}

impl PointAt {
    pub(crate) fn group(&self) -> Option<usize> {
        match *self {
            PointAt::Ground(_) => None,
            PointAt::Pivot(g) | PointAt::Offset(g, _) => Some(g),
        }
    }
    pub(crate) fn offset(&self) -> Vector3<f64> {
        match *self {
            PointAt::Ground(v) | PointAt::Offset(_, v) => v,
            PointAt::Pivot(_) => Vector3::zeros(),
        }
    }
}

/// Joint friction `b q̇ + fc s(q̇)`, `s = tanh(q̇ / v)` or `sign(q̇)`.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct JointFriction {
    pub(crate) viscous: f64,
    pub(crate) coulomb: f64,
    /// `1 / v`, or `None` for `sign`.
    pub(crate) inv_smooth: Option<f64>,
}

impl JointFriction {
    #[inline(always)]
    pub(crate) fn torque(&self, qd: f64) -> f64 {
        let s = match self.inv_smooth {
            Some(k) => (qd * k).tanh(),
            None => {
                if qd > 0.0 {
                    1.0
                } else if qd < 0.0 {
                    -1.0
                } else {
                    0.0
                }
            }
        };
        self.viscous * qd + self.coulomb * s
    }
}

/// Skin friction at a point: force `c v + f v / sqrt(|v|² + s²)` along its velocity.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SkinContact {
    pub(crate) at: PointAt,
    pub(crate) viscous: f64,
    pub(crate) coulomb: f64,
    pub(crate) smooth_sq: f64,
}

impl SkinContact {
    #[inline(always)]
    pub(crate) fn force(&self, v: &Vector3<f64>) -> Vector3<f64> {
        v * (self.viscous + self.coulomb / (v.norm_squared() + self.smooth_sq).sqrt())
    }
}

/// A layout at one preset, reduced to moving groups: group `i` is the body
/// moved by coordinate `i` together with the bodies fixed to it.
#[derive(Debug, Clone)]
pub(crate) struct Chain<const N: usize, const P: usize, const F: usize, const C: usize> {
    /// Parent group of each group ([`GROUND`] for the ground); `parent[i] < i`.
    pub(crate) parent: [usize; N],
    /// Joint axes (parent frame = own frame for the serial convention; ground
    /// frame for the absolute one).
    pub(crate) axis: [Axis; N],
    /// Pivot of group `i` from its parent's pivot, parent group frame [m].
    pub(crate) origin: [Vector3<f64>; N],
    /// Lumped mass of each group [kg].
    pub(crate) mass: [f64; N],
    /// First moment `m c` about the pivot, group frame [kg m].
    pub(crate) moment: [Vector3<f64>; N],
    /// Rotational inertia about the pivot, group frame [kg m²].
    pub(crate) inertia: [Matrix3<f64>; N],
    /// Gravity, ground frame [m/s²].
    pub(crate) gravity: Vector3<f64>,
    /// The named points, in layout order.
    pub(crate) points: [PointAt; P],
    /// The end point's index.
    pub(crate) end: usize,
    /// Joint friction per coordinate.
    pub(crate) friction: [JointFriction; N],
    /// Interaction points (where `forces[j]` acts).
    pub(crate) interaction: [PointAt; F],
    /// Skin-friction contacts.
    pub(crate) contacts: [SkinContact; C],
}

impl<const N: usize, const P: usize, const F: usize, const C: usize> Chain<N, P, F, C> {
    /// Reduces `layout` at preset `size` (by name).
    pub(crate) fn from_layout(layout: &Layout, size: &str) -> Self {
        let size = layout.size(size).unwrap_or_else(|| panic!("no size preset `{size}`"));
        let values = layout.parameter_values(size);
        let ev = |e: &modelgen::layout::ParamExpr| e.eval(&values);
        let ev3 = |v: &[modelgen::layout::ParamExpr; 3]| Vector3::new(ev(&v[0]), ev(&v[1]), ev(&v[2]));
        assert_eq!(layout.dof(), N, "DOF");
        assert_eq!(layout.points.len(), P, "points");
        assert_eq!(layout.interaction_points.len(), F, "interaction points");
        assert_eq!(layout.contacts.len(), C, "contacts");

        // Group of each body and the body origin's offset from the group pivot.
        let nb = layout.bodies();
        let mut group = vec![None; nb];
        let mut offset = vec![Vector3::zeros(); nb];
        let mut parent = [GROUND; N];
        let mut axis = [Axis::Aligned { k: 0, sign: 1.0 }; N];
        let mut origin = [Vector3::zeros(); N];
        let mut friction = [JointFriction::default(); N];
        for (j, joint) in layout.joints.iter().enumerate() {
            let body = j + 1;
            let o = ev3(&joint.origin);
            match joint.kind {
                JointKind::Fixed => {
                    group[body] = group[joint.parent];
                    offset[body] = offset[joint.parent] + o;
                }
                JointKind::Revolute { axis: a } => {
                    let i = joint.coordinate.expect("a revolute joint has a coordinate");
                    group[body] = Some(i);
                    parent[i] = group[joint.parent].unwrap_or(GROUND);
                    assert!(parent[i] == GROUND || parent[i] < i, "coordinates in chain order");
                    axis[i] = Axis::new(&a.into_inner());
                    origin[i] = offset[joint.parent] + o;
                    if let Some(f) = &joint.friction {
                        friction[i] = JointFriction {
                            viscous: ev(&f.viscous),
                            coulomb: ev(&f.coulomb),
                            inv_smooth: f.smooth.as_ref().map(|s| 1.0 / ev(s)),
                        };
                    }
                }
                JointKind::Prismatic { .. } => panic!("the runtime benchmark's references handle revolute joints only"),
            }
        }

        let mut mass = [0.0; N];
        let mut moment = [Vector3::zeros(); N];
        let mut inertia = [Matrix3::zeros(); N];
        for b in &layout.inertias {
            let Some(g) = group[b.body] else { continue }; // on the ground: no effect
            let m = ev(&b.mass);
            let c = offset[b.body] + ev3(&b.com);
            let i: Vec<f64> = b.inertia.iter().map(ev).collect();
            let ic = Matrix3::new(i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2]);
            mass[g] += m;
            moment[g] += c * m;
            inertia[g] += ic + (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m;
        }

        let at = |k: usize| {
            let p = &layout.points[k];
            let off = offset[p.body] + ev3(&p.offset);
            match group[p.body] {
                None => PointAt::Ground(off),
                Some(g) if off == Vector3::zeros() => PointAt::Pivot(g),
                Some(g) => PointAt::Offset(g, off),
            }
        };
        let points = std::array::from_fn(at);
        let interaction = std::array::from_fn(|j| at(layout.interaction_points[j]));
        let contacts = std::array::from_fn(|j| {
            let c = &layout.contacts[j];
            let s = ev(&c.smooth);
            SkinContact { at: at(c.point), viscous: ev(&c.viscous), coulomb: ev(&c.coulomb), smooth_sq: s * s }
        });
        Chain {
            parent,
            axis,
            origin,
            mass,
            moment,
            inertia,
            gravity: ev3(&layout.gravity),
            points,
            end: layout.end_point,
            friction,
            interaction,
            contacts,
        }
    }
}

/// Positions, velocities and accelerations of every named point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Kinematics<const P: usize> {
    pub(crate) position: [Vector3<f64>; P],
    pub(crate) velocity: [Vector3<f64>; P],
    pub(crate) acceleration: [Vector3<f64>; P],
}

/// Inverse dynamics split like the emitted `TorqueBreakdown`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Breakdown<const N: usize> {
    pub(crate) inertial: SVector<f64, N>,
    pub(crate) coriolis: SVector<f64, N>,
    pub(crate) gravity: SVector<f64, N>,
    pub(crate) friction: SVector<f64, N>,
    pub(crate) external: SVector<f64, N>,
    pub(crate) total: SVector<f64, N>,
}

/// M, C q̇, g and the end Jacobian, like the emitted `DynamicsTerms`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Terms<const N: usize> {
    pub(crate) mass_matrix: SMatrix<f64, N, N>,
    pub(crate) coriolis: SVector<f64, N>,
    pub(crate) gravity: SVector<f64, N>,
    pub(crate) end_jacobian: SMatrix<f64, 6, N>,
}

/// Solves `M x = b` by an in-place fixed-size Cholesky factorization; `None`
/// when `M` is not numerically positive definite.
#[inline(always)]
pub(crate) fn cholesky_solve<const N: usize>(m: &SMatrix<f64, N, N>, b: &SVector<f64, N>) -> Option<SVector<f64, N>> {
    let mut l = [[0.0f64; N]; N];
    let mut inv = [0.0f64; N];
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).fold(0.0, |s, (x, y)| s + x * y);
    for j in 0..N {
        let lj = l[j];
        let d = m[(j, j)] - dot(&lj[..j], &lj[..j]);
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let r = 1.0 / d.sqrt();
        inv[j] = r;
        for i in j + 1..N {
            l[i][j] = (m[(i, j)] - dot(&l[i][..j], &lj[..j])) * r;
        }
    }
    let mut y = [0.0f64; N];
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * y[k];
        }
        y[i] = s * inv[i];
    }
    let mut x = SVector::<f64, N>::zeros();
    for i in (0..N).rev() {
        let mut s = y[i];
        for k in i + 1..N {
            s -= l[k][i] * x[k];
        }
        x[i] = s * inv[i];
    }
    if x.iter().all(|v| v.is_finite()) {
        Some(x)
    } else {
        None
    }
}

/// What each convention's reference provides — its rotations, forward
/// kinematics, Newton–Euler pass (the const flags switch velocity,
/// acceleration, gravity, inertial, skin-friction and interaction-force terms)
/// and mass matrix — and the quantities both build from them the same way.
pub(crate) trait Numeric<const N: usize, const P: usize, const F: usize> {
    fn rotations(&self, q: &SVector<f64, N>) -> [Rot; N];
    fn fk<const V: bool, const A: bool>(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> Kinematics<P>;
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
        forces: &[Vector3<f64>; F],
    ) -> SVector<f64, N>;
    fn mass_matrix_with(&self, e: &[Rot; N]) -> SMatrix<f64, N, N>;
    fn joint_friction(&self, qd: &SVector<f64, N>) -> SVector<f64, N>;

    fn positions(&self, q: &SVector<f64, N>) -> [Vector3<f64>; P] {
        let z = SVector::zeros();
        self.fk::<false, false>(q, &z, &z).position
    }

    fn velocities(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> [Vector3<f64>; P] {
        self.fk::<true, false>(q, qd, &SVector::zeros()).velocity
    }

    fn accelerations(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>, qdd: &SVector<f64, N>) -> [Vector3<f64>; P] {
        self.fk::<false, true>(q, qd, qdd).acceleration
    }

    fn point_kinematics(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>, qdd: &SVector<f64, N>) -> Kinematics<P> {
        self.fk::<true, true>(q, qd, qdd)
    }

    /// `M q̈ + C q̇ + g` (the RNEA).
    fn rigid_body_torque(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>, qdd: &SVector<f64, N>) -> SVector<f64, N> {
        self.pass::<true, true, true, true, false, false>(&self.rotations(q), qd, qdd, &[Vector3::zeros(); F])
    }

    /// `C q̇`: the pass with `q̈ = 0` and no gravity.
    fn coriolis(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SVector<f64, N> {
        let z = SVector::zeros();
        self.pass::<true, false, false, true, false, false>(&self.rotations(q), qd, &z, &[Vector3::zeros(); F])
    }

    /// Eq. (18): `M q̈ + C q̇ + g + τ_r + τ_s − Σ JᵀΓ − λ`, one pass with the
    /// skin-friction and interaction forces applied to their bodies.
    fn inverse_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
        forces: &[Vector3<f64>; F],
        lambda: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        self.pass::<true, true, true, true, true, true>(&self.rotations(q), qd, qdd, forces) + self.joint_friction(qd)
            - lambda
    }

    /// Eq. (18) term by term (rotations shared, one pass per term).
    fn inverse_dynamics_breakdown(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
        forces: &[Vector3<f64>; F],
        lambda: &SVector<f64, N>,
    ) -> Breakdown<N> {
        let e = self.rotations(q);
        let z = SVector::zeros();
        let nf = [Vector3::zeros(); F];
        let inertial = self.pass::<false, true, false, true, false, false>(&e, &z, qdd, &nf);
        let coriolis = self.pass::<true, false, false, true, false, false>(&e, qd, &z, &nf);
        let gravity = self.pass::<false, false, true, true, false, false>(&e, &z, &z, &nf);
        let friction = self.pass::<true, false, false, false, true, false>(&e, qd, &z, &nf) + self.joint_friction(qd);
        let external = -self.pass::<false, false, false, false, false, true>(&e, &z, &z, forces);
        let total = inertial + coriolis + gravity + friction - external - lambda;
        Breakdown { inertial, coriolis, gravity, friction, external, total }
    }

    fn mass_matrix(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        self.mass_matrix_with(&self.rotations(q))
    }

    /// `q̈ = M⁻¹ (τ − bias)`, bias = eq. (18) at `q̈ = 0`.
    fn forward_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
        forces: &[Vector3<f64>; F],
        lambda: &SVector<f64, N>,
    ) -> Option<SVector<f64, N>> {
        let e = self.rotations(q);
        let z = SVector::zeros();
        let bias =
            self.pass::<true, false, true, true, true, true>(&e, qd, &z, forces) + self.joint_friction(qd) - lambda;
        cholesky_solve(&self.mass_matrix_with(&e), &(tau - bias))
    }

    /// M and the rigid-body bias `C q̇ + g` (q̈ = 0, no friction, no forces), the
    /// rotations computed once.
    fn mass_matrix_and_rigid_bias(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
    ) -> (SMatrix<f64, N, N>, SVector<f64, N>) {
        let e = self.rotations(q);
        let z = SVector::zeros();
        let bias = self.pass::<true, false, true, true, false, false>(&e, qd, &z, &[Vector3::zeros(); F]);
        (self.mass_matrix_with(&e), bias)
    }

    /// Rigid-body forward dynamics `q̈ = M⁻¹ (τ − C q̇ − g)`, the counterpart of
    /// Pinocchio's `aba`, by the mass matrix, the bias and a Cholesky solve.
    fn rigid_body_forward_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> Option<SVector<f64, N>> {
        let (m, bias) = self.mass_matrix_and_rigid_bias(q, qd);
        cholesky_solve(&m, &(tau - bias))
    }
}
