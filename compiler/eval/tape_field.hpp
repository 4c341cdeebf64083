#pragma once
// The tape VM behind the renderers' Field interface (runtime/render/core/
// field.hpp): clones share the immutable Scene and own their scratch;
// specialize(region) prunes the min/max/select decided over the region.
// The VM's and the specialization's scratch is per thread (a subdivision
// makes a Field per rect: each its own would allocate it anew); like every
// other call, specialize() runs one thread at a time per Field (threads
// specialize their own clone).
#include <memory>
#include <span>
#include <vector>

#include "compiler/eval/tape.hpp"
#include "compiler/eval/vm.hpp"
#include "runtime/render/core/field.hpp"

namespace csg::eval {

class TapeField final : public render::Field {
 public:
  // `base`: the unspecialized scene, restored when set_inputs changes the
  // inputs a specialization was made under (null: `scene` is unspecialized).
  TapeField(std::shared_ptr<const Scene> scene, std::shared_ptr<const Scene> base, std::vector<double> defaults);

  std::unique_ptr<render::Field> clone() const override;
  std::unique_ptr<render::Field> specialize(const render::Region& region) const override;
  // Whether a min, max or select is left on the tapes to decide.
  bool specializable() const override { return has_choices_; }
  void set_inputs(double t, std::span<const double> params) override;

  void points(render::PointBatch<double> p, std::span<double> out) override;
  void points(render::PointBatch<float> p, std::span<float> out) override;
  void boxes(render::BoxBatch<double> b, std::span<ia::Interval<double>> out) override;
  void boxes(render::BoxBatch<float> b, std::span<ia::Interval<float>> out) override;
  void gradients(render::PointBatch<double> p, std::span<render::FieldGradient<double>> out) override;
  void gradients(render::PointBatch<float> p, std::span<render::FieldGradient<float>> out) override;
  void surface_points(render::PointBatch<double> p, std::span<double> out) override;
  void materials(render::PointBatch<double> p, std::span<double> out) override;
  void colours(render::PointBatch<double> p, std::span<render::PointColour> out) override;

  // The same specialization as a TapeField (tests, benchmarks).
  std::unique_ptr<TapeField> specialized(const render::Region& region) const;
  const Scene& scene() const { return *scene_; }
  // Instructions on the field's tape: what a box or point costs.
  std::size_t tape_length() const { return scene_->field().instrs.size(); }
  // How many of this field's specializations took their choices from its
  // last float box batch (no box pass of their own).
  std::size_t specializations_from_boxes() const { return from_boxes_; }

 private:
  Inputs inputs() const { return {t_, params_}; }
  // `choices` (one per instruction of the all tape) for `region` from the
  // last float box batch, where it holds region's float box and the float
  // box decides alone; else false.
  bool recorded_choices(const render::Region& region, std::vector<std::uint8_t>& choices) const;

  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const Scene> base_;
  std::vector<double> defaults_;
  std::vector<double> params_;
  double t_ = 0;
  // Float box batches record their choices once this field specializes (or
  // came from a specialization): a subdivision specializes the boxes it
  // just evaluated.
  mutable bool records_ = false;
  LaneChoices lanes_;
  mutable std::size_t from_boxes_ = 0;
  bool has_choices_ = false;
  std::vector<double> channel_;  // one colour channel of a batch
};

// A TapeField over one scene function, bound to time t and the params
// (missing values: the module's defaults); copies what it needs. Throws
// std::runtime_error where this build's VM needs AVX2 and the CPU lacks it.
std::unique_ptr<TapeField> tape_field(const ir::Module& module, const ir::Function& fn, double t = 0,
                                      std::span<const double> params = {});

}  // namespace csg::eval
