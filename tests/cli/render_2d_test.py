#!/usr/bin/env python3
"""csgc render --2d (docs/rendering.md, "2D masks"): the mask PNG's size,
pixel mapping (row 0 at the top, white where f < 0) and its independence of
--threads and --specialize; .csg and 3D .vm files cut at z = 0; usage errors
(exit 2) for the options of ray casting and a non-PNG output; located errors
(exit 1) for bad files. Usage: render_2d_test.py CSGC REPO_ROOT"""
import os
import struct
import subprocess
import sys
import tempfile
import zlib

CSGC, ROOT = os.path.abspath(sys.argv[1]), sys.argv[2]
DATA = os.path.join(ROOT, "tests", "data", "vm")
failures = []


def expect(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else ": " + detail))
    if not ok:
        failures.append(name)


def csgc(name, args, rc=0, err_has=None):
    p = subprocess.run([CSGC] + args, capture_output=True, text=True, timeout=120)
    problems = []
    if p.returncode != rc:
        problems.append(f"exit {p.returncode}, want {rc}: {p.stderr[:300]!r}")
    if err_has is not None and err_has not in p.stderr:
        problems.append(f"stderr lacks {err_has!r}: {p.stderr[:300]!r}")
    if "internal error" in p.stderr:
        problems.append("internal error")
    expect(name, not problems, "; ".join(problems))
    return p


def read_gray_png(path):
    """(width, height, rows of bytes) of an 8-bit grayscale PNG."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat = 8, b""
    w = h = None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, color = struct.unpack(">IIBB", body[:10])
            assert (depth, color) == (8, 0), (depth, color)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, rows, prev = zlib.decompress(idat), [], bytearray(w)
    for j in range(h):
        f, line = raw[j * (w + 1)], bytearray(raw[j * (w + 1) + 1:(j + 1) * (w + 1)])
        for i in range(w):
            a = line[i - 1] if i else 0
            b, c = prev[i], prev[i - 1] if i else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, rows


with tempfile.TemporaryDirectory() as tmp:
    quarter, hi = os.path.join(DATA, "quarter.vm"), os.path.join(DATA, "hi.vm")
    out = os.path.join(tmp, "q.png")
    p = csgc("quarter --2d --stats", ["render", "--2d", quarter, "-o", out, "--size", "48x32", "--stats"],
             err_has="2d (")
    if p.returncode == 0:
        w, h, rows = read_gray_png(out)
        expect("quarter size", (w, h) == (48, 32), f"{w}x{h}")
        # quarter.vm: the quarter of the disc r^2 < 0.5 where x, y < 0.
        expect("quarter: just below left of the centre inside", rows[h // 2][w // 2 - 1] == 255
               and rows[h // 2 + 4][w // 2 - 8] == 255)
        expect("quarter: right, above and the far corner outside", rows[h // 2][w // 2] == 0
               and rows[h // 2 - 1][w // 2 - 1] == 0 and rows[h - 1][0] == 0 and rows[0][w - 1] == 0)
        expect("quarter only 0 and 255", set(b"".join(rows)) <= {0, 255})
    images = {}
    for name, extra in [("2 threads", ["--threads", "2"]), ("1 thread", ["--threads", "1"]),
                        ("no specialization", ["--specialize", "off"]), ("interpreter", ["--eval", "interp"])]:
        path = os.path.join(tmp, f"hi{len(images)}.png")
        if csgc(f"hi --2d {name}", ["render", "--2d", hi, "-o", path, "--size", "64x64"] + extra).returncode == 0:
            images[name] = read_gray_png(path)[2]
    expect("hi: one mask for every switch", len(images) == 4 and all(v == images["1 thread"] for v in images.values()))
    expect("hi: white in its upper-right quadrant only", len(images) == 4
           and any(255 in r[32:] for r in images["1 thread"][:32])
           and all(255 not in r for r in images["1 thread"][32:]))
    # Every scene is a field over space: a 3D model or a .csg scene is cut at z = 0.
    for f in [os.path.join(DATA, "tanglecube.vm"), os.path.join(ROOT, "examples", "paper", "primitives", "heart.csg")]:
        csgc("--2d " + os.path.basename(f), ["render", "--2d", f, "-o", os.path.join(tmp, "c.png"), "--size", "32x32"])
    # The options of ray casting do not apply to a mask.
    for flag in [["--camera", "ortho=2"], ["--shadows"], ["--reflections", "1"], ["--backend", "cpu"],
                 ["--gradient-shading"], ["--eps", "2^-8"]]:
        csgc("--2d with " + flag[0], ["render", "--2d", quarter, "-o", os.path.join(tmp, "u.png")] + flag, rc=2,
             err_has="--2d")
    csgc("--2d to .exr", ["render", "--2d", quarter, "-o", os.path.join(tmp, "u.exr")], rc=2, err_has=".png")
    expect("no file after usage errors", not os.path.exists(os.path.join(tmp, "u.png")))
    bad = os.path.join(tmp, "bad.vm")
    with open(bad, "w") as f:
        f.write("_x var-x\n_y frobnicate _x\n")
    csgc("--2d on a malformed .vm", ["render", "--2d", bad, "-o", os.path.join(tmp, "b.png")], rc=1, err_has="bad.vm:2:")
    csgc("--2d on a missing file", ["render", "--2d", os.path.join(tmp, "none.vm"), "-o", os.path.join(tmp, "b.png")],
         rc=1)
    csgc("--2d into a missing folder", ["render", "--2d", quarter, "-o", os.path.join(tmp, "no", "b.png")], rc=1)

print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
