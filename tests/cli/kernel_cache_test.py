#!/usr/bin/env python3
"""csgc build --header and the kernel cache's size bound (docs/kernel-abi.md,
"Pruning"), with a stand-in compiler that writes a 100 KiB file: no real
compile. The least recently used entries go when the total passes
$CSGC_CACHE_MAX_KB; a cache hit counts as a use; the entry just used stays.
Usage: kernel_cache_test.py CSGC REPO_ROOT"""
import os
import stat
import subprocess
import sys
import tempfile

CSGC, ROOT = sys.argv[1], sys.argv[2]
SPHERE = os.path.join(ROOT, "examples/paper/primitives/sphere.csg")
failures = []
count = 0


def report(name, problems):
    global count
    count += 1
    print(("FAIL " if problems else "ok   ") + name + ("" if not problems else ": " + "; ".join(problems)))
    if problems:
        failures.append(name)


def build(env, *args):
    p = subprocess.run([CSGC, "build", SPHERE] + list(args), capture_output=True, text=True, timeout=120, env=env)
    return p.returncode, p.stderr


def entries(cache):
    """The prefixes whose kernels are in the cache, and the compile count."""
    kernels = os.path.join(cache, "csgc", "kernels")
    found = set()
    for name in os.listdir(kernels) if os.path.isdir(kernels) else []:
        with open(os.path.join(kernels, name, "kernel.cpp")) as f:
            text = f.read()
        found.update(p for p in ("p1", "p2", "p3", "p4", "main") if f"csg_kernel_{p}(void)" in text)
    return found


with tempfile.TemporaryDirectory() as tmp:
    counter = os.path.join(tmp, "runs")
    fake = os.path.join(tmp, "fake c++")
    with open(fake, "w") as f:
        f.write('#!/bin/sh\ncase "$1" in --version) echo fake 1.0; exit 0 ;; esac\necho run >> "$KC_COUNTER"\n'
                'while [ $# -gt 0 ]; do if [ "$1" = -o ]; then head -c 102400 /dev/zero > "$2"; fi; shift; done\n')
    os.chmod(fake, os.stat(fake).st_mode | stat.S_IXUSR)
    runs = lambda: len(open(counter).read().splitlines()) if os.path.exists(counter) else 0
    cache = os.path.join(tmp, "cache")
    env = dict(os.environ, CXX=fake, XDG_CACHE_HOME=cache, KC_COUNTER=counter)

    # --header
    hdr = os.path.join(tmp, "ball.h")
    rc, err = build(env, "--prefix", "ball", "-o", os.path.join(tmp, "ball.o"), "--header", hdr)
    text = open(hdr).read() if os.path.exists(hdr) else ""
    report("--header writes the header", [] if rc == 0 and "const csg_kernel* csg_kernel_ball(void);" in text
           and '#include "csg/kernel.h"' in text else [f"exit {rc} {err[:300]!r}, header {text[:200]!r}"])
    rc, err = build(env, "--prefix", "ball", "-o", os.path.join(tmp, "ball.o"), "--header",
                    os.path.join(tmp, "no", "dir", "ball.h"))
    report("an unwritable --header is exit 1", [] if rc == 1 and "cannot write" in err else [f"exit {rc} {err[:300]!r}"])

    # The bound: three 100 KiB kernels do not fit in 250 KiB.
    env_small = dict(env, XDG_CACHE_HOME=os.path.join(tmp, "small"), CSGC_CACHE_MAX_KB="250")
    small = env_small["XDG_CACHE_HOME"]
    for p in ("p1", "p2"):
        build(env_small, "--prefix", p, "-o", os.path.join(tmp, p + ".o"))
    report("two kernels fit", [] if entries(small) == {"p1", "p2"} else [str(entries(small))])
    rc, err = build(env_small, "--prefix", "p3", "-o", os.path.join(tmp, "p3.o"))
    report("a third evicts the least recently used", [] if rc == 0 and entries(small) == {"p2", "p3"}
           else [f"exit {rc} {err[:200]!r}", str(entries(small))])
    before = runs()
    build(env_small, "--prefix", "p2", "-o", os.path.join(tmp, "p2.o"))  # a hit: p2 is now the most recent
    report("a hit runs no compiler", [] if runs() == before else [f"{runs() - before} runs"])
    build(env_small, "--prefix", "p4", "-o", os.path.join(tmp, "p4.o"))
    report("a hit counts as a use (p3 goes, not p2)", [] if entries(small) == {"p2", "p4"} else [str(entries(small))])

    env_zero = dict(env_small, CSGC_CACHE_MAX_KB="0")
    rc, _ = build(env_zero, "--prefix", "p1", "-o", os.path.join(tmp, "p1.o"))
    report("bound 0 keeps only the entry just used", [] if rc == 0 and entries(small) == {"p1"}
           and os.path.exists(os.path.join(tmp, "p1.o")) else [f"exit {rc}", str(entries(small))])

    rc, err = build(dict(env, CSGC_CACHE_MAX_KB="12MB"), "-o", os.path.join(tmp, "k.o"))
    report("a bad CSGC_CACHE_MAX_KB is exit 1", [] if rc == 1 and "CSGC_CACHE_MAX_KB='12MB'" in err
           else [f"exit {rc} {err[:300]!r}"])

print(f"{count - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
