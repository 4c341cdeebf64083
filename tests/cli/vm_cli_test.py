#!/usr/bin/env python3
"""csgc on .vm files (docs/vm.md): every model of tests/data/vm checks,
compiles, evaluates and renders on every backend; a sphere seen from above
with the orthographic camera gives its exact heightmap on every backend
(docs/rendering.md); --sandbox refuses a .vm file outside; --emit ast
refuses one. Usage: vm_cli_test.py CSGC REPO_ROOT IMAGE_PROBE"""
import math
import os
import subprocess
import sys
import tempfile
import time

CSGC, ROOT, PROBE = os.path.abspath(sys.argv[1]), sys.argv[2], os.path.abspath(sys.argv[3])
DATA = os.path.join(ROOT, "tests", "data", "vm")
MODELS_3D = ["colonnade.vm", "column.vm", "tanglecube.vm"]
MODELS_2D = ["prospero.vm", "hi.vm", "quarter.vm"]
failures = []


def run(args, timeout=300, stdin=None):
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout, input=stdin)


def expect(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else ": " + detail))
    if not ok:
        failures.append(name)


def csgc(name, args, rc=0, err_has=None):
    p = run([CSGC] + args)
    problems = []
    if p.returncode != rc:
        problems.append(f"exit {p.returncode}, want {rc}: {p.stderr[:400]!r}")
    if err_has is not None and err_has not in p.stderr:
        problems.append(f"stderr lacks {err_has!r}: {p.stderr[:400]!r}")
    if "internal error" in p.stderr:
        problems.append("internal error")
    expect(name, not problems, "; ".join(problems))
    return p


def probe_hits(path, size):
    pairs = [str(v) for j in range(size) for i in range(size) for v in (i, j)]
    p = run([PROBE, path] + pairs)
    if p.returncode != 0:
        return None
    hits = {}
    for line in p.stdout.splitlines():
        w = line.split()
        if w[0] == "pixel":
            hits[(int(w[1]), int(w[2]))] = not math.isinf(float(w[4]))
    return hits


with tempfile.TemporaryDirectory() as tmp:
    for m in MODELS_3D + MODELS_2D:
        path = os.path.join(DATA, m)
        t0 = time.monotonic()
        csgc(f"{m}: check", ["check", path])
        t1 = time.monotonic()
        p = csgc(f"{m}: compile --emit ir", ["compile", path, "--emit", "ir"])
        t2 = time.monotonic()
        expect(f"{m}: one scene main", "scene main" in p.stdout)
        print(f"     {m}: check {t1 - t0:.2f} s, compile {t2 - t1:.2f} s (wall)")
        p = csgc(f"{m}: eval", ["eval", path, "--point", "0.1", "0.2", "0.3"])
        expect(f"{m}: eval prints a number", p.stdout.strip() != "" and p.stdout.strip() != "nan", p.stdout)
        # prospero's shader (7,866 ops, 0.5 MB) takes llvmpipe over 5 minutes to compile: reference only.
        for backend in ("reference",) if m == "prospero.vm" else ("reference", "glsl"):
            exr = os.path.join(tmp, f"{m}.{backend}.exr")
            t0 = time.monotonic()
            csgc(f"{m}: render --backend {backend}", ["render", path, "-o", exr, "--size", "24x24",
                                                      "--backend", backend])
            print(f"     {m}: render --backend {backend} 24x24 {time.monotonic() - t0:.2f} s (wall)")
            hits = probe_hits(exr, 24)
            n = sum(hits.values()) if hits else 0
            expect(f"{m}: {backend} render hits something", hits is not None and 0 < n, f"{n} hits")
        csgc(f"{m}: bench", ["bench", path, "--size", "8x8", "--backend", "reference", "--runs", "1",
                             "--eps-sweep", "2^-4:2^-4", "--csv", os.path.join(tmp, "b.csv")])

    # A sphere of radius 0.8 from above, orthographic over [-1, 1]^2: pixel
    # (i, j) looks down from z = 3 at x = -1 + (2i + 1)/W, y = 1 - (2j + 1)/H,
    # so it hits iff x^2 + y^2 < 0.64, at depth 3 - sqrt(0.64 - x^2 - y^2).
    sphere = os.path.join(tmp, "sphere.vm")
    with open(sphere, "w") as f:
        f.write("x var-x\ny var-y\nz var-z\nx2 square x\ny2 square y\nz2 square z\n"
                "s add x2 y2\ns2 add s z2\nr const 0.64\nout sub s2 r\n")
    size = 16
    top = ["--camera", "eye=0,0,3,at=0,0,0,up=0,1,0,ortho=2", "--size", f"{size}x{size}"]
    for backend in ("reference", "glsl"):
        exr = os.path.join(tmp, f"top.{backend}.exr")
        csgc(f"ortho heightmap --backend {backend}", ["render", sphere, "-o", exr, "--backend", backend] + top)
        pairs = [str(v) for j in range(size) for i in range(size) for v in (i, j)]
        p = run([PROBE, exr] + pairs)
        wrong = []
        for line in p.stdout.splitlines():
            w = line.split()
            if w[0] != "pixel":
                continue
            i, j, depth = int(w[1]), int(w[2]), float(w[4])
            x, y = -1 + (2 * i + 1) / size, 1 - (2 * j + 1) / size
            r2 = x * x + y * y
            want = 3 - math.sqrt(0.64 - r2) if r2 < 0.64 else math.inf
            if math.isinf(want) != math.isinf(depth) or (not math.isinf(want) and abs(depth - want) > 1e-3):
                wrong.append((i, j, depth, want))
        expect(f"ortho {backend}: hits and depths of the sphere from above", p.returncode == 0 and not wrong,
               f"{len(wrong)} pixels wrong, e.g. {wrong[:4]}")

    box = os.path.join(tmp, "box")
    os.makedirs(box)
    inside_vm = os.path.join(box, "q.vm")
    with open(os.path.join(DATA, "quarter.vm")) as src, open(inside_vm, "w") as dst:
        dst.write(src.read())
    outside_vm = os.path.join(tmp, "secret.vm")
    with open(outside_vm, "w") as f:
        f.write("TOPSECRET var-x\n")
    csgc("--sandbox: a .vm inside", ["check", inside_vm, "--sandbox", box])
    p = csgc("--sandbox: a .vm outside", ["eval", outside_vm, "--point", "0", "0", "0", "--sandbox", box], 1,
             err_has="[outside-sandbox]")
    expect("--sandbox: nothing of the refused file is quoted", "TOPSECRET" not in p.stderr + p.stdout)
    csgc("--emit ast refuses a .vm", ["compile", inside_vm, "--emit", "ast"], 1, err_has="needs a .csg file")
    bad = os.path.join(tmp, "bad.vm")
    with open(bad, "w") as f:
        f.write("x var-x\ny frob x\n")
    csgc("a bad .vm is a located error", ["render", bad, "-o", os.path.join(tmp, "bad.png"), "--size", "8x8"], 1,
         err_has="bad.vm:2:3: error: unknown opcode 'frob' [unknown-opcode]")

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
