//! Layouts assembled from the fuzzer's bytes out of the format's own pieces
//! (module kinds, axes, links, masses, inertias, friction, contacts, names,
//! parameter expressions, extreme numbers), so that most inputs are valid or
//! nearly so and reach the derivation and the emitter, which the raw-bytes
//! target rarely does. Every input must end in `Ok` or a typed error.
#![no_main]
use libfuzzer_sys::fuzz_target;
use modelgen::{Layout, Limits, Model};

struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn byte(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }
    fn pick<'s>(&mut self, options: &[&'s str]) -> &'s str {
        options[usize::from(self.byte()) % options.len()]
    }
    fn scalar(&mut self) -> String {
        self.pick(&[
            "0",
            "1",
            "-1",
            "0.5",
            "0.25",
            "1e-9",
            "1e9",
            "-1e9",
            "1e-300",
            "2",
            "l",
            "-l",
            "m",
            "l/2",
            "1/l",
            "l*l*m",
            "(l + m)/2",
            "l - l",
            "m/l",
            "0.1",
            "3",
        ])
        .to_string()
    }
    fn vector(&mut self) -> String {
        format!("[\"{}\", \"{}\", \"{}\"]", self.scalar(), self.scalar(), self.scalar())
    }
}

fn layout(data: &[u8]) -> String {
    let mut b = Bytes(data);
    let mut y = String::from("name: fz\n");
    y += &format!("convention: {}\nside: {}\n", b.pick(&["serial", "absolute"]), b.pick(&["left", "right"]));
    y += &format!("lateral_axis: {}\n", b.pick(&["x", "y", "z"]));
    if b.byte() % 2 == 0 {
        y += &format!("gravity: {}\n", b.vector());
    }
    let sizes = ["small", "large", "_1", "self_", "preset", "a_b", "aB", "x", "medium"];
    let (s1, s2) = (b.pick(&sizes), b.pick(&sizes));
    y += &format!("sizes: {{ {s1}: one, {s2}: two }}\n");
    y += &format!(
        "parameters:\n  l: {{ {s1}: {}, {s2}: {} }}\n",
        b.pick(&["0.3", "0", "1e9", "-0.2"]),
        b.pick(&["0.2", "1"])
    );
    y += &format!("  m: {}\n", b.pick(&["1.5", "0", "2", "1e-9"]));
    y += "module_types:\n";
    for t in ["r", "p", "f"] {
        let kind = match t {
            "r" => "revolute",
            "p" => "prismatic",
            _ => "fixed",
        };
        y += &format!("  {t}:\n    kind: {kind}\n");
        if t != "f" && b.byte() % 3 != 0 {
            y += &format!("    axis: {}\n", b.pick(&["x", "-y", "+z", "[1, 1, 0]", "[0, 0, 1e-9]", "[1e9, 1, 0]"]));
        }
        if t != "f" && b.byte() % 4 == 0 {
            let smooth = b.pick(&["", ", smooth: 0.01", ", smooth: l", ", smooth: 1e-9"]);
            y += &format!("    friction: {{ viscous: \"{}\", coulomb: \"{}\"{smooth} }}\n", b.scalar(), b.scalar());
        }
    }
    y += "chain:\n";
    let modules = 1 + usize::from(b.byte() % 6);
    let mut points = vec!["O".to_string()];
    for k in 0..modules {
        let module = b.pick(&["r", "r", "p", "f"]);
        y += &format!("  - module: {module}\n    joint: J{k}\n");
        points.push(format!("J{k}"));
        if module != "f" && b.byte() % 2 == 0 {
            y += &format!("    axis: {}\n", b.pick(&["x", "y", "-z", "[0, 1, 1]", "[0.5, -0.5, 0.1]"]));
        }
        y += &format!("    link: {}\n", b.vector());
        if b.byte() % 2 == 0 {
            y += &format!("    fixed: F{k}\n");
            points.push(format!("F{k}"));
            if b.byte() % 2 == 0 {
                y += &format!("    connector_body: {{ mass: \"{}\", com: {} }}\n", b.scalar(), b.vector());
            }
        }
        if b.byte() % 3 != 0 {
            y += &format!("    connector: {}\n", b.vector());
        }
        if b.byte() % 2 == 0 {
            let inertia = match b.byte() % 3 {
                0 => String::new(),
                1 => format!(", inertia: [{}, {}, {}]", b.scalar(), b.scalar(), b.scalar()),
                _ => ", inertia: [\"0.01*m\", \"0.02*m\", \"0.02*m\", 0.001, 0, -0.001]".to_string(),
            };
            y += &format!("    link_body: {{ mass: \"{}\", com: {}{inertia} }}\n", b.scalar(), b.vector());
        }
    }
    if b.byte() % 2 == 0 {
        y += "end: T\n";
        points.push("T".into());
    }
    let mut point = |b: &mut Bytes<'_>| points[usize::from(b.byte()) % points.len()].clone();
    if b.byte() % 2 == 0 {
        y += &format!("points:\n  - {{ name: cuff, on: {}, offset: {} }}\n", point(&mut b), b.vector());
    }
    if b.byte() % 2 == 0 {
        y += &format!("bodies:\n  - {{ name: arm, on: {}, mass: m, com: {} }}\n", point(&mut b), b.vector());
    }
    if b.byte() % 2 == 0 {
        let smooth = b.pick(&["", ", smooth: 0.01", ", smooth: l"]);
        y += &format!("contacts:\n  - {{ point: {}, viscous: 0.5, coulomb: 0.3{smooth} }}\n", point(&mut b));
    }
    if b.byte() % 2 == 0 {
        y += &format!("interaction_points: [{}, {}]\n", point(&mut b), point(&mut b));
    }
    y
}

fuzz_target!(|data: &[u8]| {
    let text = layout(data);
    let limits = Limits { max_nodes: 60_000, ..Limits::default() };
    let Ok(layout) = Layout::from_yaml_with(&text, "structured.yaml", &limits) else { return };
    let layout = match data.last().map_or(0, |b| b % 3) {
        0 => layout,
        1 => layout.with_side(modelgen::Side::Left),
        _ => layout.with_folded_parameters(layout.sizes.len() - 1),
    };
    if let Ok(model) = Model::try_new(&layout, &limits) {
        let code = modelgen::emit::emit_file(&model, &Default::default());
        assert!(code.starts_with("// @generated by modelgen"));
    }
});
