#!/usr/bin/env bash
# The cpu renderer's evaluators side by side (docs/performance.md): each paper
# scene rendered with --eval interp and --eval vm, specialization off and on,
# one after another in one run, in float and double boxes (--precision).
# Usage: scripts/cpu_eval_compare.sh [CSGC] [SIZE]
set -euo pipefail
csgc=${1:-build/dev/bin/csgc}
size=${2:-256}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
configs=("interp off double" "vm off double" "interp off float" "vm off float" "vm on float")
printf '| scene | interp, double | vm, double | interp, float | vm, float | vm, float, specialize on |\n'
printf '|---|---:|---:|---:|---:|---:|\n'
for f in examples/paper/fig2_cube_sphere_union.csg examples/paper/fig2_cylinders_union.csg \
         examples/paper/fig6b_blend_gradient.csg examples/paper/fig7_superquadric_ellipsoid_difference.csg \
         examples/paper/fig7_tangle_sphere.csg examples/paper/fig7_multiple_unions.csg; do
  row="| $(basename "$f" .csg)"
  for cfg in "${configs[@]}"; do
    set -- $cfg
    s=$("$csgc" render "$f" --backend cpu --eval "$1" --specialize "$2" --precision "$3" --size "${size}x${size}" \
          -o "$out/x.png" --stats 2>&1 | sed -n 's/.*): \([0-9.]*\) s,.*/\1/p')
    row="$row | $s s"
  done
  echo "$row |"
done
