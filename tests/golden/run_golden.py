#!/usr/bin/env python3
"""Golden tests whose inputs carry their expectations.

For each tests/golden/csg/*.csg:
  fail_*.csg  `csgc check` must exit 1 and print exactly the errors named by
              its `// EXPECT: LINE:COL: error: MESSAGE [kind]` lines, in order
              (the file name prefix is left out), and no internal error.
  other       `csgc compile --emit ir` must exit 0; each `// CHECK: text`
              must match (substring) a later output line than the previous
              CHECK; `// CHECK-NOT: text` must match no line between its
              neighbouring CHECKs. Each `// EVAL: ARGS => OUTPUT` runs
              `csgc eval FILE ARGS` and compares standard output exactly.

Usage: run_golden.py CSGC GOLDEN_DIR [--update]
  --update rewrites the EXPECT lines of fail_ files and the outputs of EVAL
  lines from what csgc prints now (CHECK lines are written by hand).
"""
import pathlib
import re
import shlex
import subprocess
import sys

TIMEOUT = 10


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT)
    return p.returncode, p.stdout, p.stderr


def error_lines(stderr, path):
    prefix = str(path) + ":"
    out = []
    for line in stderr.splitlines():
        if ": error: " in line and line.startswith(prefix):
            out.append(line[len(prefix):])
    return out


def check_fail(csgc, path, text, update):
    rc, _, err = run([csgc, "check", str(path)])
    problems = []
    if "internal error" in err:
        problems.append("internal error:\n" + err)
    if rc != 1:
        problems.append(f"exit code {rc}, expected 1")
    got = error_lines(err, path)
    want = re.findall(r"^// EXPECT: (.*)$", text, re.M)
    if update:
        # At the end, so the lines they name do not move.
        body = [l for l in text.splitlines() if not l.startswith("// EXPECT: ")]
        path.write_text("\n".join(body + [f"// EXPECT: {g}" for g in got]) + "\n")
        return []
    if not want:
        problems.append("no // EXPECT: lines")
    if got != want:
        problems.append("errors differ:\n  want: " + "\n        ".join(want) + "\n  got:  " + "\n        ".join(got)
                        + "\n  stderr:\n" + err)
    return problems


def check_ir(csgc, path, text):
    rc, out, err = run([csgc, "compile", str(path), "--emit", "ir"])
    if rc != 0:
        return [f"compile exit code {rc}:\n{err}"]
    lines = out.splitlines()
    problems = []
    pos = 0
    pending_not = []
    for kind, pat in re.findall(r"^// (CHECK|CHECK-NOT): (.*)$", text, re.M):
        if kind == "CHECK-NOT":
            pending_not.append(pat)
            continue
        start = pos
        while pos < len(lines) and pat not in lines[pos]:
            pos += 1
        if pos == len(lines):
            problems.append(f"CHECK not found after line {start + 1}: {pat}")
            break
        for np in pending_not:
            if any(np in l for l in lines[start:pos]):
                problems.append(f"CHECK-NOT matched: {np}")
        pending_not = []
        pos += 1
    for np in pending_not:
        if any(np in l for l in lines[pos:]):
            problems.append(f"CHECK-NOT matched: {np}")
    if problems:
        problems.append("output:\n" + out)
    return problems


def check_evals(csgc, path, text, update):
    problems = []
    new_text = text
    for m in re.finditer(r"^// EVAL: (.*?) => (.*)$", text, re.M):
        args, want = m.group(1), m.group(2)
        rc, out, err = run([csgc, "eval", str(path)] + shlex.split(args))
        got = " | ".join(out.splitlines())
        if update:
            new_text = new_text.replace(m.group(0), f"// EVAL: {args} => {got}")
        elif rc != 0 or got != want:
            problems.append(f"EVAL {args}: want '{want}', got '{got}' (exit {rc}) {err}")
    if update and new_text != text:
        path.write_text(new_text)
    return problems


def main():
    csgc, root = sys.argv[1], pathlib.Path(sys.argv[2])
    update = "--update" in sys.argv[3:]
    files = sorted(root.glob("*.csg"))
    failed = 0
    for path in files:
        text = path.read_text()
        if path.name.startswith("fail_"):
            problems = check_fail(csgc, path, text, update)
        else:
            problems = check_ir(csgc, path, text) + check_evals(csgc, path, text, update)
        status = "FAIL" if problems else "ok"
        print(f"{status} {path.name}")
        for p in problems:
            print("   ", p.replace("\n", "\n    "))
        failed += bool(problems)
    print(f"{len(files) - failed} passed, {failed} failed")
    return 1 if failed or not files else 0


if __name__ == "__main__":
    sys.exit(main())
