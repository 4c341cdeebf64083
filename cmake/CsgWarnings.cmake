# Warnings, sanitizers and floating-point rules travel as INTERFACE targets that
# every project target links; nothing is set globally.
add_library(csg_warnings INTERFACE)
target_compile_options(csg_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Wunused -Woverloaded-virtual -Wconversion -Wsign-conversion
  -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  -Werror=switch -Werror
  # GCC 12 at -O3 reports impossible std::string copies (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# Interval code must not be contracted into FMA or reassociated: its error
# bounds assume each operation rounds once.
add_library(csg_strict_fp INTERFACE)
target_compile_options(csg_strict_fp INTERFACE -ffp-contract=off -fno-fast-math)

# UBSan findings are fatal (-fno-sanitize-recover=all) in both the fuzz and
# the sanitizer builds: a report that lets the run go on would pass a test.
add_library(csg_sanitize INTERFACE)
set(CSG_FUZZ_COMPILE_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
if(CSG_BUILD_FUZZ)
  # Coverage instrumentation for the libFuzzer targets in every library.
  target_compile_options(csg_sanitize INTERFACE ${CSG_FUZZ_COMPILE_FLAGS})
endif()
if(CSG_SANITIZE)
  target_compile_options(csg_sanitize INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(csg_sanitize INTERFACE -fsanitize=address,undefined)
endif()

# The common bundle for project targets.
add_library(csg_defaults INTERFACE)
target_link_libraries(csg_defaults INTERFACE csg_warnings csg_strict_fp csg_sanitize)
