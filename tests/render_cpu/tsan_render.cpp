// A short 2-thread render of the cpu renderer, built with ThreadSanitizer
// (the renderer's and render/core's sources compiled into this target):
// TSan fails the run on any data race; the image must equal the 1-thread one.
// Its own small Field (two spheres) keeps the compiler out of the TSan build.
#include <cstdio>
#include <cstring>
#include <memory>

#include "csg/interval.hpp"
#include "runtime/render/cpu/render_cpu.hpp"

namespace {

using namespace csg;
using render::BoxBatch;
using render::PointBatch;

// min(|p - (-0.6, 0, 0)|^2 - 0.5, |p - (0.6, 0.2, 0)|^2 - 0.4)
template <class V> V two_spheres(V x, V y, V z, V one) {
  const V a = (x + V(0.6) * one) * (x + V(0.6) * one) + y * y + z * z - V(0.5) * one;
  const V b = (x - V(0.6) * one) * (x - V(0.6) * one) + (y - V(0.2) * one) * (y - V(0.2) * one) + z * z - V(0.4) * one;
  return a < b ? a : b;
}

template <class T> ia::Interval<T> two_spheres_box(ia::Interval<T> x, ia::Interval<T> y, ia::Interval<T> z) {
  using I = ia::Interval<T>;
  // 0.6, 0.5, 0.4 and 0.2 are not floats: enclose them.
  const I c6 = I::of(T(0.59999), T(0.60001)), c5 = I::of(T(0.49999), T(0.50001));
  const I c4 = I::of(T(0.39999), T(0.40001)), c2 = I::of(T(0.19999), T(0.20001));
  const I a = ia::sqr(x + c6) + ia::sqr(y) + ia::sqr(z) - c5;
  const I b = ia::sqr(x - c6) + ia::sqr(y - c2) + ia::sqr(z) - c4;
  return ia::min(a, b);
}

class TwoSpheres final : public render::Field {
 public:
  std::unique_ptr<Field> clone() const override { return std::make_unique<TwoSpheres>(); }
  void set_inputs(double, std::span<const double>) override {}
  void points(PointBatch<double> p, std::span<double> out) override {
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = two_spheres(p.x[i], p.y[i], p.z[i], 1.0);
  }
  void points(PointBatch<float> p, std::span<float> out) override {
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = two_spheres(p.x[i], p.y[i], p.z[i], 1.0f);
  }
  void boxes(BoxBatch<double> b, std::span<ia::Interval<double>> out) override {
    for (std::size_t i = 0; i < b.size(); ++i) out[i] = two_spheres_box(b.x[i], b.y[i], b.z[i]);
  }
  void boxes(BoxBatch<float> b, std::span<ia::Interval<float>> out) override {
    for (std::size_t i = 0; i < b.size(); ++i) out[i] = two_spheres_box(b.x[i], b.y[i], b.z[i]);
  }
  void gradients(PointBatch<double> p, std::span<render::FieldGradient<double>> out) override {
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = {two_spheres(p.x[i], p.y[i], p.z[i], 1.0), 0, 0, 0};
  }
  void gradients(PointBatch<float> p, std::span<render::FieldGradient<float>> out) override {
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = {two_spheres(p.x[i], p.y[i], p.z[i], 1.0f), 0, 0, 0};
  }
  void surface_points(PointBatch<double> p, std::span<double> out) override { points(p, out); }
  void materials(PointBatch<double> p, std::span<double> out) override {
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = p.x[i] < 0 ? 0 : 1;
  }
};

bool same(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

int main() {
  render::SceneDesc scene;
  scene.materials.resize(2);
  scene.materials[1].color[0] = 0.2;
  render::RenderJob job;
  job.width = 48;
  job.height = 40;
  job.camera = render::Camera{{0.5, 1.5, 4}, {0, 0, 0}, {0, 1, 0}, 40};
  job.effects.shadows = true;
  job.effects.transparency = 0.3;
  TwoSpheres field;
  render::CpuOptions one, two;
  one.threads = 1;
  two.threads = 2;
  two.tile = one.tile = 8;  // enough tiles for both threads to take many
  render::CpuStats stats;
  const image::Image a = render::render_cpu(field, scene, job, one);
  const image::Image b = render::render_cpu(field, scene, job, two, &stats);
  if (!same(a.rgba, b.rgba) || !same(a.depth, b.depth) || !same(a.normal, b.normal) || a.material != b.material) {
    std::fprintf(stderr, "1 and 2 threads differ\n");
    return 1;
  }
  if (stats.primary_rays != job.width * job.height || stats.regions_culled == 0) {
    std::fprintf(stderr, "unexpected stats: %lld primary rays, %lld regions culled\n",
                 static_cast<long long>(stats.primary_rays), static_cast<long long>(stats.regions_culled));
    return 1;
  }
  std::printf("2-thread render: %lld rays, same bits as 1 thread\n", static_cast<long long>(stats.rays));
  return 0;
}
