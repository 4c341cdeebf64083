#!/usr/bin/env python3
"""Every malformed or out-of-range flag value of every csgc command is a usage
error: exit 2, and the message names the flag (docs/cli.md, exit codes).
The file is a valid one, so an exit 2 cannot come from reading it.
Usage: option_values_test.py CSGC REPO_ROOT"""
import os
import subprocess
import sys
import tempfile

CSGC, ROOT = sys.argv[1], sys.argv[2]
SPHERE = os.path.join(ROOT, "examples/paper/primitives/sphere.csg")
failures = []
count = 0

with tempfile.TemporaryDirectory() as tmp:
    png = os.path.join(tmp, "o.png")
    not_a_dir = os.path.join(tmp, "plain.txt")
    open(not_a_dir, "w").close()
    # Each command's arguments that make a quick valid run; the flag under test replaces its own entry.
    base = {
        "check": {"": [SPHERE]},
        "compile": {"": [SPHERE], "--emit": ["glsl"]},
        "eval": {"": [SPHERE], "--point": ["0", "0", "0"]},
        "render": {"": [SPHERE], "-o": [png], "--size": ["8x8"], "--backend": ["reference"]},
        "bench": {"": [SPHERE], "--size": ["8x8"], "--backend": ["reference"], "--runs": ["1"],
                  "--eps-sweep": ["2^-4:2^-5"], "--csv": [os.path.join(tmp, "b.csv")]},
    }
    bad = {  # flag -> malformed values (each a list of words)
        "--sandbox": [[os.path.join(tmp, "no_such_dir")], [not_a_dir]],
        "--emit": [["asm"]],
        "--reflections": [["abc"], ["-1"], ["17"], ["1.5"]],
        "--transparency": [["abc"], ["nan"], ["-0.5"], ["1.5"]],
        "--point": [["a", "0", "0"], ["0", "0", "zero"], ["1", "2"]],
        "--box": [["a", "1", "0", "1", "0", "1"], ["1", "0", "0", "1", "0", "1"], ["0", "1", "nan", "1", "0", "1"],
                  ["0", "1", "0", "1", "0"]],
        "--t": [["abc"], ["nan"], ["inf"]],
        "--param": [["r"], ["=1"], ["r=abc"], ["r=nan"], ["r=inf"], ["a b=1"]],
        "--precision": [["half"]],
        "--size": [["abc"], ["0x10"], ["10"], ["10x"], ["16385x1"], ["1.5x2"], ["-8x8"]],
        "--eps": [["abc"], ["0"], ["-1"], ["2^x"], ["2^61"], ["inf"], ["nan"]],
        "--shadow-eps": [["abc"], ["0"], ["2^0.5"]],
        "--max-steps": [["abc"], ["0"], ["1.5"]],
        "--camera": [["pos=1,2,3"], ["eye=1,2"], ["fov=200"], ["eye=0,0,0,at=0,0,0"], ["garbage"],
                     ["up=0,0,0"], ["eye=1,x,3"], ["ortho=0"], ["ortho=-1"], ["ortho=abc"], ["ortho=inf"],
                     ["ortho=nan"], ["ortho="], ["ortho=2,fov=40"], ["fov=40,ortho=2"]],
        "--backend": [["vulkan"]],
        "--gl": [["directx"]],
        "-o": [[os.path.join(tmp, "o.jpg")]],
        "--eps-sweep": [["1e-3:1e-5"], ["2^a:2^b"], ["2^-4"], ["2^-4:2^-6:0"], ["2^-4:2^-50"]],
        "--runs": [["0"], ["abc"], ["101"]],
        "--threads": [["0"], ["abc"], ["-1"], ["1.5"], ["1025"]],
        "--specialize": [["maybe"]],
        "--eval": [["jit"], ["fast"]],
    }
    for flag in ["--shadows", "--no-outward-rounding", "--no-opt", "--dump-passes", "--gradient", "--material",
                 "--gradient-shading", "--stats", "--no-region-cull", "--no-lookahead", "--no-packets", "--open-bounds"]:
        bad[flag] = [["=maybe"]]  # a flag given a value that is not a boolean
    flags = {
        "check": ["--sandbox"],
        "compile": ["--emit", "--reflections", "--transparency", "--sandbox", "--shadows", "--no-outward-rounding",
                    "--no-opt", "--dump-passes"],
        "eval": ["--point", "--box", "--t", "--param", "--precision", "--sandbox", "--gradient", "--material"],
        "render": ["--size", "--eps", "--shadow-eps", "--max-steps", "--camera", "--t", "--param", "--reflections",
                   "--transparency", "--backend", "--gl", "-o", "--sandbox", "--shadows", "--gradient-shading",
                   "--stats", "--threads", "--specialize", "--eval", "--precision", "--no-region-cull", "--no-lookahead",
                   "--no-packets", "--open-bounds"],
        "bench": ["--size", "--eps", "--shadow-eps", "--max-steps", "--camera", "--t", "--param", "--reflections",
                  "--transparency", "--backend", "--gl", "--eps-sweep", "--runs", "--sandbox", "--shadows",
                  "--gradient-shading", "--threads", "--specialize", "--eval", "--precision", "--no-region-cull",
                  "--no-lookahead", "--no-packets", "--open-bounds"],
    }
    for command, tested in flags.items():
        for flag in tested:
            for value in bad[flag]:
                args = [command]
                for key, words in base[command].items():
                    if key == flag or (flag == "--box" and key == "--point"):
                        continue
                    args += ([key] if key else []) + words
                args += [flag + value[0]] if value[0].startswith("=") else [flag] + value
                count += 1
                p = subprocess.run([CSGC] + args, capture_output=True, text=True, timeout=60)
                problems = []
                if p.returncode != 2:
                    problems.append(f"exit {p.returncode}, want 2")
                if flag not in p.stderr:
                    problems.append(f"stderr does not name {flag}: {p.stderr[:200]!r}")
                if "internal error" in p.stderr:
                    problems.append("internal error")
                name = f"{command} {flag} {' '.join(value)}"
                print(("FAIL " if problems else "ok   ") + name + ("" if not problems else ": " + "; ".join(problems)))
                if problems:
                    failures.append(name)

    # Values wrong only for this file are input errors (exit 1), checked after compiling.
    for name, args in [
        ("--camera eye at the scene's centre", ["render", SPHERE, "-o", png, "--size", "8x8", "--backend", "reference",
                                                "--camera", "eye=0,0,0"]),
        ("--param unknown name", ["eval", SPHERE, "--point", "0", "0", "0", "--param", "nope=1"]),
    ]:
        count += 1
        p = subprocess.run([CSGC] + args, capture_output=True, text=True, timeout=60)
        ok = p.returncode == 1 and "internal error" not in p.stderr
        print(("ok   " if ok else "FAIL ") + name + ("" if ok else f": exit {p.returncode}, want 1: {p.stderr[:200]!r}"))
        if not ok:
            failures.append(name)

# A --scene that names no scene of the file is a usage error (exit 2) that lists the scenes.
count += 1
p = subprocess.run([CSGC, "eval", SPHERE, "--point", "0", "0", "0", "--scene", "nope"], capture_output=True, text=True,
                   timeout=60)
ok = p.returncode == 2 and "(scenes: main)" in p.stderr and "internal error" not in p.stderr
print(("ok   " if ok else "FAIL ") + "--scene unknown" + ("" if ok else f": exit {p.returncode}, want 2: {p.stderr[:200]!r}"))
if not ok:
    failures.append("--scene unknown")

print(f"{count - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
