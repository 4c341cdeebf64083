#!/usr/bin/env python3
"""The csgc command line as users script it: exit codes (0 ok, 1 user error,
2 usage error), output formats, batch queries, params and precision.
Usage: cli_test.py CSGC REPO_ROOT"""
import os
import subprocess
import sys
import tempfile

CSGC, ROOT = sys.argv[1], sys.argv[2]
SPHERE = os.path.join(ROOT, "examples/paper/primitives/sphere.csg")
failures = []
count = 0


def run(args, stdin=None):
    p = subprocess.run([CSGC] + args, input=stdin, capture_output=True, text=True, timeout=20)
    return p.returncode, p.stdout, p.stderr


def check(name, args, rc=0, out=None, err_has=None, stdin=None, out_has=None):
    global count
    count += 1
    got_rc, got_out, got_err = run(args, stdin)
    problems = []
    if got_rc != rc:
        problems.append(f"exit {got_rc}, want {rc}")
    if out is not None and got_out != out:
        problems.append(f"stdout {got_out!r}, want {out!r}")
    if out_has is not None and out_has not in got_out:
        problems.append(f"stdout lacks {out_has!r}: {got_out[:300]!r}")
    if err_has is not None and err_has not in got_err:
        problems.append(f"stderr lacks {err_has!r}: {got_err[:300]!r}")
    if "internal error" in got_err:
        problems.append("internal error: " + got_err[:300])
    print(("FAIL " if problems else "ok   ") + name + ("" if not problems else ": " + "; ".join(problems)))
    if problems:
        failures.append(name)


with tempfile.TemporaryDirectory() as tmp:
    bad = os.path.join(tmp, "bad.csg")
    with open(bad, "w") as f:
        f.write("scene main = sphre(1);\n")
    points = os.path.join(tmp, "points.txt")
    with open(points, "w") as f:
        f.write("# x y z\n0 0 0\n\n1 0 0\n0x1p-1 0 0\n")
    badpoints = os.path.join(tmp, "badpoints.txt")
    with open(badpoints, "w") as f:
        f.write("0 0 0\n1 zero 0\n2 0 0\n")
    twoscenes = os.path.join(tmp, "two.csg")
    with open(twoscenes, "w") as f:
        f.write("scene a = x;\nscene b = y;\n")

    # Help and usage.
    check("help", ["--help"], 0, out_has="Subcommands")
    for sub in ["check", "compile", "eval"]:
        check(f"{sub} --help", [sub, "--help"], 0, out_has="Usage")
    check("no subcommand", [], 2)
    check("unknown subcommand", ["frobnicate"], 2)
    check("unknown flag", ["eval", SPHERE, "--pointz", "1", "2", "3"], 2)
    check("eval without a query", ["eval", SPHERE], 2, err_has="exactly one of")
    check("eval two queries", ["eval", SPHERE, "--point", "0", "0", "0", "--box", "0", "1", "0", "1", "0", "1"], 2)
    check("bad --emit", ["compile", SPHERE, "--emit", "asm"], 2)
    check("bad --precision", ["eval", SPHERE, "--point", "0", "0", "0", "--precision", "half"], 2)

    # check / compile.
    check("check ok is silent", ["check", SPHERE], 0, out="")
    check("check error located", ["check", bad], 1, err_has="bad.csg:1:14: error: unknown name 'sphre'")
    check("check missing file", ["check", os.path.join(tmp, "nope.csg")], 1, err_has="[file-not-found]")
    check("compile ir", ["compile", SPHERE, "--emit", "ir"], 0, out_has="scene main")
    check("compile ast", ["compile", SPHERE, "--emit", "ast"], 0, out_has="scene")
    out_ir = os.path.join(tmp, "out.csgir")
    check("compile -o", ["compile", SPHERE, "-o", out_ir], 0, out="")
    check("compiled IR evaluates", ["eval", out_ir, "--point", "0.5", "0", "0"], 0, out="-0.75\n")
    check("compile -o to a bad dir", ["compile", SPHERE, "-o", os.path.join(tmp, "no/such/dir.csgir")], 1,
          err_has="cannot write")

    # eval at points, boxes, gradients.
    check("point", ["eval", SPHERE, "--point", "0.5", "0", "0"], 0, out="-0.75\n")
    check("point %.17g", ["eval", "--expr", "x / 3", "--point", "1", "0", "0"], 0, out="0.33333333333333331\n")
    check("box", ["eval", SPHERE, "--box", "0", "1", "0", "0", "0", "0"], 0, out_has="-1")
    check("box empty range", ["eval", SPHERE, "--box", "1", "0", "0", "0", "0", "0"], 2, err_has="LO <= HI")
    check("gradient", ["eval", SPHERE, "--point", "1", "2", "3", "--gradient"], 0, out="2 4 6\n")
    check("float precision", ["eval", "--expr", "x / 3", "--point", "1", "0", "0", "--precision", "float"], 0,
          out="0.3333333432674408\n")
    check("expr", ["eval", "--expr", "x^2 + y^2 - 1", "--point", "2", "0", "0"], 0, out="3\n")
    check("expr uses stdlib", ["eval", "--expr", "sphere(r: 2)", "--point", "0", "0", "0"], 0, out="-4\n")
    check("expr error", ["eval", "--expr", "x +", "--point", "0", "0", "0"], 1, err_has="<expr>:1:")
    check("file and expr", ["eval", SPHERE, "--expr", "x", "--point", "0", "0", "0"], 2)
    check("nan prints as nan", ["eval", "--expr", "sqrt(-1 - x^2)", "--point", "0", "0", "0"], 0, out="nan\n")
    check("undefined box is empty", ["eval", "--expr", "sqrt(-1 - x^2)", "--box", "0", "1", "0", "1", "0", "1"], 0,
          out="empty\n")
    check("time", ["eval", "--expr", "x + t", "--point", "1", "0", "0", "--t", "2.5"], 0, out="3.5\n")

    # Batch queries.
    check("points file", ["eval", SPHERE, "--points", points], 0, out="-1\n0\n-0.75\n")
    check("points stdin", ["eval", SPHERE, "--points", "-"], 0, out="-1\n0\n", stdin="0 0 0\n1 0 0\n")
    check("boxes stdin", ["eval", SPHERE, "--boxes", "-"], 0, out_has=" ", stdin="0 1 0 1 0 1\n")
    check("bad batch line keeps earlier output", ["eval", SPHERE, "--points", badpoints], 1, out="-1\n",
          err_has="badpoints.txt:2:3: error: 'zero' is not a number")
    check("short batch line", ["eval", SPHERE, "--points", "-"], 1, err_has="expected 3 numbers", stdin="1 2\n")
    check("batch gradient", ["eval", SPHERE, "--points", "-", "--gradient"], 0, out="2 0 0\n", stdin="1 0 0\n")

    # Params and scenes.
    check("param", ["eval", os.path.join(ROOT, "examples/tour.csg"), "--point", "0", "0", "0", "--param",
                    "radius=1.5"], 0)
    check("unknown param", ["eval", SPHERE, "--point", "0", "0", "0", "--param", "nope=1"], 1,
          err_has="[unknown-param]")
    check("param out of range", ["eval", os.path.join(ROOT, "examples/tour.csg"), "--point", "0", "0", "0",
                                 "--param", "radius=9"], 1, err_has="[param-value-out-of-range]")
    check("param malformed", ["eval", SPHERE, "--point", "0", "0", "0", "--param", "radius"], 2,
          err_has="NAME=VALUE")
    check("ambiguous scene", ["eval", twoscenes, "--point", "1", "2", "3"], 1, err_has="[ambiguous-scene]")
    check("scene by name", ["eval", twoscenes, "--scene", "b", "--point", "1", "2", "3"], 0, out="2\n")
    check("unknown scene", ["eval", twoscenes, "--scene", "c", "--point", "1", "2", "3"], 1,
          err_has="[unknown-scene]")
    check("material", ["eval", os.path.join(ROOT, "examples/paper/fig5_sesc.csg"), "--point", "0", "0", "0",
                       "--material"], 0)

    # render and bench (tiny images: these check the command line, not the renderers).
    png = os.path.join(tmp, "s.png")
    exr = os.path.join(tmp, "s.exr")
    for sub in ["render", "bench"]:
        check(f"{sub} --help", [sub, "--help"], 0, out_has="Usage")
    check("render reference png", ["render", SPHERE, "-o", png, "--size", "16x8", "--backend", "reference"], 0)
    check("render wrote png", ["eval", "--expr", "x", "--point", str(int(os.path.getsize(png) > 0)), "0", "0"], 0,
          out="1\n")
    check("render glsl exr", ["render", SPHERE, "-o", exr, "--size", "16x16", "--stats"], 0, err_has="glsl")
    check("render bad extension", ["render", SPHERE, "-o", os.path.join(tmp, "s.jpg")], 2, err_has=".png or .exr")
    check("render bad size", ["render", SPHERE, "-o", png, "--size", "0x10"], 2, err_has="--size")
    check("render bad eps", ["render", SPHERE, "-o", png, "--eps", "-1"], 2, err_has="--eps")
    check("render eps as power", ["render", SPHERE, "-o", png, "--size", "8x8", "--eps", "2^-10",
                                  "--backend", "reference"], 0)
    check("render bad camera", ["render", SPHERE, "-o", png, "--camera", "eye=0,0,0,at=0,0,0"], 2, err_has="--camera")
    check("render bad camera key", ["render", SPHERE, "-o", png, "--camera", "pos=1,2,3"], 2, err_has="unknown key")
    check("render error in file", ["render", bad, "-o", png], 1, err_has="[unknown-name]")
    check("render unwritable", ["render", SPHERE, "-o", os.path.join(tmp, "no/dir/x.png"), "--size", "8x8",
                                "--backend", "reference"], 1)
    csv = os.path.join(tmp, "b.csv")
    check("bench tiny sweep", ["bench", SPHERE, "--size", "16x16", "--eps-sweep", "2^-4:2^-6", "--runs", "1",
                               "--csv", csv, "--backend", "reference"], 0, err_has="[3/3]")
    check("bench csv rows", ["eval", "--expr", "x", "--point", str(len(open(csv).read().splitlines())), "0", "0"],
          0, out="4\n")
    check("bench bad sweep", ["bench", SPHERE, "--eps-sweep", "1e-3:1e-5"], 2, err_has="--eps-sweep")

print(f"{count - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
