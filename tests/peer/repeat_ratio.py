"""Repeats the criterion groups of one function (emitted, prepared, folded,
numeric back to back in each run) and reports each run's medians, the
per-run ratios numeric / variant, and the median of those ratios: figures on
a shared VM drift by 20-40 % between runs, and one run can land on a slow
stretch, so issue #4's ratio targets are judged on the median of several.

    python3 tests/peer/repeat_ratio.py --runs 5 [--native] [--function rigid_body_torque]

Not in CI. Standard library only; writes criterion output under
target/repeat-ratio (native builds use their own target directory).
"""
import argparse
import json
import os
import subprocess
import sys

ROBOTS = ["upper_limb_serial", "upper_limb"]
VARIANTS = ["emitted", "prepared", "folded", "numeric"]


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--native", action="store_true", help="RUSTFLAGS=-C target-cpu=native")
    ap.add_argument("--function", default="rigid_body_torque")
    args = ap.parse_args()
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env = dict(os.environ)
    home = os.path.join(repo, "target", "repeat-ratio", "native" if args.native else "baseline")
    env["CRITERION_HOME"] = home
    if args.native:
        env["RUSTFLAGS"] = "-C target-cpu=native"
        env["CARGO_TARGET_DIR"] = os.path.join(repo, "target", "native")
    groups = "|".join(f"^{r}/{args.function}/" for r in ROBOTS)
    cmd = ["cargo", "bench", "-q", "-p", "modelgen-generated", "--bench", "runtime", "--", groups]
    per_run = {r: {v: [] for v in VARIANTS} for r in ROBOTS}
    for k in range(args.runs):
        subprocess.run(cmd, cwd=repo, env=env, check=True, stdout=subprocess.DEVNULL)
        for r in ROBOTS:
            for v in VARIANTS:
                path = os.path.join(home, f"{r}_{args.function}", v, "new", "estimates.json")
                if os.path.exists(path):
                    per_run[r][v].append(json.load(open(path))["median"]["point_estimate"])
        print(f"run {k + 1}/{args.runs} done", file=sys.stderr)
    isa = "-C target-cpu=native" if args.native else "baseline x86-64 (AVX2 copies chosen at run time)"
    print(f"`{args.function}`, {args.runs} runs, {isa}; ns per call (criterion medians), ratio = numeric / variant\n")
    print("| robot | variant | ns per run | ratio per run | median ratio |")
    print("|---|---|---|---|---:|")
    for r in ROBOTS:
        n = per_run[r]["numeric"]
        for v in VARIANTS:
            t = per_run[r][v]
            if not t or v == "numeric":
                if v == "numeric" and t:
                    print(f"| {r} | numeric | {' / '.join(f'{x:.1f}' for x in t)} | — | — |")
                continue
            ratios = [a / b for a, b in zip(n, t)]
            print(f"| {r} | {v} | {' / '.join(f'{x:.1f}' for x in t)} | {' / '.join(f'{x:.2f}×' for x in ratios)} | {median(ratios):.2f}× |")


if __name__ == "__main__":
    main()
