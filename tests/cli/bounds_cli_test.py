#!/usr/bin/env python3
"""csgc check --bounds: one line per scene (NAME X0 X1 Y0 Y1 Z0 Z1, numbers
that read back), --scene, the [bounds-clipped] and [empty-shape] warnings
(located, exit 0), a file with errors (located error, exit 1), an unknown
--scene (exit 2), and csgc render casting a scene without bounds in its
proven box (a sphere of radius 3 the old [-2, 2]^3 default would clip).
Usage: bounds_cli_test.py CSGC REPO_ROOT"""
import os
import subprocess
import sys
import tempfile

CSGC, ROOT = os.path.abspath(sys.argv[1]), sys.argv[2]
failures = []


def report(name, problem):
    print(("FAIL " if problem else "ok   ") + name + (": " + problem if problem else ""))
    if problem:
        failures.append(name)


def run(args):
    return subprocess.run([CSGC] + args, capture_output=True, text=True, timeout=60)


def boxes(stdout):
    out = {}
    for line in stdout.splitlines():
        words = line.split()
        out[words[0]] = [float(w) for w in words[1:]]
    return out


def near(got, want, tol):
    return len(got) == len(want) and all(abs(g - w) <= tol for g, w in zip(got, want))


with tempfile.TemporaryDirectory() as tmp:
    def write(name, text):
        path = os.path.join(tmp, name)
        open(path, "w").write(text)
        return path

    two = write("two.csg", "import primitives;\n"
                "scene ball = sphere(r: 3);\n"
                "scene boxed bounds(vec3(-2), vec3(2)) = sphere(r: 0.5, center: vec3(1, 0, 0));\n")
    p = run(["check", "--bounds", two])
    got = boxes(p.stdout)
    tol = 2e3 * 2 ** -20 * 2  # default region: 2000 x 2^-20 per face, and the cell's interval slack
    report("two scenes: exit 0, no warnings", None if p.returncode == 0 and p.stderr == "" else
           f"exit {p.returncode}, stderr {p.stderr!r}")
    report("scene without bounds: its extent", None if near(got.get("ball", []), [-3, 3] * 3, tol) else repr(p.stdout))
    report("scene with bounds: proven inside them",
           None if near(got.get("boxed", []), [0.5, 1.5, -0.5, 0.5, -0.5, 0.5], 1e-4) else repr(p.stdout))
    report("numbers read back", None if all(len(line.split()) == 7 for line in p.stdout.splitlines())
           and len(p.stdout.splitlines()) == 2 else repr(p.stdout))
    p = run(["check", "--bounds", two, "--scene", "boxed"])
    report("--scene picks one", None if list(boxes(p.stdout)) == ["boxed"] else repr(p.stdout))
    p = run(["check", "--bounds", two, "--scene", "nope"])
    report("unknown --scene: exit 2", None if p.returncode == 2 and "nope" in p.stderr else
           f"exit {p.returncode}, {p.stderr!r}")
    p = run(["check", two, "--scene", "ball"])
    report("--scene needs --bounds: exit 2", None if p.returncode == 2 else f"exit {p.returncode}")

    cyl = write("cyl.csg", "// an infinite cylinder\nscene tube = x^2 + y^2 - 1;\n")
    p = run(["check", "--bounds", cyl])
    got = boxes(p.stdout).get("tube", [])
    report("infinite cylinder: clipped at the region's z faces",
           None if p.returncode == 0 and near(got, [-1, 1, -1, 1, -1000, 1000], tol) else repr(p.stdout))
    report("infinite cylinder: a located warning naming the scene and the faces",
           None if f"{cyl}:2:7: warning:" in p.stderr and "'tube'" in p.stderr and "-z, +z" in p.stderr
           and "[bounds-clipped]" in p.stderr else repr(p.stderr))

    empty = write("empty.csg", "scene nothing = x^2 + y^2 + z^2 + 1;\n")
    p = run(["check", "--bounds", empty])
    report("empty shape: the empty box", None if p.returncode == 0 and
           p.stdout == "nothing inf -inf inf -inf inf -inf\n" else repr(p.stdout))
    report("empty shape: a warning", None if "[empty-shape]" in p.stderr and "'nothing'" in p.stderr
           else repr(p.stderr))

    # Placed instances: a warning about a placed shape points at its argument
    # to place(...) and names it as written there, not as SCENE.shapeK.
    placed = write("placed.csg", "import primitives;\nlet nothing = x^2 + y^2 + z^2 + 1;\n"
                   "scene main = place(sphere(r: 0.5), at: vec3(1, 0, 0)) | place(nothing, at: vec3(-1, 0, 0))\n"
                   "  | place(x^2 +   y^2 - 1, at: vec3(0, 2, 0));\n")
    p = run(["render", placed, "--backend", "reference", "--size", "8x8", "-o", os.path.join(tmp, "placed.png")])
    report("placed empty shape: located at its place(...) argument, named as written",
           None if p.returncode == 0 and f"{placed}:3:63: warning: placed shape 'nothing' is empty" in p.stderr
           and "[empty-shape]" in p.stderr else f"exit {p.returncode}, {p.stderr!r}")
    report("placed clipped shape: located, named as written (blanks collapsed), its faces",
           None if f"{placed}:4:11: warning: placed shape 'x^2 + y^2 - 1' reaches the faces -z, +z" in p.stderr
           and "[bounds-clipped]" in p.stderr else repr(p.stderr))
    report("placed shapes: no internal names in warnings", None if ".shape" not in p.stderr else repr(p.stderr))
    report("placed shapes: the well-bounded sphere gets no warning",
           None if p.stderr.count("warning:") == 2 else repr(p.stderr))

    bad = write("bad.csg", "import primitives;\nscene main = sphre(1);\n")
    p = run(["check", "--bounds", bad])
    report("file with errors: located error, exit 1",
           None if p.returncode == 1 and f"{bad}:2:14: error:" in p.stderr and "[unknown-name]" in p.stderr
           and p.stdout == "" else f"exit {p.returncode}, {p.stderr!r}")

    # The default camera frames the proven box: a radius-3 sphere fills the
    # frame instead of being cut by [-2, 2]^3 (where it would cover every pixel).
    png = os.path.join(tmp, "ball.png")
    p = run(["render", two, "--scene", "ball", "--backend", "reference", "--size", "16x16", "-o", png,
             "--stats"])
    report("render of a scene without bounds", None if p.returncode == 0 and os.path.exists(png) else
           f"exit {p.returncode}, {p.stderr!r}")
    p = run(["render", cyl, "--backend", "reference", "--size", "8x8", "-o", png])
    report("render warns about the clipped cylinder", None if p.returncode == 0 and "[bounds-clipped]" in p.stderr
           else f"exit {p.returncode}, {p.stderr!r}")

if failures:
    print(f"{len(failures)} failed")
    sys.exit(1)
