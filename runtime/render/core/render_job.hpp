#pragma once
// How to render a scene: the camera, the bisection epsilon, time, param
// values and effects. The scene itself reaches a renderer as a Field (or, for
// the GL renderer, an emitted program) and a SceneDesc. Every backend takes
// the same job and must produce the same hit mask and depth (up to epsilon):
// docs/rendering.md.
#include <vector>

#include "runtime/render/core/camera.hpp"

namespace csg::render {

struct Effects {
  bool shadows = false;
  int reflections = 0;      // reflection rays per pixel chain (0: environment lookup only)
  double transparency = 0;  // 0: opaque; else the alpha of every surface without its own
};

struct RenderJob {
  int width = 512, height = 512;
  Camera camera;
  double eps = 0x1p-16;         // absolute, in scene units along the unit ray
  double shadow_eps = 0x1p-10;  // coarser for shadow rays
  int max_steps = 20000;        // interval evaluations per ray before the cap answer
  double t = 0;                 // time
  std::vector<double> params;   // every param, in SceneDesc::params order (empty: the defaults)
  Effects effects;
  // false: the bounds cut solids, a primary ray entering the box where f < 0
  // hits the box face (docs/rendering.md, step 1); true: they only clip rays,
  // which then see inside the solid (`--open-bounds`).
  bool open_bounds = false;
};

}  // namespace csg::render
