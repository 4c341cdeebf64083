#!/usr/bin/env python3
"""csgc mesh: the three formats read back (closed, consistently oriented,
PLY normals and per-face materials), and its errors: bad flag values exit 2
before the file is read, bad files and unwritable outputs exit 1.
Usage: mesh_cli_test.py CSGC REPO_ROOT"""
import os
import struct
import subprocess
import sys
import tempfile
from collections import Counter

CSGC, ROOT = os.path.abspath(sys.argv[1]), sys.argv[2]
failures = []
SPHERE = "import primitives;\nscene main bounds(vec3(-1.5), vec3(1.5)) = sphere();\n"
TWO = ("import primitives;\nimport materials;\n"
       "scene main bounds(vec3(-1.5), vec3(1.5)) = paint(sphere(r: 1, center: vec3(-0.5, 0, 0)), ruby) "
       "| paint(sphere(r: 0.8, center: vec3(0.6, 0, 0)), jade);\n")


def report(name, problem):
    print(("FAIL " if problem else "ok   ") + name + (": " + problem if problem else ""))
    if problem:
        failures.append(name)


def run(args):
    return subprocess.run([CSGC] + args, capture_output=True, text=True, timeout=60)


def closed(tris):
    """Every directed edge once, and its reverse once."""
    edges = Counter()
    for a, b, c in tris:
        for e in ((a, b), (b, c), (c, a)):
            edges[e] += 1
    bad = [e for e, n in edges.items() if n != 1 or edges.get((e[1], e[0])) != 1]
    return None if tris and not bad else f"{len(bad)} bad edges of {len(edges)} ({len(tris)} triangles)"


def read_stl(path):
    data = open(path, "rb").read()
    n = struct.unpack_from("<I", data, 80)[0]
    if len(data) != 84 + 50 * n:
        raise ValueError(f"{len(data)} bytes for {n} triangles")
    index, tris = {}, []
    for i in range(n):
        vals = struct.unpack_from("<12f", data, 84 + 50 * i)
        tri = []
        for k in range(3):
            key = vals[3 + 3 * k: 6 + 3 * k]
            tri.append(index.setdefault(key, len(index)))
        tris.append(tuple(tri))
    return tris


def read_obj(path):
    tris, v, vn = [], 0, 0
    for line in open(path):
        f = line.split()
        if not f:
            continue
        if f[0] == "v":
            v += 1
        elif f[0] == "vn":
            vn += 1
        elif f[0] == "f":
            tris.append(tuple(int(x.split("//")[0]) - 1 for x in f[1:]))
    if v != vn:
        raise ValueError(f"{v} vertices, {vn} normals")
    return tris


def read_ply(path):
    lines = open(path).read().split("\n")
    end = lines.index("end_header")
    nv = int(next(l for l in lines if l.startswith("element vertex")).split()[2])
    nf = int(next(l for l in lines if l.startswith("element face")).split()[2])
    for l in lines[end + 1: end + 1 + nv]:
        nx, ny, nz = map(float, l.split()[3:6])
        if abs(nx * nx + ny * ny + nz * nz - 1) > 1e-4:
            raise ValueError("a vertex normal is not unit: " + l)
    tris, mats = [], set()
    for l in lines[end + 1 + nv: end + 1 + nv + nf]:
        f = l.split()
        tris.append(tuple(map(int, f[1:4])))
        mats.add(int(f[4]))
    return tris, mats


with tempfile.TemporaryDirectory() as tmp:
    sphere = os.path.join(tmp, "sphere.csg")
    open(sphere, "w").write(SPHERE)
    two = os.path.join(tmp, "two.csg")
    open(two, "w").write(TWO)
    for fmt, reader in (("stl", read_stl), ("obj", read_obj)):
        out = os.path.join(tmp, "s." + fmt)
        p = run(["mesh", sphere, "-o", out, "--depth", "4"])
        problem = None if p.returncode == 0 else f"exit {p.returncode}: {p.stderr}"
        if not problem and "cells evaluated" not in p.stderr:
            problem = "no cell counts on stderr: " + p.stderr
        if not problem:
            try:
                problem = closed(reader(out))
            except (ValueError, struct.error) as e:
                problem = str(e)
        report(f"{fmt}: closed sphere", problem)
    out = os.path.join(tmp, "two.ply")
    p = run(["mesh", two, "-o", out, "--resolution", "20", "--quiet", "--threads", "2"])
    problem = None if p.returncode == 0 else f"exit {p.returncode}: {p.stderr}"
    if not problem and p.stderr:
        problem = "--quiet printed: " + p.stderr
    if not problem:
        tris, mats = read_ply(out)
        problem = closed(tris) or (None if len(mats) == 2 else f"materials {sorted(mats)}, want two")
    report("ply: two materials, unit normals, --resolution, --quiet", problem)

    usage = [("unknown suffix", ["-o", os.path.join(tmp, "x.png")]),
             ("depth past the maximum", ["--depth", "13"]),
             ("depth 0", ["--depth", "0"]),
             ("resolution 1", ["--resolution", "1"]),
             ("depth and resolution", ["--depth", "3", "--resolution", "8"]),
             ("threads 0", ["--threads", "0"]),
             ("t not a number", ["--t", "abc"])]
    for name, args in usage:
        if "-o" not in args:
            args = args + ["-o", os.path.join(tmp, "x.stl")]
        p = run(["mesh", sphere] + args)
        report("exit 2: " + name, None if p.returncode == 2 else f"exit {p.returncode}: {p.stderr}")

    bad = os.path.join(tmp, "bad.csg")
    open(bad, "w").write("scene main = sphere(;\n")
    p = run(["mesh", bad, "-o", os.path.join(tmp, "b.stl")])
    report("exit 1 located: a bad file",
           None if p.returncode == 1 and f"{bad}:1:" in p.stderr else f"exit {p.returncode}: {p.stderr}")
    p = run(["mesh", sphere, "-o", os.path.join(tmp, "missing", "dir", "s.stl"), "--depth", "3"])
    report("exit 1: an unwritable output", None if p.returncode == 1 and "error" in p.stderr
           else f"exit {p.returncode}: {p.stderr}")
    flat = os.path.join(tmp, "flat.csg")
    open(flat, "w").write("import primitives;\nscene main bounds(vec3(-1, -1, 0), vec3(1, 1, 0)) = sphere();\n")
    p = run(["mesh", flat, "-o", os.path.join(tmp, "f.stl"), "--depth", "3"])
    report("exit 1: a region of zero size", None if p.returncode == 1 and "error" in p.stderr
           else f"exit {p.returncode}: {p.stderr}")
    p = run(["mesh", sphere, "-o", os.path.join(tmp, "p.stl"), "--param", "nope=1"])
    report("exit 1: an unknown --param", None if p.returncode == 1 else f"exit {p.returncode}: {p.stderr}")
    leftovers = [f for f in os.listdir(tmp) if ".tmp" in f]
    report("no temp files left", ", ".join(leftovers) or None)

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
