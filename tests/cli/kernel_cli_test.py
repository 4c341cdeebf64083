#!/usr/bin/env python3
"""csgc build and csgc eval --backend kernel: the output kinds, the cache (a
second build of an unchanged scene runs no compiler: a wrapper compiler
counts its runs), the errors (no compiler: exit 1; a failing compiler: exit
3 naming a log), paths with spaces and quotes, and the kernel against the
interpreter on points (equal in double) and boxes (each backend's enclosure
holds the interpreter's values at points sampled in the box).
Every build uses a private XDG_CACHE_HOME.
Usage: kernel_cli_test.py CSGC REPO_ROOT"""
import os
import random
import shutil
import stat
import subprocess
import sys
import tempfile

CSGC, ROOT = sys.argv[1], sys.argv[2]
PAPER = os.path.join(ROOT, "examples/paper")
SPHERE = os.path.join(PAPER, "primitives/sphere.csg")
SCENES = [SPHERE, os.path.join(PAPER, "fig2_cube_sphere_difference.csg"), os.path.join(PAPER, "fig4_dynamic_union.csg"),
          os.path.join(PAPER, "fig7_trig_sphere.csg")]
REAL_CXX = shutil.which(os.environ.get("CXX") or "c++") or shutil.which("c++")
failures = []
count = 0


def run(args, env=None, stdin=None, timeout=120):
    p = subprocess.run([CSGC] + args, input=stdin, capture_output=True, text=True, timeout=timeout, env=env)
    return p.returncode, p.stdout, p.stderr


def report(name, problems):
    global count
    count += 1
    print(("FAIL " if problems else "ok   ") + name + ("" if not problems else ": " + "; ".join(problems)))
    if problems:
        failures.append(name)


def check(name, args, rc, env, err_has=None, out=None):
    got_rc, got_out, got_err = run(args, env)
    problems = [] if got_rc == rc else [f"exit {got_rc}, want {rc}: {got_err[:400]!r}"]
    if err_has is not None and err_has not in got_err:
        problems.append(f"stderr lacks {err_has!r}: {got_err[:400]!r}")
    if out is not None and got_out != out:
        problems.append(f"stdout {got_out[:200]!r}, want {out[:200]!r}")
    if rc != 3 and "internal error" in got_err:
        problems.append("internal error: " + got_err[:300])
    report(name, problems)
    return got_out, got_err


def script(path, body):
    with open(path, "w") as f:
        f.write("#!/bin/sh\n" + body)
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)


def magic(path, n):
    with open(path, "rb") as f:
        return f.read(n)


def build_tests(tmp):
    env = dict(os.environ, XDG_CACHE_HOME=os.path.join(tmp, "cache"))
    check("build usage: bad suffix", ["build", SPHERE, "-o", os.path.join(tmp, "k.dylib")], 2, env, ".so, .o or .a")
    check("build usage: no -o", ["build", SPHERE], 2, env)
    check("build usage: bad prefix", ["build", SPHERE, "--prefix", "a-b", "-o", os.path.join(tmp, "k.so")], 2, env,
          "--prefix")
    bad = os.path.join(tmp, "bad.csg")
    with open(bad, "w") as f:
        f.write("scene main = sphre(1);\n")
    check("build error in the file", ["build", bad, "-o", os.path.join(tmp, "k.so")], 1, env, "[unknown-name]")
    check("build unknown scene", ["build", SPHERE, "--scene", "nope", "-o", os.path.join(tmp, "k.so")], 2, env,
          "no such scene (scenes: main)")
    check("build no compiler", ["build", SPHERE, "-o", os.path.join(tmp, "k.so")], 1,
          dict(env, CXX=os.path.join(tmp, "no such", "c++")), "no C++ compiler found: CXX='")
    check("build no c++ on PATH", ["build", SPHERE, "-o", os.path.join(tmp, "k.so")], 1,
          dict(env, CXX="", PATH=os.path.join(tmp, "empty")), "no 'c++' on PATH")

    # A wrapper compiler, at a path with a space and quotes, counting its compile runs.
    odd = os.path.join(tmp, "dir with 'single' \"double\"")
    os.makedirs(odd)
    counter = os.path.join(odd, "runs")
    wrapper = os.path.join(odd, "my c++")
    script(wrapper, 'case "$1" in --version) ;; *) echo run >> "$KCLI_COUNTER" ;; esac\nexec "$KCLI_REAL_CXX" "$@"\n')
    env_odd = dict(env, CXX=wrapper, XDG_CACHE_HOME=os.path.join(odd, "cache dir"), KCLI_COUNTER=counter,
                   KCLI_REAL_CXX=REAL_CXX)
    runs = lambda: len(open(counter).read().splitlines()) if os.path.exists(counter) else 0
    so = os.path.join(odd, "out 'k'.so")
    check("build .so through a wrapper at an odd path", ["build", SPHERE, "-o", so], 0, env_odd)
    report("the .so is an ELF file", [] if os.path.exists(so) and magic(so, 4) == b"\x7fELF" else ["no ELF at " + so])
    report("the compiler ran once", [] if runs() == 1 else [f"{runs()} runs"])
    os.remove(so)
    check("build the same scene again", ["build", SPHERE, "-o", so], 0, env_odd)
    report("the second build ran no compiler (cache)", [] if runs() == 1 else [f"{runs()} runs"])
    report("the second build wrote OUT", [] if os.path.exists(so) else ["no " + so])
    check("build another prefix", ["build", SPHERE, "--prefix", "ball", "-o", so], 0, env_odd)
    report("another prefix is another source: compiled", [] if runs() == 2 else [f"{runs()} runs"])
    obj = os.path.join(odd, "k.o")
    check("build .o", ["build", SPHERE, "-o", obj], 0, env_odd)
    report("the .o is an ELF file", [] if magic(obj, 4) == b"\x7fELF" else ["not ELF"])
    arc = os.path.join(odd, "k.a")
    check("build .a", ["build", SPHERE, "-o", arc], 0, env_odd)
    report("the .a is an archive", [] if magic(arc, 8) == b"!<arch>\n" else ["not an archive"])
    check("build unwritable OUT", ["build", SPHERE, "-o", os.path.join(tmp, "no/dir/k.so")], 1, env_odd,
          "cannot write")
    nm = shutil.which("nm")
    if nm:
        syms = subprocess.run([nm, "-D", so], capture_output=True, text=True).stdout
        report("the .so exports csg_kernel_ball and csg_kernel_entry",
               [] if "csg_kernel_ball" in syms and "csg_kernel_entry" in syms else [syms[-300:]])

    # A compiler that fails: exit 3, and the message names a log holding its output.
    failing = os.path.join(odd, "failing c++")
    script(failing, 'case "$1" in --version) echo fake 1.0; exit 0 ;; esac\necho "boom: the generated kernel" >&2\n'
                    'exit 1\n')
    _, err = check("build with a failing compiler", ["build", SPHERE, "-o", so], 3, dict(env_odd, CXX=failing),
                   "its output is in ")
    log = err.split("its output is in ", 1)[-1].strip()
    text = open(log).read() if os.path.isfile(log) else ""
    report("the log holds the compiler's output", [] if "boom: the generated kernel" in text else [f"log {log!r}"])


def numbers(line):
    return [float(v) for v in line.split()]


def compare_tests(tmp):
    env = dict(os.environ, XDG_CACHE_HOME=os.path.join(tmp, "cache2"))
    rng = random.Random(11)
    for scene in SCENES:
        name = os.path.relpath(scene, PAPER)
        lo, hi = -2.0, 2.0  # every scene here lives in [-2, 2]^3
        pts = [[rng.uniform(lo, hi) for _ in range(3)] for _ in range(300)] + [[0, 0, 0], [1, 0, 0], [0.5, 0.25, -1]]
        text = "".join(" ".join(repr(v) for v in p) + "\n" for p in pts)
        res = {}
        for backend in ("interp", "kernel"):
            p = subprocess.run([CSGC, "eval", scene, "--points", "-", "--material", "--backend", backend, "--t", "0.5"],
                               input=text, capture_output=True, text=True, timeout=300, env=env)
            res[backend] = p
        a, b = res["interp"], res["kernel"]
        problems = [] if a.returncode == 0 and b.returncode == 0 else [f"exit {a.returncode}/{b.returncode}: "
                                                                       f"{(a.stderr + b.stderr)[:400]!r}"]
        if not problems and a.stdout != b.stdout:
            diff = [(i, x, y) for i, (x, y) in enumerate(zip(a.stdout.splitlines(), b.stdout.splitlines())) if x != y]
            problems.append(f"{len(diff)} points differ, first {diff[:2]}")
        report(f"{name}: kernel points and materials equal the interpreter's in double", problems)

        boxes, samples = [], []
        for _ in range(40):
            c = [rng.uniform(lo, hi) for _ in range(3)]
            w = rng.choice([1e-3, 0.05, 0.3, 1.0])
            box = [c[0] - w, c[0] + w, c[1] - w / 2, c[1] + w, c[2] - w, c[2] + w / 3]
            boxes.append(box)
            samples.append([[box[2 * k] + (box[2 * k + 1] - box[2 * k]) * rng.random() for k in range(3)]
                            for _ in range(12)] + [[box[0], box[2], box[4]], [box[1], box[3], box[5]]])
        flat = [s for group in samples for s in group]
        values = subprocess.run([CSGC, "eval", scene, "--points", "-", "--t", "0.5"],
                                input="".join(" ".join(repr(v) for v in p) + "\n" for p in flat),
                                capture_output=True, text=True, timeout=60, env=env).stdout.split()
        box_text = "".join(" ".join(repr(v) for v in b) + "\n" for b in boxes)
        for backend in ("interp", "kernel"):
            for precision in ("double", "float"):
                p = subprocess.run([CSGC, "eval", scene, "--boxes", "-", "--backend", backend, "--t", "0.5",
                                    "--precision", precision], input=box_text, capture_output=True, text=True,
                                   timeout=300, env=env)
                lines = p.stdout.splitlines()
                problems = [] if p.returncode == 0 and len(lines) == len(boxes) else [f"exit {p.returncode}, "
                                                                                     f"{p.stderr[:300]!r}"]
                for i, line in enumerate(lines if not problems else []):
                    group = [float(v) for v in values[i * 14:(i + 1) * 14]]
                    if line == "empty":
                        bad = [v for v in group if v == v]
                    else:
                        blo, bhi = numbers(line)
                        bad = [v for v in group if v == v and not (blo <= v <= bhi)]
                    if bad:
                        problems.append(f"box {boxes[i]} -> {line} misses {bad[:2]}")
                report(f"{name}: {backend} {precision} boxes hold the sampled values", problems[:3])
        grads = {}
        for backend in ("interp", "kernel"):
            grads[backend] = subprocess.run([CSGC, "eval", scene, "--points", "-", "--gradient", "--backend", backend,
                                             "--t", "0.5"], input=text, capture_output=True, text=True, timeout=300,
                                            env=env).stdout.splitlines()
        problems = [] if len(grads["interp"]) == len(pts) == len(grads["kernel"]) else ["missing gradient lines"]
        for x, y in zip(grads["interp"], grads["kernel"]):
            for u, v in zip(numbers(x), numbers(y)):
                if not (u == v or (u != u and v != v) or abs(u - v) <= 1e-12 * max(1.0, abs(u))):
                    problems.append(f"{x} vs {y}")
        report(f"{name}: kernel gradients match the interpreter's", problems[:3])


with tempfile.TemporaryDirectory() as tmp:
    check("eval bad --backend", ["eval", SPHERE, "--point", "0", "0", "0", "--backend", "gpu"], 2,
          dict(os.environ, XDG_CACHE_HOME=tmp))
    check("eval --backend interp is the default", ["eval", SPHERE, "--point", "0.5", "0", "0", "--backend", "interp"],
          0, dict(os.environ, XDG_CACHE_HOME=tmp), out="-0.75\n")
    check("eval --backend kernel", ["eval", SPHERE, "--point", "0.5", "0", "0", "--backend", "kernel"], 0,
          dict(os.environ, XDG_CACHE_HOME=tmp), out="-0.75\n")
    check("eval --backend kernel --expr", ["eval", "--expr", "x / 3", "--point", "1", "0", "0", "--backend", "kernel"],
          0, dict(os.environ, XDG_CACHE_HOME=tmp), out="0.33333333333333331\n")
    check("eval --backend kernel without a compiler", ["eval", SPHERE, "--point", "0", "0", "0", "--backend",
                                                       "kernel"], 1,
          dict(os.environ, XDG_CACHE_HOME=os.path.join(tmp, "c3"), CXX=os.path.join(tmp, "none")), "no C++ compiler")
    build_tests(tmp)
    compare_tests(tmp)

print(f"{count - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
