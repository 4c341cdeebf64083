#!/usr/bin/env python3
"""Runs `csgc check` on every file of tests/malformed/MANIFEST.tsv.

Each must: exit 1, print `FILE:LINE:COL: error: ... [kind]` for every kind
the manifest names, never print "internal error", and stay under a
CPU-time ceiling (2 s by default; tests/CMakeLists.txt says why) (user + system of the child, so a loaded machine, where wall
time stretches, does not fail it; a hang is caught by a 60 s wall limit).
Usage: run_catalogue.py CSGC MALFORMED_DIR [LIMIT_SECONDS] [--min-rows N]
(the committed catalogue must hold at least 40 inputs; --min-rows changes that)
(sanitizer builds pass a larger limit: they run several times slower)
"""
import pathlib
import re
import resource
import subprocess
import sys

WALL_LIMIT_S = 60


def children_cpu_seconds():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def main():
    csgc, root = sys.argv[1], pathlib.Path(sys.argv[2])
    args = sys.argv[3:]
    min_rows = 40
    if "--min-rows" in args:
        k = args.index("--min-rows")
        min_rows = int(args[k + 1])
        del args[k:k + 2]
    LIMIT_S = float(args[0]) if args else 2.0
    rows = []
    for line in (root / "MANIFEST.tsv").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        cols = line.split("\t")
        rows.append((cols[0], [k for k in cols[1].split(",") if k]))
    failed = 0
    for name, kinds in rows:
        path = root / name
        problems = []
        start = children_cpu_seconds()
        try:
            p = subprocess.run([csgc, "check", str(path)], capture_output=True, timeout=WALL_LIMIT_S)
            err = p.stderr.decode("utf-8", "replace")
            rc = p.returncode
        except subprocess.TimeoutExpired:
            err, rc = "", None
            problems.append(f"timed out ({WALL_LIMIT_S} s wall)")
        cpu = children_cpu_seconds() - start
        if rc is not None:
            if rc != 1:
                problems.append(f"exit code {rc}, expected 1")
            if "internal error" in err:
                problems.append("internal error")
            if not re.search(r"^.+:\d+:\d+: error: ", err, re.M):
                problems.append("no located 'file:line:col: error:' line")
            for k in kinds:
                if f"[{k}]" not in err:
                    problems.append(f"missing [{k}]")
        if cpu > LIMIT_S:
            problems.append(f"took {cpu:.2f} s of CPU time (limit {LIMIT_S} s)")
        print(("FAIL " if problems else "ok   ") + name + (": " + "; ".join(problems) if problems else ""))
        if problems:
            print("    stderr: " + err[:2000].replace("\n", "\n            "))
        failed += bool(problems)
    print(f"{len(rows) - failed} passed, {failed} failed")
    return 1 if failed or len(rows) < min_rows else 0


if __name__ == "__main__":
    sys.exit(main())
