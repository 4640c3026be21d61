//! Seeded random chains, inertias and states for property tests.
//!
//! Use with a deterministic generator, e.g.
//! `rand_chacha::ChaCha8Rng::seed_from_u64(42)`.

use nalgebra::{DVector, Matrix3, Vector3};
use rand::Rng;

use super::rotation::rodrigues;
use super::{Chain, Convention, Inertia, Joint, JointKind, Point};

/// Uniform vector in the cube `[-s, s]³`.
pub fn random_vector<R: Rng>(rng: &mut R, s: f64) -> Vector3<f64> {
    Vector3::new(rng.gen_range(-s..s), rng.gen_range(-s..s), rng.gen_range(-s..s))
}

/// Random unit vector (rejection sampling in the unit ball).
pub fn random_unit<R: Rng>(rng: &mut R) -> Vector3<f64> {
    loop {
        let v = random_vector(rng, 1.0);
        let n = v.norm();
        if n > 0.1 && n <= 1.0 {
            return v / n;
        }
    }
}

/// A joint axis: half of the time `±x`, `±y` or `±z`, otherwise a random unit vector.
pub fn random_axis<R: Rng>(rng: &mut R) -> Vector3<f64> {
    if rng.gen_bool(0.5) {
        let sign = if rng.gen_bool(0.5) { 1.0 } else { -1.0 };
        let mut v = Vector3::zeros();
        v[rng.gen_range(0..3)] = sign;
        v
    } else {
        random_unit(rng)
    }
}

/// Random rotation matrix (random axis, random angle).
pub fn random_rotation<R: Rng>(rng: &mut R) -> Matrix3<f64> {
    rodrigues(&random_unit(rng), rng.gen_range(-3.0..3.0))
}

/// Physically valid random mass properties: mass in `[0.5, 3]` kg, centre of
/// mass in `[-0.3, 0.3]³` m, and an inertia `R diag(s₂+s₃, s₁+s₃, s₁+s₂) Rᵀ`
/// built from positive second moments `sₖ`, so it is positive definite and
/// satisfies the triangle inequality strictly.
pub fn random_inertia<R: Rng>(rng: &mut R) -> Inertia {
    let mass = rng.gen_range(0.5..3.0);
    let s: Vec<f64> = (0..3).map(|_| mass * rng.gen_range(0.002..0.05)).collect();
    let principal = Matrix3::from_diagonal(&Vector3::new(s[1] + s[2], s[0] + s[2], s[0] + s[1]));
    let r = random_rotation(rng);
    let inertia = r * principal * r.transpose();
    Inertia { mass, com: random_vector(rng, 0.3), inertia: 0.5 * (inertia + inertia.transpose()) }
}

/// A random tree with `dof` movable joints (about 20 % prismatic) plus up to
/// two fixed joints, mostly serial with occasional branches, random origins
/// in `[-0.5, 0.5]³` m, mixed axes, random inertias and gravity `[0, 0, -9.81]`.
/// Coordinates are numbered in joint order.
pub fn random_chain<R: Rng>(rng: &mut R, dof: usize, convention: Convention) -> Chain {
    let fixed = rng.gen_range(0..=2);
    let total = dof + fixed;
    let mut kinds: Vec<JointKind> =
        (0..total).map(|k| if k < fixed { JointKind::Fixed } else { JointKind::Revolute }).collect();
    for k in (1..total).rev() {
        kinds.swap(k, rng.gen_range(0..=k));
    }
    let mut joints = Vec::with_capacity(total);
    let mut next_coordinate = 0;
    for (k, kind) in kinds.into_iter().enumerate() {
        let kind = if kind == JointKind::Revolute && rng.gen_bool(0.2) { JointKind::Prismatic } else { kind };
        let parent = if rng.gen_bool(0.8) { k } else { rng.gen_range(0..=k) };
        let coordinate = (kind != JointKind::Fixed).then(|| {
            next_coordinate += 1;
            next_coordinate - 1
        });
        joints.push(Joint { parent, origin: random_vector(rng, 0.5), axis: random_axis(rng), kind, coordinate });
    }
    let mut inertias = vec![Inertia::zero()];
    inertias.extend((0..total).map(|_| random_inertia(rng)));
    Chain { convention, dof, joints, inertias, gravity: Vector3::new(0.0, 0.0, -9.81) }
}

/// Random state `(q, q̇, q̈)` with `q ∈ [-π, π]`, `q̇ ∈ [-2, 2]`, `q̈ ∈ [-3, 3]`.
pub fn random_state<R: Rng>(rng: &mut R, dof: usize) -> (DVector<f64>, DVector<f64>, DVector<f64>) {
    let pi = std::f64::consts::PI;
    let q = DVector::from_fn(dof, |_, _| rng.gen_range(-pi..pi));
    let qd = DVector::from_fn(dof, |_, _| rng.gen_range(-2.0..2.0));
    let qdd = DVector::from_fn(dof, |_, _| rng.gen_range(-3.0..3.0));
    (q, qd, qdd)
}

/// A random point on a random non-ground body of `chain`.
pub fn random_point<R: Rng>(rng: &mut R, chain: &Chain) -> Point {
    Point { body: rng.gen_range(1..chain.body_count()), offset: random_vector(rng, 0.4) }
}

/// A random [`Convention::Serial`] tree whose revolute axes are all `±z`
/// (prismatic axes and origins arbitrary), together with the matrix `T` that
/// maps its serial coordinates to the coordinates of the same mechanism in
/// the [`Convention::Absolute`] convention: `q_abs = T q_serial`.
///
/// With all rotations about `z`, body `c` has `R_c = Rot(z, Σ_j s_j q_j)`
/// over the revolute joints `j` on its path (`s_j = ±1` the axis sign), while
/// the absolute convention gives `R_c = Rot(z, s_c θ_c)`; hence
/// `θ_c = s_c Σ_j s_j q_j`. Prismatic coordinates are unchanged. By virtual
/// work, `τ_serial = Tᵀ τ_abs` and `M_serial = Tᵀ M_abs T`.
pub fn random_parallel_axis_chain<R: Rng>(rng: &mut R, dof: usize) -> (Chain, nalgebra::DMatrix<f64>) {
    let mut chain = random_chain(rng, dof, Convention::Serial);
    for joint in chain.joints.iter_mut().filter(|j| j.kind == JointKind::Revolute) {
        joint.axis = Vector3::new(0.0, 0.0, if rng.gen_bool(0.5) { 1.0 } else { -1.0 });
    }
    let mut t = nalgebra::DMatrix::zeros(dof, dof);
    for (k, joint) in chain.joints.iter().enumerate() {
        let Some(row) = joint.coordinate else {
            continue;
        };
        if joint.kind == JointKind::Prismatic {
            t[(row, row)] = 1.0;
            continue;
        }
        let s_c = joint.axis.z;
        for body in chain.path_to_ground(k + 1).into_iter().filter(|&b| b != 0) {
            let ancestor = &chain.joints[body - 1];
            if let (JointKind::Revolute, Some(col)) = (ancestor.kind, ancestor.coordinate) {
                t[(row, col)] = s_c * ancestor.axis.z;
            }
        }
    }
    (chain, t)
}
