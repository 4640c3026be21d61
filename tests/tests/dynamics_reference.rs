//! The emitted dynamics of every shipped module against the independent numeric
//! reference (`modelgen_tests::reference`: spatial RNEA / CRBA for serial
//! chains, projected Newton–Euler for the absolute convention), at
//! `STATES_PER_LAYOUT` seeded random states per layout split over its size
//! presets. Mass data go through `adapter::dynamic_chain_from_layout` (several
//! mass items on one body are combined by the parallel-axis theorem; the
//! combination itself is checked in `combined_inertias_equal_separate_bodies`).
//!
//! Tolerance: relative `TOL = 1e-9`, component-wise and scale-aware: a
//! component may differ by `TOL · max(|want_i|, ‖want‖∞)`, so small quantities
//! (a wrist's mass matrix) are not compared absolutely and a component that
//! nearly cancels is judged against its quantity's magnitude. Each quantity
//! keeps and prints its worst case (layout, preset, full-precision state).
//!
//! Quantities: `M` (also from `mass_matrix_and_bias`) vs CRBA / projected `M`;
//! `C q̇` vs `coriolis_torque`; `g` vs `gravity_torque`; `M q̈`;
//! `rigid_body_torque` vs `rnea`; inverse dynamics
//! with friction switched off (Params friction coefficients = 0), no forces and
//! λ = 0 vs `rnea`; then friction vs a direct formula from the layout's friction
//! data (joint viscous + Coulomb with tanh / sign law, skin friction mapped by
//! the reference's point Jacobians), interaction torques vs the reference's
//! `external_torque` summed over the interaction points, and the full
//! `inverse_dynamics`, every `inverse_dynamics_breakdown` field and the bias
//! with all of them; `forward_dynamics` vs the reference's `forward_dynamics`;
//! `mass_matrix_and_rigid_bias` vs CRBA and `rnea(q, q̇, 0)`;
//! `rigid_body_forward_dynamics` vs the reference's `forward_dynamics` at the
//! same τ, and the τ that the reference's `rnea` recovers from its q̈;
//! kinetic and potential energy. Every `FD_EVERY`-th state also compares
//! `coriolis_matrix` with the reference's Christoffel-symbol `C` built from
//! finite differences of its mass matrix (relative `FD_TOL`).

use modelgen::{Layout, Side};
use modelgen_tests::adapter::{self, DynamicsInput, DynamicsModule, Worst};
use modelgen_tests::emitted_dynamics;
use modelgen_tests::reference::kinematics::body_motions;
use modelgen_tests::reference::{self, Chain, Joint, JointKind, Point};
use nalgebra::{DVector, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Random states per layout, split evenly over its size presets.
const STATES_PER_LAYOUT: usize = 1200;
/// Every `FD_EVERY`-th state also checks `coriolis_matrix` by finite differences.
const FD_EVERY: usize = 10;
/// Relative tolerance against the reference's analytic algorithms.
const TOL: f64 = 1e-9;
/// Relative tolerance against the reference's finite-difference `C`.
const FD_TOL: f64 = 1e-6;
/// Interaction force components are drawn from `±FORCE` N, λ and τ from `±TORQUE`.
const FORCE: f64 = 50.0;
/// See [`FORCE`].
const TORQUE: f64 = 5.0;

/// Friction `τ_f` computed directly from the layout's friction data: per joint
/// `viscous · q̇ + coulomb · s(q̇)` with `s = tanh(q̇ / smooth)` (or `sign`, 0 at
/// 0, without a smoothing scale), plus for every contact the force
/// `viscous · v + coulomb · v / sqrt(|v|² + smooth²)` at the point's reference
/// velocity `v`, mapped by the reference's linear Jacobian `Jᵀ F`.
fn friction_reference(
    layout: &Layout,
    params: &[f64],
    chain: &Chain,
    q: &DVector<f64>,
    qd: &DVector<f64>,
) -> DVector<f64> {
    let mut tau = DVector::zeros(chain.dof);
    for joint in &layout.joints {
        let (Some(c), Some(f)) = (joint.coordinate, &joint.friction) else { continue };
        let v = qd[c];
        let s = match &f.smooth {
            Some(smooth) => (v / smooth.eval(params)).tanh(),
            None if v == 0.0 => 0.0,
            None => v.signum(),
        };
        tau[c] += f.viscous.eval(params) * v + f.coulomb.eval(params) * s;
    }
    for contact in &layout.contacts {
        let point = adapter::point_from_layout(layout, params, contact.point);
        let v = reference::point_velocity(chain, &point, q, qd);
        let smooth = contact.smooth.eval(params);
        let force = v * contact.viscous.eval(params)
            + v * (contact.coulomb.eval(params) / (v.norm_squared() + smooth * smooth).sqrt());
        tau += reference::point_linear_jacobian(chain, &point, q).transpose() * force;
    }
    tau
}

/// `Σ_j J_jᵀ Γ_j` by the reference, over the interaction points.
fn external_reference(chain: &Chain, points: &[Point], q: &DVector<f64>, forces: &[Vector3<f64>]) -> DVector<f64> {
    points
        .iter()
        .zip(forces)
        .fold(DVector::zeros(chain.dof), |acc, (p, f)| acc + reference::external_torque(chain, p, q, *f))
}

/// `Σ m |g| |p_com|`: the magnitude scale of the potential energy at `q`.
fn potential_scale(chain: &Chain, q: &DVector<f64>) -> f64 {
    let z = DVector::zeros(chain.dof);
    let motions = body_motions(chain, q, &z, &z);
    (1..chain.body_count())
        .map(|b| {
            let i = chain.inertia(b);
            i.mass * chain.gravity.norm() * (motions[b].position + motions[b].rotation * i.com).norm()
        })
        .sum()
}

/// One [`Worst`] per compared quantity, in first-use order.
struct Report(Vec<(&'static str, Worst)>);

impl Report {
    fn get(&mut self, name: &'static str, tol: f64) -> &mut Worst {
        match self.0.iter().position(|(n, _)| *n == name) {
            Some(i) => &mut self.0[i].1,
            None => {
                self.0.push((name, Worst::new(tol)));
                &mut self.0.last_mut().unwrap().1
            }
        }
    }

    /// Compares with floor `‖want‖∞`.
    fn check(&mut self, name: &'static str, got: &[f64], want: &[f64], at: &dyn Fn() -> String) {
        let floor = want.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        self.get(name, TOL).check_scaled(got, want, floor, || format!("{}: {name}", at()));
    }
}

/// Compares every dynamics function of `module` with the reference for `file` / `side`.
fn run(module: DynamicsModule, file: &str, side: Side, seed: u64) {
    let layout = adapter::load_layout(file, side);
    run_layout(module, &layout, &format!("{} ({file}, {side:?})", layout.name), seed);
}

/// [`run`] for a layout given as such (a test layout under `tests/layouts/`).
fn run_layout(module: DynamicsModule, layout: &Layout, label: &str, seed: u64) {
    let per_size = STATES_PER_LAYOUT.div_ceil(layout.sizes.len());
    let mut report = Report(Vec::new());
    let mut states = 0;
    for size in 0..layout.sizes.len() {
        let params = layout.parameter_values(size);
        let chain = adapter::dynamic_chain_from_layout(layout, &params);
        let interaction = adapter::interaction_points_from_layout(layout, &params);
        let mut rng = ChaCha8Rng::seed_from_u64(seed + size as u64);
        for n in 0..per_size {
            let input = adapter::random_dynamics_input(&mut rng, layout, FORCE, TORQUE);
            let (q, qd, qdd) = (&input.state.q, &input.state.qd, &input.state.qdd);
            let preset = &layout.sizes[size].name;
            let at = || format!("{label}, size {preset}, state #{n} ({input})");
            let v = |x: &DVector<f64>| x.as_slice().to_vec();
            let e = (module.eval)(size, false, &input);

            // Reference quantities.
            let zero = DVector::zeros(chain.dof);
            let m_ref = reference::crba(&chain, q);
            let cqd_ref = reference::coriolis_torque(&chain, q, qd);
            let g_ref = reference::gravity_torque(&chain, q);
            let id_ref = reference::rnea(&chain, q, qd, qdd);
            let bias_ref = reference::rnea(&chain, q, qd, &zero);
            let fric_ref = friction_reference(layout, &params, &chain, q, qd);
            let ext_ref = external_reference(&chain, &interaction, q, &input.forces);
            let extra = &fric_ref - &ext_ref - &input.lambda;

            report.check("M", e.mass_matrix.as_slice(), m_ref.as_slice(), &at);
            report.check("M (mass_matrix_and_bias)", e.mass_and_bias.0.as_slice(), m_ref.as_slice(), &at);
            report.check("C q̇", e.torques[0].as_slice(), cqd_ref.as_slice(), &at);
            report.check("g", e.torques[1].as_slice(), g_ref.as_slice(), &at);
            report.check("M q̈", e.torques[2].as_slice(), &v(&(&m_ref * qdd)), &at);
            report.check("friction", e.torques[3].as_slice(), fric_ref.as_slice(), &at);
            report.check("external", e.torques[4].as_slice(), ext_ref.as_slice(), &at);

            report.check("rigid_body_torque vs rnea", e.rigid_body.as_slice(), id_ref.as_slice(), &at);

            // Inverse dynamics without friction, forces and λ: exactly rnea.
            let bare = DynamicsInput {
                forces: vec![Vector3::zeros(); interaction.len()],
                lambda: zero.clone(),
                ..input.clone()
            };
            let e0 = (module.eval)(size, true, &bare);
            if module.friction_params {
                assert!(e0.torques[3].iter().all(|&x| x == 0.0), "{}: friction not zeroed: {}", at(), e0.torques[3]);
                report.check("ID (frictionless) vs rnea", e0.inverse_dynamics.as_slice(), id_ref.as_slice(), &at);
            } else {
                let fixed = &e0.inverse_dynamics - &fric_ref;
                report.check("ID − own friction vs rnea", fixed.as_slice(), id_ref.as_slice(), &at);
            }

            // Everything together.
            let full = &id_ref + &extra;
            report.check("inverse_dynamics", e.inverse_dynamics.as_slice(), full.as_slice(), &at);
            let want = [&m_ref * qdd, cqd_ref.clone(), g_ref.clone(), fric_ref.clone(), ext_ref.clone(), full.clone()];
            for (got, want) in e.breakdown.iter().zip(&want) {
                report.check("inverse_dynamics_breakdown", got.as_slice(), want.as_slice(), &at);
            }
            report.check("bias", e.mass_and_bias.1.as_slice(), &v(&(&bias_ref + &extra)), &at);

            let qdd_ref = reference::forward_dynamics(&chain, q, qd, &(&input.tau - &extra));
            match &e.forward_dynamics {
                Some(got) => report.check("forward_dynamics", got.as_slice(), qdd_ref.as_slice(), &at),
                None => panic!("{}: forward_dynamics returned Err", at()),
            }

            // Rigid-body forward dynamics (no friction, forces or λ): the reference's
            // own forward dynamics at the same τ, and τ recovered by its RNEA.
            report.check("M (mass_matrix_and_rigid_bias)", e.mass_and_rigid_bias.0.as_slice(), m_ref.as_slice(), &at);
            report.check("rigid bias vs rnea(q, q̇, 0)", e.mass_and_rigid_bias.1.as_slice(), bias_ref.as_slice(), &at);
            let rigid_qdd_ref = reference::forward_dynamics(&chain, q, qd, &input.tau);
            let Some(rigid_qdd) = &e.rigid_body_forward_dynamics else {
                panic!("{}: rigid_body_forward_dynamics returned Err", at())
            };
            report.check("rigid_body_forward_dynamics", rigid_qdd.as_slice(), rigid_qdd_ref.as_slice(), &at);
            let recovered = reference::rnea(&chain, q, qd, rigid_qdd);
            // Judged against the sizes of the terms that cancel: τ, the bias and M q̈.
            let floor = input.tau.amax().max(bias_ref.amax()).max((&m_ref * rigid_qdd).amax());
            report.get("rnea(rigid_body_forward_dynamics) vs τ", TOL).check_scaled(
                recovered.as_slice(),
                input.tau.as_slice(),
                floor,
                || format!("{}: rnea(q, q̇, rigid_body_forward_dynamics)", at()),
            );

            let t_ref = reference::kinetic_energy(&chain, q, qd);
            report
                .get("kinetic_energy", TOL)
                .check_scaled(&[e.energies[0]], &[t_ref], t_ref.abs(), || format!("{}: T", at()));
            let v_ref = reference::potential_energy(&chain, q);
            let v_scale = potential_scale(&chain, q);
            report
                .get("potential_energy", TOL)
                .check_scaled(&[e.energies[1]], &[v_ref], v_scale, || format!("{}: V", at()));

            if n % FD_EVERY == 0 {
                let c_ref = reference::coriolis_matrix_fd(&chain, q, qd);
                let floor = c_ref.amax().max(m_ref.amax() * qd.amax());
                report.get("coriolis_matrix (FD)", FD_TOL).check_scaled(
                    e.coriolis_matrix.as_slice(),
                    c_ref.as_slice(),
                    floor,
                    || format!("{}: coriolis_matrix (column-major)", at()),
                );
            }
            states += 1;
        }
    }
    println!("{label}: {states} states");
    for (name, w) in &report.0 {
        println!("  {name}: {}", w.summary());
    }
    for (name, w) in &report.0 {
        w.assert_ok(&format!("{label}: {name} vs reference"));
    }
}

/// One `#[test]` per module: `name: module, [friction params], layout file, side, seed;`.
macro_rules! dynamics_tests {
    ($($test:ident: $module:ident, [$($f:ident),*], $file:literal, $side:ident, $seed:literal;)*) => {$(
        #[test]
        #[doc = concat!("`modelgen_generated::", stringify!($module), "` dynamics (", $file, ", ",
            stringify!($side), ") against the reference.")]
        fn $test() {
            run(emitted_dynamics!(modelgen_generated::$module, [$($f),*]), $file, Side::$side, $seed);
        }
    )*};
}

dynamics_tests! {
    upper_limb_dynamics: upper_limb, [b_joint, fc_joint, c_skin, f_skin], "upper_limb.yaml", Right, 100;
    upper_limb_left_dynamics: upper_limb_left, [b_joint, fc_joint, c_skin, f_skin], "upper_limb.yaml", Left, 200;
    upper_limb_serial_dynamics:
        upper_limb_serial, [b_joint, fc_joint, c_skin, f_skin], "upper_limb_serial.yaml", Right, 300;
    elbow_dynamics: elbow, [b_joint, fc_joint], "elbow.yaml", Right, 400;
    wrist_dynamics: wrist, [b_joint, fc_joint], "wrist.yaml", Right, 500;
    shoulder_elbow_dynamics: shoulder_elbow, [b_joint, fc_joint], "shoulder_elbow.yaml", Right, 600;
    scara_dynamics: scara, [], "scara.yaml", Right, 700;
    bilateral_dynamics: bilateral, [b_joint, fc_joint, c_skin, f_skin], "bilateral.yaml", Right, 800;
}

#[allow(dead_code, unreachable_pub, missing_docs)]
mod three_branch {
    modelgen_macros::model!("layouts/three_branch.yaml");
}

#[allow(dead_code, unreachable_pub, missing_docs)]
mod three_branch_absolute {
    modelgen_macros::model!("layouts/three_branch_absolute.yaml");
}

/// A test layout under `tests/layouts/`.
fn test_layout(file: &str) -> Layout {
    let path = format!("{}/layouts/{file}", env!("CARGO_MANIFEST_DIR"));
    Layout::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// A tree with three branches from a turning trunk (serial convention), with
/// friction, skin friction and interaction points on three branches.
#[test]
fn three_branch_dynamics() {
    let layout = test_layout("three_branch.yaml");
    run_layout(emitted_dynamics!(three_branch, []), &layout, "three_branch (serial)", 810);
}

/// The same tree in the absolute convention.
#[test]
fn three_branch_absolute_dynamics() {
    let layout = test_layout("three_branch_absolute.yaml");
    run_layout(emitted_dynamics!(three_branch_absolute, []), &layout, "three_branch (absolute)", 820);
}

/// The adapter's parallel-axis combination is exact: a chain where every mass
/// item of the layout sits on its own extra body, rigidly attached (fixed
/// joint at the body origin) to the body it belongs to, has the same `M`,
/// inverse dynamics and energies in the reference as the combined chain.
#[test]
fn combined_inertias_equal_separate_bodies() {
    let mut rng = ChaCha8Rng::seed_from_u64(900);
    let mut worst = Worst::new(1e-12);
    let mut shared = 0;
    for file in ["upper_limb.yaml", "upper_limb_serial.yaml", "shoulder_elbow.yaml", "scara.yaml", "wrist.yaml"] {
        let layout = adapter::load_layout(file, Side::Right);
        let params = layout.parameter_values(layout.default_size);
        let combined = adapter::dynamic_chain_from_layout(&layout, &params);
        let mut split = combined.clone();
        split.inertias = vec![reference::Inertia::zero(); split.body_count()];
        for (body, item) in adapter::mass_items(&layout, &params) {
            let fixed = Joint {
                parent: body,
                origin: Vector3::zeros(),
                axis: Vector3::zeros(),
                kind: JointKind::Fixed,
                coordinate: None,
            };
            split.joints.push(fixed);
            split.inertias.push(item);
        }
        split.validate().unwrap();
        let bodies: Vec<usize> = layout.inertias.iter().map(|i| i.body).collect();
        shared += bodies.iter().enumerate().filter(|(k, b)| bodies[..*k].contains(b)).count();
        for _ in 0..50 {
            let s = adapter::random_state(&mut rng, &layout);
            let what = || format!("{file} at {s}");
            worst.check(reference::crba(&combined, &s.q).as_slice(), reference::crba(&split, &s.q).as_slice(), what);
            let (a, b) =
                (reference::rnea(&combined, &s.q, &s.qd, &s.qdd), reference::rnea(&split, &s.q, &s.qd, &s.qdd));
            worst.check(a.as_slice(), b.as_slice(), what);
            let t = |c: &Chain| [reference::kinetic_energy(c, &s.q, &s.qd), reference::potential_energy(c, &s.q)];
            worst.check(&t(&combined), &t(&split), what);
        }
    }
    println!("combined vs split inertias: {}", worst.summary());
    worst.assert_ok("combined vs split inertias");
    assert!(shared > 0, "no body carries several mass items: the combination is untested");
}

/// A layout with full inertia tensors (non-zero products `xy, xz, yz`), offset
/// centres of mass and skew axes (x, y, z in turn): no shipped layout has
/// products of inertia that enter `M`, so the `[xx, yy, zz, xy, xz, yz]`
/// reading (tensor entries, as the layout validator builds the matrix) is
/// checked here, through modelgen's own model and interpreter (`Model::new`,
/// `program::catalog`, `pool.eval`; the emitted code equals the interpreter by
/// `interpreter.rs`) against the reference's `M` and `T`, in both conventions.
#[test]
fn products_of_inertia_follow_the_tensor_convention() {
    const YAML: &str = r#"
name: tensor_check
doc: Full inertia tensors on skew axes.
convention: CONVENTION
parameters:
  m: { doc: "a mass", unit: kg, value: 1.5 }
module_types:
  rx: { doc: "about x", kind: revolute, axis: x }
  ry: { doc: "about y", kind: revolute, axis: y }
  rz: { doc: "about z", kind: revolute, axis: z }
chain:
  - { module: rx, joint: J1, link: [0.1, 0.2, 0.3],
      link_body: { mass: m, com: [0.05, -0.02, 0.1], inertia: [0.03, 0.04, 0.05, 0.004, -0.003, 0.002] } }
  - { module: ry, joint: J2, link: [0.2, -0.1, 0.1],
      link_body: { mass: 0.8, com: [0.1, 0.03, -0.04], inertia: [0.02, 0.015, 0.025, -0.002, 0.001, 0.003] } }
  - { module: rz, joint: J3, link: [0.05, 0.1, -0.2],
      link_body: { mass: 0.4, com: [-0.02, 0.05, 0.03], inertia: [0.004, 0.005, 0.006, 0.0005, 0.0007, -0.0004] } }
end: E
"#;
    let mut rng = ChaCha8Rng::seed_from_u64(950);
    let mut worst = Worst::new(TOL);
    for convention in ["serial", "absolute"] {
        let layout = Layout::from_yaml(&YAML.replace("CONVENTION", convention), "tensor_check.yaml").unwrap();
        let model = modelgen::Model::new(&layout);
        let functions = modelgen::program::catalog(&model);
        let roots = |name: &str| functions.iter().find(|f| f.name == name).unwrap().roots();
        let (m_roots, t_roots) = (roots("mass_matrix"), roots("kinetic_energy"));
        let params = layout.parameter_values(0);
        let chain = adapter::dynamic_chain_from_layout(&layout, &params);
        for n in 0..200 {
            let s = adapter::random_state(&mut rng, &layout);
            let (q, qd, qdd) = (s.q.as_slice(), s.qd.as_slice(), s.qdd.as_slice());
            let env = modelgen::expr::Env { params: &params, q, qd, qdd, ext: &[] };
            let m_ref = reference::crba(&chain, &s.q);
            let row_major: Vec<f64> = m_ref.transpose().iter().copied().collect();
            let at = || format!("{convention}, state #{n} ({s}): mass_matrix (row-major)");
            worst.check_scaled(&model.pool.eval(&m_roots, &env), &row_major, m_ref.amax(), at);
            let t_ref = reference::kinetic_energy(&chain, &s.q, &s.qd);
            let at = || format!("{convention}, state #{n} ({s}): kinetic_energy");
            worst.check_scaled(&model.pool.eval(&t_roots, &env), &[t_ref], t_ref, at);
        }
    }
    println!("products of inertia: {}", worst.summary());
    worst.assert_ok("full inertia tensors vs reference");
}

#[allow(dead_code, unreachable_pub, missing_docs)]
mod fill_in {
    modelgen_macros::model!("layouts/fill_in.yaml");
}

/// The unrolled solve (`modelgen/src/emit/solve.rs`) where M has a structural
/// zero that the factorization fills in (`tests/layouts/fill_in.yaml`: sliders
/// along the rotating x and y axes, both coupled to the base rotation): no
/// shipped layout has fill-in. `M[y][x]` is a constant 0 in the model, the
/// emitted M and, numerically, the reference's CRBA; `rigid_body_forward_dynamics`
/// and `forward_dynamics` (the layout has no friction or interaction points)
/// match the reference's forward dynamics at `TOL`.
#[test]
fn unrolled_solve_with_fill_in_matches_the_reference() {
    let path = format!("{}/layouts/fill_in.yaml", env!("CARGO_MANIFEST_DIR"));
    let layout = Layout::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let model = modelgen::Model::new(&layout);
    assert!(model.pool.is_const(model.dynamics.mass_matrix[2][1], 0.0), "M[y][x] is not a structural zero any more");
    let params = layout.parameter_values(layout.default_size);
    let chain = adapter::dynamic_chain_from_layout(&layout, &params);
    let p = fill_in::Params::default();
    let zero = nalgebra::SVector::zeros();
    let mut rng = ChaCha8Rng::seed_from_u64(960);
    let mut report = Report(Vec::new());
    for n in 0..500 {
        let input = adapter::random_dynamics_input(&mut rng, &layout, FORCE, TORQUE);
        let at = || format!("fill_in, state #{n} ({input})");
        let s = |v: &DVector<f64>| nalgebra::SVector::<f64, { fill_in::DOF }>::from_column_slice(v.as_slice());
        let (q, qd, tau) = (s(&input.state.q), s(&input.state.qd), s(&input.tau));
        let m = fill_in::mass_matrix(&q, &p);
        assert_eq!((m[(2, 1)], m[(1, 2)]), (0.0, 0.0), "{}", at());
        let m_ref = reference::crba(&chain, &input.state.q);
        assert!(m_ref[(2, 1)].abs() <= 1e-15 * m_ref.amax(), "{}: reference M[y][x] = {:e}", at(), m_ref[(2, 1)]);
        let want = reference::forward_dynamics(&chain, &input.state.q, &input.state.qd, &input.tau);
        let rigid = fill_in::rigid_body_forward_dynamics(&q, &qd, &tau, &p).expect("M is positive definite");
        report.check("rigid_body_forward_dynamics (fill-in)", rigid.as_slice(), want.as_slice(), &at);
        let full = fill_in::forward_dynamics(&q, &qd, &tau, &[], &zero, &p).expect("M is positive definite");
        report.check("forward_dynamics (fill-in)", full.as_slice(), want.as_slice(), &at);
    }
    for (name, w) in &report.0 {
        println!("fill_in: {name}: {}", w.summary());
        w.assert_ok(&format!("fill_in: {name} vs reference"));
    }
}
