#!/usr/bin/env python3
"""The embedding examples as an outside project builds them: install csgc from
the build tree into a temporary prefix, configure and build examples/embed/*
against it with find_package(csgc) only, run them, and check that an edit of
a file the model imports regenerates the kernel (csgc_add_kernel's depfile).

usage: embed_test.py BUILD_DIR SOURCE_DIR CSGC_IN_BUILD_TREE CMAKE C_COMPILER CXX_COMPILER
"""
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

BUILD, SOURCE, CSGC_BUILD, CMAKE, CC, CXX = sys.argv[1:7]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        print("$", " ".join(cmd), "\n", r.stdout[-3000:], r.stderr[-3000:])
    return r


def png_pixels(path):
    """(width, height, rows of (r, g, b[, a]) tuples) of an 8-bit RGB/RGBA PNG."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6) and body[12] == 0, "unsupported PNG"
            ch = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, rows, prev = zlib.decompress(idat), [], bytearray(w * ch)
    stride = w * ch + 1
    for j in range(h):
        f, line = raw[j * stride], bytearray(raw[j * stride + 1:(j + 1) * stride])
        for i in range(len(line)):
            a = line[i - ch] if i >= ch else 0
            b = prev[i]
            c = prev[i - ch] if i >= ch else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[i:i + ch]) for i in range(0, len(line), ch)])
        prev = line
    return w, h, rows


def configure_and_build(src, build, prefix):
    r = run([CMAKE, "-S", src, "-B", build, "-G", "Ninja", "-DCMAKE_PREFIX_PATH=" + prefix,
             "-DCMAKE_C_COMPILER=" + CC, "-DCMAKE_CXX_COMPILER=" + CXX, "-DCMAKE_BUILD_TYPE=Release"])
    check(r.returncode == 0, f"configure {src}")
    r = run([CMAKE, "--build", build])
    check(r.returncode == 0, f"build {src}")
    return r


with tempfile.TemporaryDirectory(prefix="csg_embed_") as tmp:
    prefix = os.path.join(tmp, "prefix")
    r = run([CMAKE, "--install", BUILD, "--prefix", prefix])
    check(r.returncode == 0, "cmake --install into a temporary prefix")
    for f in ["bin/csgc", "include/csg/kernel.h", "include/csg/interval.hpp", "lib/cmake/csgc/csgcConfig.cmake",
              "lib/cmake/csgc/csgcConfigVersion.cmake", "lib/cmake/csgc/csgcAddKernel.cmake"]:
        check(os.path.exists(os.path.join(prefix, f)), f"installed {f}")
    # The copies are the outside project: nothing of the source tree is used.
    src = os.path.join(tmp, "src")
    shutil.copytree(os.path.join(SOURCE, "examples", "embed"), src)

    # distance: value, gradient and material of known points of the model.
    dist_build = os.path.join(tmp, "distance")
    configure_and_build(os.path.join(src, "distance"), dist_build, prefix)
    tool = os.path.join(dist_build, "distance")
    r = run([tool], input="0 0 0\n3 3 3\n1 0 0\n")
    lines = r.stdout.split("\n")
    check(r.returncode == 0 and lines[0] == "-1 0 0 0 steel", f"distance at the sphere's centre: {lines[:1]}")
    check(len(lines) > 1 and lines[1] == "26 6 6 6 steel", f"distance at (3,3,3): {lines[1:2]}")
    check(len(lines) > 2 and lines[2].endswith(" gold") and float(lines[2].split()[0]) < 0,
          f"distance inside the golden block: {lines[2:3]}")
    r = run([tool, "radius=1.4"], input="0 0 0\n")
    check(r.returncode == 0 and abs(float(r.stdout.split()[0]) + 1.96) < 1e-12, "distance with radius=1.4")
    r = subprocess.run([tool, "radius=9"], input="0 0 0\n", capture_output=True, text=True)
    check(r.returncode == 2 and "range" in r.stderr, "a param outside its range is refused via check_inputs")
    r = subprocess.run([tool], input="0 0\n", capture_output=True, text=True)
    check(r.returncode == 1 and "line 1" in r.stderr, "a malformed point line")

    # raycast: its mask against csgc's reference renderer at the same camera.
    ray_src, ray_build = os.path.join(src, "raycast"), os.path.join(tmp, "raycast")
    configure_and_build(ray_src, ray_build, prefix)
    out = os.path.join(tmp, "ray.png")
    r = run([os.path.join(ray_build, "raycast"), out, "64"])
    check(r.returncode == 0 and os.path.exists(out), "raycast writes a PNG")
    ref = os.path.join(tmp, "ref.png")
    r = run([os.path.join(prefix, "bin", "csgc"), "render", os.path.join(ray_src, "model.csg"), "--backend",
             "reference", "--size", "64x64", "-o", ref])
    check(r.returncode == 0, "csgc render of the same model")
    if os.path.exists(out) and os.path.exists(ref):
        w, h, mine = png_pixels(out)
        _, _, theirs = png_pixels(ref)
        check((w, h) == (64, 64), f"raycast size {w}x{h}")
        hit_mine = [[any(p[:3]) for p in row] for row in mine]
        hit_ref = [[p[3] > 0 for p in row] for row in theirs]
        differ = sum(a != b for ra, rb in zip(hit_mine, hit_ref) for a, b in zip(ra, rb))
        hits = sum(map(sum, hit_ref))
        check(hits > 500, f"the reference shows the model ({hits} pixels)")
        check(differ <= 8, f"raycast's mask differs from the reference renderer's in {differ} pixels")
        check(not hit_mine[0][0] and hit_mine[32][32], "corner empty, centre hit")

    # The depfile: editing the imported shape.csg regenerates the kernel.
    kernel = os.path.join(ray_build, "raycast_model.csgc", "raycast_model.cpp")
    before = open(kernel).read()
    r = run([CMAKE, "--build", ray_build])
    check("no work to do" in r.stdout, f"an unchanged model rebuilds nothing: {r.stdout[-300:]}")
    with open(os.path.join(ray_src, "shape.csg"), "a") as f:
        f.write("fn unused_by_the_scene(r: num) -> num = r;\n")
    r = run([CMAKE, "--build", ray_build])
    check("csgc: kernel raycast_model" in r.stdout, "an edit of the imported file re-runs csgc")
    text = open(os.path.join(ray_src, "shape.csg")).read().replace("sphere(r: r)", "sphere(r: r * 0.5)")
    open(os.path.join(ray_src, "shape.csg"), "w").write(text)
    run([CMAKE, "--build", ray_build])
    check(open(kernel).read() != before, "a changed shape changes the generated kernel")

print("FAILED" if failures else "OK", len(failures))
sys.exit(1 if failures else 0)
