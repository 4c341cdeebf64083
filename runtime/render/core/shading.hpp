#pragma once
// The shading terms of docs/rendering.md ("Shading"): the light, the
// environment and Blinn-Phong, in linear RGB.
#include "runtime/render/core/camera.hpp"
#include "runtime/render/core/scene.hpp"

namespace csg::render {

// normalize(-0.35 right + 0.6 up' - 0.7 forward).
Vec3 light_direction(const CameraFrame& frame);
// mix(horizon, zenith, clamp(0.5 + 0.5 d.y, 0, 1)).
Vec3 environment(Vec3 d);
Vec3 reflect(Vec3 d, Vec3 n);
// c (0.12 + 0.88 max(n.L, 0) vis) + k_s max(n.H, 0)^shininess vis, H = normalize(L - d).
Vec3 blinn_phong(const Material& m, Vec3 n, Vec3 d, Vec3 light, double vis);

}  // namespace csg::render
