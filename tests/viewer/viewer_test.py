#!/usr/bin/env python3
"""csgc view under Xvfb (started here, on a free display): scripted screenshots
against csgc render, params, reload on save (a broken save keeps the picture),
located script errors, exit codes.
usage: viewer_test.py CSGC SOURCE_DIR CSG_IMGCOMPARE"""
import os
import select
import shutil
import subprocess
import sys
import tempfile
import time

CSGC, SRC, IMGCOMPARE = sys.argv[1], sys.argv[2], sys.argv[3]
failures = []
# The conformance tolerance between two renders of one backend (tests/conformance/agreement_test.cpp).
SAME = ["--max-mask-mismatch", "0.001", "--max-material-mismatch", "0.002", "--max-color-rmse", "0.01"]


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def start_xvfb():
    r, w = os.pipe()
    p = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "640x480x24", "-nolisten", "tcp"],
                         pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    number = b""
    deadline = time.time() + 30
    while not number.endswith(b"\n") and time.time() < deadline:
        ready, _, _ = select.select([r], [], [], 1)
        if ready:
            chunk = os.read(r, 16)
            if not chunk:
                break
            number += chunk
    os.close(r)
    if not number.strip():
        p.kill()
        sys.exit("FAIL: Xvfb did not start")
    return p, ":" + number.decode().strip()


def same(a, b):
    r = subprocess.run([IMGCOMPARE, a, b] + SAME, capture_output=True, text=True)
    return r.returncode == 0, r.stdout + r.stderr


def render(scene_file, out, *flags):
    r = subprocess.run([CSGC, "render", scene_file, "-o", out] + list(flags), capture_output=True, text=True)
    check(r.returncode == 0, f"csgc render {flags}: {r.stderr}")


def view(env, scene_file, script_text, tmp, *flags, timeout=120):
    steps = os.path.join(tmp, "steps.txt")
    open(steps, "w").write(script_text)
    return subprocess.run([CSGC, "view", scene_file, "--script", steps] + list(flags), capture_output=True,
                          text=True, env=env, timeout=timeout)


def wait_for(path, proc, limit=60):  # a guard against hangs, not a timing
    deadline = time.time() + limit
    while not os.path.exists(path):
        if proc.poll() is not None or time.time() > deadline:
            return False
        time.sleep(0.05)
    return True


xvfb, display = start_xvfb()
env = dict(os.environ, DISPLAY=display)
try:
    with tempfile.TemporaryDirectory(prefix="csg-view-") as tmp:
        model = os.path.join(tmp, "model.csg")
        shutil.copy(os.path.join(SRC, "examples/embed/distance/model.csg"), model)
        cam = "eye=2.5,1.8,4,at=0,0,0,up=0,1,0,fov=40"

        # A screenshot matches csgc render with the same camera; param NAME VALUE matches --param;
        # the camera the viewer copies after an orbit renders the same picture.
        shots = {k: os.path.join(tmp, k + ".exr") for k in ["view", "param", "orbit"]}
        r = view(env, model, f"size 96x96\ncamera {cam}\nwait-frame\nscreenshot {shots['view']}\n"
                             f"param radius 0.6\nscreenshot {shots['param']}\n"
                             f"orbit 40 15\ncopy-camera\nwait-frame\nscreenshot {shots['orbit']}\nquit\n", tmp)
        check(r.returncode == 0, f"scripted view exits 0: {r.returncode} {r.stderr}")
        ref = {k: os.path.join(tmp, "ref_" + k + ".exr") for k in shots}
        render(model, ref["view"], "--size", "96x96", "--camera", cam)
        render(model, ref["param"], "--size", "96x96", "--camera", cam, "--param", "radius=0.6")
        copied = [l for l in r.stdout.splitlines() if l.startswith("--camera ")]
        check(len(copied) == 1, f"copy-camera prints one --camera line: {r.stdout!r}")
        if copied:
            render(model, ref["orbit"], "--size", "96x96", "--camera", copied[0].split(" ", 1)[1], "--param", "radius=0.6")
        for k in shots:
            ok, out = same(shots[k], ref[k]) if os.path.exists(shots[k]) else (False, "no screenshot")
            check(ok, f"viewer screenshot '{k}' matches csgc render: {out}")
        ok, _ = same(shots["view"], shots["param"])
        check(not ok, "param radius 0.6 changes the picture")

        # The cpu backend draws into a texture: its screenshot is csgc render --backend cpu's.
        cpu_shot, cpu_ref = os.path.join(tmp, "cpu.exr"), os.path.join(tmp, "ref_cpu.exr")
        r = view(env, model, f"camera {cam}\nscreenshot {cpu_shot}\n", tmp, "--backend", "cpu", "--size", "48x48")
        check(r.returncode == 0, f"--backend cpu: {r.returncode} {r.stderr}")
        render(model, cpu_ref, "--size", "48x48", "--camera", cam, "--backend", "cpu")
        ok, out = same(cpu_shot, cpu_ref) if os.path.exists(cpu_shot) else (False, "no screenshot")
        check(ok, f"--backend cpu screenshot matches csgc render --backend cpu: {out}")

        # toggle open-bounds (the B key, the panel's checkbox) switches a clipped cylinder's cut disc
        # to the inside view: each screenshot is csgc render's without and with --open-bounds.
        tube = os.path.join(tmp, "tube.csg")
        open(tube, "w").write("scene main bounds(vec3(-1.5, -1.5, -1), vec3(1.5, 1.5, 1)) = x^2 + y^2 - 1;\n")
        tcam = "eye=0.6,2.2,3.5,at=0,0,0,up=0,1,0,fov=40"
        cut, opened = os.path.join(tmp, "cut.exr"), os.path.join(tmp, "opened.exr")
        r = view(env, tube, f"size 48x48\ncamera {tcam}\nscreenshot {cut}\ntoggle open-bounds\nscreenshot {opened}\n", tmp)
        check(r.returncode == 0, f"toggle open-bounds: {r.returncode} {r.stderr}")
        for shot, flags in [(cut, []), (opened, ["--open-bounds"])]:
            ref_shot = shot.replace(".exr", "_ref.exr")
            render(tube, ref_shot, "--size", "48x48", "--camera", tcam, *flags)
            ok, out = same(shot, ref_shot) if os.path.exists(shot) else (False, "no screenshot")
            check(ok, f"viewer screenshot {os.path.basename(shot)} matches csgc render {flags}: {out}")
        ok, _ = same(cut, opened) if os.path.exists(cut) and os.path.exists(opened) else (True, "")
        check(not ok, "toggle open-bounds changes the picture")

        # Reload: a broken save of an imported file keeps the last picture and reports the
        # diagnostic as csgc check does; a fixed save (written and renamed, as editors do) shows it,
        # with the camera and the param values kept.
        lib = os.path.join(tmp, "ball.csg")
        main = os.path.join(tmp, "main.csg")
        open(lib, "w").write("import primitives;\nfn ball(r: num) -> shape = sphere(r: r);\n")
        open(main, "w").write('import "ball.csg";\nparam radius = 1 in [0.3, 1.5];\n'
                               'scene main bounds(vec3(-2), vec3(2)) = ball(radius);\n')
        a, b, c = (os.path.join(tmp, n + ".exr") for n in "abc")
        steps = os.path.join(tmp, "reload.txt")
        open(steps, "w").write(f"size 64x64\ncamera {cam}\nparam radius 0.8\nwait-frame\nscreenshot {a}\nwait-reload\n"
                               f"screenshot {b}\nwait-reload\nwait-frame\nscreenshot {c}\nquit\n")
        p = subprocess.Popen([CSGC, "view", main, "--script", steps], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=env)
        if wait_for(a, p):
            open(lib, "w").write("import primitives;\nfn ball(r: num) -> shape = sphere(r: r) +;\n")
        if wait_for(b, p):
            t0 = time.time()
            open(lib + ".tmp", "w").write("import primitives;\nfn ball(r: num) -> shape = sphere(r: r * 0.6);\n")
            os.replace(lib + ".tmp", lib)
            if wait_for(c, p):
                print(f"fixed save to new picture: {time.time() - t0:.2f} s")
        try:
            out, err = p.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            p.kill()
            out, err = p.communicate()
        check(p.returncode == 0, f"reload script exits 0: {p.returncode} {err}")
        check(all(os.path.exists(x) for x in (a, b, c)), f"three reload screenshots: {err}")
        if all(os.path.exists(x) for x in (a, b, c)):
            ok, o = same(a, b)
            check(ok, f"a broken save keeps the last picture: {o}")
            fixed = open(lib).read()
            open(lib, "w").write("import primitives;\nfn ball(r: num) -> shape = sphere(r: r) +;\n")
            chk = subprocess.run([CSGC, "check", main], capture_output=True, text=True)
            check(chk.returncode == 1 and "[expected-expression]" in chk.stderr and chk.stderr in err,
                  f"the diagnostic as csgc check prints it: {chk.stderr!r} in {err!r}")
            open(lib, "w").write(fixed)
            new_ref = os.path.join(tmp, "ref_c.exr")
            render(main, new_ref, "--size", "64x64", "--camera", cam, "--param", "radius=0.8")  # kept by name
            ok, o = same(c, new_ref)
            check(ok, f"the fixed save shows the new scene: {o}")
            ok, _ = same(a, c)
            check(not ok, "the new scene differs from the first")

        # Bad lines are located errors before any window opens; run-time ones too.
        for text, where, kind in [
                ("size 64x64\nfrobnicate 3\n", ":2:1:", "[script-syntax]"),
                ("size 64\n", ":1:6:", "[script-syntax]"),
                ("wait-frame\n  orbit 1 x\n", ":2:11:", "[script-syntax]"),
                ("toggle fog\n", ":1:8:", "[script-syntax]"),
                ("screenshot out.jpg\n", ":1:12:", "[script-syntax]"),
                ("quit now\n", ":1:6:", "[script-syntax]"),
                ("camera eye=1,2\n", ":1:8:", "[script-syntax]"),
                ("size 32x32\nparam nosuch 1\n", ":2:7:", "[unknown-param]"),
                ("size 32x32\nparam radius 9\n", ":2:7:", "[param-value-out-of-range]")]:
            r = view(env, model, text, tmp)
            check(r.returncode == 1 and "steps.txt" + where in r.stderr and kind in r.stderr,
                  f"{text!r}: exit 1 and steps.txt{where} {kind}: {r.returncode} {r.stderr!r}")
        r = view(env, model, "# only a comment\n\nquit\n", tmp)
        check(r.returncode == 0, f"quit exits 0: {r.returncode} {r.stderr}")
        # Progressive frames: with every frame counted slow (--interactive-ms 0) a scripted orbit
        # (a drag) is drawn reduced, then at full size once the input stops; with a threshold no
        # frame reaches, it stays full. Eps is a uniform: one program serves every frame.
        prog = "size 96x96\nwait-frame\nprint-frame\norbit 10 0\nwait-draw\nprint-frame\nwait-frame\nprint-frame\n"
        for ms, want in [("0", ["96x96 full", "12x12 reduced", "96x96 full"]),
                         ("1e9", ["96x96 full", "96x96 full", "96x96 full"])]:
            r = view(env, model, prog, tmp, "--interactive-ms", ms)
            frames = [l for l in r.stdout.splitlines() if l.startswith("frame ")]
            check(r.returncode == 0 and [f.split(",")[0] for f in frames] == ["frame " + w for w in want]
                  and all(f.endswith(", 1 programs held") for f in frames),
                  f"--interactive-ms {ms}: frames {want}: {r.returncode} {frames} {r.stderr}")
        # Closing the window ends the loop with exit 0 and runs nothing after it (under the
        # sanitizer build LeakSanitizer checks the exit: tests/lsan.supp holds Mesa's own).
        after = os.path.join(tmp, "after_close.png")
        r = view(env, model, f"size 32x32\nwait-frame\nclose\nscreenshot {after}\n", tmp)
        check(r.returncode == 0 and not os.path.exists(after), f"close exits 0 at once: {r.returncode} {r.stderr}")
        r = view(env, model, "quit\n", tmp, "--interactive-ms", "-1")
        check(r.returncode == 2 and "--interactive-ms" in r.stderr, f"--interactive-ms -1 exits 2: {r.returncode}")
        r = view(env, model, "quit\n", tmp, "--scene", "nosuch")
        check(r.returncode == 2 and "nosuch" in r.stderr, f"unknown --scene exits 2: {r.returncode}")
        r = view(env, os.path.join(tmp, "missing.csg"), "quit\n", tmp)
        check(r.returncode == 1 and "missing.csg" in r.stderr, f"missing file exits 1: {r.stderr}")
        no_display = {k: v for k, v in env.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        r = view(no_display, model, "quit\n", tmp)
        check(r.returncode == 1 and "needs a display" in r.stderr, f"no display: exit 1: {r.returncode} {r.stderr}")
finally:
    xvfb.kill()
    xvfb.wait()

print("FAILED" if failures else "OK", len(failures))
sys.exit(1 if failures else 0)
