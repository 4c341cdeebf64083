#!/usr/bin/env bash
# Renders every paper scene (examples/paper/*.csg) with the GLSL backend at
# the paper's 1024x1024 and eps 2^-16, with the effects its `// render-flags:`
# line names, and prints a markdown table beside the paper's frame rates
# (`// paper-fps:`). Timings exclude shader compilation (reported apart);
# the Mesa shader cache is off so compile times are honest.
# Usage: bench/paper_scenes.sh [CSGC] [SIZE] [BACKEND] [FLAG...]
# (FLAGs go to every render, e.g. `cpu --eval vm --precision float`).
set -euo pipefail
cd "$(dirname "$0")/.."
csgc=${1:-build/release/bin/csgc}
size=${2:-1024x1024}
backend=${3:-glsl}
extra=("${@:4}")
export MESA_SHADER_CACHE_DISABLE=true
out=$(mktemp -d)
echo "| scene | flags | paper fps (8800 GTX) | render ms | fps here | compile ms | capped rays |"
echo "|---|---|---:|---:|---:|---:|---:|"
for f in examples/paper/*.csg; do
  name=$(basename "$f" .csg)
  flags=$(sed -n 's|^// render-flags:[[:space:]]*||p' "$f" | head -1)
  fps=$(sed -n 's|^// paper-fps:[[:space:]]*||p' "$f" | head -1)
  # shellcheck disable=SC2086
  stats=$("$csgc" render "$f" -o "$out/$name.png" --size "$size" --backend "$backend" --stats $flags "${extra[@]}" 2>&1 >/dev/null)
  if [ "$backend" = glsl ]; then
    compile=$(sed -n 's|.*compile \([0-9.]*\) ms.*|\1|p' <<<"$stats")
    render=$(sed -n 's|.*render \([0-9.]*\) ms, readback \([0-9.]*\) ms.*|\1 \2|p' <<<"$stats" | awk '{print $1 + $2}')
  else
    compile=0
    render=$(sed -n 's|^reference: \([0-9.]*\) s.*|\1|p; s|^cpu ([^)]*): \([0-9.]*\) s.*|\1|p' <<<"$stats" |
             awk '{print $1 * 1000}')
  fi
  capped=$(sed -n 's|.*, \([0-9]*\) capped rays.*|\1|p' <<<"$stats")
  here=$(awk -v ms="$render" 'BEGIN { printf "%.2f", 1000 / ms }')
  echo "| $name | ${flags:--} | $fps | $render | $here | $compile | $capped |"
done
rm -rf "$out"
