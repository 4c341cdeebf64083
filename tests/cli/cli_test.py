#!/usr/bin/env python3
"""The csgc command line as users script it: exit codes (0 ok, 1 user error,
2 usage error), output formats, batch queries, params and precision, and
what render writes (size, channels, hits, a known pixel's depth). Exact
outputs use exactly representable constants only.
Usage: cli_test.py CSGC REPO_ROOT IMAGE_PROBE"""
import math
import os
import re
import struct
import subprocess
import sys
import tempfile

CSGC, ROOT, PROBE = sys.argv[1], sys.argv[2], sys.argv[3]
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
    report(name, [] if got_rc == rc else [f"exit {got_rc}, want {rc}"], got_out, got_err, out, out_has, err_has)


def report(name, problems, got_out, got_err, out=None, out_has=None, err_has=None):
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


def png_header(path):
    """(width, height, bit depth, color type) from a PNG's IHDR chunk."""
    with open(path, "rb") as f:
        head = f.read(29)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">IIBB", head[16:26])


def check_image(name, path, want):
    """The probe's report of a rendered file, line by line, against `want`;
    depths compare within `depth_tol`."""
    global count
    count += 1
    p = subprocess.run([PROBE, path] + [str(v) for ij in want.get("pixels", []) for v in ij[:2]],
                       capture_output=True, text=True, timeout=20)
    problems = [] if p.returncode == 0 else [f"probe exit {p.returncode}: {p.stderr.strip()}"]
    lines = p.stdout.splitlines()
    expect = [f"size {want['size']}", "channels " + want["channels"], f"hits {want['hits']}"]
    for k, e in enumerate(expect):
        got = lines[k] if k < len(lines) else "<nothing>"
        if got != e:
            problems.append(f"{got!r}, want {e!r}")
    for k, (i, j, depth, material) in enumerate(want.get("pixels", [])):
        got = lines[3 + k].split() if 3 + k < len(lines) else []
        if len(got) != 7 or got[5] != "material":
            problems.append(f"pixel {i} {j}: no report")
            continue
        d = float(got[4])
        if not (d == depth or abs(d - depth) <= want["depth_tol"]) or int(got[6]) != material:
            problems.append(f"pixel {i} {j}: depth {d} material {got[6]}, want {depth} material {material}")
    report(name, problems, p.stdout, p.stderr)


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
    small = os.path.join(tmp, "small.csg")
    with open(small, "w") as f:
        f.write("scene main = x + 1;\n")
    check("compile ast", ["compile", small, "--emit", "ast"], 0,
          out=f'(module "{small}"\n  (scene main @1:1-1:20\n    (binary + @1:14-1:19\n'
              '      (name x @1:14-1:15)\n      (number 1 @1:18-1:19))))\n')
    out_ir = os.path.join(tmp, "out.csgir")
    check("compile -o", ["compile", SPHERE, "-o", out_ir], 0, out="")
    check("compiled IR evaluates", ["eval", out_ir, "--point", "0.5", "0", "0"], 0, out="-0.75\n")
    check("compile -o to a bad dir", ["compile", SPHERE, "-o", os.path.join(tmp, "no/such/dir.csgir")], 1,
          err_has="cannot write")

    # eval at points, boxes, gradients.
    check("point", ["eval", SPHERE, "--point", "0.5", "0", "0"], 0, out="-0.75\n")
    check("point %.17g", ["eval", "--expr", "x / 3", "--point", "1", "0", "0"], 0, out="0.33333333333333331\n")
    # Boxes round outward at every operation: exact inputs still widen by an ulp or so.
    check("box", ["eval", SPHERE, "--box", "0", "1", "0", "0", "0", "0"], 0,
          out="-1.0000000000000002 6.6613381477509402e-16\n")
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
    check("boxes stdin", ["eval", SPHERE, "--boxes", "-"], 0,
          out="-1.0000000000000002 2.0000000000000018\n-0.75000000000000022 -0.74999999999999967\n",
          stdin="0 1 0 1 0 1\n0.5 0.5 0 0 0 0\n")
    check("bad batch line keeps earlier output", ["eval", SPHERE, "--points", badpoints], 1, out="-1\n",
          err_has="badpoints.txt:2:3: error: 'zero' is not a number")
    check("short batch line", ["eval", SPHERE, "--points", "-"], 1, err_has="expected 3 numbers", stdin="1 2\n")
    check("batch gradient", ["eval", SPHERE, "--points", "-", "--gradient"], 0, out="2 0 0\n", stdin="1 0 0\n")

    # Params and scenes.
    tour = os.path.join(ROOT, "examples/tour.csg")
    check("param", ["eval", tour, "--point", "0", "0", "0", "--param", "radius=1.5"], 0, out="-2.25\n")
    check("param in a box", ["eval", tour, "--box", "0", "0", "0", "0", "0", "0", "--param", "radius=1.5"], 0,
          out="-2.2500000000000009 -2.2499999999999991\n")
    check("unknown param", ["eval", SPHERE, "--point", "0", "0", "0", "--param", "nope=1"], 1,
          err_has="[unknown-param]")
    check("param out of range", ["eval", os.path.join(ROOT, "examples/tour.csg"), "--point", "0", "0", "0",
                                 "--param", "radius=9"], 1, err_has="[param-value-out-of-range]")
    check("param malformed", ["eval", SPHERE, "--point", "0", "0", "0", "--param", "radius"], 2,
          err_has="NAME=VALUE")
    check("ambiguous scene", ["eval", twoscenes, "--point", "1", "2", "3"], 1, err_has="[ambiguous-scene]")
    check("scene by name", ["eval", twoscenes, "--scene", "b", "--point", "1", "2", "3"], 0, out="2\n")
    # A --scene naming no scene is a usage error listing the scenes, in every command that takes one.
    check("unknown scene", ["eval", twoscenes, "--scene", "c", "--point", "1", "2", "3"], 2,
          err_has="--scene 'c': no such scene (scenes: a, b)")
    check("unknown scene, compile", ["compile", twoscenes, "--scene", "c"], 2, err_has="(scenes: a, b)")
    check("unknown scene, glsl", ["compile", twoscenes, "--emit", "glsl", "--scene", "c"], 2, err_has="(scenes: a, b)")
    check("unknown scene, render", ["render", twoscenes, "--scene", "c", "--backend", "reference", "-o",
                                    os.path.join(tmp, "none.png")], 2, err_has="(scenes: a, b)")
    check("unknown scene, bench", ["bench", twoscenes, "--scene", "c", "--backend", "reference"], 2,
          err_has="(scenes: a, b)")
    check("material", ["eval", tour, "--point", "0", "0", "0", "--param", "radius=1.5", "--material"], 0,
          out="-2.25 gold\n")
    painted = os.path.join(tmp, "painted.csg")
    with open(painted, "w") as f:
        f.write("import materials;\nscene main = paint(x^2 + y^2 + z^2 - 4, gold) | paint(x - 0.5, steel);\n")
    check("materials follow the union", ["eval", painted, "--points", "-", "--material"], 0,
          out="-4 gold\n2.5 steel\n", stdin="0 0 0\n3 0 0\n")
    # --colour: the material a hit there is shaded with and its colour and specular (the point colour's).
    coloured = os.path.join(tmp, "coloured.csg")
    with open(coloured, "w") as f:
        f.write("import materials;\nlet tint = material(color: vec3(0.5 + 0.25 * x, 0.25, y), specular: 0.125);\n"
                "scene main = paint(x^2 + y^2 + z^2 - 4, tint) | paint(x - 2.5, steel);\n")
    check("colour at the point", ["eval", coloured, "--points", "-", "--colour"], 0,
          out="-4 tint 0.5 0.25 0 0.125\n-2.75 tint 0.75 0.25 0.5 0.125\n0.5 steel 0.55000000000000004 "
              "0.56999999999999995 0.62 0.59999999999999998\n", stdin="0 0 0\n1 0.5 0\n3 0 0\n")
    check("colour of a table material", ["eval", tour, "--point", "0", "0", "0", "--param", "radius=1.5", "--colour"],
          0, out="-2.25 gold 1 0.80000000000000004 0.20000000000000001 0.59999999999999998\n")
    check("colour over boxes", ["eval", coloured, "--box", "0", "1", "0", "1", "0", "1", "--colour"], 2,
          err_has="--colour works with --point")
    check("colour and gradient", ["eval", coloured, "--point", "0", "0", "0", "--colour", "--gradient"], 2,
          err_has="--colour works with --point")

    # render and bench (tiny images: these check the command line, not the renderers).
    png = os.path.join(tmp, "s.png")
    exr = os.path.join(tmp, "s.exr")
    for sub in ["render", "bench"]:
        check(f"{sub} --help", [sub, "--help"], 0, out_has="Usage")
    check("render reference png", ["render", SPHERE, "-o", png, "--size", "16x8", "--backend", "reference"], 0)
    check("render wrote png", ["eval", "--expr", "x", "--point", str(int(os.path.getsize(png) > 0)), "0", "0"], 0,
          out="1\n")
    check("render glsl exr", ["render", SPHERE, "-o", exr, "--size", "16x16", "--stats"], 0, err_has="glsl")

    # The unit sphere seen from z = 5 down the axis, 9x9 at 40 degrees: the
    # centre pixel looks straight at (0, 0, 1) (depth 4), a corner misses, and
    # the hits are the rays passing within 1 of the origin (docs/rendering.md's
    # camera; none closer than 0.1 to the silhouette, so IA slack cannot flip one).
    camera = ["--size", "9x9", "--camera", "eye=0,0,5,at=0,0,0,up=0,1,0,fov=40"]
    tan = math.tan(math.radians(20))
    hits = 0
    for j in range(9):
        for i in range(9):
            px, py = (2 * (i + 0.5) / 9 - 1) * tan, (1 - 2 * (j + 0.5) / 9) * tan
            hits += 25 * (px * px + py * py) / (1 + px * px + py * py) < 1
    exr_channels = "A B G N.X N.Y N.Z R Z materialId"
    miss = 0xFFFFFFFF
    for backend, tol in [("reference", 2.0 ** -15), ("glsl", 1e-4), ("cpu", 2.0 ** -15), ("embree", 2.0 ** -15)]:
        out_exr = os.path.join(tmp, f"probe_{backend}.exr")
        out_png = os.path.join(tmp, f"probe_{backend}.png")
        check(f"render {backend} sphere exr", ["render", SPHERE, "-o", out_exr, "--backend", backend] + camera, 0)
        check_image(f"{backend} exr: size, channels, hits, depths", out_exr,
                    {"size": "9x9", "channels": exr_channels, "hits": hits, "depth_tol": tol,
                     "pixels": [(4, 4, 4.0, 0), (0, 0, math.inf, miss), (8, 8, math.inf, miss)]})
        check(f"render {backend} sphere png", ["render", SPHERE, "-o", out_png, "--backend", backend] + camera, 0)
        count += 1
        header = png_header(out_png)
        report(f"{backend} png is 9x9 8-bit RGBA", [] if header == (9, 9, 8, 6) else [f"IHDR {header}"], "", "")
        check_image(f"{backend} png: hits by alpha", out_png, {"size": "9x9", "channels": "R G B A", "hits": hits})
    # The bounds cut solids (docs/rendering.md, step 1): an infinite cylinder
    # seen from above along its axis, through its top cut at z = 2 (depth 4),
    # every ray inside the disc. --open-bounds: an open pipe, seen through.
    tube = os.path.join(tmp, "tube.csg")
    with open(tube, "w") as f:
        f.write("scene main bounds(vec3(-2), vec3(2)) = x^2 + y^2 - 1;\n")
    down = ["--size", "3x3", "--camera", "eye=0.3,0,6,at=0.3,0,0,up=0,1,0,ortho=0.5"]
    for backend in ["reference", "cpu"]:
        out_exr = os.path.join(tmp, f"tube_{backend}.exr")
        check(f"render {backend} cut cylinder", ["render", tube, "-o", out_exr, "--backend", backend] + down, 0)
        check_image(f"{backend}: the cut disc at the box face", out_exr,
                    {"size": "3x3", "channels": exr_channels, "hits": 9, "depth_tol": 2.0 ** -20,
                     "pixels": [(1, 1, 4.0, 0), (0, 2, 4.0, 0)]})
        check(f"render {backend} --open-bounds", ["render", tube, "-o", out_exr, "--backend", backend,
                                                 "--open-bounds"] + down, 0)
        check_image(f"{backend} --open-bounds: the open pipe, seen through", out_exr,
                    {"size": "3x3", "channels": exr_channels, "hits": 0, "depth_tol": 0,
                     "pixels": [(1, 1, math.inf, miss)]})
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
    check("bench glsl links once", ["bench", SPHERE, "--size", "16x16", "--eps-sweep", "2^-4:2^-5", "--runs", "2",
                                    "--csv", os.path.join(tmp, "g.csv"), "--backend", "glsl"], 0,
          err_has="once for the run")
    check("bench cpu, 1 thread, switches off", ["bench", SPHERE, "--size", "16x16", "--eps-sweep", "2^-4:2^-5",
                                                "--runs", "1", "--csv", os.path.join(tmp, "c.csv"), "--backend", "cpu",
                                                "--threads", "1", "--no-region-cull", "--no-lookahead", "--specialize", "off"], 0,
          err_has="[2/2]")
    check("render cpu stats", ["render", SPHERE, "-o", png, "--size", "16x16", "--backend", "cpu", "--threads", "2",
                               "--specialize", "on", "--stats"], 0, err_has="region evaluations")
    # --refine moves hits on the sphere (its leaves hold a proved sign change); off, none move.
    for flag, want_some in (["--refine"], True), ([], False):
        count += 1
        got_rc, got_out, got_err = run(["render", SPHERE, "-o", png, "--size", "16x16", "--backend", "cpu",
                                        "--stats"] + flag, None)
        m = re.search(r"(\d+) refined hits", got_err)
        problems = [] if got_rc == 0 else [f"exit {got_rc}, want 0"]
        if not m or (int(m.group(1)) > 0) != want_some:
            problems.append("refined hits: " + (m.group(0) if m else "<none>"))
        report("render cpu refined hits " + " ".join(flag), problems, got_out, got_err)
    check("bench embree, single rays", ["bench", SPHERE, "--size", "16x16", "--eps-sweep", "2^-4:2^-5", "--runs", "1",
                                        "--csv", os.path.join(tmp, "e.csv"), "--backend", "embree", "--threads", "2",
                                        "--no-packets"], 0, err_has="[2/2]")
    check("render embree stats", ["render", SPHERE, "-o", png, "--size", "16x16", "--backend", "embree", "--stats"], 0,
          err_has="embree (8-ray packets)")
    instances = os.path.join(ROOT, "examples", "instances.csg")
    check("render embree instances", ["render", instances, "--scene", "placed", "-o", png, "--size", "16x16",
                                      "--backend", "embree", "--stats", "--shadows"], 0,
          err_has="8 instances of 2 shapes")
    check("bench bad sweep", ["bench", SPHERE, "--eps-sweep", "1e-3:1e-5"], 2, err_has="--eps-sweep")

print(f"{count - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
