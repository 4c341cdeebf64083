#pragma once
// The dual-contouring vertex of one cell: the point that best fits the
// tangent planes at its edge crossings (a QEF), solved by a truncated
// eigen-decomposition so flat and edge-like cells fall back toward the mass
// point along their free directions while corners stay sharp.
#include <array>
#include <vector>

namespace csg::mesh {

struct Plane {
  std::array<double, 3> point;   // an edge crossing
  std::array<double, 3> normal;  // unit, or zero when unknown
};

// The minimizer of sum (n.(x - p))^2 nearest the planes' mass point, with
// eigenvalues under `rel_cutoff` times the largest dropped; `planes` non-empty.
std::array<double, 3> solve_qef(const std::vector<Plane>& planes, double rel_cutoff = 0.1);

}  // namespace csg::mesh
