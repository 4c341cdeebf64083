#!/usr/bin/env python3
"""Writes the malformed inputs too large to commit (> 100 KB), with their own
MANIFEST.tsv, into OUT_DIR (a build directory, never this one):

    generate.py OUT_DIR && run_catalogue.py CSGC OUT_DIR
"""
import os
import sys

if len(sys.argv) != 2:
    sys.exit("usage: generate.py OUT_DIR")
out = sys.argv[1]
if os.path.abspath(out) == os.path.dirname(os.path.abspath(__file__)):
    sys.exit("generate.py: OUT_DIR must not be tests/malformed (it has its own MANIFEST.tsv)")
os.makedirs(out, exist_ok=True)

files = [
    # One binary chain of 100,000 operands (300 KB): taller than the parser's tree limit.
    ("parse_long_chain.csg", "scene main = " + " + ".join(["a"] * 100000) + ";\n",
     "nesting-too-deep", "100,000-term a + a + ... + a"),
    # 10,000 nested `if ... then ... else` (170 KB).
    ("parse_deep_if.csg", "scene main = " + "if c then " * 10000 + "x" + " else y" * 10000 + ";\n",
     "nesting-too-deep", "10,000 nested if"),
    # A 1 MB run of unary minus and parentheses: one error, quickly.
    ("parse_huge_nest.csg", "scene main = " + "-(" * 250000 + "x" + ")" * 250000 + ";\n",
     "nesting-too-deep", "250,000 nested -( ... )"),
    # .vm (docs/vm.md): 100,000 bad lines stop at the error limit, quickly.
    ("vm_100000_errors.vm", "".join(f"n{i} bogus\n" for i in range(100000)),
     "unknown-opcode,too-many-errors", "100,000 unknown opcodes"),
    # A 200,000-line chain (3.6 MB) whose last line names nothing defined.
    ("vm_long_chain_bad_end.vm",
     "v0 var-x\n" + "".join(f"v{i} add v{i - 1} v0\n" for i in range(1, 200000)) + "out add v199999 nope\n",
     "unknown-name", "a 200,000-line chain, then an unknown name"),
]
with open(os.path.join(out, "MANIFEST.tsv"), "w") as manifest:
    manifest.write("# file\texpected-kind[,kind2...]\tnote (written by tests/malformed/generate.py)\n")
    for name, text, kinds, note in files:
        with open(os.path.join(out, name), "w") as f:
            f.write(text)
        manifest.write(f"{name}\t{kinds}\t{note}\n")
