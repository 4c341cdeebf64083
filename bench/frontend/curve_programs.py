#!/usr/bin/env python3
"""Front-end compile time on big programs (docs/performance.md, "Front end on
big programs"): writes the N-segment trefoil convolution curve of
examples/hyperfun/arrays.{hf,csg} as curveN.hf (a while loop filling arrays,
then hfConvCurve) and curveN.csg (a comprehension and conv_curve) into OUT,
and with --csgc times `csgc compile --emit ir` of each, the binaries
alternating, as user CPU seconds of the child.

  bench/frontend/curve_programs.py OUT [--segments 200 2000] [--csgc BIN ...] [--runs 2]
"""
import argparse
import os
import resource
import subprocess
import sys


def hf_program(n):
    return f"""curve{n}(x[3], a[1])
{{
  array v[{3 * (n + 1)}], sw[{n}];
  k = 0;
  while (k <= {n}) loop
    u = 6.283185307179586 * k / {n};
    v[3 * k + 1] = 0.4 * (sin(u) + 2 * sin(2 * u));
    v[3 * k + 2] = 0.4 * (cos(u) - 2 * cos(2 * u));
    v[3 * k + 3] = 0.4 * (-sin(3 * u));
    if (k < {n}) then sw[k + 1] = 6; endif;
    k = k + 1;
  endloop;
  curve{n} = hfConvCurve(x, v, sw, 0.2);
}}
"""


def csg_program(n):
    return f"""import primitives;
fn trefoil(s: num) -> vec3 = 0.4 * vec3(sin(s) + 2 * sin(2 * s), cos(s) - 2 * cos(2 * s), -sin(3 * s));
let knot = [trefoil(6.283185307179586 * i / {n}) for i in 0..{n + 1}];
scene curve{n} bounds(vec3(-1.7), vec3(1.7)) = conv_curve(knot, 6, 0.2);
"""


def child_cpu(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--segments", type=int, nargs="+", default=[200, 2000])
    ap.add_argument("--csgc", nargs="*", default=[], help="csgc binaries to time, side by side")
    ap.add_argument("--runs", type=int, default=2)
    args = ap.parse_args()
    if any(n < 1 for n in args.segments):
        sys.exit("curve_programs.py: --segments must be positive")
    os.makedirs(args.out, exist_ok=True)
    files = []
    for n in args.segments:
        for ext, text in (("hf", hf_program(n)), ("csg", csg_program(n))):
            path = os.path.join(args.out, f"curve{n}.{ext}")
            with open(path, "w") as f:
                f.write(text)
            files.append(path)
    if not args.csgc:
        print("\n".join(files))
        return
    print("file " + " ".join(args.csgc))
    ir_out = os.path.join(args.out, "out.ir")
    for path in files:
        times = {b: [] for b in args.csgc}
        for _ in range(args.runs):
            for b in args.csgc:  # alternate the binaries: the load drifts
                times[b].append(child_cpu([b, "compile", path, "--emit", "ir", "-o", ir_out]))
        print(os.path.basename(path) + " " + " ".join(",".join(f"{t:.2f}" for t in times[b]) for b in args.csgc))


if __name__ == "__main__":
    main()
