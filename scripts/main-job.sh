#!/usr/bin/env bash
# The main job (after `cmake --build --preset release`): compile a paper
# scene, ray-cast it headless with the GLSL backend (OSMesa) to PNG and EXR,
# and evaluate it with the reference interpreter. Images go to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
csgc=build/release/bin/csgc
scene=examples/paper/fig2_cube_sphere_union.csg
mkdir -p out
echo "== $scene"
"$csgc" check "$scene"
"$csgc" compile "$scene" --emit ir
echo "== render (glsl via OSMesa, 512x512, eps 2^-16)"
"$csgc" render "$scene" -o out/fig2_cube_sphere_union.png --size 512x512 --stats
"$csgc" render "$scene" -o out/fig2_cube_sphere_union.exr --size 512x512
echo "== the CPU reference renderer, same camera and epsilon"
"$csgc" render "$scene" -o out/fig2_cube_sphere_union_reference.png --size 512x512 --backend reference --stats
echo "== value at (0.5, 0.5, 0.5), enclosure over [0,1]^3, gradient at (1, 0, 0)"
"$csgc" eval "$scene" --point 0.5 0.5 0.5
"$csgc" eval "$scene" --box 0 1 0 1 0 1
"$csgc" eval "$scene" --point 1 0 0 --gradient
ls -l out/
