#pragma once
// The primary rays of one tile: region culling over the quadtree x depth
// subdivision of (tile, depth segment), then per-ray bisection in 8-lane
// packets at the leaves, near to far. A leaf's rays wait in a queue with
// the next leaves' (of other rays, on the same Field) so that the packets'
// lanes refill from all of them.
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "runtime/render/core/camera.hpp"
#include "runtime/render/core/field.hpp"
#include "runtime/render/cpu/packet_caster.hpp"
#include "runtime/render/cpu/render_cpu.hpp"

namespace csg::render::cpu {

struct TileRay {
  Ray ray;
  bool in_bounds = false;  // the ray meets the bounds on [t0, t1]
  double t0 = 0, t1 = 0;
  std::int64_t evals = 0;  // interval evaluations spent (the cap counts these)
  bool done = false;       // hit, capped, or every segment dropped
  bool queued = false;     // its leaf segment waits in the queue (done is not known yet)
  bool hit = false, capped = false;
  double t = 0;
  Vec3 face{};  // non-zero: the hit is a cut face of the bounds (decided before the cast: done)
};

class TileCaster {
 public:
  TileCaster(const CpuOptions& options, double eps, std::int64_t max_steps, CpuStats& stats);
  // rays: w x h, row-major; each ray's span already clipped (a ray already
  // done, such as a cut face's, is left as it is).
  void cast(Field& field, std::vector<TileRay>& rays, int w, int h);

  // The live rays of a rect over a depth segment: their ends in
  // round-to-nearest (one error bound for all), origins and directions.
  struct Hull {
    int live = 0;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, scale[3] = {0, 0, 0};
    double olo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, ohi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    double dlo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, dhi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  };

 private:
  // Flushes the queue first where the rect holds a queued ray.
  Hull hull(int x0, int y0, int w, int h, double ta, double tb);
  void evaluate(Field& field, std::span<const Hull* const> hulls, bool* maybe, Region* regions);
  void node(Field& field, int x0, int y0, int w, int h, double ta, double tb);
  void visit(Field& field, int x0, int y0, int w, int h, double ta, double tb, const Hull& u, bool maybe,
             const Region& region);
  void descend(Field& field, int x0, int y0, int w, int h, double ta, double tb, const Hull& u);
  // A ray's part of [ta, tb] into the queue (flushed first when it holds another Field's rays).
  void enqueue(Field& field, TileRay& r, double ta, double tb);
  // Bisects every queued ray (one packet cast) and records what each found.
  void flush();

  const CpuOptions& options_;
  double eps_;
  std::int64_t max_steps_;
  CpuStats& stats_;
  std::vector<TileRay>* rays_ = nullptr;
  Field* field_for_cap_ = nullptr;  // the tile's own Field: a capped ray's whole span leaves any region
  int width_ = 0;
  PacketCaster packets_;
  // The queue: its rays, the end of each one's segment, their lanes, and the Field they are cast on.
  std::vector<TileRay*> queued_;
  std::vector<double> queued_tb_;
  std::vector<LaneRay> lanes_;
  std::vector<LaneResult> results_;
  Field* queue_field_ = nullptr;
};

}  // namespace csg::render::cpu
