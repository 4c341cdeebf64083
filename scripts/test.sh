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

echo "== fuzz: parser, ${CSG_FUZZ_SECONDS:-30} s"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs" --target fuzz_parser
mkdir -p build/fuzz/corpus
./build/fuzz/tests/fuzz/fuzz_parser -max_total_time="${CSG_FUZZ_SECONDS:-30}" -timeout=2 \
  -max_len=4096 build/fuzz/corpus tests/fuzz/corpus
echo "all test suites passed"
