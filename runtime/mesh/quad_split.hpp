#pragma once
// How a dual-contouring quad becomes two triangles (docs/mesh.md, "Faces").
#include <array>

namespace csg::mesh {

double triangle_area(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c);

// Whether the quad q0 q1 q2 q3 splits along q0-q2 (else q1-q3): the shorter
// diagonal, which follows a crease, unless that split's smaller triangle is
// under a tenth of the other split's. Four points not on one line never make
// both splits degenerate, so the chosen triangles never have zero area.
bool split_on_first_diagonal(const std::array<double, 3>& q0, const std::array<double, 3>& q1,
                             const std::array<double, 3>& q2, const std::array<double, 3>& q3);

}  // namespace csg::mesh
