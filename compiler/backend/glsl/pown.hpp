#pragma once
// Interval x^n for one literal n as straight-line GLSL: the backend emits
// `vec2 ipown_N(vec2 x)` only for the exponents a scene uses, so the shader
// holds just the products each needs and no loop (docs/glsl-backend.md).
#include <cstdint>
#include <set>
#include <string>

namespace csg::backend::glsl {

// "ipown_" + n, the function the interval code calls for x^n (0 <= n <= 0x3fffffff).
std::string pown_function_name(std::int64_t n);
// Its definition (needs the prelude section "ipown_chain"); throws InternalError out of range.
std::string pown_function(std::int64_t n);
// The exponents of the ipown_N named in `calls` (names from called_names).
std::set<std::int64_t> pown_exponents(const std::set<std::string>& calls);

}  // namespace csg::backend::glsl
