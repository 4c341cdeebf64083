#pragma once
// The harness's inputs: one case per fragment, made from the fragment's index
// by integer hashing only, once in GLSL (kCaseGlsl) and once here, so both
// sides agree bit for bit without uploading a table. Bounds mix edge cases
// (zeros of both signs, denormals, FLT_MIN/MAX, infinities, the critical
// points of sin, cos, tan, pow, atan2) with their neighbours and random floats.
#include <cstdint>

namespace csg::glsl_ia {

// GLSL: `uint ia_case_hash(uint)`, `float ia_case_bound(uint id, uint slot)`,
// `vec2 ia_case_interval(uint id, uint slot)`, `int ia_case_int(uint id, uint slot, int n)`.
extern const char* const kCaseGlsl;

std::uint32_t case_hash(std::uint32_t x);
float case_bound(std::uint32_t id, std::uint32_t slot);
// Bounds from slots 2 slot and 2 slot + 1, ordered by value (denormals kept
// apart by their bits); every eighth a single point.
void case_interval(std::uint32_t id, std::uint32_t slot, float& lo, float& hi);
// A small integer in [0, n) from slot `slot`.
int case_int(std::uint32_t id, std::uint32_t slot, int n);

}  // namespace csg::glsl_ia
