//! Base parameters: a minimal set of combinations of the standard parameters
//! (see `regressor`) on which τ depends, and the base regressor `Y_B` with
//! `Y_B β = Y π` for every π and every value of the layout's lengths.
//!
//! ## Method
//! 1. **Symbolic regrouping** (Khalil–Bennis). The standard atoms of each
//!    moving body are regrouped across the revolute joints about a basis
//!    axis `e_k` (`b = k + 1`, `c = k + 2` mod 3):
//!    - serial convention: `regroup` (the serial passes' own rule): the
//!      child keeps `h` without `h_k`, `I_bb → 0`, `I_cc → I_cc − I_bb`; the
//!      mass, `h_k e_k` and `I_bb (1 − e_k e_kᵀ)` move to the parent across
//!      the joint's offset (parallel-axis theorem, lengths symbolic);
//!    - absolute convention: the child's angular velocity is `e_k q̇` alone,
//!      so `I_bb (1 − e_k e_kᵀ)` exerts nothing, `h_k e_k` is ground-fixed
//!      and exerts nothing (`e_k × e_k = 0`, and its moment `h_k e_k × a` has
//!      no `e_k` component, the only one the joint's torque reads — a
//!      revolute child's moment does not reach its parent in this
//!      convention), and the mass sits at the joint's point of the parent: the
//!      child keeps the same as above, and only the mass moves, as a point
//!      mass at the joint's offset in the parent's group.
//!
//!    What moves to the ground disappears. Each regrouped value `ψ` is linear
//!    in the standard atoms with coefficients in the lengths, and `Y ψ = Y π`
//!    exactly, so every `ψ` that is the constant 0 is dropped.
//! 2. **Numeric elimination** of what symbolic regrouping leaves (e.g. the
//!    first joint's first moments when its axis is vertical). `Y` is evaluated
//!    at [`STATES`] seeded pseudo-random states at the layout's default
//!    parameter values; in standard-parameter order, a column whose norm is
//!    below [`ZERO`] times the largest is dropped (no effect), and one whose
//!    Gram–Schmidt residual against the columns kept so far is below
//!    [`DEPENDENT`] times its norm is folded into them. Its coefficients may
//!    depend on the lengths (a prismatic joint parallel to the revolute axes
//!    above it, as in the SCARA, moves its first moments by the parallel-axis
//!    theorem): they are computed by least squares at random parameter
//!    values (every value scaled by a factor in [0.7, 1.3]) and fitted by a
//!    polynomial of degree ≤ 2 in the parameters that `Y` reads, which must
//!    reproduce them within [`FIT`] at [`CHECK_SETS`] further sets; a column
//!    no polynomial fits stays a base parameter of its own (never seen on the
//!    shipped layouts; the tests compare `N_BASE` with the numeric rank).
//!
//! Assumption: the default preset's lengths are generic — a length that is
//! zero there but not in general (rather than a literal 0 in the layout)
//! could drop a column that other values would need.
//!
//! A base parameter is named after its column's standard parameter, with a
//! trailing `R` when it is a combination (SYMORO's `ZZ1R`).

use super::regressor::{BaseParameters, Regressor, StandardParameter};
use super::rigid::{groups, Group};
use super::vec3::{self, V3};
use super::Model;
use crate::expr::{Env, ExprId, Node, Pool, Var};
use crate::layout::{Convention, JointKind, Layout};

/// Random states at which `Y` is evaluated: rows `STATES · DOF`.
const STATES: usize = 60;
/// A column below `ZERO` times the largest column norm has no effect.
const ZERO: f64 = 1e-10;
/// A Gram–Schmidt residual below `DEPENDENT` times the column's norm is a dependency.
const DEPENDENT: f64 = 1e-8;
/// Relative accuracy a dependency's fitted coefficients must reach at
/// [`CHECK_SETS`] parameter sets not used in the fit.
const FIT: f64 = 1e-7;
/// Parameter sets that check each fit.
const CHECK_SETS: usize = 3;
/// A dependency coefficient that moves less than `NOISE` of the dependent
/// column's norm (at the default values) is zero: well below [`DEPENDENT`],
/// so no real dependency is that small.
const NOISE: f64 = 1e-10;

/// The base parameters of `reg`, whose body atoms `masses` holds per moving body.
pub(super) fn derive(model: &mut Model, reg: &Regressor, masses: &[Option<Group>]) -> BaseParameters {
    let layout = model.layout.clone();
    let p = &mut model.pool;
    let (root, shift) = groups(p, &layout);
    let mut psi = masses.to_vec();
    match layout.convention {
        Convention::Serial => super::regroup::regroup(p, &layout, &root, &shift, &mut psi),
        Convention::Absolute => regroup_absolute(p, &layout, &root, &shift, &mut psi),
    }
    let mut candidates: Vec<(usize, ExprId)> = Vec::new();
    for (k, par) in reg.parameters.iter().enumerate() {
        let e = match *par {
            StandardParameter::Body { body, component } => {
                let (m, h, i) = psi[body].expect("every moving body has atoms");
                match component {
                    0 => m,
                    1..=3 => h[component - 1],
                    _ => i[component - 4],
                }
            }
            _ => p.var(reg.atom(k)),
        };
        if !p.is_const(e, 0.0) {
            candidates.push((k, e));
        }
    }

    let defaults = layout.parameter_values(layout.default_size);
    let mut rng = SplitMix(0x5eed_ba5e);
    let columns: Vec<usize> = candidates.iter().map(|c| c.0).collect();
    // Structure at the default values: dropped, kept or dependent.
    let a = sample(p, &layout, reg, &columns, &defaults, &mut rng);
    let max_norm = a.iter().map(|c| norm(c)).fold(0.0, f64::max);
    let mut basis = Basis::default();
    let mut kept: Vec<usize> = Vec::new(); // indices into `candidates`
    let mut dependent: Vec<usize> = Vec::new();
    for (c, column) in a.iter().enumerate() {
        let n = norm(column);
        if n <= ZERO * max_norm {
            continue;
        }
        if basis.dependency(column, n).is_some() {
            dependent.push(c);
        } else {
            basis.push(column);
            kept.push(c);
        }
    }
    // The dependencies' coefficients as polynomials of degree ≤ 2 in the
    // parameters `Y` reads, fitted at random parameter values and checked at
    // others.
    let mut monomials: Vec<Vec<u32>> = vec![Vec::new()];
    let folds = if dependent.is_empty() {
        Vec::new()
    } else {
        let used: Vec<u32> = {
            let roots: Vec<ExprId> = reg.rows.iter().flatten().copied().collect();
            let mut v: Vec<u32> = p
                .reachable(roots)
                .into_iter()
                .filter_map(|id| match p.node(id) {
                    Node::Var(Var::Param(i)) => Some(i),
                    _ => None,
                })
                .collect();
            v.sort_unstable();
            v.dedup();
            v
        };
        for (x, &i) in used.iter().enumerate() {
            monomials.push(vec![i]);
            monomials.extend(used[x..].iter().map(|&j| vec![i, j]));
        }
        let fit_sets = monomials.len() + 4;
        let (mut phi, mut betas) = (Vec::new(), Vec::new());
        for _ in 0..fit_sets + CHECK_SETS {
            let values: Vec<f64> = defaults.iter().map(|v| v * (0.7 + 0.6 * rng.unit())).collect();
            let cols = sample(p, &layout, reg, &columns, &values, &mut rng);
            let mut basis = Basis::default();
            kept.iter().for_each(|&c| basis.push(&cols[c]));
            phi.push(monomials.iter().map(|m| m.iter().map(|&i| values[i as usize]).product::<f64>()).collect());
            betas.push(dependent.iter().map(|&d| basis.coefficients(&cols[d])).collect::<Vec<_>>());
        }
        // A coefficient whose share of the dependent column is far below what
        // the dependency test resolves is noise of the least squares.
        let noise: Vec<Vec<f64>> =
            dependent.iter().map(|&d| kept.iter().map(|&j| NOISE * norm(&a[d]) / norm(&a[j])).collect()).collect();
        fit(&phi, &betas, &noise, fit_sets, kept.len(), dependent.len())
            .into_iter()
            .zip(&dependent)
            .map(|(c, &d)| (d, c))
            .collect::<Vec<_>>()
    };
    let mut combinations: Vec<ExprId> = kept.iter().map(|&c| candidates[c].1).collect();
    for (d, fold) in folds {
        let Some(per_kept) = fold else {
            // No polynomial fits: the column stays (the base set is then not
            // minimal, which the tests' rank check reports).
            kept.push(d);
            combinations.push(candidates[d].1);
            continue;
        };
        for (j, fitted) in per_kept.into_iter().enumerate() {
            let Some(coefs) = fitted else { continue };
            let terms: Vec<ExprId> = coefs
                .iter()
                .zip(&monomials)
                .filter(|(c, _)| **c != 0.0)
                .map(|(&c, m)| {
                    let c = p.constant(c);
                    let factors: Vec<ExprId> = m.iter().map(|&i| p.var(Var::Param(i))).collect();
                    factors.into_iter().fold(c, |acc, f| p.mul(acc, f))
                })
                .collect();
            let coefficient = p.sum(terms);
            let t = p.mul(coefficient, candidates[d].1);
            combinations[j] = p.add(combinations[j], t);
        }
    }
    let combinations = p.collect_like_terms(&combinations);
    let base_atom = reg.atom_base;
    let n_std = reg.len() as u32;
    let values = p.substitute(&combinations, |_, node| match node {
        Node::Var(Var::Ext(k)) if (base_atom..base_atom + n_std).contains(&k) => {
            Some(reg.values[(k - base_atom) as usize])
        }
        _ => None,
    });
    let values = p.collect_like_terms(&values);
    let columns: Vec<usize> = kept.iter().map(|&c| candidates[c].0).collect();
    let names = columns
        .iter()
        .zip(&combinations)
        .map(|(&k, &e)| {
            let plain = p.node(e) == Node::Var(reg.atom(k));
            format!("{}{}", reg.names[k], if plain { "" } else { "R" })
        })
        .collect();
    let rows = reg.rows.iter().map(|row| columns.iter().map(|&k| row[k]).collect()).collect();
    BaseParameters { names, combinations, values, columns, rows }
}

/// The absolute convention's regrouping (see the module docs).
fn regroup_absolute(p: &mut Pool, layout: &Layout, root: &[usize], shift: &[V3], groups: &mut [Option<Group>]) {
    let zero = p.zero();
    for (j, joint) in layout.joints.iter().enumerate().rev() {
        let JointKind::Revolute { axis } = joint.kind else { continue };
        let (Some(k), Some(_)) = (super::regroup::basis_axis(&axis), joint.coordinate) else { continue };
        let child = j + 1;
        let Some((m, h, inertia)) = groups[child] else { continue };
        let (b, c) = ((k + 1) % 3, (k + 2) % 3);
        let mut kept_h = h;
        kept_h[k] = zero;
        let mut kept_i = inertia;
        kept_i[b] = zero;
        kept_i[c] = p.sub(inertia[c], inertia[b]);
        groups[child] = Some((zero, kept_h, kept_i));
        let parent = root[joint.parent];
        if parent == 0 {
            continue;
        }
        let o = super::lower::lower3(p, &joint.origin);
        let r = vec3::add(p, shift[joint.parent], o);
        let mr = vec3::scale(p, m, r);
        let rr = super::vec3::dot(p, r, r);
        let pairs = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
        let moved: [ExprId; 6] = std::array::from_fn(|n| {
            let (a, b) = pairs[n];
            let outer = p.mul(r[a], r[b]);
            let s = if a == b { p.sub(rr, outer) } else { p.neg(outer) };
            p.mul(m, s)
        });
        groups[parent] = Some(match groups[parent] {
            None => (m, mr, moved),
            Some((m0, h0, i0)) => {
                let m1 = p.add(m0, m);
                let h1 = vec3::add(p, h0, mr);
                (m1, h1, std::array::from_fn(|n| p.add(i0[n], moved[n])))
            }
        });
    }
}

/// The standard columns `columns` of `Y` stacked over [`STATES`] random states at `params`.
fn sample(
    p: &Pool,
    layout: &Layout,
    reg: &Regressor,
    columns: &[usize],
    params: &[f64],
    rng: &mut SplitMix,
) -> Vec<Vec<f64>> {
    let dof = layout.dof();
    let roots: Vec<ExprId> = reg.rows.iter().flat_map(|row| columns.iter().map(|&k| row[k])).collect();
    let mut tape = crate::expr::Tape::new(p, &roots);
    let mut out = vec![Vec::with_capacity(STATES * dof); columns.len()];
    for _ in 0..STATES {
        let q: Vec<f64> = (0..dof).map(|_| std::f64::consts::PI * (2.0 * rng.unit() - 1.0)).collect();
        let qd: Vec<f64> = (0..dof).map(|_| 2.0 * (2.0 * rng.unit() - 1.0)).collect();
        let qdd: Vec<f64> = (0..dof).map(|_| 5.0 * (2.0 * rng.unit() - 1.0)).collect();
        let values = tape.eval(&Env { params, q: &q, qd: &qd, qdd: &qdd, ext: &[] });
        for i in 0..dof {
            for (c, column) in out.iter_mut().enumerate() {
                column.push(values[i * columns.len() + c]);
            }
        }
    }
    out
}

/// Per dependent column, per kept column, the polynomial coefficients (over
/// the monomials `phi` was evaluated on) of its dependency coefficient: least
/// squares over the first `fit_sets` sets, checked on the rest; `None` for a
/// dependent column some of whose coefficients no polynomial fits, and a
/// kept column's entry `None` when the coefficient is zero or below
/// `noise[d][j]` at every set.
#[allow(clippy::type_complexity)]
fn fit(
    phi: &[Vec<f64>],
    betas: &[Vec<Vec<f64>>],
    noise: &[Vec<f64>],
    fit_sets: usize,
    kept: usize,
    dependent: usize,
) -> Vec<Option<Vec<Option<Vec<f64>>>>> {
    let m = phi[0].len();
    let a = nalgebra::DMatrix::from_fn(fit_sets, m, |t, k| phi[t][k]);
    let svd = a.svd(true, true);
    (0..dependent)
        .map(|d| {
            (0..kept)
                .map(|j| {
                    let y = nalgebra::DVector::from_fn(fit_sets, |t, _| betas[t][d][j]);
                    let scale = y.amax().max(1.0);
                    if y.amax() <= 1e-12 * scale && betas[fit_sets..].iter().all(|b| b[d][j].abs() <= 1e-12) {
                        return Some(None);
                    }
                    if betas.iter().all(|b| b[d][j].abs() <= noise[d][j]) {
                        return Some(None);
                    }
                    let c = svd.solve(&y, 1e-14).ok()?;
                    // Terms below 1e-11 of the coefficient at every fitted set are noise.
                    let c: Vec<f64> = (0..m)
                        .map(|k| {
                            let size = (0..fit_sets).map(|t| (c[k] * phi[t][k]).abs()).fold(0.0, f64::max);
                            if size <= 1e-11 * scale {
                                0.0
                            } else {
                                snap(c[k])
                            }
                        })
                        .collect();
                    let ok = (0..phi.len()).all(|t| {
                        let v: f64 = (0..m).map(|k| c[k] * phi[t][k]).sum();
                        (v - betas[t][d][j]).abs() <= FIT * betas[t][d][j].abs().max(1.0)
                    });
                    ok.then_some(Some(c))
                })
                .collect()
        })
        .collect()
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// An orthonormal basis of the kept columns (modified Gram–Schmidt, twice)
/// and the triangular factor `R` that maps it back to them.
#[derive(Default)]
struct Basis {
    q: Vec<Vec<f64>>,
    /// `r[j]`: column `j`'s coordinates in `q[..=j]`.
    r: Vec<Vec<f64>>,
}

impl Basis {
    /// Coordinates of `v` in `q` and its residual.
    fn project(&self, v: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let mut res = v.to_vec();
        let mut coords = vec![0.0; self.q.len()];
        for _ in 0..2 {
            for (j, qj) in self.q.iter().enumerate() {
                let c = dot(qj, &res);
                coords[j] += c;
                res.iter_mut().zip(qj).for_each(|(x, y)| *x -= c * y);
            }
        }
        (coords, res)
    }

    fn push(&mut self, v: &[f64]) {
        let (mut coords, res) = self.project(v);
        let n = norm(&res);
        coords.push(n);
        self.q.push(res.iter().map(|x| x / n).collect());
        self.r.push(coords);
    }

    /// Least-squares coefficients of `v` on the kept columns: `R β = Qᵀ v`.
    fn coefficients(&self, v: &[f64]) -> Vec<f64> {
        let (coords, _) = self.project(v);
        let n = coords.len();
        let mut beta = vec![0.0; n];
        for j in (0..n).rev() {
            let s: f64 = (j + 1..n).map(|l| self.r[l][j] * beta[l]).sum();
            beta[j] = (coords[j] - s) / self.r[j][j];
        }
        beta
    }

    /// The coefficients of `v` (norm `n`) on the kept columns, if it depends on them.
    fn dependency(&self, v: &[f64], n: f64) -> Option<Vec<f64>> {
        let (_, res) = self.project(v);
        (norm(&res) <= DEPENDENT * n).then(|| self.coefficients(v))
    }
}

/// `x` rounded to a nearby integer or half-integer when within 1e-9 of one
/// (the coefficients of constant dependencies are such in practice), so that
/// printed combinations read `2 x` rather than `1.9999999998 x`.
fn snap(x: f64) -> f64 {
    let h = (2.0 * x).round() / 2.0;
    if (x - h).abs() <= 1e-9 * x.abs().max(1.0) {
        h
    } else {
        x
    }
}

/// SplitMix64: a fixed, dependency-free pseudo-random sequence, so that the
/// base set (and the emitted code) is the same on every run.
struct SplitMix(u64);

impl SplitMix {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}
