#!/usr/bin/env python3
"""csgc compile --depfile: the Make-style depfile of what a compilation read.
usage: depfile_test.py CSGC SOURCE_DIR"""
import os
import subprocess
import sys
import tempfile

CSGC = sys.argv[1]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


with tempfile.TemporaryDirectory(prefix="csg depfile #1 ") as tmp:  # a space and a '#' to escape
    os.makedirs(os.path.join(tmp, "lib"))
    main = os.path.join(tmp, "main.csg")
    lib = os.path.join(tmp, "lib", "ball.csg")
    open(lib, "w").write("import primitives;\nfn ball(r: num) -> shape = sphere(r: r);\n")
    open(main, "w").write('import "lib/ball.csg";\nscene main = ball(1);\n')
    dep = os.path.join(tmp, "k.d")

    def esc(p):
        return p.replace("$", "$$").replace(" ", "\\ ").replace("#", "\\#")

    for emit, target in [("cpp", os.path.join(tmp, "k.cpp")), ("ir", os.path.join(tmp, "k.ir"))]:
        out = os.path.join(tmp, "k") if emit == "cpp" else target
        r = subprocess.run([CSGC, "compile", main, "--emit", emit, "-o", out, "--depfile", dep],
                           capture_output=True, text=True)
        check(r.returncode == 0, f"--emit {emit} --depfile: {r.stderr}")
        text = open(dep).read() if os.path.exists(dep) else ""
        check(text.startswith(esc(target) + ":"), f"the target is the output ({emit}): {text[:200]!r}")
        check(esc(main) in text and esc(lib) in text, f"main and imported files listed ({emit}): {text!r}")
        check("stdlib" not in text and "primitives" not in text, f"the embedded stdlib is not listed: {text!r}")
        os.remove(dep)

    r = subprocess.run([CSGC, "compile", main, "--depfile", dep], capture_output=True, text=True)
    check(r.returncode == 2 and "-o" in r.stderr, f"--depfile without -o is a usage error: {r.returncode}")
    check(not os.path.exists(dep), "no depfile after a usage error")
    bad = os.path.join(tmp, "bad.csg")
    open(bad, "w").write("scene main = nope;\n")
    r = subprocess.run([CSGC, "compile", bad, "-o", os.path.join(tmp, "b.ir"), "--depfile", dep],
                       capture_output=True, text=True)
    check(r.returncode == 1 and not os.path.exists(dep), "an input error writes no depfile")
    r = subprocess.run([CSGC, "compile", main, "-o", os.path.join(tmp, "c.ir"), "--depfile",
                        os.path.join(tmp, "no", "such", "dir", "k.d")], capture_output=True, text=True)
    check(r.returncode == 1 and "k.d" in r.stderr, f"an unwritable depfile is exit 1 naming it: {r.stderr}")

print("FAILED" if failures else "OK", len(failures))
sys.exit(1 if failures else 0)
