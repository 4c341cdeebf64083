#include "runtime/render/core/cut_face.hpp"

#include <algorithm>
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
  // One box around every entry point first: where the field is proven >= 0
  // over it, each point's enclosure (which holds the real value there too)
  // reaches 0 or above, and no ray can enter the solid. The same answers
  // as ray by ray, for one evaluation where the bounds are clear.
  if (which.size() > 1) {
    ia::Interval<double> hull[3] = {xs[0], ys[0], zs[0]};
    for (std::size_t k = 1; k < which.size(); ++k) {
      hull[0] = ia::Interval<double>::of(std::min(hull[0].lo, xs[k].lo), std::max(hull[0].hi, xs[k].hi));
      hull[1] = ia::Interval<double>::of(std::min(hull[1].lo, ys[k].lo), std::max(hull[1].hi, ys[k].hi));
      hull[2] = ia::Interval<double>::of(std::min(hull[2].lo, zs[k].lo), std::max(hull[2].hi, zs[k].hi));
    }
    const ia::Interval<double> f = field.box(hull[0], hull[1], hull[2]);
    if (!f.is_empty() && f.lo >= 0) return;  // NaN or empty: no conclusion
  }
  fs.resize(which.size());
  field.boxes(BoxBatch<double>{xs, ys, zs}, fs);
  for (std::size_t k = 0; k < which.size(); ++k) out[which[k]] = below_zero(fs[k]) ? 1 : 0;
}

}  // namespace csg::render
