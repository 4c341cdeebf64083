#!/usr/bin/env python3
"""csgc render --backend cpu --eval interp|vm|auto: each evaluator gives the
same image bit for bit (the tape VM equals the interpreter in double), with
specialization off and on, and --stats names the evaluator.
usage: cpu_eval_test.py CSGC SOURCE_DIR"""
import os
import subprocess
import sys
import tempfile

CSGC, SOURCE = sys.argv[1:3]
failures = []
scene = os.path.join(SOURCE, "examples", "paper", "fig6b_blend_gradient.csg")
with tempfile.TemporaryDirectory(prefix="csg_cpu_eval_") as tmp:
    images = {}
    for ev in ["interp", "vm", "auto"]:
        for spec in ["off", "on"]:
            out = os.path.join(tmp, f"{ev}_{spec}.exr")
            r = subprocess.run([CSGC, "render", scene, "--backend", "cpu", "--eval", ev, "--specialize", spec,
                                "--size", "40x32", "--shadows", "-o", out, "--stats"], capture_output=True, text=True)
            if r.returncode != 0:
                failures.append(f"{ev}/{spec}: exit {r.returncode}: {r.stderr}")
                continue
            want = "interpreter" if ev == "interp" else "tape VM" if ev == "vm" else ""
            if want and f"cpu ({want})" not in r.stderr:
                failures.append(f"{ev}/{spec}: --stats does not name the evaluator: {r.stderr.strip()}")
            images[(ev, spec)] = open(out, "rb").read()
    ref = images.get(("interp", "off"))
    for key, data in images.items():
        if data != ref:
            failures.append(f"{key} differs from interp/off")
for f in failures:
    print("FAIL:", f)
print("FAILED" if failures else "OK", len(failures))
sys.exit(1 if failures else 0)
