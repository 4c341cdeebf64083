#!/usr/bin/env python3
"""bench/scale: render time against the object count N (docs/performance.md,
"Scenes of many objects").

Unions of N spheres and tori at random, non-overlapping places (one object
per cell of a cubic grid, jittered inside it; tori randomly turned), written
twice: as one field union (translate/rotate of transforms.csg) and as placed
instances (place(...), docs/language.md). Each is rendered with
`csgc render --stats` on each backend. The render's CPU time (the
process's user CPU, /usr/bin/time, less that of the same render at 1x1
pixel: parsing, lowering, the optimizer, bounds), the wall seconds --stats reports and the compile CPU go
to a CSV; gnuplot draws the render CPU (glsl: its wall time, the GPU's)
against N (log-log) into a PNG.

A backend/form stops growing N once one render takes longer than --limit
seconds (the field union grows with N: that is where it stops).

Usage: scale.py CSGC OUT_DIR [--sizes 1,10,100,1000,10000] [--size 256x256]
       [--backends embree,reference,cpu,glsl] [--forms instances,field]
       [--layout cube|layer] [--threads T] [--limit S]
"""
import argparse
import math
import os
import random
import re
import signal
import subprocess
import sys


TIMEOUT_S = 300  # one render's wall-time ceiling (glsl compiling a huge union)


def objects(n, layout, seed=1):
    """n objects: (kind, centre, angles), one per grid cell of side 1: of a
    cube (layout 'cube': rays pass more objects as N grows) or of one layer
    in z (layout 'layer': the same part of the frame covered at every N)."""
    rng = random.Random(seed)
    dims = 3 if layout == "cube" else 2
    side = max(1, math.ceil(n ** (1 / dims) - 1e-9))
    depth = side if layout == "cube" else 1
    cells = [(i, j, k) for i in range(side) for j in range(side) for k in range(depth)]
    rng.shuffle(cells)
    out = []
    for (i, j, k) in cells[:n]:
        c = [v - (d - 1) / 2 + rng.uniform(-0.08, 0.08) for v, d in zip((i, j, k), (side, side, depth))]
        kind = "sphere" if rng.random() < 0.5 else "torus"
        angles = [round(rng.uniform(0, 3.14159), 4) for _ in range(3)]
        out.append((kind, [round(v, 4) for v in c], angles))
    return out, (side, side, depth)


def vec(v):
    return "vec3(" + ", ".join(repr(x) for x in v) + ")"


def scene_text(objs, side, form):
    """form: 'field' (transforms in the field) or 'instances' (place)."""
    spheres = [o for o in objs if o[0] == "sphere"]
    tori = [o for o in objs if o[0] == "torus"]
    lines = ["import primitives;", "import transforms;",
             "let red = material(color: vec3(0.9, 0.3, 0.2));",
             "let blue = material(color: vec3(0.2, 0.4, 0.9));"]
    terms = []
    if spheres:
        lines.append("let sc = [" + ", ".join(vec(o[1]) for o in spheres) + "];")
        if form == "field":
            terms.append("union(paint(translate(sphere(r: 0.3), c), red) for c in sc)")
        else:
            terms.append("union(place(sphere(r: 0.3), at: c, material: red) for c in sc)")
    if tori:
        lines.append("let tc = [" + ", ".join(vec(o[1]) for o in tori) + "];")
        lines.append("let ta = [" + ", ".join(vec(o[2]) for o in tori) + "];")
        torus = "torus_z(R: 0.28, r: 0.1)"
        if form == "field":
            terms.append(f"union(paint(translate(rotate_z(rotate_y(rotate_x({torus}, ta[k].x), ta[k].y), ta[k].z), "
                         f"tc[k]), blue) for k in 0..{len(tori)})")
        else:
            terms.append(f"union(place({torus}, at: tc[k], rotate: ta[k], material: blue) for k in 0..{len(tori)})")
    h = [d / 2 + 0.5 for d in side]
    lines.append(f"scene main bounds(vec3({-h[0]}, {-h[1]}, {-h[2]}), vec3({h[0]}, {h[1]}, {h[2]})) = "
                 + " | ".join(terms) + ";")
    return "\n".join(lines) + "\n"


def compile_cpu_of(csgc, path, backend):
    """User CPU seconds of the same render at 1x1 pixel: parsing, lowering, the optimizer (which a backend that
    walks instances skips on their flattened union), bounds and scene set-up, the compile part of a render."""
    cmd = [csgc, "render", path, "-o", path + ".1x1.png", "--size", "1x1", "--backend", backend, "--threads", "1"]
    if backend == "glsl":  # its figure is the render's wall time; a 1x1 render would compile the whole shader
        cmd = [csgc, "compile", path, "--emit", "ir", "-o", os.devnull]
    p = subprocess.run(["/usr/bin/time", "-f", "usercpu %U"] + cmd, capture_output=True, text=True)
    return float(re.search(r"usercpu ([0-9.]+)", p.stderr).group(1))


def render(csgc, path, backend, size, threads):
    cmd = ["/usr/bin/time", "-f", "usercpu %U", csgc, "render", path, "-o", path + "." + backend + ".png",
           "--size", size, "--backend", backend, "--stats", "--max-steps", "20000"]
    if threads and backend in ("reference", "cpu", "embree"):
        cmd += ["--threads", str(threads)]
    # Its own process group, so that a timeout ends csgc too, not only time(1).
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        stdout, stderr = p.communicate(timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return None, None, [f"over {TIMEOUT_S} s of wall time"]
    text = stderr + stdout
    if p.returncode != 0:
        return None, None, text.strip().splitlines()[-3:]
    cpu = float(re.search(r"usercpu ([0-9.]+)", text).group(1))
    evals = re.search(r"([0-9]+) interval evaluations", text)
    render.evals = int(evals.group(1)) if evals else -1
    m = re.search(r": ([0-9.]+) s, ", text) if backend != "glsl" else re.search(r"render ([0-9.]+) ms", text)
    seconds = float(m.group(1)) if backend != "glsl" else float(m.group(1)) / 1000
    return seconds, cpu, None


def plot(csv, png):
    gp = png + ".gp"
    series = []
    with open(csv) as f:
        next(f)
        for line in f:
            key = ",".join(line.split(",")[:2])
            if key not in series:
                series.append(key)
    with open(gp, "w") as g:
        g.write("set terminal pngcairo size 900,600\n")
        g.write(f"set output '{png}'\nset datafile separator ','\n")
        g.write("set title 'bench/scale: render time against the object count' noenhanced\n")
        g.write("set xlabel 'objects N'\nset ylabel 'render CPU seconds (glsl: render wall seconds)'\n")
        g.write("set logscale xy\nset grid\nset key top left\nset format x '10^{%L}'\n")
        plots = []
        for s in series:
            b, form = s.split(",")
            plots.append(f"'{csv}' using (strcol(1) eq '{b}' && strcol(2) eq '{form}' ? $3 : 1/0):4 "
                         f"with linespoints title '{b} {form}'")
        g.write("plot " + ", ".join(plots) + "\n")
    subprocess.run(["gnuplot", gp], check=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csgc")
    ap.add_argument("out")
    ap.add_argument("--sizes", default="1,10,100,1000,10000")
    ap.add_argument("--size", default="256x256")
    ap.add_argument("--backends", default="embree,reference,cpu,glsl")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--limit", type=float, default=120.0)
    ap.add_argument("--layout", choices=["cube", "layer"], default="cube")
    ap.add_argument("--forms", default="instances,field")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    sizes = [int(s) for s in a.sizes.split(",")]
    csv = os.path.join(a.out, "scale.csv")
    with open(csv, "w") as out:
        out.write("backend,form,N,render_cpu_s,render_s,user_cpu_s,compile_cpu_s,interval_evals\n")
        for backend in a.backends.split(","):
            # embree, reference and cpu walk instances; glsl casts the flattened union, the field form.
            forms = [f for f in a.forms.split(",") if backend != "glsl" or f == "field"]
            for form in forms:
                for n in sizes:
                    objs, side = objects(n, a.layout)
                    path = os.path.join(a.out, f"{form}_{n}.csg")
                    with open(path, "w") as f:
                        f.write(scene_text(objs, side, form))
                    seconds, cpu, err = render(a.csgc, path, backend, a.size, a.threads)
                    if seconds is None:
                        print(f"{backend} {form} N={n}: failed: {err}", file=sys.stderr)
                        break
                    compile_cpu = compile_cpu_of(a.csgc, path, backend)
                    # CPU backends: the render's CPU (the process's, less compiling); glsl: its render wall time.
                    render_cpu = seconds if backend == "glsl" else max(cpu - compile_cpu, 0.0)
                    print(f"{backend} {form} N={n}: render {render_cpu:.3f} s (wall {seconds:.3f} s), "
                          f"user CPU {cpu:.2f} s, compile {compile_cpu:.2f} s, {render.evals} interval evaluations",
                          flush=True)
                    out.write(f"{backend},{form},{n},{render_cpu},{seconds},{cpu},{compile_cpu},{render.evals}\n")
                    out.flush()
                    if render_cpu > a.limit:
                        print(f"{backend} {form}: stopping after N={n} (render over {a.limit} s)", file=sys.stderr)
                        break
    plot(csv, os.path.join(a.out, "scale.png"))


if __name__ == "__main__":
    main()
