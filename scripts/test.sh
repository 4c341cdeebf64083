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
echo "== fuzz: the parser, the whole compiler, then .vm files, ${secs} s each"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs" --target fuzz_parser fuzz_compile fuzz_vm
# Seeds: the kept corpus (tests/fuzz/corpus/TARGET, minimized by
# scripts/fuzz-corpus.sh), the malformed catalogue and the examples. New
# finds go to build/fuzz/corpus-TARGET (the first directory), never the repo.
# A hang is an input over the timeout: 5 s for the parser; 30 s for the whole
# compiler, whose seed examples/hyperfun/arrays.csg (a 200-segment convolution
# curve through every pass, GLSL and C++) takes 6-12 s under the fuzzer's
# instrumentation.
for target in fuzz_parser fuzz_compile; do
  finds="build/fuzz/corpus-$target"
  mkdir -p "$finds"
  timeout=5
  [ "$target" = fuzz_compile ] && timeout=30
  "./build/fuzz/tests/fuzz/$target" -max_total_time="$secs" -timeout="$timeout" -max_len=4096 \
    -dict=tests/fuzz/csg.dict "$finds" "tests/fuzz/corpus/${target#fuzz_}" tests/malformed examples
done
# .vm files: seeded with their own catalogue and the models of tests/data/vm.
mkdir -p build/fuzz/corpus-fuzz_vm
./build/fuzz/tests/fuzz/fuzz_vm -max_total_time="$secs" -timeout=5 -max_len=4096 -dict=tests/fuzz/vm.dict \
  build/fuzz/corpus-fuzz_vm tests/fuzz/corpus/vm tests/malformed/vm tests/data/vm
# The fuzzing build skips glslangValidator (a process per run); the dev
# replay validates every shader of the new finds.
find build/fuzz/corpus-fuzz_compile -type f -print0 | xargs -0 -r ./build/dev/tests/fuzz/fuzz_compile_replay
echo "all test suites passed"
