#!/usr/bin/env bash
# Mutation check: applies each deliberate fault below, one at a time, to a
# copy of this tree, rebuilds only the targets it lists, runs only the tests
# it lists and reports whether they caught it (failed). Every fault must be
# caught; the exit status is 0 only then. Not part of ctest or CI.
#
#   scripts/mutate.sh [--list] [--no-baseline] [FAULT...]
#
# The copy lives in $CSG_MUTATE_DIR (default /tmp/csgc-mutate) with its own
# build/dev; ccache (when installed; base dir set to the copy) makes its
# first build cheap, later runs rebuild only what changed. Before the faults
# the listed tests run once on the unmutated copy (the baseline): a test that
# already fails there catches nothing. --no-baseline skips that.
#
# Adding a fault: one `fault` line below. Its text must occur exactly once in
# the file (the script refuses a stale fault; $'..\n..' spans lines when one
# line is not unique); the targets are the test
# binaries that see the file; the tests are ctest arguments (-L label or
# -R regex). A fault no listed test catches is reported SURVIVED: fix the
# tests, not the fault.
set -euo pipefail -f  # -f: the ctest selections are regexes, never globs

src=$(cd "$(dirname "$0")/.." && pwd)
work=${CSG_MUTATE_DIR:-/tmp/csgc-mutate}
copy="$work/tree"
logs="$work/logs"
jobs=${CSG_MUTATE_JOBS:-2}

names=() files=() froms=() tos=() targets=() tests=()
# fault NAME FILE TEXT REPLACEMENT "BUILD TARGETS" "CTEST ARGS"
fault() {
  names+=("$1") files+=("$2") froms+=("$3") tos+=("$4") targets+=("$5") tests+=("$6")
}

# Inward rounding in a C++ interval op: add's lower bound rounded up.
fault cpp_add_inward runtime/include/csg/interval/core.hpp \
  'return {detail::down_sum(x.lo + y.lo), detail::up_sum(x.hi + y.hi)};' \
  'return {detail::up_sum(x.lo + y.lo), detail::up_sum(x.hi + y.hi)};' \
  "test_interval" "-L ^interval$"
# Inward (no) rounding in a GLSL prelude op: iadd's lower bound unrounded.
# Caught by the GLSL interval containment harness (label glsl_ia).
fault glsl_add_unrounded compiler/backend/glsl/prelude/ia_core.glsl \
  'return vec2(ia_sum_dn(lo, a.x, b.x), ia_sum_up(hi, a.y, b.y));' \
  'return vec2(lo, ia_sum_up(hi, a.y, b.y));' \
  "glsl_ia_test" "-L ^glsl_ia$"
# A two-part sin/cos reduction (k * P3 dropped): near k pi/2 the remainder
# loses its relative accuracy, which the point-error tests must see.
fault poly_reduction_two_parts runtime/include/csg/interval/poly_elementary.hpp \
  'mul(k, like(x, kP2))), mul(k, like(x, kP3)));' \
  'mul(k, like(x, kP2))), like(x, 0.0));' \
  "test_interval" "-R ^PolyElementary"
# A sign error in a rewrite rule: x * -1 -> x instead of -x.
fault rule_mul_minus_one compiler/passes/simplify.cpp \
  $'else if (is_const(fn, b, -1.0)) unary(Op::Neg, a);\n        else if (is_const(fn, a, -1.0))' \
  $'else if (is_const(fn, b, -1.0)) alias(a);\n        else if (is_const(fn, a, -1.0))' \
  "csg_passes_tests" "-L ^passes$"
# A dropped branch in select's hull: Unknown keeps only the first branch.
fault select_hull_drops_branch runtime/include/csg/interval/misc.hpp \
  'return c == Tri::True ? a : (c == Tri::False ? b : hull(a, b));' \
  'return c == Tri::True ? a : (c == Tri::False ? b : a);' \
  "test_interval" "-L ^interval$"
# An off-by-one in the GLSL bisection depth: segments sized for one level
# deeper than they are, so the walk covers only the near half of each ray.
fault bisection_depth_off_by_one runtime/render/gl/glsl/render_ray.glsl \
  'float q = float(k) * exp2(-float(depth));' \
  'float q = float(k) * exp2(-float(depth + 1));' \
  "conformance_test" "-R ^Backends/(Extremes|Analytic)\\..*/glsl"
# A wrong side recorded in the 8-lane box pass: min's operand 0 taken where
# the operands merely overlap, which a specialization from the batch trusts.
fault lane_choice_min_overlap compiler/eval/vm_boxes8.cpp \
  'const M8 first = defined & (min ? le(a.hi, b.lo) : le(b.hi, a.lo));' \
  'const M8 first = defined & (min ? le(b.lo, a.hi) : le(b.hi, a.lo));' \
  "csg_eval_tests" "-L ^eval$"

usage() { sed -n '2,/^set /p' "$0" | sed -n 's/^# \{0,1\}//p'; }
baseline=1
selected=()
for arg in "$@"; do
  case "$arg" in
    --list) for i in "${!names[@]}"; do printf '%-28s %s  [%s]\n' "${names[$i]}" "${files[$i]}" "${tests[$i]}"; done; exit 0 ;;
    --no-baseline) baseline=0 ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "unknown option $arg" >&2; usage >&2; exit 2 ;;
    *) selected+=("$arg") ;;
  esac
done
run=()
for i in "${!names[@]}"; do
  if [[ ${#selected[@]} -eq 0 ]] || printf '%s\n' "${selected[@]}" | grep -qx "${names[$i]}"; then run+=("$i"); fi
done
for s in "${selected[@]}"; do
  printf '%s\n' "${names[@]}" | grep -qx "$s" || { echo "no fault named $s (see --list)" >&2; exit 2; }
done

# ---- the copy: the working tree's files (tracked and untracked, not ignored), mtimes kept ----
# Only files that differ are copied (a fresh mtime: ninja rebuilds what they
# touch, including what the last run's restored faults left built).
mkdir -p "$copy" "$logs"
(cd "$src" && git ls-files -co --exclude-standard -z) | python3 -c '
import filecmp, os, shutil, sys
src, copy = sys.argv[1:]
want = {p for p in sys.stdin.read().split("\0") if p and os.path.isfile(os.path.join(src, p))}
for p in sorted(want):
    a, b = os.path.join(src, p), os.path.join(copy, p)
    if not os.path.isfile(b) or not filecmp.cmp(a, b, shallow=False):
        os.makedirs(os.path.dirname(b), exist_ok=True)
        shutil.copyfile(a, b)
        shutil.copymode(a, b)
for root, dirs, fs in os.walk(copy):
    rel = os.path.relpath(root, copy)
    if rel == "build":
        dirs[:] = []
        continue
    for f in fs:
        if os.path.normpath(os.path.join(rel, f)) not in want:
            os.remove(os.path.join(root, f))
' "$src" "$copy"
if command -v ccache >/dev/null; then  # a rebuild per fault: cache what did not change
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache CCACHE_NOHASHDIR=1
fi
export CCACHE_BASEDIR="$copy"  # paths relative to the copy: hits from the worktree's builds
(cd "$copy" && cmake --preset dev >"$logs/configure.log" 2>&1) ||
  { echo "configure failed: $logs/configure.log" >&2; exit 1; }

build() {  # "TARGET..."
  local t=() x
  for x in $1; do t+=(--target "$x"); done
  (cd "$copy" && cmake --build --preset dev -j "$jobs" "${t[@]}")
}
# The listed targets this tree does not define (a test suite not there yet).
missing_targets() {
  local x known
  known=$(cd "$copy/build/dev" && ninja -t targets all | sed 's/:.*//')
  for x in $1; do grep -qx "$x" <<<"$known" || echo "$x"; done
}
# The number of tests a selection names (0: nothing would catch the fault).
count_tests() {
  # shellcheck disable=SC2086
  (cd "$copy/build/dev" && ctest -N $1 | sed -n 's/^Total Tests: //p')
}
run_tests() {
  # shellcheck disable=SC2086
  (cd "$copy/build/dev" && ctest -j "$jobs" --timeout 300 --output-on-failure $1)
}

if [[ $baseline -eq 1 ]]; then
  echo "== baseline (no fault)"
  declare -A seen=()
  for i in "${run[@]}"; do
    key="${targets[$i]}|${tests[$i]}"
    [[ -n ${seen[$key]:-} ]] && continue
    seen[$key]=1
    log="$logs/baseline-${names[$i]}.log"
    missing=$(missing_targets "${targets[$i]}")
    if [[ -n $missing ]]; then echo "   ${tests[$i]}: no target" $missing; continue; fi
    build "${targets[$i]}" >"$log" 2>&1 || { echo "baseline build failed: $log" >&2; exit 1; }
    n=$(count_tests "${tests[$i]}")
    if [[ ${n:-0} -eq 0 ]]; then echo "   ${tests[$i]}: no such tests"; continue; fi
    run_tests "${tests[$i]}" >>"$log" 2>&1 || { echo "baseline fails (${tests[$i]}): $log" >&2; exit 1; }
    echo "   ${tests[$i]}: $n tests pass"
  done
fi

status=0
results=()
for i in "${run[@]}"; do
  name=${names[$i]} file=${files[$i]} log="$logs/${names[$i]}.log"
  echo "== $name: $file"
  # Apply: the exact text, exactly once.
  if ! python3 - "$copy/$file" "${froms[$i]}" "${tos[$i]}" <<'EOF'
import sys
path, old, new = sys.argv[1:]
text = open(path).read()
n = text.count(old)
if n != 1:
    sys.exit(f"{path}: the fault's text occurs {n} times (want 1)")
open(path, "w").write(text.replace(old, new))
EOF
  then
    results+=("STALE       $name (its text is not in $file once: update the fault)"); status=1
    continue
  fi
  verdict=""
  missing=$(missing_targets "${targets[$i]}")
  if [[ -n $missing ]]; then
    verdict="NOT CAUGHT  $name (no target $(echo $missing) in this tree, so no test runs ${tests[$i]})"; status=1
  elif ! build "${targets[$i]}" >"$log" 2>&1; then
    verdict="NOT BUILT   $name (the mutant does not compile: $log)"; status=1
  else
    n=$(count_tests "${tests[$i]}")
    if [[ ${n:-0} -eq 0 ]]; then
      verdict="NOT CAUGHT  $name (no test matches ${tests[$i]})"; status=1
    elif run_tests "${tests[$i]}" >>"$log" 2>&1; then
      verdict="SURVIVED    $name (${tests[$i]}: $n tests pass with the fault: $log)"; status=1
    else
      failed=$(sed -n 's/.*, \([0-9]*\) tests failed out of .*/\1/p' "$log" | tail -1)
      verdict="caught      $name (${tests[$i]}: ${failed:-some} of $n tests fail)"
    fi
  fi
  results+=("$verdict")
  # Restore the original (a fresh mtime: the next build sees it).
  cp "$src/$file" "$copy/$file"
  touch "$copy/$file"
done

echo
echo "== mutation check ($copy)"
printf '%s\n' "${results[@]}"
exit $status
