#!/usr/bin/env bash
# The main job: compile a paper scene and evaluate it with the reference
# interpreter (after `cmake --build --preset release`).
set -euo pipefail
cd "$(dirname "$0")/.."
csgc=build/release/bin/csgc
scene=examples/paper/fig2_cube_sphere_union.csg
echo "== $scene"
"$csgc" check "$scene"
"$csgc" compile "$scene" --emit ir
echo "== value at (0.5, 0.5, 0.5), enclosure over [0,1]^3, gradient at (1, 0, 0)"
"$csgc" eval "$scene" --point 0.5 0.5 0.5
"$csgc" eval "$scene" --box 0 1 0 1 0 1
"$csgc" eval "$scene" --point 1 0 0 --gradient
