//! `modelgen emit --timings`: the wall time of every generation stage on
//! standard error, the module unchanged.

use std::path::PathBuf;
use std::process::{Command, Output};

fn modelgen(args: &[&str]) -> Output {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).current_dir(root).output().unwrap()
}

#[test]
fn timings_name_every_stage_and_leave_the_module_alone() {
    let layout = "generated/layouts/elbow.yaml";
    let timed = modelgen(&["emit", layout, "--timings"]);
    assert!(timed.status.success(), "{}", String::from_utf8_lossy(&timed.stderr));
    let plain = modelgen(&["emit", layout]);
    assert!(plain.status.success() && plain.stderr.is_empty());
    assert_eq!(timed.stdout, plain.stdout, "--timings changes only standard error");
    let report = String::from_utf8(timed.stderr).unwrap();
    let stages: Vec<(&str, f64)> = report
        .lines()
        .map(|line| {
            let mut words = line.split_whitespace();
            let name = words.next().expect("a stage name");
            let ms = words.next().and_then(|v| v.parse().ok()).expect("milliseconds");
            assert_eq!(words.next(), Some("ms"), "{line}");
            (name, ms)
        })
        .collect();
    let names: Vec<&str> = stages.iter().map(|(n, _)| *n).collect();
    for stage in [
        "layout",
        "model",
        "model.kinematics",
        "model.dynamics",
        "model.derivatives",
        "plan",
        "write",
        "write.thread1.parse",
        "write.thread2.format",
        "output",
        "total",
    ] {
        assert!(names.contains(&stage), "{stage} missing:\n{report}");
    }
    assert_eq!(names.last(), Some(&"total"), "{report}");
    let time = |name: &str| stages.iter().find(|(n, _)| *n == name).map(|&(_, t)| t).unwrap();
    let parts = time("layout") + time("model") + time("plan") + time("write") + time("output");
    assert!(parts <= time("total") + 0.05, "the stages run one after another within the total:\n{report}");
}
