#pragma once
// Bounds proven by interval subdivision (docs/bounds.md): the hull of every
// point of a region where a scene's field may be <= 0, found face by face by
// a best-first search over the interpreter's sound double box evaluation.
// The driver uses it for scenes that declare no bounds; the Embree
// renderer's object boxes come from the same function.
#include <cstddef>
#include <span>

#include "compiler/ir/ir.hpp"
#include "csg/interval.hpp"

namespace csg::ir {

struct Box3 {
  double lo[3], hi[3];
};

// Where the search starts for a scene that declares no bounds: [-1e3, 1e3]^3.
Box3 default_bounds_region();

struct BoundsOptions {
  // A face is settled by a kept cell at most rel_tol x (the region's width on
  // that axis) wide on that axis.
  double rel_tol = 0x1p-20;
  // Box evaluations allowed to decide one slab (whether the part of the
  // region beyond a candidate face holds f <= 0); undecided, the face stays
  // out there: sound, looser, and budget_exhausted is set.
  std::size_t max_evals_per_slab = 1000;
  // And per face, all slabs together (a slab started may finish past it).
  std::size_t max_evals_per_face = 20000;
};

// Faces of a box, as bits of ProvenBounds::faces_reached: -x, +x, -y, +y, -z, +z.
enum Face : unsigned { kMinusX = 1, kPlusX = 2, kMinusY = 4, kPlusY = 8, kMinusZ = 16, kPlusZ = 32 };
const char* face_name(int axis, bool high);  // "-x", "+x", ...

struct ProvenBounds {
  // Empty: no point of the region has f <= 0; box is then the empty box
  // (lo = +inf, hi = -inf on every axis).
  bool empty = false;
  Box3 box{};                  // every point of the region with f <= 0 lies in it
  unsigned faces_reached = 0;  // faces where the box is the region's own: the shape may go on beyond
  bool budget_exhausted = false;
  std::size_t evaluations = 0;
};

// Proves a box for fn's field over `region` at time t (an interval: a box for
// every t in it) and the given params (empty: the module's defaults).
// Throws std::invalid_argument on a region that is not finite with lo < hi.
ProvenBounds prove_bounds(const Module& module, const Function& fn, ia::Interval<double> t,
                          std::span<const double> params, const Box3& region, const BoundsOptions& options = {});

}  // namespace csg::ir
