#!/usr/bin/env python3
"""Reference operation counts for `modelgen show`'s simplified dynamics (issue #16).

For every entry of M and g of the 1- to 4-DOF shipped layouts, this script
takes the formula as the model builds it (`modelgen show --raw`, shared
subexpressions substituted back), expands it with SymPy, runs `trigsimp` and
counts the operations of the result. The counts are stored in
`modelgen/tests/fixtures/trigsimp_ops.tsv`, which `modelgen/tests/display.rs`
reads: the shown (simplified) formula must not have more operations. Run once
when the layouts change; CI needs no Python.

The operation count is the same on both sides: the formula's text parsed as a
Python expression (`^` read as `**`), counting every binary operator
(`+ - * / **`), every unary minus and every function call. SymPy's numbers are
printed the way modelgen prints them: a rational whose decimal expansion ends
within six digits as a decimal (981/100 -> 9.81, 1/2 -> 0.5), others as
fractions (1/12).

Usage: python3 tools/trigsimp_fixtures.py [path/to/modelgen]
  (default: target/release/modelgen; needs `pip install sympy`)
"""

import ast
import re
import subprocess
import sys
import time

import sympy as sp

LAYOUTS = ["elbow", "wrist", "shoulder_elbow", "scara"]
QUANTITIES = ["mass-matrix", "gravity"]
OUT = "modelgen/tests/fixtures/trigsimp_ops.tsv"


def count_ops(text):
    """Binary operators, unary minuses and calls in an infix formula."""
    tree = ast.parse(text.replace("^", "**"), mode="eval")
    n = 0
    for node in ast.walk(tree):
        if isinstance(node, ast.BinOp):
            n += 1
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            n += 1
        elif isinstance(node, ast.Call):
            n += 1
    return n


def parse(text, env):
    text = text.replace("^", "**")
    names = set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text))
    local = {"sin": sp.sin, "cos": sp.cos, "tanh": sp.tanh, "sign": sp.sign, "sqrt": sp.sqrt}
    for n in names:
        if n not in local:
            local[n] = env.get(n, sp.Symbol(n, real=True))
    return sp.parse_expr(text, local_dict=local, evaluate=True)


def decimal_like(expr):
    """Rationals with a short decimal expansion printed as decimals."""
    subs = {}
    for r in expr.atoms(sp.Rational):
        if r.q == 1:
            continue
        q = r.q
        for p in (2, 5):
            while q % p == 0:
                q //= p
        if q == 1 and r.q <= 10**6:
            subs[r] = sp.Float(r, 15)
    return expr.xreplace(subs)


def formulas(binary, layout, quantity):
    out = subprocess.run(
        [binary, "show", f"generated/layouts/{layout}.yaml", "--quantity", quantity, "--raw"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    env = {}
    for line in out.splitlines():
        if line.startswith("#") or "=" not in line:
            continue
        name, text = (s.strip() for s in line.split("=", 1))
        expr = parse(text, env)
        if re.fullmatch(r"t\d+", name):
            env[name] = expr
        else:
            yield name, expr


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "target/release/modelgen"
    rows = []
    for layout in LAYOUTS:
        for quantity in QUANTITIES:
            for name, expr in formulas(binary, layout, quantity):
                start = time.time()
                exact = sp.nsimplify(expr, tolerance=1e-12, rational=True)
                simple = sp.trigsimp(sp.expand(exact))
                ops = count_ops(str(decimal_like(simple)))
                print(f"{layout} {name}: {ops} ops ({time.time() - start:.1f} s): {decimal_like(simple)}", flush=True)
                rows.append(f"{layout}\t{name}\t{ops}")
    with open(OUT, "w") as f:
        f.write("# layout\tentry\toperations of SymPy trigsimp(expand(raw formula)); written by tools/trigsimp_fixtures.py\n")
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
