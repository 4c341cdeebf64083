#pragma once
// What to render: one scene of a compiled module, the camera, the bisection
// epsilon and the effects. Every backend takes the same job and must produce
// the same hit mask and depth (up to epsilon): docs/rendering.md.
#include <vector>

#include "compiler/ir/ir.hpp"
#include "runtime/render/camera.hpp"

namespace csg::render {

struct Effects {
  bool shadows = false;
  int reflections = 0;      // reflection rays per pixel chain (0: environment lookup only)
  double transparency = 0;  // 0: opaque; else the alpha of every surface without its own
};

struct RenderJob {
  const ir::Module* module = nullptr;
  const ir::Function* scene = nullptr;
  int width = 512, height = 512;
  Camera camera;
  double eps = 0x1p-16;         // absolute, in scene units along the unit ray
  double shadow_eps = 0x1p-10;  // coarser for shadow rays
  int max_steps = 20000;        // interval evaluations per ray before the cap answer
  double t = 0;                 // time
  std::vector<double> params;   // every param, in Module::params order
  Effects effects;
};

}  // namespace csg::render
