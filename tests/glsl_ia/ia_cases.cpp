#include "tests/glsl_ia/ia_cases.hpp"

#include <algorithm>
#include <bit>

namespace csg::glsl_ia {
namespace {

// Edge cases as float bits (a hash bit flips the sign): zeros, denormals,
// FLT_MIN, FLT_MAX, inf; 1 2 1/2 3; k pi/2 for k = 1..7, 100 pi, 1000.5 pi;
// the sincos cut-offs 65536 and 6.25; exp overflow/underflow 88.72, 87.34,
// 103.97; e; 2^126 (division's clamp), 2^+-64, 1e-30; 1.5 1/3 8 27 pi/4 0.1
// 1e-7 4096 1e4 200; 2^23 (fract).
constexpr std::uint32_t kSpecial[48] = {
    0x00000000u, 0x80000000u, 0x00000001u, 0x00000002u, 0x007fffffu, 0x00400000u, 0x00800000u, 0x00800001u,
    0x7f7fffffu, 0x7f800000u, 0x3f800000u, 0x40000000u, 0x3f000000u, 0x40400000u, 0x3fc90fdbu, 0x40490fdbu,
    0x4096cbe4u, 0x40c90fdbu, 0x40fb53d1u, 0x412feddfu, 0x439d1463u, 0x4544729du, 0x47800000u, 0x461c4000u,
    0x40c80000u, 0x43480000u, 0x42b17218u, 0x42aeac50u, 0x42cff1aau, 0x402df854u, 0x7e800000u, 0x5f800000u,
    0x1f800000u, 0x0da24260u, 0x3fc00000u, 0x3eaaaaabu, 0x41000000u, 0x41d80000u, 0x3f490fdbu, 0x3dcccccdu,
    0x33d6bf95u, 0x45800000u, 0x4b000000u, 0x3f7fffffu, 0x40c90fdau, 0x3fc90fdau, 0x40490fdau, 0x00000000u};

}  // namespace

// Kept in step with the C++ below, line for line.
const char* const kCaseGlsl = R"(
const uint IA_CASE_SPECIAL[48] = uint[48](
    0x00000000u, 0x80000000u, 0x00000001u, 0x00000002u, 0x007fffffu, 0x00400000u, 0x00800000u, 0x00800001u,
    0x7f7fffffu, 0x7f800000u, 0x3f800000u, 0x40000000u, 0x3f000000u, 0x40400000u, 0x3fc90fdbu, 0x40490fdbu,
    0x4096cbe4u, 0x40c90fdbu, 0x40fb53d1u, 0x412feddfu, 0x439d1463u, 0x4544729du, 0x47800000u, 0x461c4000u,
    0x40c80000u, 0x43480000u, 0x42b17218u, 0x42aeac50u, 0x42cff1aau, 0x402df854u, 0x7e800000u, 0x5f800000u,
    0x1f800000u, 0x0da24260u, 0x3fc00000u, 0x3eaaaaabu, 0x41000000u, 0x41d80000u, 0x3f490fdbu, 0x3dcccccdu,
    0x33d6bf95u, 0x45800000u, 0x4b000000u, 0x3f7fffffu, 0x40c90fdau, 0x3fc90fdau, 0x40490fdau, 0x00000000u);
uint ia_case_hash(uint x) {
  x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
  return x;
}
uint ia_case_bits(uint id, uint slot) {
  uint h = ia_case_hash(id * 8u + slot + 0x9e3779b9u);
  uint g = ia_case_hash(h ^ 0x85ebca6bu);
  uint sign = (g & 1u) << 31;
  uint mode = h & 7u;
  uint m = g >> 9;
  uint special = IA_CASE_SPECIAL[(g >> 1) % 48u];
  if (mode <= 1u) return special ^ sign;
  if (mode == 2u) return uint(clamp(int(special & 0x7fffffffu) + int((g >> 7) % 9u) - 4, 0, 0x7f800000)) | sign;
  if (mode == 3u) return sign | (((h >> 3) % 255u) << 23) | m;
  if (mode <= 5u) return sign | ((123u + (h >> 3) % 9u) << 23) | m;
  return sign | ((103u + (h >> 3) % 49u) << 23) | m;
}
int ia_case_key(uint b) { return (b & 0x80000000u) != 0u ? -int(b & 0x7fffffffu) : int(b); }
float ia_case_bound(uint id, uint slot) { return uintBitsToFloat(ia_case_bits(id, slot)); }
vec2 ia_case_interval(uint id, uint slot) {
  uint a = ia_case_bits(id, 2u * slot), b = ia_case_bits(id, 2u * slot + 1u);
  if (ia_case_key(b) < ia_case_key(a)) { uint c = a; a = b; b = c; }
  if ((ia_case_hash(id * 8u + slot + 0x632be5abu) & 7u) == 0u) b = a;
  if (a == 0x7f800000u) a = 0x7f7fffffu;
  if (b == 0xff800000u) b = 0xff7fffffu;
  return vec2(uintBitsToFloat(a), uintBitsToFloat(b));
}
int ia_case_int(uint id, uint slot, int n) { return int(ia_case_hash(id * 8u + slot + 0x1b873593u) % uint(n)); }
)";

std::uint32_t case_hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

namespace {

std::uint32_t case_bits(std::uint32_t id, std::uint32_t slot) {
  const std::uint32_t h = case_hash(id * 8u + slot + 0x9e3779b9u);
  const std::uint32_t g = case_hash(h ^ 0x85ebca6bu);
  const std::uint32_t sign = (g & 1u) << 31;
  const std::uint32_t mode = h & 7u;
  const std::uint32_t m = g >> 9;
  const std::uint32_t special = kSpecial[(g >> 1) % 48u];
  if (mode <= 1u) return special ^ sign;
  if (mode == 2u) {
    const int mag = std::clamp(static_cast<int>(special & 0x7fffffffu) + static_cast<int>((g >> 7) % 9u) - 4, 0,
                               0x7f800000);
    return static_cast<std::uint32_t>(mag) | sign;
  }
  if (mode == 3u) return sign | (((h >> 3) % 255u) << 23) | m;
  if (mode <= 5u) return sign | ((123u + (h >> 3) % 9u) << 23) | m;
  return sign | ((103u + (h >> 3) % 49u) << 23) | m;
}

int case_key(std::uint32_t b) {
  return (b & 0x80000000u) != 0u ? -static_cast<int>(b & 0x7fffffffu) : static_cast<int>(b);
}

}  // namespace

float case_bound(std::uint32_t id, std::uint32_t slot) { return std::bit_cast<float>(case_bits(id, slot)); }

void case_interval(std::uint32_t id, std::uint32_t slot, float& lo, float& hi) {
  std::uint32_t a = case_bits(id, 2u * slot), b = case_bits(id, 2u * slot + 1u);
  if (case_key(b) < case_key(a)) std::swap(a, b);
  if ((case_hash(id * 8u + slot + 0x632be5abu) & 7u) == 0u) b = a;
  if (a == 0x7f800000u) a = 0x7f7fffffu;
  if (b == 0xff800000u) b = 0xff7fffffu;
  lo = std::bit_cast<float>(a);
  hi = std::bit_cast<float>(b);
}

int case_int(std::uint32_t id, std::uint32_t slot, int n) {
  return static_cast<int>(case_hash(id * 8u + slot + 0x1b873593u) % static_cast<std::uint32_t>(n));
}

}  // namespace csg::glsl_ia
