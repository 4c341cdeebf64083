#!/usr/bin/env python3
"""The docs say what csgc does: the README's error example runs exactly as
written, and docs/language.md's limits are the parser's (the stated number
is accepted, one more is rejected).
Usage: docs_test.py CSGC REPO_ROOT"""
import os
import re
import subprocess
import sys
import tempfile

CSGC, ROOT = os.path.abspath(sys.argv[1]), sys.argv[2]
failures = []


def report(name, problem):
    print(("FAIL " if problem else "ok   ") + name + (": " + problem if problem else ""))
    if problem:
        failures.append(name)


def readme_error_example():
    text = open(os.path.join(ROOT, "README.md")).read()
    m = re.search(r"A mistake gets a located error[^\n]*\n\n```\n\$ ([^\n]*)\n(.*?)```", text, re.S)
    if not m:
        return report("README error example", "no '$ command' block after 'A mistake gets a located error'")
    command, expected = m.group(1), m.group(2)
    env = dict(os.environ, PATH=os.path.dirname(CSGC) + os.pathsep + os.environ["PATH"])
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.run(["bash", "-c", command], cwd=tmp, env=env, capture_output=True, text=True, timeout=20)
    got = p.stdout + p.stderr
    problem = None
    if got != expected:
        problem = f"output {got!r}, README shows {expected!r}"
    elif p.returncode != 1:
        problem = f"exit {p.returncode}, want 1"
    report("README error example", problem)


def check_source(text):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "limit.csg")
        with open(path, "w") as f:
            f.write(text)
        p = subprocess.run([CSGC, "check", path], capture_output=True, text=True, timeout=60)
    return p.returncode, p.stderr


def limit(name, documented, make):
    """make(n) is a scene at nesting n; n = documented passes, n + 1 is nesting-too-deep."""
    rc, err = check_source(make(documented))
    problem = None
    if rc != 0:
        problem = f"{documented} (documented as allowed) fails: {err[:200]!r}"
    else:
        rc, err = check_source(make(documented + 1))
        if rc != 1 or "[nesting-too-deep]" not in err:
            problem = f"{documented + 1} (one past the documented limit) gives exit {rc}: {err[:200]!r}"
    report(f"{name}: limit {documented}", problem)


def language_limits():
    text = " ".join(open(os.path.join(ROOT, "docs/language.md")).read().split())
    m = re.search(r"nest at most (\d+) parentheses/blocks deep", text)
    chain = re.search(r"may have at most (\d+) operators", text)
    if not m or not chain:
        return report("language.md limits", "the sentence on nesting limits is gone")
    depth = int(m.group(1))
    limit("parentheses", depth, lambda n: "scene main = " + "(" * n + "x" + ")" * n + ";\n")
    limit("blocks", depth, lambda n: "scene main = " + "{" * n + "x" + "}" * n + ";\n")
    limit("mixed", depth, lambda n: "scene main = " + "({" * (n // 2) + "(" * (n % 2) + "x" + ")" * (n % 2) +
          "})" * (n // 2) + ";\n")
    limit("operator chain", int(chain.group(1)), lambda n: "scene main = " + " + ".join(["x"] * (n + 1)) + ";\n")


readme_error_example()
language_limits()
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
