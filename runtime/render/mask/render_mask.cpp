#include "runtime/render/mask/render_mask.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <memory>

#include "runtime/render/core/work_threads.hpp"

namespace csg::render {

double mask_x(int i, int n) { return -1.0 + (2.0 * i + 1.0) / n; }
double mask_y(int j, int n) { return 1.0 - (2.0 * j + 1.0) / n; }

namespace {

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

using If = ia::Interval<float>;

// Pixels [i0, i1) x [j0, j1).
struct Rect {
  int i0, j0, i1, j1;
  int side() const { return std::max(i1 - i0, j1 - j0); }
  int area() const { return (i1 - i0) * (j1 - j0); }
};

constexpr int kSplit = 4;      // an undecided rect splits into up to 4 x 4 children
constexpr int kLeafArea = 16;  // an undecided rect of at most this many pixels is point-evaluated
constexpr int kMaxDepth = 24;  // 4^24 pixels per side: more than any image

// What one thread keeps: its Field, scratch per subdivision level, stats.
class MaskWorker {
 public:
  MaskWorker(const Field& root, const MaskOptions& options, Mask& mask)
      : field_(root.clone()), o_(options), m_(mask), levels_(kMaxDepth) {}

  void tile(int k) {
    const int per_row = (m_.width + o_.tile - 1) / o_.tile;
    const int i0 = (k % per_row) * o_.tile, j0 = (k / per_row) * o_.tile;
    const Rect r{i0, j0, std::min(i0 + o_.tile, m_.width), std::min(j0 + o_.tile, m_.height)};
    Level& l = levels_[0];
    l.kids.assign(1, r);
    box_pass(*field_, l);
    decide(*field_, l, 0);
  }

  MaskStats stats;

 private:
  struct Level {
    std::vector<Rect> kids;
    std::vector<If> bx, by, bz, bout;
    std::vector<double> px, py, pz, pout;
    std::vector<std::size_t> pidx;
  };

  // Every pixel centre of r lies in this region (z: the plane).
  Region region(const Rect& r) const {
    return {{mask_x(r.i0, m_.width), mask_y(r.j1 - 1, m_.height), o_.z},
            {mask_x(r.i1 - 1, m_.width), mask_y(r.j0, m_.height), o_.z}};
  }

  // The float boxes of l.kids (outward, so each holds its real pixel centres).
  void box_pass(Field& f, Level& l) {
    l.bx.clear(), l.by.clear(), l.bz.clear();
    for (const Rect& c : l.kids) {
      const Region g = region(c);
      l.bx.push_back(If::of(ia::float_down(g.lo[0]), ia::float_up(g.hi[0])));
      l.by.push_back(If::of(ia::float_down(g.lo[1]), ia::float_up(g.hi[1])));
      l.bz.push_back(If::of(ia::float_down(g.lo[2]), ia::float_up(g.hi[2])));
    }
    l.bout.assign(l.kids.size(), If::point(0.0f));
    f.boxes(BoxBatch<float>{l.bx, l.by, l.bz}, l.bout);
    stats.box_evals += static_cast<std::int64_t>(l.kids.size());
  }

  void fill(const Rect& r, std::uint8_t v) {
    for (int j = r.j0; j < r.j1; ++j)
      std::fill_n(m_.inside.begin() + static_cast<std::ptrdiff_t>(m_.index(r.i0, j)), r.i1 - r.i0, v);
    stats.pixels_by_box += r.area();
  }

  // Fills what l's boxes decide; point-evaluates the small undecided rects
  // (one batch), subdivides the others on level depth + 1.
  void decide(Field& f, Level& l, int depth) {
    l.px.clear(), l.py.clear(), l.pz.clear(), l.pidx.clear();
    for (std::size_t k = 0; k < l.kids.size(); ++k) {
      const Rect& c = l.kids[k];
      const If v = l.bout[k];
      if (v.lo >= 0.0f) fill(c, 0);  // also the empty enclosure: undefined everywhere, never f < 0
      else if (v.hi < 0.0f) fill(c, 255);
      else if (c.area() <= kLeafArea || depth + 1 == kMaxDepth) add_points(l, c);
      else split(f, c, depth + 1);
    }
    if (l.px.empty()) return;
    l.pout.assign(l.px.size(), 0.0);
    f.points(PointBatch<double>{l.px, l.py, l.pz}, l.pout);
    stats.point_evals += static_cast<std::int64_t>(l.px.size());
    for (std::size_t p = 0; p < l.px.size(); ++p) m_.inside[l.pidx[p]] = l.pout[p] < 0.0 ? 255 : 0;
  }

  void add_points(Level& l, const Rect& c) {
    for (int j = c.j0; j < c.j1; ++j)
      for (int i = c.i0; i < c.i1; ++i) {
        l.px.push_back(mask_x(i, m_.width));
        l.py.push_back(mask_y(j, m_.height));
        l.pz.push_back(o_.z);
        l.pidx.push_back(m_.index(i, j));
      }
  }

  // An undecided rect: specialized for it where it is large enough, then
  // its up to 4 x 4 children as one box batch.
  void split(Field& f, const Rect& r, int depth) {
    std::unique_ptr<Field> specialized;
    Field* g = &f;
    if (o_.specialize && r.side() >= o_.specialize_min) {
      specialized = f.specialize(region(r));
      g = specialized.get();
      ++stats.specializations;
    }
    Level& l = levels_[static_cast<std::size_t>(depth)];
    const int w = r.i1 - r.i0, h = r.j1 - r.j0, nx = std::min(kSplit, w), ny = std::min(kSplit, h);
    l.kids.clear();
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a)
        l.kids.push_back({r.i0 + w * a / nx, r.j0 + h * b / ny, r.i0 + w * (a + 1) / nx, r.j0 + h * (b + 1) / ny});
    box_pass(*g, l);
    decide(*g, l, depth);
  }

  std::unique_ptr<Field> field_;
  const MaskOptions& o_;
  Mask& m_;
  std::vector<Level> levels_;
};

}  // namespace

Mask render_mask(const Field& field, int width, int height, const MaskOptions& options, MaskStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  Mask m;
  if (width < 1 || height < 1) {
    if (stats) *stats = MaskStats{};
    return m;
  }
  m.width = width;
  m.height = height;
  m.inside.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  MaskOptions o = options;
  o.tile = std::max(o.tile, 1);
  o.specialize_min = std::max(o.specialize_min, 1);
  // One specialization for the whole image, which every thread's clone starts from.
  MaskStats total;
  std::unique_ptr<Field> root = field.clone();
  if (o.specialize) {
    root = root->specialize({{mask_x(0, width), mask_y(height - 1, height), o.z},
                             {mask_x(width - 1, width), mask_y(0, height), o.z}});
    ++total.specializations;
  }
  const int tiles = ((width + o.tile - 1) / o.tile) * ((height + o.tile - 1) / o.tile);
  auto workers = run_on_threads<MaskWorker>(
      tiles, o.threads, [](MaskWorker& w, int k) { w.tile(k); }, *root, o, m);
  for (const auto& w : workers) {
    if (!w) continue;
    total.box_evals += w->stats.box_evals;
    total.point_evals += w->stats.point_evals;
    total.specializations += w->stats.specializations;
    total.pixels_by_box += w->stats.pixels_by_box;
  }
  total.cpu_seconds = process_cpu_seconds() - cpu_start;
  total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stats) *stats = total;
  return m;
}

}  // namespace csg::render
