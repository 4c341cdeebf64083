#pragma once
// Hand-written programs that honor docs/glsl-interface.md, for testing the
// GL pipeline without the GLSL backend.
namespace csg::render::gl::testing {

inline constexpr const char* kFullScreenVertex = R"(#version 450 core
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

inline constexpr const char* kOutputs = R"(
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal_depth;
layout(location = 2) out float o_material;
layout(location = 3) out float o_steps;
)";

// Every output a function of the pixel (column i, row j from the top), with
// misses (+inf depth, material -1) and capped rays (negative steps) mixed in.
inline constexpr const char* kPatternBody = R"(
uniform vec2 u_resolution;
void main() {
  int i = int(gl_FragCoord.x);
  int j = int(u_resolution.y) - 1 - int(gl_FragCoord.y);
  int id = j * int(u_resolution.x) + i;
  bool miss = (i + j) % 3 == 0;
  o_color = vec4(float(i), float(j), float(id), 0.25);
  o_normal_depth = vec4(intBitsToFloat(0x3f800001 + id), -float(j), 0.375,
                        miss ? uintBitsToFloat(0x7f800000u) : float(id) * 0.5 + 0.125);
  o_material = miss ? -1.0 : float(id % 7);
  o_steps = id % 5 == 0 ? -float(id) - 1.0 : float(id);
}
)";

// The unit sphere at the origin, hit analytically along the camera rays of
// docs/rendering.md; rays whose hit normal points up report a capped count.
inline constexpr const char* kSphereBody = R"(
uniform vec2 u_resolution;
uniform vec3 u_eye, u_right, u_up, u_forward;
uniform float u_tan_half_fov;
void main() {
  vec2 ndc = 2.0 * gl_FragCoord.xy / u_resolution - 1.0;
  vec3 d = normalize(u_forward + ndc.x * u_tan_half_fov * u_resolution.x / u_resolution.y * u_right +
                     ndc.y * u_tan_half_fov * u_up);
  float b = dot(u_eye, d);
  float disc = b * b - (dot(u_eye, u_eye) - 1.0);
  o_color = vec4(0.5, 0.6, 0.7, 0.0);
  o_normal_depth = vec4(0.0, 0.0, 0.0, uintBitsToFloat(0x7f800000u));
  o_material = -1.0;
  o_steps = 3.0;
  if (disc >= 0.0) {
    float t = -b - sqrt(disc);
    vec3 n = normalize(u_eye + t * d);
    o_color = vec4(0.5 + 0.5 * n, 1.0);
    o_normal_depth = vec4(n, t);
    o_material = 2.0;
    o_steps = n.y > 0.9 ? -7.0 : 7.0;
  }
}
)";

}  // namespace csg::render::gl::testing
