#!/usr/bin/env python3
"""Runs `csgc check` on every file of tests/malformed/MANIFEST.tsv.

Each must: exit 1, print `FILE:LINE:COL: error: ... [kind]` for every kind
the manifest names, never print "internal error", and finish in under a
second (measured; the hard limit is 5 s so a slow machine reports a clear
failure instead of hanging).
Usage: run_catalogue.py CSGC MALFORMED_DIR [LIMIT_SECONDS] [--min-rows N]
(the committed catalogue must hold at least 40 inputs; --min-rows changes that)
(sanitizer builds pass a larger limit: they run several times slower)
"""
import pathlib
import re
import subprocess
import sys
import time



def main():
    csgc, root = sys.argv[1], pathlib.Path(sys.argv[2])
    args = sys.argv[3:]
    min_rows = 40
    if "--min-rows" in args:
        k = args.index("--min-rows")
        min_rows = int(args[k + 1])
        del args[k:k + 2]
    LIMIT_S = float(args[0]) if args else 1.0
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
        start = time.monotonic()
        try:
            p = subprocess.run([csgc, "check", str(path)], capture_output=True, timeout=5)
            err = p.stderr.decode("utf-8", "replace")
            rc = p.returncode
        except subprocess.TimeoutExpired:
            err, rc = "", None
            problems.append("timed out (5 s)")
        elapsed = time.monotonic() - start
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
        if elapsed > LIMIT_S:
            problems.append(f"took {elapsed:.2f} s (limit {LIMIT_S} s)")
        print(("FAIL " if problems else "ok   ") + name + (": " + "; ".join(problems) if problems else ""))
        if problems:
            print("    stderr: " + err[:2000].replace("\n", "\n            "))
        failed += bool(problems)
    print(f"{len(rows) - failed} passed, {failed} failed")
    return 1 if failed or len(rows) < min_rows else 0


if __name__ == "__main__":
    sys.exit(main())
