#!/usr/bin/env python3
"""csgc compile --emit cpp as scripts use it: -o OUT (with or without an
extension) writes OUT.hpp and OUT.cpp, --prefix names the symbol, and bad
input and unwritable outputs exit 1 (an unknown --scene exits 2) with a clear message
and leave no file behind; usage mistakes exit 2.
Usage: compile_cpp_test.py CSGC REPO_ROOT"""
import os
import subprocess
import sys
import tempfile

CSGC, ROOT = sys.argv[1], sys.argv[2]
SPHERE = os.path.join(ROOT, "examples/paper/primitives/sphere.csg")
failures = []


def run(args):
    p = subprocess.run([CSGC] + args, capture_output=True, text=True, timeout=20)
    return p.returncode, p.stdout, p.stderr


def expect(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else ": " + detail))
    if not ok:
        failures.append(name)


with tempfile.TemporaryDirectory() as tmp:
    base = os.path.join(tmp, "k")
    rc, out, err = run(["compile", SPHERE, "--emit", "cpp", "-o", base])
    expect("writes OUT.hpp and OUT.cpp", rc == 0 and out == "" and os.path.exists(base + ".hpp")
           and os.path.exists(base + ".cpp"), f"exit {rc} {err!r}")
    src = open(base + ".cpp").read() if os.path.exists(base + ".cpp") else ""
    hdr = open(base + ".hpp").read() if os.path.exists(base + ".hpp") else ""
    expect("the source includes its header by basename", '#include "k.hpp"' in src)
    expect("the default symbol is the scene name", "const csg_kernel* csg_kernel_main(void);" in hdr, hdr[:300])
    expect("no temporary left", sorted(os.listdir(tmp)) == ["k.cpp", "k.hpp"], str(os.listdir(tmp)))

    for ext in [".cpp", ".hpp"]:
        d = os.path.join(tmp, "ext" + ext[1:])
        os.mkdir(d)
        rc, _, err = run(["compile", SPHERE, "--emit", "cpp", "-o", os.path.join(d, "s" + ext), "--prefix", "sph"])
        expect(f"-o OUT{ext} is the same pair", rc == 0 and sorted(os.listdir(d)) == ["s.cpp", "s.hpp"],
               f"exit {rc} {err!r} {os.listdir(d)}")
        text = open(os.path.join(d, "s.cpp")).read() if os.path.exists(os.path.join(d, "s.cpp")) else ""
        expect(f"--prefix names the symbol ({ext})", "csg_kernel_sph(void)" in text and "csg_kernel_main" not in text)

    rc, _, err = run(["compile", SPHERE, "--emit", "cpp"])
    expect("cpp without -o is a usage error", rc == 2 and "-o OUT" in err, f"exit {rc} {err!r}")
    rc, _, err = run(["compile", SPHERE, "--emit", "cpp", "-o", base, "--prefix", "a-b"])
    expect("a bad prefix is a usage error", rc == 2, f"exit {rc} {err!r}")
    rc, _, err = run(["compile", SPHERE, "--emit", "ir", "--prefix", "p"])
    expect("--prefix without cpp is a usage error", rc == 2, f"exit {rc} {err!r}")

    bad = os.path.join(tmp, "bad.csg")
    with open(bad, "w") as f:
        f.write("scene main = sphre(1);\n")
    rc_check, _, err_check = run(["check", bad])
    rc, _, err = run(["compile", bad, "--emit", "cpp", "-o", os.path.join(tmp, "bad")])
    expect("bad input: the diagnostics of check, exit 1", rc == 1 and rc_check == 1 and err == err_check
           and "bad.csg:1:14: error" in err, f"exit {rc} {err!r} vs {err_check!r}")
    expect("bad input writes nothing", not os.path.exists(os.path.join(tmp, "bad.cpp")))

    two = os.path.join(tmp, "two.csg")
    with open(two, "w") as f:
        f.write("scene a = x;\nscene b = y;\n")
    rc, _, err = run(["compile", two, "--emit", "cpp", "-o", os.path.join(tmp, "two"), "--scene", "c"])
    expect("unknown scene is a usage error listing the scenes", rc == 2 and "a, b" in err and "'c'" in err and not os.path.exists(os.path.join(tmp, "two.cpp")),
           f"exit {rc} {err!r}")
    rc, _, err = run(["compile", two, "--emit", "cpp", "-o", os.path.join(tmp, "two"), "--scene", "b"])
    expect("--scene picks the scene", rc == 0 and "csg_kernel_b(void)" in open(os.path.join(tmp, "two.hpp")).read())

    rc, _, err = run(["compile", SPHERE, "--emit", "cpp", "-o", os.path.join(tmp, "no/such/dir/k")])
    expect("unwritable output exits 1", rc == 1 and "cannot write" in err, f"exit {rc} {err!r}")
    ro = os.path.join(tmp, "ro")
    os.mkdir(ro)
    os.chmod(ro, 0o500)
    rc, _, err = run(["compile", SPHERE, "--emit", "cpp", "-o", os.path.join(ro, "k")])
    writable = os.access(ro, os.W_OK)  # root ignores the mode
    expect("read-only directory exits 1, nothing left", writable or (rc == 1 and "cannot write" in err
                                                                     and os.listdir(ro) == []),
           f"exit {rc} {err!r} {os.listdir(ro)}")
    os.chmod(ro, 0o700)

if failures:
    print(f"{len(failures)} failed: {', '.join(failures)}")
    sys.exit(1)
print("all passed")
