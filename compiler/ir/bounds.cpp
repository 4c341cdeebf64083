#include "compiler/ir/bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "compiler/ir/interpreter.hpp"

namespace csg::ir {
namespace {

using I = ia::Interval<double>;

// The field may be <= 0 somewhere in the cell. NaN bounds (maybe undefined
// there) keep it; an empty enclosure (undefined everywhere) drops it.
bool may_be_inside(I r) {
  if (std::isnan(r.lo) || std::isnan(r.hi)) return true;
  return !r.is_empty() && r.lo <= 0;
}

// One face is a bisection on its coordinate v: the slab of the region
// beyond v is either proven empty of f <= 0 (the face moves to v), or shown
// to hold a point with f <= 0, or not decided within the budget (either way
// the face stays out). Proving a whole slab empty at once is what keeps an
// infinite cylinder cheap: no cells are spent along it.
class FaceSearch {
 public:
  FaceSearch(BoxEvaluator<double>& eval, I t, std::span<const double> params, const Box3& region,
             const BoundsOptions& options, ProvenBounds& out)
      : eval_(eval), t_(t), params_(params), region_(region), options_(options), out_(out) {}

  enum class Slab { Empty, Holds, Undecided };

  // Whether any point of box may have f <= 0: a depth-first subdivision,
  // widest axis (relative to the region) first, that stops at a point it
  // proves inside (the centre of a kept cell whose value is <= 0).
  Slab classify(const Box3& box, std::size_t budget) {
    stack_.clear();
    std::size_t evals = 1;
    if (may_be_inside(eval(box))) stack_.push_back(box);
    while (!stack_.empty()) {
      const Box3 c = stack_.back();
      stack_.pop_back();
      Box3 centre{};
      for (int k = 0; k < 3; ++k) centre.lo[k] = centre.hi[k] = c.lo[k] * 0.5 + c.hi[k] * 0.5;
      const I v = eval(centre);
      if (!std::isnan(v.lo) && !std::isnan(v.hi) && !v.is_empty() && v.hi <= 0) return Slab::Holds;
      evals += 3;
      if (evals >= budget) return Slab::Undecided;
      int k = 0;
      for (int j = 1; j < 3; ++j)
        if (rel(c, j) > rel(c, k)) k = j;
      const double mid = c.lo[k] * 0.5 + c.hi[k] * 0.5;
      if (!(c.lo[k] < mid && mid < c.hi[k])) return Slab::Undecided;
      Box3 a = c, b = c;
      a.hi[k] = b.lo[k] = mid;
      const I fa = eval(a), fb = eval(b);
      const bool keep_a = may_be_inside(fa), keep_b = may_be_inside(fb);
      // The half more likely inside (lower enclosure) on top: a point is found sooner.
      const bool a_first = !keep_b || (keep_a && !(fb.lo < fa.lo));
      if (a_first) {
        if (keep_b) stack_.push_back(b);
        if (keep_a) stack_.push_back(a);
      } else {
        if (keep_a) stack_.push_back(a);
        stack_.push_back(b);
      }
    }
    return Slab::Empty;
  }

  // The face's coordinate: no point with f <= 0 lies beyond it.
  // An undecided slab only stops this pass from trying below it: once the
  // face has moved in, the slabs below are thinner, so passes repeat (at
  // most 6) while the face moves.
  double face(int axis, bool high) {
    const double tol = options_.rel_tol * (region_.hi[axis] - region_.lo[axis]);
    double out = high ? region_.hi[axis] : region_.lo[axis];  // proven: nothing beyond
    double holds = high ? region_.lo[axis] : region_.hi[axis];  // a point of the shape is beyond
    const std::size_t first = out_.evaluations;
    for (int pass = 0; pass < 6; ++pass) {
      const double start = out;
      double in = holds;
      for (int step = 0; step < 64 && std::abs(out - in) > tol; ++step) {
        if (out_.evaluations - first >= options_.max_evals_per_face) {
          out_.budget_exhausted = true;
          return out;
        }
        const double v = in * 0.5 + out * 0.5;
        if (v == in || v == out) break;
        Box3 slab = region_;
        (high ? slab.lo : slab.hi)[axis] = v;
        (high ? slab.hi : slab.lo)[axis] = out;
        switch (classify(slab, options_.max_evals_per_slab)) {
          case Slab::Empty: out = v; break;
          case Slab::Holds: in = holds = v; break;
          case Slab::Undecided:
            in = v;
            out_.budget_exhausted = true;
            break;
        }
      }
      if (out == start || std::abs(out - holds) <= tol) break;
    }
    return out;
  }

 private:
  double rel(const Box3& c, int k) const { return (c.hi[k] - c.lo[k]) / (region_.hi[k] - region_.lo[k]); }

  I eval(const Box3& c) {
    ++out_.evaluations;
    return eval_.eval(I{c.lo[0], c.hi[0]}, I{c.lo[1], c.hi[1]}, I{c.lo[2], c.hi[2]}, t_, params_);
  }

  BoxEvaluator<double>& eval_;
  I t_;
  std::span<const double> params_;
  const Box3& region_;
  const BoundsOptions& options_;
  ProvenBounds& out_;
  std::vector<Box3> stack_;
};

}  // namespace

Box3 default_bounds_region() { return Box3{{-1e3, -1e3, -1e3}, {1e3, 1e3, 1e3}}; }

const char* face_name(int axis, bool high) {
  static const char* const names[3][2] = {{"-x", "+x"}, {"-y", "+y"}, {"-z", "+z"}};
  return names[axis][high ? 1 : 0];
}

ProvenBounds prove_bounds(const Module& module, const Function& fn, I t, std::span<const double> params,
                          const Box3& region, const BoundsOptions& options) {
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(region.lo[k]) || !std::isfinite(region.hi[k]) || !(region.lo[k] < region.hi[k]))
      throw std::invalid_argument("prove_bounds: the region must be finite with lo < hi on every axis");
  std::vector<double> defaults;
  if (params.empty()) {
    defaults = default_params(module);
    params = defaults;
  }
  BoxEvaluator<double> eval(fn);
  ProvenBounds out;
  out.box = region;
  FaceSearch search(eval, t, params, region, options, out);
  if (search.classify(region, options.max_evals_per_slab) == FaceSearch::Slab::Empty) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    out.empty = true;
    out.box = Box3{{inf, inf, inf}, {-inf, -inf, -inf}};
    return out;
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (bool high : {false, true}) {
      const double v = search.face(axis, high);
      (high ? out.box.hi : out.box.lo)[axis] = v;
      if (v == (high ? region.hi : region.lo)[axis]) out.faces_reached |= 1u << (2 * axis + (high ? 1 : 0));
    }
  }
  return out;
}

}  // namespace csg::ir
