#!/usr/bin/env python3
"""csgc render --backend cpu --eval interp|vm|auto: each evaluator gives the
same image bit for bit (the tape VM equals the interpreter in double and in
float), with specialization off and on, in --precision float and double;
--stats names the evaluator and the precision.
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
    for prec in ["float", "double"]:
        for ev in ["interp", "vm", "auto"]:
            for spec in ["off", "on"]:
                out = os.path.join(tmp, f"{ev}_{spec}_{prec}.exr")
                r = subprocess.run([CSGC, "render", scene, "--backend", "cpu", "--eval", ev, "--specialize", spec,
                                    "--precision", prec, "--size", "40x32", "--shadows", "-o", out, "--stats"],
                                   capture_output=True, text=True)
                if r.returncode != 0:
                    failures.append(f"{ev}/{spec}/{prec}: exit {r.returncode}: {r.stderr}")
                    continue
                want = "interpreter" if ev == "interp" else "tape VM" if ev == "vm" else ""
                if want and f"cpu ({want}, {prec} boxes)" not in r.stderr:
                    failures.append(f"{ev}/{spec}/{prec}: --stats does not name the evaluator: {r.stderr.strip()}")
                images[(ev, spec, prec)] = open(out, "rb").read()
    for key, data in images.items():
        if data != images.get(("interp", "off", key[2])):
            failures.append(f"{key} differs from interp/off/{key[2]}")
    if images.get(("vm", "off", "float")) == images.get(("vm", "off", "double")):
        failures.append("--precision float and double give the same bits: the switch does nothing")
for f in failures:
    print("FAIL:", f)
print("FAILED" if failures else "OK", len(failures))
sys.exit(1 if failures else 0)
