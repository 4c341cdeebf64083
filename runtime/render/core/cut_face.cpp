#include "runtime/render/core/cut_face.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace csg::render {

namespace {
bool on_face(const Span& s) { return s.face.x != 0 || s.face.y != 0 || s.face.z != 0; }
bool below_zero(ia::Interval<double> f) { return !f.is_empty() && f.hi < 0; }  // NaN compares false
}  // namespace

bool enters_solid(Field& field, const Ray& ray, const Span& span) {
  if (!on_face(span)) return false;
  const SegmentBox b = segment_box(ray, span.t0, span.t0);
  return below_zero(field.box(b.x, b.y, b.z));
}

void enters_solid(Field& field, std::span<const Ray> rays, std::span<const Span> spans, std::span<std::uint8_t> out) {
  if (spans.size() != rays.size() || out.size() != rays.size())
    throw std::invalid_argument("enters_solid: one span and one answer per ray");
  // Only the rays that enter by a face are evaluated, in one batch.
  thread_local std::vector<ia::Interval<double>> xs, ys, zs, fs;
  thread_local std::vector<std::size_t> which;
  xs.clear();
  ys.clear();
  zs.clear();
  which.clear();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    out[i] = 0;
    if (!on_face(spans[i])) continue;
    const SegmentBox b = segment_box(rays[i], spans[i].t0, spans[i].t0);
    xs.push_back(b.x);
    ys.push_back(b.y);
    zs.push_back(b.z);
    which.push_back(i);
  }
  if (which.empty()) return;
  fs.resize(which.size());
  field.boxes(BoxBatch<double>{xs, ys, zs}, fs);
  for (std::size_t k = 0; k < which.size(); ++k) out[which[k]] = below_zero(fs[k]) ? 1 : 0;
}

}  // namespace csg::render
