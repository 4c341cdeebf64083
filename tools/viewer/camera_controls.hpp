#pragma once
// Orbit, pan and zoom about the camera's `at` point (the viewer's mouse and
// keys, and the script's `orbit DX DY`).
#include "runtime/render/core/camera.hpp"

namespace csg::viewer {

// Turns the eye about `at`: dx degrees about up (positive: the eye moves
// right), then dy degrees towards up (stopping short of the pole).
void orbit(render::Camera& c, double dx_deg, double dy_deg);
// Moves eye and at together by dx, dy pixels of a width x height view.
void pan(render::Camera& c, double dx_px, double dy_px, int width, int height);
// Scales the eye's distance from at (and the ortho width) by `factor`.
void zoom(render::Camera& c, double factor);

}  // namespace csg::viewer
