#!/usr/bin/env bash
# Shader compile time (compile + link + llvmpipe's JIT on a one-pixel draw,
# as `csgc render --stats` reports it) of every paper scene with the effects
# its `// render-flags:` line names, as a markdown table. The image is tiny:
# compile time does not depend on it. The Mesa shader cache is off.
# Usage: scripts/glsl_compile_times.sh [CSGC] [RUNS]   (the median of RUNS)
set -euo pipefail
cd "$(dirname "$0")/.."
csgc=${1:-build/dev/bin/csgc}
runs=${2:-3}
export MESA_SHADER_CACHE_DISABLE=true
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| scene | flags | compile ms (median of $runs) | fragment shader bytes |"
echo "|---|---|---:|---:|"
for f in examples/paper/*.csg; do
  name=$(basename "$f" .csg)
  flags=$(sed -n 's|^// render-flags:[[:space:]]*||p' "$f" | head -1)
  times=()
  for _ in $(seq "$runs"); do
    # shellcheck disable=SC2086
    stats=$("$csgc" render "$f" -o "$out/$name.png" --size 16x16 --backend glsl --stats $flags 2>&1 >/dev/null)
    times+=("$(sed -n 's|.*compile \([0-9.]*\) ms.*|\1|p' <<<"$stats")")
  done
  median=$(printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
  # shellcheck disable=SC2086
  if "$csgc" compile "$f" --emit glsl $flags -o "$out/$name.frag" 2>/dev/null; then
    bytes=$(wc -c <"$out/$name.frag")
  else
    bytes='?'  # a render flag that compile does not take
  fi
  echo "| $name | ${flags:--} | $median | $bytes |"
done
