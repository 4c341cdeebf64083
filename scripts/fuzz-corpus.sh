#!/usr/bin/env bash
# Folds what fuzzing found (build/fuzz/corpus-TARGET, written by scripts/test.sh)
# into the kept corpus tests/fuzz/corpus/TARGET, minimized with libFuzzer's
# -merge=1: only inputs that add coverage stay (edges only, -use_counters=0:
# hit-count buckets would keep several times more files), so the next CI run
# starts where this one left off without the corpus growing. Run after test.sh (or
# after fuzzing longer: CSG_FUZZ_SECONDS=600 scripts/test.sh), then commit.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)" --target fuzz_parser fuzz_compile
for target in fuzz_parser fuzz_compile; do
  kept="tests/fuzz/corpus/${target#fuzz_}"
  merged="build/fuzz/merged-$target"
  rm -rf "$merged" && mkdir -p "$merged" "$kept" "build/fuzz/corpus-$target"
  # The seeds test.sh always passes start the merge and leave after it: the
  # kept corpus holds only what they do not already cover.
  for seed in tests/malformed/*.csg $(find examples -name '*.csg'); do
    cp "$seed" "$merged/seed-$(echo "$seed" | tr / _)"
  done
  "./build/fuzz/tests/fuzz/$target" -merge=1 -use_counters=0 -timeout=5 -max_len=4096 \
    "$merged" "$kept" "build/fuzz/corpus-$target"
  rm -f "$merged"/seed-*
  rm -rf "$kept" && mv "$merged" "$kept"
  echo "$kept: $(find "$kept" -type f | wc -l) files, $(du -sh "$kept" | cut -f1)"
done
