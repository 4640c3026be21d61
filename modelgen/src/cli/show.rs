//! `modelgen show`: closed-form formulas of points, as text, LaTeX or Rust.

use super::{Failure, LayoutArgs};
use clap::ValueEnum;
use modelgen::expr::{ExprId, Printer, TextStyle};
use modelgen::layout::LayoutNames;
use modelgen::Model;

#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
pub(crate) enum Quantity {
    Position,
    Velocity,
    Acceleration,
    Jacobian,
    /// M(q), upper triangle.
    MassMatrix,
    /// C(q, q̇) q̇.
    Coriolis,
    /// The Christoffel symbols of the first kind Γ_ijk of M (j ≤ k, nonzero ones).
    Christoffel,
    /// g(q).
    Gravity,
    /// τ_f = τ_r + τ_s.
    Friction,
    /// Σ JᵀΓ.
    External,
    /// τ of eq. (18).
    InverseDynamics,
    /// T and V.
    Energy,
    /// Each base parameter as a combination of the standard ones.
    BaseParameters,
    /// The grasped object (eqs. 7–8; a layout with `grasp:`).
    Grasp,
}

#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
pub(crate) enum Format {
    Text,
    Latex,
    Rust,
}

#[derive(clap::Args)]
pub(crate) struct ShowArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// Only this named point (default: every point).
    #[arg(long)]
    point: Option<String>,
    /// Only this quantity (default: position, velocity and acceleration).
    #[arg(long, value_enum)]
    quantity: Option<Quantity>,
    /// Notation.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Print formulas as the model builds them (shared parts named), not
    /// simplified for reading.
    #[arg(long)]
    raw: bool,
    /// M, C q̇ and g in the base parameters (SYMORO+'s form; with
    /// `--quantity mass-matrix`, `coriolis` or `gravity`, default all three).
    #[arg(long)]
    lumped: bool,
}

/// Expanded size (flops) past which a formula is printed with named shared parts.
const INLINE_LIMIT: f64 = 150.0;

pub(crate) fn run(args: &ShowArgs) -> Result<(), Failure> {
    let layout = args.layout.load()?;
    let mut model = Model::try_new(&layout, &modelgen::Limits::default())?;
    // Formed on demand: n³ partials of M that no emitted function needs.
    let christoffel = (args.quantity == Some(Quantity::Christoffel) && !layout.inertias.is_empty()).then(|| {
        let m = model.dynamics.mass_matrix.clone();
        modelgen::model::christoffel_symbols(&mut model.pool, &m)
    });
    let model = model;
    let points: Vec<usize> = match &args.point {
        Some(name) => vec![layout.point(name).ok_or_else(|| {
            let known: Vec<&str> = layout.points.iter().map(|p| p.name.as_str()).collect();
            Failure(format!("error: unknown point `{name}`; the layout's points are: {}", known.join(", ")))
        })?],
        None => (0..layout.points.len()).collect(),
    };
    let quantities = match args.quantity {
        Some(q) => vec![q],
        None => vec![Quantity::Position, Quantity::Velocity, Quantity::Acceleration],
    };
    if args.lumped {
        return lumped(&model, args.quantity, args.format);
    }
    if args.quantity == Some(Quantity::BaseParameters) {
        return base_parameters(&model, args.format);
    }
    if args.quantity == Some(Quantity::Grasp) {
        let labelled = grasp_roots(&model).ok_or_else(|| {
            Failure("error: --quantity grasp: the layout has no `grasp:` key, so it holds no object\n  hint: see docs/layout.md#grasp".into())
        })?;
        match args.format {
            Format::Rust => {
                let pairs: Vec<(String, ExprId)> = labelled.iter().map(|(_, l, r)| (l.clone(), *r)).collect();
                out!("{}", modelgen::emit::rust_snippet(&model, &pairs));
            }
            Format::Text | Format::Latex => print_formulas(&model, &labelled, args.format, args.raw),
        }
        return Ok(());
    }
    let mut labelled: Vec<(String, String, ExprId)> = Vec::new(); // (heading, label, root)
    let mut points = points;
    if let Some(q) = args.quantity.filter(|q| dynamics_quantity(*q)) {
        if layout.inertias.is_empty() {
            return Err(Failure("error: the layout has no mass data, so it has no dynamics".into()));
        }
        labelled = match &christoffel {
            Some(gamma) => christoffel_roots(&model, gamma),
            None => dynamics_roots(&model, q),
        };
        if labelled.is_empty() && christoffel.is_some() {
            let mark = if args.format == Format::Latex { "%" } else { "#" };
            outln!("{mark} Christoffel symbols of the first kind: every Γ_ijk is zero (M does not depend on q)");
            return Ok(());
        }
        points.clear();
    }
    for &k in &points {
        let name = &layout.points[k].name;
        for &q in &quantities {
            let (heading, prefix, roots): (&str, &str, Vec<ExprId>) = match q {
                Quantity::Position => ("position [m]", "", model.points[k].position.to_vec()),
                Quantity::Velocity => ("velocity [m/s]", "v", model.points[k].velocity.to_vec()),
                Quantity::Acceleration => ("acceleration [m/s²]", "a", model.points[k].acceleration.to_vec()),
                Quantity::Jacobian => ("linear Jacobian dv/dq̇ (rows x y z, columns in q order)", "J", Vec::new()),
                _ => unreachable!("dynamics quantities are handled above"),
            };
            if q == Quantity::Jacobian {
                for (r, axis) in ["x", "y", "z"].iter().enumerate() {
                    for (c, coord) in layout.coordinates.iter().enumerate() {
                        let root = model.linear_jacobians[k][c][r];
                        labelled.push((format!("{name}: {heading}"), format!("J_{axis}_{name}_{}", coord.name), root));
                    }
                }
                continue;
            }
            for (axis, root) in ["x", "y", "z"].iter().zip(roots) {
                labelled.push((
                    format!("{name}: {heading}"),
                    format!("{prefix}{}{axis}_{name}", if prefix.is_empty() { "" } else { "_" }),
                    root,
                ));
            }
        }
    }
    match args.format {
        Format::Rust => {
            let pairs: Vec<(String, ExprId)> = labelled.iter().map(|(_, l, r)| (l.clone(), *r)).collect();
            out!("{}", modelgen::emit::rust_snippet(&model, &pairs));
        }
        Format::Text | Format::Latex => print_formulas(&model, &labelled, args.format, args.raw),
    }
    Ok(())
}

fn print_formulas(model: &Model, labelled: &[(String, String, ExprId)], format: Format, raw: bool) {
    let names = LayoutNames(&model.layout);
    let style = if format == Format::Latex { TextStyle::Latex } else { TextStyle::Text };
    let roots: Vec<ExprId> = labelled.iter().map(|(_, _, r)| *r).collect();
    // Simplified for reading (modelgen::display); the model's own form when
    // asked for, or when some formula is too large to expand.
    let simplified: Option<Vec<String>> = if raw {
        None
    } else {
        roots.iter().map(|&r| modelgen::display::formula(&model.pool, r, &names, style)).collect()
    };
    if let Some(texts) = simplified {
        print_lines(labelled, &texts, style);
        return;
    }
    let big = modelgen::program::tree_counts(&model.pool, &roots).flops() > INLINE_LIMIT * roots.len() as f64;
    let program = modelgen::program::Program::schedule(&model.pool, &roots);
    let temp_names: std::collections::HashMap<ExprId, String> = if big {
        program
            .lets
            .iter()
            .filter(|id| !roots.contains(id))
            .enumerate()
            .map(|(k, &id)| (id, if style == TextStyle::Latex { format!("t_{{{k}}}") } else { format!("t{k}") }))
            .collect()
    } else {
        Default::default()
    };
    let bound = |id: ExprId| temp_names.get(&id).cloned();
    let printer = Printer::new(&model.pool, &names, style).with_bound(&bound);
    let latex = style == TextStyle::Latex;
    if latex {
        outln!("\\begin{{align*}}");
    }
    if big {
        outln!("{}", if latex { "% shared subexpressions" } else { "# shared subexpressions" });
        for &id in program.lets.iter().filter(|id| temp_names.contains_key(id)) {
            let eq = if latex { "&=" } else { "=" };
            let end = if latex { " \\\\" } else { "" };
            outln!("{} {eq} {}{end}", temp_names[&id], printer.print(id));
        }
    }
    let mut heading = "";
    for (h, label, root) in labelled {
        if h != heading {
            heading = h;
            outln!("{} {h}", if latex { "%" } else { "#" });
        }
        if latex {
            outln!("{} &= {} \\\\", latex_label(label), printer.print(*root));
        } else {
            outln!("{label} = {}", printer.print(*root));
        }
    }
    if latex {
        outln!("\\end{{align*}}");
    }
}

/// `label = text` lines under their headings (an `align*` block in LaTeX).
fn print_lines(labelled: &[(String, String, ExprId)], texts: &[String], style: TextStyle) {
    let latex = style == TextStyle::Latex;
    if latex {
        outln!("\\begin{{align*}}");
    }
    let mut heading = "";
    for ((h, label, _), text) in labelled.iter().zip(texts) {
        if h != heading {
            heading = h;
            outln!("{} {h}", if latex { "%" } else { "#" });
        }
        if latex {
            outln!("{} &= {text} \\\\", latex_label(label));
        } else {
            outln!("{label} = {text}");
        }
    }
    if latex {
        outln!("\\end{{align*}}");
    }
}

/// `v_xT` → `v_{x,T}`, `xT` → `x_{T}`.
fn latex_label(label: &str) -> String {
    let parts: Vec<&str> = label.split('_').collect();
    match parts.as_slice() {
        [axis, point] => format!("{axis}_{{{point}}}"),
        [q, axis, point] => format!("{q}_{{{axis}{point}}}"),
        [q, axis, point, coord] => format!("{q}_{{{axis}{point},{}}}", modelgen::expr::latex_identifier(coord)),
        _ => label.to_string(),
    }
}

fn dynamics_quantity(q: Quantity) -> bool {
    !matches!(
        q,
        Quantity::Position | Quantity::Velocity | Quantity::Acceleration | Quantity::Jacobian | Quantity::Grasp
    )
}

/// `--lumped`: M, C q̇ and g in the base parameters, simplified for reading.
fn lumped(model: &Model, quantity: Option<Quantity>, format: Format) -> Result<(), Failure> {
    let wanted = match quantity {
        None => vec![Quantity::MassMatrix, Quantity::Coriolis, Quantity::Gravity],
        Some(q @ (Quantity::MassMatrix | Quantity::Coriolis | Quantity::Gravity)) => vec![q],
        Some(_) => {
            return Err(Failure(
                "error: --lumped writes M, C q̇ and g in the base parameters\n  hint: use --quantity mass-matrix, coriolis or gravity, or leave --quantity out".into(),
            ))
        }
    };
    if format == Format::Rust {
        return Err(Failure(
            "error: --lumped prints formulas (text or LaTeX); the emitted code has base_regressor and base_parameters\n  hint: use --format text or --format latex".into(),
        ));
    }
    let Some(l) = modelgen::display::Lumped::new(model) else {
        return Err(Failure("error: the layout has no mass data, so it has no base parameters".into()));
    };
    let layout_names = LayoutNames(&model.layout);
    let names = modelgen::display::LumpedNames { inner: &layout_names, lumped: &l };
    let style = if format == Format::Latex { TextStyle::Latex } else { TextStyle::Text };
    let coords: Vec<&str> = model.layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    let mut labelled: Vec<(String, String, ExprId)> = Vec::new();
    for q in wanted {
        match q {
            Quantity::MassMatrix => {
                for (i, row) in l.mass_matrix.iter().enumerate() {
                    for (j, &r) in row.iter().enumerate().skip(i) {
                        labelled.push((
                            "mass matrix M in the base parameters".into(),
                            format!("M_{}_{}", i + 1, j + 1),
                            r,
                        ));
                    }
                }
            }
            Quantity::Coriolis => labelled.extend(
                l.coriolis
                    .iter()
                    .zip(&coords)
                    .map(|(&r, c)| ("C(q, q̇) q̇ in the base parameters".into(), format!("C_{c}"), r)),
            ),
            _ => labelled.extend(
                l.gravity
                    .iter()
                    .zip(&coords)
                    .map(|(&r, c)| ("g(q) in the base parameters".into(), format!("g_{c}"), r)),
            ),
        }
    }
    let texts: Vec<String> = labelled
        .iter()
        .map(|(_, _, r)| {
            modelgen::display::formula(&l.pool, *r, &names, style).unwrap_or_else(|| l.pool.display(*r, &names, style))
        })
        .collect();
    print_lines(&labelled, &texts, style);
    Ok(())
}

/// `(heading, label, root)` of the nonzero Christoffel symbols `Γ_ijk`, `j ≤ k`.
fn christoffel_roots(model: &Model, gamma: &[Vec<Vec<ExprId>>]) -> Vec<(String, String, ExprId)> {
    let heading = "Christoffel symbols of the first kind Γ_ijk = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i), j ≤ k \
(Γ_ikj = Γ_ijk; (C q̇)_i = Σ_jk Γ_ijk q̇_j q̇_k); the zero ones left out";
    let mut out = Vec::new();
    for (i, plane) in gamma.iter().enumerate() {
        for (j, row) in plane.iter().enumerate() {
            for (k, &g) in row.iter().enumerate().skip(j) {
                // Terms that cancel only after expansion are zero too.
                let names = LayoutNames(&model.layout);
                let zero = model.pool.is_const(g, 0.0)
                    || modelgen::display::formula(&model.pool, g, &names, TextStyle::Text).as_deref() == Some("0");
                if !zero {
                    out.push((heading.to_string(), format!("Gamma_{}_{}_{}", i + 1, j + 1, k + 1), g));
                }
            }
        }
    }
    out
}

/// `(heading, label, root)` for a dynamics quantity; labels are identifiers.
fn dynamics_roots(model: &Model, q: Quantity) -> Vec<(String, String, ExprId)> {
    let d = &model.dynamics;
    let coords: Vec<String> = model.layout.coordinates.iter().map(|c| c.name.clone()).collect();
    let per_joint = |heading: &str, prefix: &str, roots: &[ExprId]| -> Vec<(String, String, ExprId)> {
        roots.iter().zip(&coords).map(|(&r, c)| (heading.to_string(), format!("{prefix}_{c}"), r)).collect()
    };
    match q {
        Quantity::MassMatrix => {
            let mut out = Vec::new();
            for (i, row) in d.mass_matrix.iter().enumerate() {
                for (j, &r) in row.iter().enumerate().skip(i) {
                    out.push(("mass matrix M (upper triangle)".to_string(), format!("M_{}_{}", i + 1, j + 1), r));
                }
            }
            out
        }
        Quantity::Coriolis => per_joint("Coriolis and centrifugal torques C(q, q̇) q̇", "C", &d.coriolis),
        Quantity::Gravity => per_joint("gravity torques g(q)", "g", &d.gravity),
        Quantity::Friction => per_joint("friction torques τ_f = τ_r + τ_s", "tau_f", &d.friction),
        Quantity::External => per_joint("interaction torques Σ JᵀΓ (Γ_j = forces_j)", "tau_ext", &d.external),
        Quantity::InverseDynamics => {
            per_joint("inverse dynamics τ = M q̈ + C q̇ + g + τ_f − Σ JᵀΓ − λ_u", "tau", &d.total)
        }
        Quantity::Energy => vec![
            ("energies [J]".to_string(), "T".to_string(), d.kinetic_energy),
            ("energies [J]".to_string(), "V".to_string(), d.potential_energy),
        ],
        _ => Vec::new(),
    }
}

/// `(heading, label, root)` of the grasp quantities (eqs. 7–8), for a layout with `grasp:`.
pub(crate) fn grasp_roots(model: &Model) -> Option<Vec<(String, String, ExprId)>> {
    let g = model.grasp.as_ref()?;
    let h = |s: &str| s.to_string();
    let mut out = Vec::new();
    for (axis, &r) in ["x", "y", "z"].iter().zip(&g.object_acceleration) {
        out.push((h("object acceleration [m/s²], jaw frame (x = jaw normal)"), format!("a_obj_{axis}"), r));
    }
    let eq8 = "eq. (8): tangential force per jaw [N], N_L − N_R [N]";
    out.push((h(eq8), h("F_y"), g.friction_per_jaw[0]));
    out.push((h(eq8), h("F_z"), g.friction_per_jaw[1]));
    out.push((h(eq8), h("N_L_minus_N_R"), g.normal_force_difference));
    let grip = "grip: least normal force on the less loaded jaw [N] (μ_min), slip for every μ below [N] (μ_max), contact compression [m]";
    out.push((h(grip), h("N_min"), g.normal_force_min));
    out.push((h(grip), h("N_slip"), g.normal_force_slip));
    out.push((h(grip), h("squeeze_min"), g.squeeze_min));
    for (c, &r) in model.layout.coordinates.iter().zip(&g.joint_torque) {
        out.push((h("eq. (7): the object's load on the joints J_Gᵀ m (a_G − g)"), format!("tau_obj_{}", c.name), r));
    }
    Some(out)
}

/// `--quantity base-parameters`: each base parameter as a combination of the
/// standard parameters (text or LaTeX), or its value from `p` (Rust).
fn base_parameters(model: &Model, format: Format) -> Result<(), Failure> {
    let Some(reg) = &model.regressor else {
        return Err(Failure("error: the layout has no mass data, so it has no regressor or base parameters".into()));
    };
    let base = &reg.base;
    if format == Format::Rust {
        let pairs: Vec<(String, ExprId)> =
            base.names.iter().zip(&base.values).map(|(n, &v)| (n.replace('.', "_"), v)).collect();
        out!("{}", modelgen::emit::rust_snippet(model, &pairs));
        return Ok(());
    }
    let latex = format == Format::Latex;
    let style = if latex { TextStyle::Latex } else { TextStyle::Text };
    let heading = format!(
        "{} base parameters of {} standard ones (m, m c, I about the body origin in the body frame; friction)",
        base.len(),
        reg.len()
    );
    outln!("{} {heading}", if latex { "%" } else { "#" });
    if latex {
        outln!("\\begin{{align*}}");
    }
    for (j, name) in base.names.iter().enumerate() {
        let text = modelgen::model::base_parameter_formula(model, j, style);
        if latex {
            outln!("\\mathrm{{{}}} &= {text} \\\\", name.replace('_', "\\_"));
        } else {
            outln!("{name} = {text}");
        }
    }
    if latex {
        outln!("\\end{{align*}}");
    }
    Ok(())
}
