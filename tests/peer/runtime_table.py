"""Writes tests/peer/RUNTIME.md from one run of tests/peer/run_peer_bench.sh:
Pinocchio's timings (the kit's pinocchio-bench output) and criterion's medians
(target/peer-bench/criterion/*/*/new/estimates.json) of the runtime benchmark
(generated/benches/runtime.rs), with the ratios and issue #4's targets.

Also cross-checks Pinocchio's fixed-state CHECK lines against modelgen's own
model (`modelgen eval`, friction off), so that the timed functions are known to
compute the same quantities. Standard library only.
"""
import argparse
import glob
import json
import os
import platform
import re
import subprocess
import sys

LAYOUT = "generated/layouts/upper_limb_serial.yaml"
CHECK_Q = [0.1, -0.2, 0.3, -0.4, 0.5, -0.6, 0.7]  # bench.cpp's fixed state
CHECK_V = [0.3, 0.1, -0.2, 0.4, -0.5, 0.6, -0.7]
CHECK_A = [-0.1, 0.2, 0.5, -0.3, 0.4, 0.1, -0.6]


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def parse_pinocchio(paths):
    """{algorithm: median ns over the rounds of every run}, {check name: [numbers]}, header
    lines (of the first run), {algorithm: [per-run medians]}."""
    rounds, per_run, checks, header = {}, {}, {}, []
    row = re.compile(r"^(.*?)\s+(\d+\.\d)\s+(\d+\.\d)\s+(\d+\.\d)\s+((?:\d+\.\d\s*)+)$")
    for k, path in enumerate(paths):
        for line in open(path, encoding="utf-8"):
            line = line.rstrip("\n")
            if line.startswith("CHECK "):
                _, name, rest = line.split(" ", 2)
                checks.setdefault(name, [float(x) for x in rest.replace("[", " ").replace("]", " ").split()])
            elif line.startswith("#"):
                if k == 0:
                    header.append(line)
            else:
                m = row.match(line)
                if m:
                    name = m.group(1).strip()
                    rounds.setdefault(name, []).extend(float(x) for x in m.group(5).split())
                    per_run.setdefault(name, []).append(float(m.group(3)))
    return {n: median(r) for n, r in rounds.items()}, checks, header, per_run


def parse_criterion(root):
    """{(group, function): median ns} of every benchmark under root."""
    out = {}
    for meta in glob.glob(os.path.join(root, "*", "*", "new", "benchmark.json")):
        new = os.path.dirname(meta)
        b = json.load(open(meta, encoding="utf-8"))
        e = json.load(open(os.path.join(new, "estimates.json"), encoding="utf-8"))
        out[(b["group_id"], b["function_id"])] = e["median"]["point_estimate"]
    return out


def cross_check(modelgen, checks):
    """Worst relative difference between Pinocchio's CHECK values and modelgen eval."""
    fmt = lambda x: ",".join(repr(v) for v in x)
    off = ["--param=b_joint=0", "--param=fc_joint=0", "--param=c_skin=0", "--param=f_skin=0"]
    cmd = [modelgen, "eval", LAYOUT, "--size", "large", "--q", fmt(CHECK_Q), "--qd", fmt(CHECK_V),
           "--qdd", fmt(CHECK_A), "--tau", fmt(CHECK_A), "--format", "json"] + off
    ev = json.loads(subprocess.check_output(cmd))
    t = ev["torque"]
    ours = {
        "rnea": [a + b + c for a, b, c in zip(t["inertial"], t["coriolis"], t["gravity"])],
        "crba": [x for row in ev["mass_matrix"] for x in row],
        "nle": [a + b for a, b in zip(ev["coriolis"], ev["gravity"])],
        "gravity": ev["gravity"],
        "aba": ev["forward_dynamics"],  # bench.cpp calls aba(q, v, a): tau = a
    }
    result = {}
    for name, mine in ours.items():
        theirs = checks.get(name)
        if theirs is None or len(theirs) != len(mine):
            result[name] = None
            continue
        scale = max(1.0, max(abs(x) for x in theirs))
        result[name] = max(abs(a - b) for a, b in zip(mine, theirs)) / scale
    return result, " ".join(cmd)


def flops(modelgen, layout, fold):
    """{function: flops} of the emitted code (`modelgen stats`), symbolic or with `large` folded."""
    cmd = [modelgen, "stats", layout, "--format", "json"] + (["--fold", "large"] if fold else [])
    try:
        d = json.loads(subprocess.check_output(cmd))
    except (OSError, subprocess.CalledProcessError, ValueError):
        return {}
    return {k: v["flops"] for k, v in d["functions"].items()}


def cpu_model():
    for line in open("/proc/cpuinfo", encoding="utf-8"):
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown"


def first_line(cmd):
    try:
        return subprocess.check_output(cmd, stderr=subprocess.STDOUT, text=True).splitlines()[0]
    except (OSError, subprocess.CalledProcessError):
        return "unavailable"


def ns(x):
    return "—" if x is None else (f"{x:,.0f}" if x >= 100 else f"{x:.1f}")


def ratio(a, b):
    return "—" if a is None or b is None else f"{a / b:.2f}×"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pinocchio", action="append", required=True)
    for a in ["--criterion", "--criterion-log", "--modelgen", "--started", "--load",
              "--load-after", "--calls", "--rounds", "--out"]:
        ap.add_argument(a, required=True)
    ap.add_argument("--prefix", default="")
    ap.add_argument("--source", default="unknown")
    ap.add_argument("--invocation", default="tests/peer/run_peer_bench.sh")
    args = ap.parse_args()

    pin, checks, header, pin_runs = parse_pinocchio(args.pinocchio)
    cr = parse_criterion(args.criterion)
    agreement, eval_cmd = cross_check(args.modelgen, checks)

    def c(robot, fn, variant):
        return cr.get((f"{robot}/{fn}", variant))

    def p(*names):
        vals = [pin[n] for n in names if n in pin]
        return min(vals) if vals else None

    # forwardKinematics(q, v, a) + updateFramePlacements is not timed as one call by the
    # kit: its cost is fk(q, v, a) plus what updateFramePlacements adds to fk(q).
    fk_q = pin.get("forwardKinematics(q) only")
    fk_q_frames = pin.get("forwardKinematics(q)+updateFramePlacements")
    fk_qva = pin.get("forwardKinematics(q,v,a)")
    fk_qva_frames = None
    if None not in (fk_q, fk_q_frames, fk_qva):
        fk_qva_frames = fk_qva + (fk_q_frames - fk_q)

    parts = [p("crba(q) LOCAL [upper tri of M]", "crba(q) WORLD [upper tri of M]"), p("nonLinearEffects(q,v)"),
             p("computeJointJacobians(q)")]
    terms_sum = None if None in parts else sum(parts)
    nle_sum = None if None in parts[:2] else sum(parts[:2])

    S = "upper_limb_serial"
    peer_rows = [
        # (what, Pinocchio label, Pinocchio ns, emitted function, target)
        ("inverse dynamics, rigid body (M q̈ + C q̇ + g)", "`rnea`", p("rnea(q,v,a)"), "rigid_body_torque", 4.0),
        ("inverse dynamics, eq. (18) (+ friction, JᵀΓ, λ; more work)", "`rnea`", p("rnea(q,v,a)"), "inverse_dynamics", 4.0),
        ("mass matrix M(q)", "`crba` (faster of LOCAL / WORLD)",
         p("crba(q) LOCAL [upper tri of M]", "crba(q) WORLD [upper tri of M]"), "mass_matrix", 3.0),
        ("forward dynamics, rigid body (M⁻¹(τ − C q̇ − g))", "`aba` (faster of LOCAL / WORLD)",
         p("aba(q,v,tau) LOCAL", "aba(q,v,tau) WORLD"), "rigid_body_forward_dynamics", 3.0),
        ("(same, sin/cos precomputed in a `JointTrig` outside the timing)", "`aba` (faster of LOCAL / WORLD)",
         p("aba(q,v,tau) LOCAL", "aba(q,v,tau) WORLD"), "rigid_body_forward_dynamics_with_trig", None),
        ("forward dynamics (emitted: eq. (18) bias + friction; more work)", "`aba` (faster of LOCAL / WORLD)",
         p("aba(q,v,tau) LOCAL", "aba(q,v,tau) WORLD"), "forward_dynamics", 3.0),
        ("all 18 points: positions, velocities, accelerations", "`forwardKinematics(q,v,a)` + `updateFramePlacements` (derived)",
         fk_qva_frames, "point_kinematics", 3.0),
        ("(same, against fk(q,v,a) alone: joint motions, no frames)", "`forwardKinematics(q,v,a)`", fk_qva, "point_kinematics", None),
        ("all 18 points: positions", "`forwardKinematics(q)` + `updateFramePlacements`", fk_q_frames, "positions", None),
        ("C q̇ + g (emitted: rigid_body_torque, computes M q̈ too)", "`nonLinearEffects`", p("nonLinearEffects(q,v)"), "rigid_body_torque", None),
        ("gravity torque g(q)", "`computeGeneralizedGravity`", p("computeGeneralizedGravity(q)"), "gravity_torque", None),
        ("Jacobian (emitted: end point 6 × 7; Pinocchio: all joints)", "`computeJointJacobians`", p("computeJointJacobians(q)"), "end_jacobian", None),
        ("M and C q̇ + g in one call", "`crba` + `nonLinearEffects` (sum)", nle_sum, "mass_matrix_and_rigid_bias", None),
        ("M, C q̇, g and the Jacobian in one call", "`crba` + `nonLinearEffects` + `computeJointJacobians` (sum)",
         terms_sum, "dynamics_terms", None),
        ("joint-torque regressor Y(q, q̇, q̈) (emitted: 7 × 88 with the friction columns; Pinocchio: 7 × 70)",
         "`computeJointTorqueRegressor`", p("computeJointTorqueRegressor(q,v,a)"), "regressor", 5.0),
    ]

    lines = []
    w = lines.append
    w("# Runtime of the emitted code (issue #4, parts 1–2)")
    w("")
    w(f"Run of {args.started} by `tests/peer/run_peer_bench.sh` (Pinocchio first, then criterion, one after the "
      f"other), source {args.source}.")
    w("")
    rustflags = os.environ.get("RUSTFLAGS", "").strip()
    isa = f"`RUSTFLAGS={rustflags}`" if rustflags else "no RUSTFLAGS (rustc's baseline x86-64, SSE2; the emitted functions and `sin_cos_all` run their AVX2 copies, chosen at run time)"
    w(f"Machine: {first_line(['nproc'])} cores, {cpu_model()}, {first_line(['rustc', '--version'])}, "
      f"{first_line(['g++', '--version'])}; load average {args.load} before, {args.load_after} after "
      "(a shared 2-core VM: figures drift by ±10–20 % between runs, ratios are taken within this run). "
      f"Rust built with {isa}.")
    w("")
    w("Pinocchio: " + "; ".join(h.lstrip("# ") for h in header if not h.startswith("# checksum")) + ".")
    w("")
    w("## Commands")
    w("")
    w("```sh")
    w(f"{args.invocation}      # all of the below, then this file")
    w("# which runs:")
    w("(cd target/peer-bench && $PEER_KIT/build.sh $VENV)   # once, reused afterwards; PEER_KIT = ../shared/peer-bench")
    w("target/release/modelgen urdf generated/layouts/upper_limb_serial.yaml --size large -o target/peer-bench/upper_limb_serial.urdf")
    pre = args.prefix + " " if args.prefix else ""
    w(f"{pre}target/peer-bench/pinocchio-bench target/peer-bench/upper_limb_serial.urdf {args.calls} {args.rounds} 1000   # before and after criterion")
    w(f"CRITERION_HOME=target/peer-bench/criterion {pre}cargo bench -p modelgen-generated --bench runtime")
    w("python3 tests/peer/runtime_table.py …   # this table")
    w("```")
    w("")
    w(f"Timings are medians: Pinocchio's over the {len(args.pinocchio)} × {args.rounds} rounds of its "
      f"{len(args.pinocchio)} runs (before and after criterion), each round {int(args.calls):,} calls cycling "
      "over 1,000 random states; criterion's median per call over 50 samples (1.5 s) "
      "cycling over 64 random states (`black_box` inputs). `emitted` = the build.rs module with symbolic "
      "parameters (`Params::large()`, behind `black_box` like every model's data), `prepared` = its `_with_trig` twin over "
      "`JointTrig::new(q)` (timed) and a `Prepared` built once, `folded` = `model!(…, fold = \"large\")`, `numeric` = the in-repo "
      "numeric reference (generated/benches/numeric/), each checked against the emitted function to 1e-9 at "
      "bench start.")
    w("")
    w("## Against Pinocchio (serial upper limb, `large`)")
    w("")
    w("| quantity | Pinocchio | Pinocchio ns | emitted ns | prepared ns | folded ns | Pinocchio / emitted | Pinocchio / prepared | Pinocchio / folded | target | met (emitted / prepared / folded) |")
    w("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    verdicts = []
    yn = lambda x, t: "—" if x is None else ("yes" if x >= t else "no")
    for what, label, pns, fn, target in peer_rows:
        e, pr, f = c(S, fn, "emitted"), c(S, fn, "prepared"), c(S, fn, "folded")
        met = ""
        if target is not None and pns is not None and e is not None and f is not None:
            rp = None if pr is None else pns / pr
            met = f"{yn(pns / e, target)} / {yn(rp, target)} / {yn(pns / f, target)}"
            verdicts.append((f"{what} ≥ {target:g}× faster than {label}", pns / e, rp, pns / f, target))
        w(f"| {what} (`{fn}`) | {label} | {ns(pns)} | {ns(e)} | {ns(pr)} | {ns(f)} | {ratio(pns, e)} | {ratio(pns, pr)} | {ratio(pns, f)} | "
          f"{'' if target is None else f'≥ {target:g}×'} | {met} |")
    w("")
    if fk_qva_frames is not None:
        w(f"The kit times `forwardKinematics(q)+updateFramePlacements` ({ns(fk_q_frames)} ns), "
          f"`forwardKinematics(q)` alone ({ns(fk_q)} ns) and `forwardKinematics(q,v,a)` ({ns(fk_qva)} ns); "
          f"fk(q, v, a) + updateFramePlacements is taken as {ns(fk_qva)} + ({ns(fk_q_frames)} − {ns(fk_q)}) = "
          f"{ns(fk_qva_frames)} ns. That call gives every frame's placement (the exported URDF has a frame per "
          "link, fixed joint and named point) but only the joints' velocities and accelerations, while "
          "`point_kinematics` returns all 18 points' positions, velocities and accelerations in the ground frame.")
        w("")
    w("Pinocchio's per-run medians (before / after criterion): " + "; ".join(
        f"{n} {' / '.join(ns(v) for v in vs)}" for n, vs in pin_runs.items()) + " ns.")
    w("")
    w("Pinocchio's fixed-state values (its CHECK lines) against `modelgen eval` with friction off, worst "
      "relative difference: " + ", ".join(f"{k} {('—' if v is None else f'{v:.1e}')}" for k, v in agreement.items())
      + f" (`{eval_cmd}`). Its `tool_pos` line reads a frame named `tool`, which the exported URDF does not "
      "have (the kit's arm7.urdf does): ignore it.")
    w("")

    w("## Against the in-repo numeric references (same criterion run)")
    w("")
    for robot, title in [(S, "serial (`upper_limb_serial`)"), ("upper_limb", "absolute (`upper_limb`, the paper's)")]:
        w(f"### {title}")
        w("")
        layout = f"generated/layouts/{robot}.yaml"
        fe, ff = flops(args.modelgen, layout, False), flops(args.modelgen, layout, True)
        w("| function | emitted ns | prepared ns | folded ns | numeric ns | numeric / emitted | numeric / prepared | numeric / folded | emitted flops | prepared flops | folded flops |")
        w("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        fns = ["positions", "velocities", "accelerations", "point_kinematics", "end_jacobian", "mass_matrix",
               "coriolis", "gravity_torque", "rigid_body_torque", "inverse_dynamics", "inverse_dynamics_breakdown",
               "forward_dynamics", "dynamics_terms", "mass_matrix_and_bias", "mass_matrix_and_rigid_bias",
               "rigid_body_forward_dynamics", "joint_trig_new"]
        fns += [f"{fn}_with_trig" for fn in ["point_kinematics", "end_jacobian", "mass_matrix", "gravity_torque",
                                             "rigid_body_torque", "inverse_dynamics", "dynamics_terms",
                                             "mass_matrix_and_bias", "mass_matrix_and_rigid_bias",
                                             "rigid_body_forward_dynamics"]]
        for fn in fns:
            e, pr, f, n = c(robot, fn, "emitted"), c(robot, fn, "prepared"), c(robot, fn, "folded"), c(robot, fn, "numeric")
            fl = lambda d, k=fn: f"{d[k]:,.0f}" if k in d else "—"
            # `prepared` runs the twin, whose per-call flops `modelgen stats` lists under its name.
            w(f"| `{fn}` | {ns(e)} | {ns(pr)} | {ns(f)} | {ns(n)} | {ratio(n, e)} | {ratio(n, pr)} | {ratio(n, f)} | "
              f"{fl(fe)} | {fl(fe, fn + '_with_trig') if pr is not None else '—'} | {fl(ff)} |")
        w("")
        for fn, target in [("rigid_body_torque", 4.0), ("inverse_dynamics", 4.0)]:
            e, pr, f, n = c(robot, fn, "emitted"), c(robot, fn, "prepared"), c(robot, fn, "folded"), c(robot, fn, "numeric")
            if None not in (e, f, n):
                verdicts.append((f"{robot} `{fn}` ≥ {target:g}× faster than the numeric reference", n / e,
                                 None if pr is None else n / pr, n / f, target))
    base = {k[1]: v for k, v in cr.items() if k[0].startswith("baseline/")}
    sc = cr.get(("baseline/sin_cos_x7", "libm"))
    chn, chf = cr.get(("baseline/cholesky_solve_7x7", "nalgebra")), cr.get(("baseline/cholesky_solve_7x7", "fixed_size"))
    chu = cr.get(("baseline/cholesky_solve_7x7", "emitted_unrolled"))
    if base:
        w(f"Baselines: seven `f64::sin_cos` {ns(sc)} ns; 7 × 7 factor + solve: nalgebra "
          f"`Cholesky::new` + `solve` {ns(chn)} ns, the numeric references' fixed-size Cholesky loop {ns(chf)} ns, "
          f"the emitted LDLᵀ unrolled for the layout's M (`solve_mass_matrix`, what the emitted forward dynamics "
          f"uses) {ns(chu)} ns.")
        w("")

    w("## Where the time goes (computed from this run)")
    w("")
    fs = flops(args.modelgen, f"generated/layouts/{S}.yaml", False)
    rb, rbn = c(S, "rigid_body_torque", "emitted"), c(S, "rigid_body_torque", "numeric")
    st = c(S, "joint_trig_new", "emitted")
    rbt = c(S, "rigid_body_torque_with_trig", "emitted")
    rbp = c(S, "rigid_body_torque", "prepared")
    if None not in (sc, rb, rbn, st, rbt):
        w(f"- **sin/cos.** Seven libm `sin_cos` cost {ns(sc)} ns; the emitted `sin_cos_all` of all seven (timed as "
          f"`JointTrig::new`) {ns(st)} ns ({ratio(sc, st)} less). The numeric references call libm: their "
          f"`rigid_body_torque` ({ns(rbn)} ns) spends {100 * sc / rbn:.0f} % of its time there. The emitted one "
          f"({ns(rb)} ns) is {ns(rbt)} ns without any trigonometry (`rigid_body_torque_with_trig`), so "
          f"numeric / emitted is bounded by {ns(rbn)} / ({ns(rbt)} + the trigonometry): "
          f"{rbn / (rbt + st):.1f}× with `sin_cos_all`, {rbn / rbt:.1f}× with the trigonometry free"
          + ("; the ≥ 4× target against the in-repo RNEA needs fewer flops in the serial recursion as well."
             if rbn / rbt < 4 else ".")
          + ("" if rbp is None else f" The twin over `JointTrig::new(q)` and a `Prepared` (`prepared`) takes "
             f"{ns(rbp)} ns, {ratio(rbn, rbp)} faster than the numeric reference."))
    fd, mb = c(S, "forward_dynamics", "emitted"), c(S, "mass_matrix_and_bias", "emitted")
    aba = p("aba(q,v,tau) LOCAL", "aba(q,v,tau) WORLD")
    rfd, mrb = c(S, "rigid_body_forward_dynamics", "emitted"), c(S, "mass_matrix_and_rigid_bias", "emitted")
    if None not in (fd, mb, chu, aba):
        w(f"- **Forward dynamics.** Emitted `forward_dynamics` ({ns(fd)} ns) = `mass_matrix_and_bias` ({ns(mb)} ns, "
          f"{fs.get('mass_matrix_and_bias', 0):,.0f} flops) + the unrolled `solve_mass_matrix` ({ns(chu)} ns "
          f"alone; nalgebra's `Cholesky::new` + `solve` takes {ns(chn)} ns). 3× over `aba` means ≤ {ns(aba / 3)} ns.")
    if None not in (rfd, mrb, chu, aba):
        w(f"- **Rigid-body forward dynamics** (what `aba` computes): `rigid_body_forward_dynamics` ({ns(rfd)} ns) = "
          f"`mass_matrix_and_rigid_bias` ({ns(mrb)} ns, {fs.get('mass_matrix_and_rigid_bias', 0):,.0f} flops) + "
          f"`solve_mass_matrix` ({ns(chu)} ns); {ratio(aba, rfd)} faster than `aba` ({ns(aba)} ns).")
    me, mn = c(S, "mass_matrix", "emitted"), c(S, "mass_matrix", "numeric")
    crba = p("crba(q) LOCAL [upper tri of M]", "crba(q) WORLD [upper tri of M]")
    if None not in (me, mn, crba):
        w(f"- **Mass matrix.** Emitted serial M: {ns(me)} ns for {fs.get('mass_matrix', 0):,.0f} flops; the numeric "
          f"CRBA (rotations about ±x/±y/±z specialized, composite inertias as m, m c, Ī): {ns(mn)} ns "
          f"({ratio(mn, me)}). 3× over `crba` means ≤ {ns(crba / 3)} ns.")
    ie, inn = c(S, "inverse_dynamics", "emitted"), c(S, "inverse_dynamics", "numeric")
    if None not in (ie, inn, rb, rbn):
        w(f"- **Eq. (18) over the rigid-body torque.** Emitted: {ns(ie)} − {ns(rb)} = {ns(ie - rb)} ns more "
          f"({fs.get('inverse_dynamics', 0) - fs.get('rigid_body_torque', 0):,.0f} flops more; `external_torque` "
          f"alone is {fs.get('external_torque', 0):,.0f} flops, `friction_torque` {fs.get('friction_torque', 0):,.0f}, "
          f"with 7 `tanh` and 2 `sqrt`). Numeric: {ns(inn)} − {ns(rbn)} = {ns(inn - rbn)} ns more. Both apply "
          "the interaction and skin-friction forces as body wrenches inside the Newton–Euler pass "
          "(≈ 30 flops a force), not as Jacobian-transpose products.")
    tq = cr.get(("baseline/tanh_x7", "libm"))
    if tq is not None:
        w(f"- Seven `tanh` (the smooth Coulomb friction) cost {ns(tq)} ns.")
    slower = [fn for (g, v), x in cr.items() if v == "folded" for fn in [g]
              if cr.get((g, "emitted")) is not None and x > cr[(g, "emitted")]]
    if slower:
        w(f"- **Folding** a preset removes parameter-only work but is not always faster in time: folded was slower "
          f"than symbolic in this run for {', '.join(f'`{g}`' for g in sorted(slower))} (within noise for most; "
          "the parameter-only subexpressions are a small share next to the trigonometry).")
    w("")

    w("## Issue #4 targets (medians, this run)")
    w("")
    w("| target | emitted | prepared | folded | met |")
    w("|---|---:|---:|---:|---|")
    for what, re_, rp, rf, target in verdicts:
        shown = "—" if rp is None else f"{rp:.2f}×"
        w(f"| {what} | {re_:.2f}× | {shown} | {rf:.2f}× | {yn(re_, target)} / {yn(rp, target)} / {yn(rf, target)} |")
    w("")
    w("(`met` is emitted / prepared / folded. `emitted`: the plain function, `p: &Params`; `prepared`: its "
      "`_with_trig` twin over `JointTrig::new(q)` (inside the timing) and a `Prepared` built once, as a "
      "controller with fixed parameters calls it; `folded`: the preset's values compiled in.)")
    w("")
    open(args.out, "w", encoding="utf-8").write("\n".join(lines))
    print("\n".join(lines))
    bad = [k for k, v in agreement.items() if v is None or v > 1e-9]
    if bad:
        print(f"warning: Pinocchio's CHECK values differ from modelgen's for {bad}", file=sys.stderr)


if __name__ == "__main__":
    main()
