#!/usr/bin/env bash
# Builds and runs every test suite: the dev build (all tests), the
# asan-ubsan build (all tests under AddressSanitizer + UBSan) and a short
# libFuzzer run of the parser. Run from anywhere; needs scripts/setup-deps.sh first.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

echo "== dev: build + ctest"
cmake --preset dev >/dev/null
cmake --build --preset dev -j "$jobs"
ctest --preset dev -j "$jobs"

echo "== asan-ubsan: build + ctest"
cmake --preset asan-ubsan >/dev/null
cmake --build --preset asan-ubsan -j "$jobs"
ctest --preset asan-ubsan -j "$jobs"

secs=${CSG_FUZZ_SECONDS:-30}
echo "== fuzz: the parser, then the whole compiler, ${secs} s each"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs" --target fuzz_parser fuzz_compile
for target in fuzz_parser fuzz_compile; do
  mkdir -p "build/fuzz/corpus-$target"
  "./build/fuzz/tests/fuzz/$target" -max_total_time="$secs" -timeout=5 -max_len=4096 \
    "build/fuzz/corpus-$target" tests/fuzz/corpus examples/paper
done
echo "all test suites passed"
