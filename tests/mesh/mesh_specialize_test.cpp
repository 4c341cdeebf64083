// The block walk's specialization (docs/mesh.md, "Specialization") leaves
// the mesh unchanged: with the tape VM, which prunes per cell, the mesh of
// long and short tapes is the same, bit for bit, with specialization off
// (and no block walk) and on at several block, specialization and group
// levels; and the walk does specialize.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "compiler/driver/driver.hpp"
#include "compiler/eval/tape_field.hpp"
#include "compiler/ir/interpreter_field.hpp"
#include "runtime/mesh/mesh.hpp"

namespace csg::mesh {
namespace {

// A Field that counts the specializations made from it and from them.
class CountingField final : public render::Field {
 public:
  CountingField(std::unique_ptr<render::Field> f, int* count) : f_(std::move(f)), count_(count) {}
  std::unique_ptr<render::Field> clone() const override { return std::make_unique<CountingField>(f_->clone(), count_); }
  std::unique_ptr<render::Field> specialize(const render::Region& r) const override {
    ++*count_;
    return std::make_unique<CountingField>(f_->specialize(r), count_);
  }
  void set_inputs(double t, std::span<const double> p) override { f_->set_inputs(t, p); }
  void points(render::PointBatch<double> p, std::span<double> o) override { f_->points(p, o); }
  void points(render::PointBatch<float> p, std::span<float> o) override { f_->points(p, o); }
  void boxes(render::BoxBatch<double> b, std::span<ia::Interval<double>> o) override { f_->boxes(b, o); }
  void boxes(render::BoxBatch<float> b, std::span<ia::Interval<float>> o) override { f_->boxes(b, o); }
  void gradients(render::PointBatch<double> p, std::span<render::FieldGradient<double>> o) override {
    f_->gradients(p, o);
  }
  void gradients(render::PointBatch<float> p, std::span<render::FieldGradient<float>> o) override {
    f_->gradients(p, o);
  }
  void surface_points(render::PointBatch<double> p, std::span<double> o) override { f_->surface_points(p, o); }
  void materials(render::PointBatch<double> p, std::span<double> o) override { f_->materials(p, o); }

 private:
  std::unique_ptr<render::Field> f_;
  int* count_;
};

void expect_same(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.materials, b.materials);
}

class SpecializedMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(SpecializedMesh, IsTheMeshWithoutSpecialization) {
  auto c = driver::compile_file(std::string(CSG_SOURCE_DIR) + "/" + GetParam(), {});
  ASSERT_TRUE(c->ok());
  const ir::Function* fn = driver::select_scene(*c, "main");
  ASSERT_NE(fn, nullptr);
  std::unique_ptr<eval::TapeField> vm;
  try {
    vm = eval::tape_field(*c->module, *fn);
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << e.what();
  }
  const render::SceneDesc desc = ir::describe_scene(*c->module, *fn);
  const render::Region region{{desc.bounds_lo[0], desc.bounds_lo[1], desc.bounds_lo[2]},
                              {desc.bounds_hi[0], desc.bounds_hi[1], desc.bounds_hi[2]}};
  int count = 0;
  CountingField field(std::move(vm), &count);
  MeshOptions o;
  o.depth = 4;
  o.threads = 2;
  o.material_count = static_cast<int>(desc.materials.size());
  o.specialize = false;
  o.block_level = o.depth;  // whole-level batches all the way down
  const Mesh plain = mesh_field(field, region, o);
  ASSERT_GT(plain.triangles.size(), 0u);
  EXPECT_EQ(count, 0);
  o.specialize = true;
  const int settings[][3] = {{2, 2, 3}, {1, 1, 1}, {2, 1, 2}, {0, 3, 0}};
  for (const auto& s : settings) {
    SCOPED_TRACE("block level " + std::to_string(s[0]) + ", specialize levels " + std::to_string(s[1]) +
                 ", group levels " + std::to_string(s[2]));
    o.block_level = s[0];
    o.specialize_levels = s[1];
    o.group_levels = s[2];
    count = 0;
    expect_same(mesh_field(field, region, o), plain);
    EXPECT_GT(count, 0);
  }
}

// A long tape of unions (colonnade, 810 lines), a CSG difference with two
// materials and sharp corners, a blend of short tapes.
INSTANTIATE_TEST_SUITE_P(Scenes, SpecializedMesh,
                         ::testing::Values("tests/data/vm/colonnade.vm", "examples/paper/fig2_cube_sphere_difference.csg",
                                           "examples/paper/fig7_tangle_sphere.csg"));

}  // namespace
}  // namespace csg::mesh
