#!/usr/bin/env python3
"""csgc --sandbox DIR on every command that reads a .csg file, and the file
checks that hold without it (regular files only, a size limit): refused files
are located errors (exit 1) that quote nothing of the file; nothing hangs.
Usage: sandbox_cli_test.py CSGC REPO_ROOT"""
import os
import subprocess
import sys
import tempfile

CSGC, ROOT = os.path.abspath(sys.argv[1]), sys.argv[2]
SECRET = "TOPSECRET_first_token"
failures = []
count = 0


def check(name, args, rc, err_has=None, out=None, may_quote=False):
    global count
    count += 1
    try:
        p = subprocess.run([CSGC] + args, capture_output=True, text=True, timeout=20)
    except subprocess.TimeoutExpired:
        print("FAIL " + name + ": hangs")
        failures.append(name)
        return
    problems = []
    if p.returncode != rc:
        problems.append(f"exit {p.returncode}, want {rc}: {p.stderr[:300]!r}")
    if err_has is not None and err_has not in p.stderr:
        problems.append(f"stderr lacks {err_has!r}: {p.stderr[:300]!r}")
    if out is not None and p.stdout != out:
        problems.append(f"stdout {p.stdout!r}, want {out!r}")
    if not may_quote and (SECRET in p.stderr or SECRET in p.stdout):
        problems.append("the refused file's content is quoted")
    if "internal error" in p.stderr:
        problems.append("internal error")
    print(("FAIL " if problems else "ok   ") + name + ("" if not problems else ": " + "; ".join(problems)))
    if problems:
        failures.append(name)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


with tempfile.TemporaryDirectory() as tmp:
    box = os.path.join(tmp, "box")
    secret = os.path.join(tmp, "secret.csg")
    write(secret, SECRET + " = 1;\nscene main = x;\n")
    write(os.path.join(box, "lib/ball.csg"), "import primitives;\nlet ball = sphere(1);\n")
    main = os.path.join(box, "main.csg")
    write(main, 'import "lib/ball.csg";\nscene main = ball;\n')
    up = os.path.join(box, "up.csg")
    write(up, 'import "../secret.csg";\nscene main = x;\n')
    absolute = os.path.join(box, "abs.csg")
    write(absolute, f'import "{secret}";\nscene main = x;\n')
    os.symlink(secret, os.path.join(box, "link.csg"))
    linked = os.path.join(box, "linked.csg")
    write(linked, 'import "link.csg";\nscene main = x;\n')
    box_link = os.path.join(tmp, "box_link")
    os.symlink(box, box_link)
    pipe = os.path.join(box, "pipe.csg")
    os.mkfifo(pipe)
    points_in = os.path.join(box, "points.txt")
    write(points_in, "0 0 0\n")
    points_out = os.path.join(tmp, "points.txt")
    write(points_out, "0 0 0\n")
    ir_out = os.path.join(tmp, "outside.csgir")
    subprocess.run([CSGC, "compile", os.path.join(ROOT, "examples/paper/primitives/sphere.csg"), "-o", ir_out],
                   check=True)
    big = os.path.join(tmp, "big.csg")
    with open(big, "w") as f:
        f.truncate((64 << 20) + 1)  # sparse
    png = os.path.join(tmp, "o.png")
    sb = ["--sandbox", box]
    render_args = ["--size", "8x8", "--backend", "reference"]
    bench_args = render_args + ["--runs", "1", "--eps-sweep", "2^-4:2^-4", "--csv", os.path.join(tmp, "b.csv")]

    # Inside the sandbox, every command works as without it.
    check("check inside", ["check", main] + sb, 0)
    check("compile inside", ["compile", main, "--emit", "ir"] + sb, 0)
    check("eval inside", ["eval", main, "--point", "0", "0", "0"] + sb, 0, out="-1\n")
    check("eval --points inside", ["eval", main, "--points", points_in] + sb, 0, out="-1\n")
    check("eval --expr (stdlib only)", ["eval", "--expr", "sphere(r: 2)", "--point", "0", "0", "0"] + sb, 0,
          out="-4\n")
    check("render inside", ["render", main, "-o", png] + render_args + sb, 0)
    check("bench inside", ["bench", main] + bench_args + sb, 0)
    check("sandbox through a symlinked DIR", ["check", os.path.join(box_link, "main.csg"), "--sandbox", box_link], 0)
    check("real path under a symlinked DIR", ["check", main, "--sandbox", box_link], 0)

    # The main file outside: every command refuses it.
    refused = f"{secret}:1:1: error: cannot open file '{secret}': it resolves outside the sandbox directory " \
              "[outside-sandbox]"
    check("check outside", ["check", secret] + sb, 1, err_has=refused)
    check("compile outside", ["compile", secret] + sb, 1, err_has=refused)
    check("eval outside", ["eval", secret, "--point", "0", "0", "0"] + sb, 1, err_has=refused)
    check("render outside", ["render", secret, "-o", png] + render_args + sb, 1, err_has=refused)
    check("bench outside", ["bench", secret] + bench_args + sb, 1, err_has=refused)
    check("main via ..", ["check", os.path.join(box, "..", "secret.csg")] + sb, 1, err_has="[outside-sandbox]")
    check("main via a symlink out", ["check", os.path.join(box, "link.csg")] + sb, 1, err_has="[outside-sandbox]")
    check(".csgir outside", ["eval", ir_out, "--point", "0", "0", "0"] + sb, 1, err_has="[outside-sandbox]")
    check("eval --points outside", ["eval", main, "--points", points_out] + sb, 1,
          err_has="it resolves outside the sandbox directory")
    check("eval --points FIFO", ["eval", main, "--points", pipe] + sb, 1, err_has="not a regular file")

    # Imports out of the sandbox.
    check("import ..", ["check", up] + sb, 1,
          err_has="up.csg:1:8: error: cannot open imported file '../secret.csg'")
    check("import .. kind", ["compile", up] + sb, 1, err_has="[outside-sandbox]")
    check("import absolute", ["eval", absolute, "--point", "0", "0", "0"] + sb, 1, err_has="[outside-sandbox]")
    check("import a symlink out", ["render", linked, "-o", png] + render_args + sb, 1, err_has="[outside-sandbox]")
    check("the same import without sandbox reads it", ["check", up], 1, err_has=SECRET, may_quote=True)

    # Files no command reads, with or without a sandbox.
    check("FIFO main", ["check", pipe], 1, err_has="[not-a-regular-file]")
    check("FIFO main in sandbox", ["check", pipe] + sb, 1, err_has="[not-a-regular-file]")
    check("/dev/zero", ["check", "/dev/zero"], 1, err_has="[not-a-regular-file]")
    check("directory", ["check", box], 1, err_has="it is a directory [not-a-regular-file]")
    check("too large", ["check", big], 1, err_has="it is larger than the limit of 64 MiB [file-too-large]")
    check("vanished", ["check", os.path.join(box, "gone.csg")] + sb, 1, err_has="no such file [file-not-found]")

    # bench names its CSV and plot after the file: a hostile name runs nothing (no shell, quoted for gnuplot).
    hostile_dir = os.path.join(box, "hostile")
    os.makedirs(hostile_dir)
    sphere_text = open(os.path.join(ROOT, "examples/paper/primitives/sphere.csg")).read()
    for name, extra, rc in [("x';touch SHELL_RAN;'.csg", [], 0), ("it's.csg", [], 0),
                            ("p.csg", ["--plot", "p.png'\nsystem('touch GNUPLOT_RAN')\nset output 'q.png"], 1)]:
        write(os.path.join(hostile_dir, name), sphere_text)
        count += 1
        p = subprocess.run([CSGC, "bench", name, "--size", "8x8", "--backend", "reference", "--runs", "1",
                            "--eps-sweep", "2^-4:2^-4"] + extra + sb, cwd=hostile_dir, capture_output=True,
                           text=True, timeout=60)
        made = os.listdir(hostile_dir)
        ran = [f for f in made if f in ("SHELL_RAN", "GNUPLOT_RAN")]
        plot = name[:-4] + ".png"
        ok = p.returncode == rc and not ran and (rc != 0 or "bench-" + plot in made)
        print(("ok   " if ok else "FAIL ") + f"bench {name!r} {extra}" +
              ("" if ok else f": exit {p.returncode}, ran {ran}, files {made}: {p.stderr[-300:]!r}"))
        if not ok:
            failures.append(f"bench {name!r}")

print(f"{count - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
