#!/usr/bin/env bash
# csgc bench at one epsilon (2^-16) per paper scene, each backend and cpu
# switch side by side in one run, as a markdown table of render ms (median
# of RUNS; glsl's is the draw, its compile apart). The rows are interleaved
# per scene so that load on a shared machine hits every column alike.
# Usage: [CONFIGS=...] scripts/cpu_bench.sh [CSGC] [SIZE] [RUNS] [SCENE...]   (default: every examples/paper scene)
set -euo pipefail
cd "$(dirname "$0")/.."
csgc=${1:-build/dev/bin/csgc}
size=${2:-256x256}
runs=${3:-1}
shift $(($# < 3 ? $# : 3))
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(examples/paper/*.csg)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
configs=("reference" "glsl" "cpu --no-region-cull" "cpu" "cpu --specialize on")
# CONFIGS="reference;cpu;embree;embree --no-packets" picks other columns (';'-separated).
[ -z "${CONFIGS:-}" ] || IFS=';' read -r -a configs <<< "$CONFIGS"
echo "| scene | $(printf '%s | ' "${configs[@]}")cpu / reference |"
echo "|---|$(printf -- '---:|%.0s' "${configs[@]}")---:|"
for f in "${scenes[@]}"; do
  name=$(basename "$f" .csg)
  row="| $name |"
  ref_ms='' cpu_ms=''
  for c in "${configs[@]}"; do
    # shellcheck disable=SC2086
    if "$csgc" bench "$f" --size "$size" --backend $c --eps-sweep 2^-16:2^-16 --runs "$runs" \
         --csv "$out/b.csv" --plot "$out/b.png" >/dev/null 2>&1 || [ -s "$out/b.csv" ]; then
      ms=$(awk -F, 'NR == 2 {print $3}' "$out/b.csv")
    else
      ms='?'
    fi
    rm -f "$out/b.csv"
    row+=" $ms |"
    [ "$c" = reference ] && ref_ms=$ms
    [ "$c" = cpu ] && cpu_ms=$ms
  done
  ratio=$(awk -v a="$cpu_ms" -v b="$ref_ms" 'BEGIN {if (b > 0) printf "%.2f", a / b; else print "?"}')
  echo "$row $ratio |"
done
