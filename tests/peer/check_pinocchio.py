"""Outside check (not run by CI): the serial upper limb exported by `modelgen urdf`,
loaded in Pinocchio, against modelgen's own model (`modelgen eval`): rnea vs
M q̈ + C q̇ + g, crba vs M, and the frame of point T vs its position, at 20
random states, frictionless, size `large`.

    python3 -m venv /tmp/pin && /tmp/pin/bin/pip install pin==4.1.0
    cargo build --release -p modelgen
    target/release/modelgen urdf generated/layouts/upper_limb_serial.yaml --size large -o /tmp/ul.urdf
    /tmp/pin/bin/python tests/peer/check_pinocchio.py target/release/modelgen

Measured 2026-12-13: worst relative difference 6.7e-16.
"""
import json, subprocess, sys, numpy as np, pinocchio as pin
mg = sys.argv[1] if len(sys.argv) > 1 else "target/release/modelgen"
layout = "generated/layouts/upper_limb_serial.yaml"
model = pin.buildModelFromUrdf("/tmp/ul.urdf")
data = model.createData()
print("nq", model.nq, "names", [model.names[i] for i in range(1, model.njoints)])
rng = np.random.default_rng(0)
worst = 0
for k in range(20):
    q, v, a = rng.uniform(-3, 3, 7), rng.uniform(-2, 2, 7), rng.uniform(-5, 5, 7)
    fmt = lambda x: ",".join(repr(float(t)) for t in x)
    params = ["--param=b_joint=0", "--param=fc_joint=0", "--param=c_skin=0", "--param=f_skin=0"]
    out = json.loads(subprocess.check_output([mg, "eval", layout, "--size", "large", "--q", fmt(q), "--qd", fmt(v), "--qdd", fmt(a)] + params))
    t = out["torque"]
    ours = np.array(t["inertial"]) + np.array(t["coriolis"]) + np.array(t["gravity"])
    theirs = pin.rnea(model, data, q, v, a)
    M = pin.crba(model, data, q); M = np.triu(M) + np.triu(M, 1).T
    pin.forwardKinematics(model, data, q, v, a); pin.updateFramePlacements(model, data)
    fid = model.getFrameId("T")
    pos = data.oMf[fid].translation
    e = max(np.max(np.abs(ours - theirs)) / max(1, np.max(np.abs(theirs))), np.max(np.abs(np.array(out["mass_matrix"]) - M)), np.max(np.abs(pos - out["points"]["T"]["position"])))
    worst = max(worst, e)
print("worst relative difference vs Pinocchio (rnea, crba, frame T):", worst)
