//! The imported chain or tree → layout YAML text: names from [`super::names`], every
//! non-zero number a parameter (exact zeros literal `0`), numbers printed in
//! Rust's shortest round-trip form so that the layout holds the URDF's values
//! bit for bit (after the zero-pose composition of [`super::tree`]).

use super::names::{self, Namer};
use super::read::Robot;
use super::tree::Imported;
use nalgebra::Vector3;
use std::fmt::Write;

/// A YAML double-quoted scalar: `\` and `"` escaped, control characters,
/// line and paragraph separators, bidirectional controls and non-ASCII as
/// `\uXXXX` escapes, so the text stays one safe line.
fn quoted(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '"' => out.push_str("\\\""),
            ' '..='~' => out.push(c),
            c => {
                let mut buf = [0u16; 2];
                for unit in c.encode_utf16(&mut buf) {
                    let _ = write!(out, "\\u{unit:04x}");
                }
            }
        }
    }
    out.push('"');
    out
}

/// A number as YAML: the shortest text that reads back as the same `f64`.
fn number(x: f64) -> String {
    let x = if x == 0.0 { 0.0 } else { x };
    let s = format!("{x:?}");
    // `1e-7` and `0.333` are YAML 1.2 floats; `5.0` too.
    s
}

/// The layout's parameters, in the order they are made.
struct Params {
    namer: Namer,
    entries: Vec<(String, String, &'static str, f64)>,
}

impl Params {
    /// A parameter for `value` (a quoted name in the YAML), or a literal 0.
    fn value(&mut self, raw: &str, doc: String, unit: &'static str, value: f64) -> String {
        if value == 0.0 {
            return "0".into();
        }
        let name = self.namer.fresh(raw);
        self.entries.push((name.clone(), doc, unit, value));
        quoted(&name)
    }

    /// Three components `raw_x/_y/_z`.
    fn vector(&mut self, raw: &str, doc: &str, v: &Vector3<f64>) -> String {
        let parts: Vec<String> = ["x", "y", "z"]
            .iter()
            .zip(v.iter())
            .map(|(axis, &x)| {
                self.value(&format!("{raw}_{axis}"), format!("{doc} ({axis}, ground axes at q = 0)"), "m", x)
            })
            .collect();
        format!("[{}]", parts.join(", "))
    }
}

/// The layout YAML of `imported` (read from `robot` in `file`).
pub(super) fn yaml(robot: &Robot, imported: &Imported, file: &str) -> String {
    let link_name = |l: usize| robot.links[l].name.as_str();
    // Points: the root (origin), the moving bodies' links, then the welded links.
    let mut points = names::points();
    let mut all: Vec<String> = std::iter::once(imported.root)
        .chain(imported.bodies.iter().map(|b| b.link))
        .chain(imported.welded.iter().map(|w| w.link))
        .map(|l| points.fresh(link_name(l)))
        .collect();
    // The URDF export names each body's link `body_<point>`: no point may be
    // named so. Each rename makes a new name, so this ends.
    let n_bodies = imported.bodies.len();
    while let Some(k) = (0..all.len())
        .find(|&k| all[k].strip_prefix("body_").is_some_and(|rest| all[1..=n_bodies].iter().any(|b| b == rest)))
    {
        all[k] = points.fresh(&format!("{}_link", all[k]));
    }
    let origin = all[0].clone();
    let body_points: Vec<String> = all[1..=n_bodies].to_vec();
    let welded_points: Vec<String> = all[n_bodies + 1..].to_vec();
    // Coordinates: the joint names, none equal to a point's `<point>_frame` URDF joint.
    let mut coordinates = Namer::new(false);
    for p in std::iter::once(&origin).chain(&body_points).chain(&welded_points) {
        coordinates.reserve(&format!("{p}_frame"));
    }
    let coordinate_names: Vec<String> =
        imported.bodies.iter().map(|b| coordinates.fresh(&robot.joints[b.joint].name)).collect();

    let mut params = Params { namer: Namer::new(true), entries: Vec::new() };
    let body_link = |b: usize| if b == 0 { imported.root } else { imported.bodies[b - 1].link };
    let joint_doc = |k: usize| {
        let parent = link_name(body_link(imported.bodies[k].parent));
        format!("URDF joint `{}`: origin from link `{parent}`'s", robot.joints[imported.bodies[k].joint].name)
    };
    let offsets: Vec<String> = (0..imported.bodies.len())
        .map(|k| params.vector(&coordinate_names[k], &joint_doc(k), &imported.bodies[k].offset))
        .collect();
    let mut chain = String::new();
    for (k, body) in imported.bodies.iter().enumerate() {
        let kind = if robot.joints[body.joint].kind == super::read::Kind::Prismatic { "prismatic" } else { "revolute" };
        let a = body.axis;
        let _ = writeln!(chain, "  - module: {kind}");
        let _ = writeln!(chain, "    joint: {}", quoted(&body_points[k]));
        let _ = writeln!(chain, "    coordinate: {}", quoted(&coordinate_names[k]));
        let _ = writeln!(chain, "    axis: [{}, {}, {}]", number(a.x), number(a.y), number(a.z));
        // The next body in preorder hangs from this one when this one has
        // moving descendants: its offset is this module's link. A body that
        // hangs elsewhere (a second branch) names its parent body's point.
        if k > 0 && body.parent != k {
            let on = if body.parent == 0 { &origin } else { &body_points[body.parent - 1] };
            let _ = writeln!(chain, "    parent: {}", quoted(on));
            let _ = writeln!(chain, "    base: {}", offsets[k]);
        }
        if let Some(next) = offsets.get(k + 1).filter(|_| imported.bodies[k + 1].parent == k + 1) {
            let _ = writeln!(chain, "    link: {next}");
        }
        let limit = &robot.joints[body.joint].limit;
        let coordinate = &coordinate_names[k];
        let unit = if kind == "prismatic" { ["m", "m/s", "N"] } else { ["rad", "rad/s", "N m"] };
        let mut entries = Vec::new();
        let what = format!("URDF joint `{}`: <limit>", robot.joints[body.joint].name);
        if let Some((lo, hi)) = limit.range {
            entries.push(format!(
                "lower: {}",
                params.value(&format!("{coordinate}_lower"), format!("{what} lower"), unit[0], lo)
            ));
            entries.push(format!(
                "upper: {}",
                params.value(&format!("{coordinate}_upper"), format!("{what} upper"), unit[0], hi)
            ));
        }
        if let Some(v) = limit.velocity {
            entries.push(format!(
                "velocity: {}",
                params.value(&format!("{coordinate}_velocity"), format!("{what} velocity"), unit[1], v)
            ));
        }
        if let Some(e) = limit.effort {
            entries.push(format!(
                "effort: {}",
                params.value(&format!("{coordinate}_effort"), format!("{what} effort"), unit[2], e)
            ));
        }
        if !entries.is_empty() {
            let _ = writeln!(chain, "    limits: {{ {} }}", entries.join(", "));
        }
        if let Some((rotor_inertia, gear_ratio)) = robot.joints[body.joint].motor {
            let what = format!("URDF joint `{}`: <transmission> motor", robot.joints[body.joint].name);
            let rotor = params.value(
                &format!("{coordinate}_rotor_inertia"),
                format!("{what} rotor inertia"),
                "kg m^2",
                rotor_inertia,
            );
            let ratio = params.value(&format!("{coordinate}_gear_ratio"), format!("{what} gear ratio"), "", gear_ratio);
            let _ = writeln!(chain, "    motor: {{ rotor_inertia: {rotor}, gear_ratio: {ratio} }}");
        }
        if let Some(m) = &body.mass {
            let owner = &body_points[k];
            let from = if m.links.len() == 1 && m.links[0] == body.link {
                format!("URDF link `{}`", link_name(body.link))
            } else {
                let names: Vec<&str> = m.links.iter().map(|&l| link_name(l)).collect();
                format!("URDF links {} combined (welded by fixed joints)", names.join(" + "))
            };
            let mass = params.value(&format!("{owner}_mass"), format!("{from}: mass"), "kg", m.mass);
            let com: Vec<String> = ["x", "y", "z"]
                .iter()
                .zip(m.com.iter())
                .map(|(axis, &x)| {
                    let doc = format!("{from}: centre of mass from `{owner}`'s origin ({axis}, ground axes at q = 0)");
                    params.value(&format!("{owner}_com_{axis}"), doc, "m", x)
                })
                .collect();
            let i = &m.inertia;
            let entries = [
                ("xx", i[(0, 0)]),
                ("yy", i[(1, 1)]),
                ("zz", i[(2, 2)]),
                ("xy", i[(0, 1)]),
                ("xz", i[(0, 2)]),
                ("yz", i[(1, 2)]),
            ];
            let inertia: Vec<String> = entries
                .iter()
                .map(|&(ij, x)| {
                    let doc = format!("{from}: inertia I_{ij} about the centre of mass (ground axes at q = 0)");
                    params.value(&format!("{owner}_i{ij}"), doc, "kg m^2", x)
                })
                .collect();
            let _ = write!(chain, "    link_body: {{ mass: {mass}, com: [{}]", com.join(", "));
            if m.inertia != nalgebra::Matrix3::zeros() {
                let _ = write!(chain, ", inertia: [{}]", inertia.join(", "));
            }
            let _ = writeln!(chain, " }}");
        }
    }
    let mut extra = String::new();
    for (w, name) in imported.welded.iter().zip(&welded_points) {
        let on = if w.body == 0 { &origin } else { &body_points[w.body - 1] };
        let on_link = if w.body == 0 { link_name(imported.root) } else { link_name(imported.bodies[w.body - 1].link) };
        let doc = format!("URDF link `{}`: frame origin from link `{on_link}`'s", link_name(w.link));
        let offset = params.vector(name, &doc, &w.offset);
        let _ = writeln!(extra, "  - {{ name: {}, on: {}, offset: {offset} }}", quoted(name), quoted(on));
    }

    let mut out = String::new();
    let _ = writeln!(out, "# Imported from a URDF file by `modelgen import`; see docs/urdf.md.");
    let _ = writeln!(out, "name: {}", quoted(&names::sanitize(&robot.name, true)));
    let mut doc = format!("URDF robot `{}` imported from {file}", robot.name);
    if !imported.grounded_masses.is_empty() {
        let names: Vec<&str> = imported.grounded_masses.iter().map(|&l| link_name(l)).collect();
        let _ = write!(doc, "; the masses of {} never move (welded to the root) and are left out", names.join(", "));
    }
    let _ = writeln!(out, "doc: {}", quoted(&doc));
    let _ = writeln!(out, "convention: serial");
    if params.entries.is_empty() {
        let _ = writeln!(out, "parameters: {{}}");
    } else {
        let _ = writeln!(out, "parameters:");
    }
    for (name, doc, unit, value) in &params.entries {
        let _ =
            writeln!(out, "  {}: {{ doc: {}, unit: {unit}, value: {} }}", quoted(name), quoted(doc), number(*value));
    }
    let _ = writeln!(out, "module_types:");
    let _ = writeln!(out, "  revolute: {{ kind: revolute }}");
    let _ = writeln!(out, "  prismatic: {{ kind: prismatic }}");
    let _ = writeln!(out, "origin: {}", quoted(&origin));
    let _ = writeln!(out, "base: {}", offsets[0]);
    let _ = writeln!(out, "chain:");
    out.push_str(&chain);
    if !extra.is_empty() {
        let _ = writeln!(out, "points:");
        out.push_str(&extra);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoting_keeps_one_safe_line_and_numbers_round_trip() {
        assert_eq!(quoted("a\"b\\c"), r#""a\"b\\c""#);
        assert_eq!(quoted("x\ny\u{202e}é"), r#""x\u000ay\u202e\u00e9""#);
        for x in [0.333, 1e-7, -0.0825, 4.0, 1.0 / 3.0] {
            assert_eq!(number(x).parse::<f64>().unwrap(), x);
        }
        assert_eq!(number(-0.0), "0.0");
    }
}
