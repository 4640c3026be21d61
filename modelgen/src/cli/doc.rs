//! `modelgen doc`: every formula of a layout as a document, as the paper's
//! appendix prints them — each point's coordinates, velocity and acceleration,
//! the links' angular rates, then M, C q̇, g, friction and the inverse
//! dynamics — the base parameters as combinations of the standard ones, and
//! the parameter table. Formulas are simplified for reading
//! (`modelgen::display`: collected, cancelled, `cos(theta2 + theta4)`,
//! `(l6 + l7)*sin(theta3)`, short numbers), with square roots and `tanh`
//! defined once where they would make a formula too long; a block still too
//! long to typeset prints the model's own form with shared subexpressions
//! named.

use super::{Failure, LayoutArgs};
use clap::ValueEnum;
use modelgen::escape;
use modelgen::expr::{latex_identifier, ExprId, Printer, TextStyle};
use modelgen::layout::LayoutNames;
use modelgen::model::StandardNames;
use modelgen::program::{tree_counts, Program};
use modelgen::Model;
use std::collections::HashMap;
use std::fmt::Write;

#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
pub(crate) enum DocFormat {
    Markdown,
    Latex,
}

#[derive(clap::Args)]
pub(crate) struct DocArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// Document format.
    #[arg(long, value_enum, default_value = "markdown")]
    format: DocFormat,
    /// Output file (written atomically, only when changed); default: standard output.
    /// `-o/--output` like the other commands; `--out` is kept as an alias.
    #[arg(short, long = "output", visible_alias = "out")]
    out: Option<std::path::PathBuf>,
}

/// A block of formulas: `(label, root)`; shared subexpressions are named when
/// the block written as trees would be long.
struct Block {
    title: String,
    latex_title: String,
    /// `(text label, LaTeX label, root)`.
    rows: Vec<(String, String, ExprId)>,
    /// The rows already written out `(text, LaTeX)`, printed as they are
    /// (the base parameters, see `modelgen::model::base_parameter_formula`).
    shown: Option<Vec<(String, String)>>,
}

/// `upper_arm_cuff` → `\text{upper\_arm\_cuff}` (a subscript-safe name).
fn tex_name(name: &str) -> String {
    if name.contains('_') {
        format!("\\text{{{}}}", name.replace('_', "\\_"))
    } else {
        latex_identifier(name)
    }
}

fn block(title: &str, latex_title: &str, rows: Vec<(String, String, ExprId)>) -> Block {
    Block { title: title.into(), latex_title: latex_title.into(), rows, shown: None }
}

const INLINE_LIMIT: f64 = 120.0;

fn blocks(model: &Model) -> Vec<Block> {
    let l = &model.layout;
    let mut out = Vec::new();
    let axes = ["x", "y", "z"];
    for (k, p) in l.points.iter().enumerate() {
        let pk = &model.points[k];
        let mut rows = Vec::new();
        for (prefix, v) in [("", pk.position), ("v_", pk.velocity), ("a_", pk.acceleration)] {
            for (a, &r) in axes.iter().zip(&v) {
                let tex = if prefix.is_empty() {
                    format!("{a}_{{{}}}", tex_name(&p.name))
                } else {
                    format!("{}_{{{a}{}}}", &prefix[..1], tex_name(&p.name))
                };
                rows.push((format!("{prefix}{a}{}", p.name), tex, r));
            }
        }
        out.push(block(&format!("Point {}", p.name), &format!("Point {}", p.name.replace('_', "\\_")), rows));
    }
    let mut rates = Vec::new();
    for (j, joint) in l.joints.iter().enumerate() {
        if joint.coordinate.is_none() {
            continue;
        }
        let b = &model.bodies[j + 1];
        for (a, (&w, &al)) in axes.iter().zip(b.angular_velocity.iter().zip(&b.angular_acceleration)) {
            rates.push((format!("omega_{a}{}", joint.name), format!("\\omega_{{{a}{}}}", tex_name(&joint.name)), w));
            rates.push((format!("alpha_{a}{}", joint.name), format!("\\alpha_{{{a}{}}}", tex_name(&joint.name)), al));
        }
    }
    out.push(block(
        "Angular velocities and accelerations of the links",
        "Angular velocities and accelerations of the links",
        rates,
    ));
    if !l.inertias.is_empty() {
        let d = &model.dynamics;
        let coords: Vec<&str> = l.coordinates.iter().map(|c| c.name.as_str()).collect();
        let per = |prefix: &str, tex: &str, v: &[ExprId]| {
            v.iter()
                .zip(&coords)
                .map(|(&r, c)| (format!("{prefix}_{c}"), format!("{{{tex}}}_{{{}}}", tex_name(c)), r))
                .collect::<Vec<_>>()
        };
        let mut m = Vec::new();
        for (i, row) in d.mass_matrix.iter().enumerate() {
            for (j, &r) in row.iter().enumerate().skip(i) {
                m.push((format!("M_{}_{}", i + 1, j + 1), format!("M_{{{},{}}}", i + 1, j + 1), r));
            }
        }
        out.push(block(
            "Mass matrix M(q) (upper triangle; M is symmetric)",
            "Mass matrix $M(q)$ (upper triangle; $M$ is symmetric)",
            m,
        ));
        out.push(block(
            "Coriolis and centrifugal torques C(q, q̇) q̇",
            "Coriolis and centrifugal torques $C(q,\\dot q)\\,\\dot q$",
            per("C", "(C\\dot q)", &d.coriolis),
        ));
        out.push(block("Gravity torques g(q)", "Gravity torques $g(q)$", per("g", "g", &d.gravity)));
        out.push(block(
            "Friction τ_f = τ_r + τ_s",
            "Friction $\\tau_f = \\tau_r + \\tau_s$",
            per("tau_f", "\\tau_f", &d.friction),
        ));
        let has_external = d.external.iter().any(|&e| !model.pool.is_const(e, 0.0));
        if has_external {
            out.push(block(
                "Interaction torques Σ_j J_jᵀ Γ_j (F_P_x: the force on point P along x)",
                "Interaction torques $\\sum_j J_j^T\\Gamma_j$",
                per("tau_ext", "\\tau_{\\mathrm{ext}}", &d.external),
            ));
        }
        let mut b = block(
            "Inverse dynamics, eq. (18): τ = M q̈ + C q̇ + g + τ_f − Σ JᵀΓ − λ_u",
            "Inverse dynamics, eq.~(18): $\\tau = M\\ddot q + C\\dot q + g + \\tau_f - \\sum_j J_j^T\\Gamma_j - \\lambda_u$",
            per("tau", "\\tau", &d.total),
        );
        b.shown = Some(inverse_dynamics_rows(model, has_external));
        out.push(b);
    }
    if let Some(g) = super::show::grasp_roots(model) {
        let rows = g
            .into_iter()
            .map(|(_, label, r)| {
                let tex = format!("\\mathrm{{{}}}", label.replace('_', "\\_"));
                (label, tex, r)
            })
            .collect();
        out.push(block(
            "The grasped object, eqs. (7)–(8): its acceleration in the jaw frame, the friction per jaw, N_L − N_R, the minimum grip N_min = sqrt(F_y² + F_z²)/μ_min, and the load J_Gᵀ m (a_G − g) on the joints",
            "The grasped object, eqs.~(7)--(8): acceleration in the jaw frame, friction per jaw, $N_L - N_R$, $N_{\\min} = \\sqrt{F_y^2 + F_z^2}/\\mu_{\\min}$, and the load $J_G^T m (a_G - g)$",
            rows,
        ));
    }
    if let Some(reg) = &model.regressor {
        let base = &reg.base;
        let rows = base
            .names
            .iter()
            .zip(&base.combinations)
            .map(|(n, &e)| (n.clone(), format!("\\mathrm{{{}}}", n.replace('_', "\\_")), e))
            .collect();
        let mut b = block(
            &format!(
                "Base parameters: {} combinations of the {} standard ones (per moving body m, m c, I about its origin in its frame; friction), the columns of base_regressor",
                base.len(),
                reg.len()
            ),
            &format!("Base parameters: {} combinations of the {} standard ones", base.len(), reg.len()),
            rows,
        );
        b.shown = Some(
            (0..base.len())
                .map(|j| {
                    let text = |style| modelgen::model::base_parameter_formula(model, j, style);
                    (text(TextStyle::Text), text(TextStyle::Latex))
                })
                .collect(),
        );
        out.push(b);
    }
    out
}

/// Eq. (18) row by row in the terms the blocks above print: `tau_theta1 =
/// M_1_1*theta1_ddot + … + C_theta1 + g_theta1 + tau_f_theta1 − tau_ext_theta1
/// − lambda_1`, `(text, LaTeX)`, M's lower triangle read from the printed upper
/// one. A term that is the constant zero (a tree's cross-arm M entries, a
/// joint gravity does not load) is left out. Written out whole the 7-DOF rows
/// run to thousands of operations; in these terms each is one line, and the
/// terms are the simplified formulas above (`has_external`: the document
/// prints the interaction-torque block).
fn inverse_dynamics_rows(model: &Model, has_external: bool) -> Vec<(String, String)> {
    let d = &model.dynamics;
    let names = LayoutNames(&model.layout);
    let zero = |id: ExprId| model.pool.is_const(id, 0.0);
    let atom = |var: modelgen::expr::Var, style| {
        let mut pool = modelgen::expr::Pool::new();
        let id = pool.var(var);
        Printer::new(&pool, &names, style).print(id)
    };
    let coords: Vec<&str> = model.layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    (0..coords.len())
        .map(|i| {
            let (mut text, mut tex): (Vec<String>, Vec<String>) = (Vec::new(), Vec::new());
            for (j, &m) in d.mass_matrix[i].iter().enumerate() {
                if zero(m) {
                    continue;
                }
                let (a, b) = (i.min(j) + 1, i.max(j) + 1);
                let qdd = modelgen::expr::Var::Qdd(j as u32);
                text.push(format!("+ M_{a}_{b}*{}", atom(qdd, TextStyle::Text)));
                tex.push(format!("+ M_{{{a},{b}}}\\,{}", atom(qdd, TextStyle::Latex)));
            }
            let c = tex_name(coords[i]);
            let mut terms = vec![
                (d.coriolis[i], "+", "C", format!("{{(C\\dot q)}}_{{{c}}}")),
                (d.gravity[i], "+", "g", format!("{{g}}_{{{c}}}")),
                (d.friction[i], "+", "tau_f", format!("{{\\tau_f}}_{{{c}}}")),
            ];
            if has_external {
                terms.push((d.external[i], "-", "tau_ext", format!("{{\\tau_{{\\mathrm{{ext}}}}}}_{{{c}}}")));
            }
            for (id, sign, label, latex) in terms {
                if !zero(id) {
                    text.push(format!("{sign} {label}_{}", coords[i]));
                    tex.push(format!("{sign} {latex}"));
                }
            }
            let lambda = d.disturbance[i];
            text.push(format!("- {}", Printer::new(&model.pool, &names, TextStyle::Text).print(lambda)));
            tex.push(format!("- {}", Printer::new(&model.pool, &names, TextStyle::Latex).print(lambda)));
            let join = |terms: Vec<String>| {
                let s = terms.join(" ");
                s.strip_prefix("+ ").map(str::to_string).unwrap_or_else(|| format!("-{}", &s[1..]))
            };
            (join(text), join(tex))
        })
        .collect()
}

/// Breaks a long LaTeX right-hand side at top-level `+`/`−` into aligned lines.
fn break_lines(tex: &str) -> String {
    const WIDTH: usize = 140;
    let mut out = String::new();
    let (mut depth, mut line) = (0i32, 0usize);
    let mut i = 0;
    while i < tex.len() {
        let rest = &tex[i..];
        // `\left(` counts twice (here and at its `(`), as `\right)` does: balanced.
        if rest.starts_with("\\left(") || rest.starts_with('{') || rest.starts_with('(') {
            depth += 1;
        } else if rest.starts_with("\\right)") || rest.starts_with('}') || rest.starts_with(')') {
            depth -= 1;
        }
        if depth == 0 && line > WIDTH && (rest.starts_with(" + ") || rest.starts_with(" - ")) {
            out.push_str(" \\\\\n&\\quad");
            line = 0;
        }
        let ch = rest.chars().next().expect("in bounds");
        out.push(ch);
        line += 1;
        i += ch.len_utf8();
    }
    out
}

/// Longest LaTeX line (after [`break_lines`]) a simplified block may have:
/// a sum nested in one product cannot be broken, and TeX refuses a line
/// past ~16,000 pt.
const LONGEST_LINE: usize = 1500;

/// Formulas simplified for reading: `(definitions, rows)`, each `(label or
/// formula text, LaTeX)`.
type Readable = (Vec<(String, String, String, String)>, Vec<(String, String)>);

/// The block's formulas simplified for reading, or `None` when one is too
/// large to expand or too long to typeset unbroken, and the block prints the
/// model's form with shared subexpressions named instead. When the formulas
/// alone are too long, the nodes they keep whole (the skin friction's square
/// roots, `tanh`) are defined once as `s0`, `s1`, … first. Decided on the
/// LaTeX so that the Markdown and LaTeX documents show the same forms.
fn readable(model: &Model, roots: &[ExprId], names: &dyn modelgen::expr::Names) -> Option<Readable> {
    let fits = |tex: &str| tex.lines().all(|l| l.len() <= LONGEST_LINE);
    let rows = |named: &modelgen::display::Named| -> Option<Vec<(String, String)>> {
        roots
            .iter()
            .map(|&r| {
                let (text, tex) = modelgen::display::formula_text_and_latex(&model.pool, r, names, named)?;
                let tex = break_lines(&tex);
                fits(&tex).then_some((text, tex))
            })
            .collect()
    };
    if let Some(r) = rows(&Default::default()) {
        return Some((Vec::new(), r));
    }
    let kept = modelgen::display::kept_whole(&model.pool, roots);
    let named: modelgen::display::Named =
        kept.iter().enumerate().map(|(k, &id)| (id, (format!("s{k}"), format!("s_{{{k}}}")))).collect();
    let definitions = kept
        .iter()
        .map(|&id| {
            let (text, tex) = modelgen::display::definition_text_and_latex(&model.pool, id, names, &named);
            let tex = break_lines(&tex);
            let (label, latex_label) = named[&id].clone();
            fits(&tex).then_some((label, latex_label, text, tex))
        })
        .collect::<Option<Vec<_>>>()?;
    Some((definitions, rows(&named)?))
}

fn render(model: &Model, format: DocFormat) -> String {
    let l = &model.layout;
    // The standard parameters' names for the base parameters' atoms.
    let layout_names = LayoutNames(l);
    let standard_names = model.regressor.as_ref().map(|regressor| StandardNames { layout: l, regressor });
    let names: &dyn modelgen::expr::Names = match &standard_names {
        Some(n) => n,
        None => &layout_names,
    };
    let latex = format == DocFormat::Latex;
    let style = if latex { TextStyle::Latex } else { TextStyle::Text };
    let mut s = String::new();
    let w = &mut s;
    if latex {
        let _ = writeln!(w, "% @generated by `modelgen doc` from {}: do not edit.", escape::latex_comment(&l.file));
        let _ = writeln!(w, "\\documentclass[10pt]{{article}}\n\\usepackage{{amsmath}}\n\\setlength{{\\textwidth}}{{17cm}}\n\\setlength{{\\oddsidemargin}}{{-0.5cm}}\n\\usepackage[T1]{{fontenc}}\n\\allowdisplaybreaks\n\\begin{{document}}");
        let _ = writeln!(
            w,
            "\\section*{{Model \\texttt{{{}}}: closed-form kinematics and dynamics}}",
            l.name.replace('_', "\\_")
        );
    } else {
        let _ =
            writeln!(w, "<!-- @generated by `modelgen doc` from {}: do not edit. -->", escape::xml_comment(&l.file));
        let _ = writeln!(w, "# Model `{}`: closed-form kinematics and dynamics\n", l.name);
    }
    let convention = format!("{:?}", l.convention).to_lowercase();
    let intro = format!(
        "{} Convention: {convention}; {} arm. All vectors in the ground frame, SI units; \
angles in rad. `thetaN_dot` and `thetaN_ddot` are the paper's ω and α.",
        if latex { escape::latex_text(&l.doc) } else { escape::markdown_text(&l.doc) },
        format!("{:?}", l.side).to_lowercase()
    );
    // The layout's doc is escaped already; the fixed text around it has `_`, `` ` ``, ω and α.
    let tex_intro = || {
        let doc = escape::latex_text(&l.doc);
        let (head, tail) = intro.split_at(doc.len());
        let tail = tail.replace('_', "\\_").replace('`', "").replace('ω', "$\\omega$").replace('α', "$\\alpha$");
        format!("{head}{tail}")
    };
    let _ = writeln!(w, "{}\n", if latex { tex_intro() } else { intro.clone() });
    // Parameter table.
    let sizes: Vec<&str> = l.sizes.iter().map(|s| s.name.as_str()).collect();
    if latex {
        let _ = writeln!(
            w,
            "\\subsection*{{Parameters}}\n\\begin{{tabular}}{{l l {}}}\nname & unit & {} \\\\ \\hline",
            "r ".repeat(sizes.len()),
            sizes.join(" & ")
        );
        for p in &l.parameters {
            let vals: Vec<String> = p.values.iter().map(|v| format!("{v}")).collect();
            let _ =
                writeln!(w, "${}$ & {} & {} \\\\", tex_name(&p.name), escape::latex_text(&p.unit), vals.join(" & "));
        }
        let _ = writeln!(w, "\\end{{tabular}}\n");
    } else {
        let _ = writeln!(
            w,
            "## Parameters\n\n| name | unit | {} | description |\n|---|---|{}---|",
            sizes.join(" | "),
            "---:|".repeat(sizes.len())
        );
        for p in &l.parameters {
            let vals: Vec<String> = p.values.iter().map(|v| format!("{v}")).collect();
            let (unit, doc) = (escape::markdown_text(&p.unit), escape::markdown_text(&p.doc));
            let _ = writeln!(w, "| `{}` | {unit} | {} | {doc} |", p.name, vals.join(" | "));
        }
        let _ = writeln!(w);
    }
    for block in blocks(model) {
        if let Some(shown) = &block.shown {
            if latex {
                let _ = writeln!(w, "\\subsection*{{{}}}\n\\begin{{align*}}", block.latex_title);
                for ((_, tex, _), (_, formula)) in block.rows.iter().zip(shown) {
                    let _ = writeln!(w, "{tex} &= {} \\\\", break_lines(formula));
                }
                let _ = writeln!(w, "\\end{{align*}}\n");
            } else {
                let _ = writeln!(w, "## {}\n\n```text", block.title);
                for ((label, _, _), (formula, _)) in block.rows.iter().zip(shown) {
                    let _ = writeln!(w, "{label} = {formula}");
                }
                let _ = writeln!(w, "```\n");
            }
            continue;
        }
        let roots: Vec<ExprId> = block.rows.iter().map(|(_, _, r)| *r).collect();
        if let Some((definitions, texts)) = readable(model, &roots, names) {
            if latex {
                let _ = writeln!(w, "\\subsection*{{{}}}\n\\begin{{align*}}", block.latex_title);
                for (_, label, _, tex) in &definitions {
                    let _ = writeln!(w, "{label} &= {tex} \\\\");
                }
                for ((_, tex, _), (_, text)) in block.rows.iter().zip(&texts) {
                    let _ = writeln!(w, "{tex} &= {text} \\\\");
                }
                let _ = writeln!(w, "\\end{{align*}}\n");
            } else {
                let _ = writeln!(w, "## {}\n\n```text", block.title);
                for (label, _, text, _) in &definitions {
                    let _ = writeln!(w, "{label} = {text}");
                }
                for ((label, _, _), (text, _)) in block.rows.iter().zip(&texts) {
                    let _ = writeln!(w, "{label} = {text}");
                }
                let _ = writeln!(w, "```\n");
            }
            continue;
        }
        let long = tree_counts(&model.pool, &roots).flops() > INLINE_LIMIT * roots.len().max(1) as f64;
        let program = Program::schedule(&model.pool, &roots);
        let temps: HashMap<ExprId, String> = if long {
            program
                .lets
                .iter()
                .filter(|id| !roots.contains(id))
                .enumerate()
                .map(|(k, &id)| (id, if latex { format!("t_{{{k}}}") } else { format!("t{k}") }))
                .collect()
        } else {
            HashMap::new()
        };
        let bound = |id: ExprId| temps.get(&id).cloned();
        let printer = Printer::new(&model.pool, names, style).with_bound(&bound);
        let ordered: Vec<ExprId> = program.lets.iter().copied().filter(|id| temps.contains_key(id)).collect();
        if latex {
            let _ = writeln!(w, "\\subsection*{{{}}}\n\\begin{{align*}}", block.latex_title);
            for &id in &ordered {
                let _ = writeln!(w, "{} &= {} \\\\", temps[&id], break_lines(&printer.print(id)));
            }
            for (_, tex, root) in &block.rows {
                let _ = writeln!(w, "{tex} &= {} \\\\", break_lines(&printer.print(*root)));
            }
            let _ = writeln!(w, "\\end{{align*}}\n");
        } else {
            let _ = writeln!(w, "## {}\n\n```text", block.title);
            for &id in &ordered {
                let _ = writeln!(w, "{} = {}", temps[&id], printer.print(id));
            }
            for (label, _, root) in &block.rows {
                let _ = writeln!(w, "{label} = {}", printer.print(*root));
            }
            let _ = writeln!(w, "```\n");
        }
    }
    if latex {
        let _ = writeln!(w, "\\end{{document}}");
    }
    s
}

pub(crate) fn run(args: &DocArgs) -> Result<(), Failure> {
    let layout = args.layout.load()?;
    let text = render(&Model::try_new(&layout, &modelgen::Limits::default())?, args.format);
    match &args.out {
        Some(path) => {
            modelgen::emit::write_if_changed(path, text.as_bytes())?;
        }
        None => out!("{text}"),
    }
    Ok(())
}
