#include "compiler/eval/tape_field.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "compiler/ir/interpreter.hpp"

namespace csg::eval {

using render::check_sizes;

namespace {
// What a call needs only while it runs, kept per thread.
struct ThreadScratch {
  Vm vm;
  TapeScratch tape;
  std::vector<std::uint8_t> choices;
};
ThreadScratch& scratch() {
  thread_local ThreadScratch s;
  return s;
}
Vm& vm() { return scratch().vm; }
// What specialization prunes: a min, max or select on the `all` tape (field, material, surface).
bool has_choice(const Tape& tape) {
  return std::any_of(tape.instrs.begin(), tape.instrs.end(), [](const Instr& in) {
    return in.op == ir::Op::Min || in.op == ir::Op::Max || in.op == ir::Op::Select;
  });
}
}  // namespace

TapeField::TapeField(std::shared_ptr<const Scene> scene, std::shared_ptr<const Scene> base,
                     std::vector<double> defaults)
    : scene_(std::move(scene)), base_(std::move(base)), defaults_(std::move(defaults)), params_(defaults_),
      has_choices_(has_choice(scene_->all)) {
  if (scene_->num_params > params_.size())
    throw std::invalid_argument("the function reads " + std::to_string(scene_->num_params) + " params, the module has " +
                                std::to_string(params_.size()));
}

std::unique_ptr<render::Field> TapeField::clone() const {
  auto c = std::make_unique<TapeField>(scene_, base_, defaults_);
  c->t_ = t_;
  c->params_ = params_;
  return c;
}

void TapeField::set_inputs(double t, std::span<const double> params) {
  std::vector<double> next = defaults_;
  std::copy_n(params.begin(), std::min(params.size(), next.size()), next.begin());
  // A specialization holds only for the inputs it was made under.
  if (base_ && (next != params_ || t != t_)) {
    scene_ = base_;
    base_ = nullptr;
    has_choices_ = has_choice(scene_->all);
  }
  lanes_.tape = nullptr;  // recorded under the old inputs
  t_ = t;
  params_ = std::move(next);
}

bool TapeField::recorded_choices(const render::Region& region, std::vector<std::uint8_t>& choices) const {
  if (!scene_->float_box_decides || lanes_.tape != &scene_->field()) return false;
  const ia::Interval<float> x = enclose<float>(region.lo[0], region.hi[0]),
                            y = enclose<float>(region.lo[1], region.hi[1]),
                            z = enclose<float>(region.lo[2], region.hi[2]);
  const auto same = [](ia::Interval<float> a, ia::Interval<float> b) { return a.lo == b.lo && a.hi == b.hi; };
  for (std::size_t e = 0; e < lanes_.boxes.size(); ++e) {
    const LaneChoices::Box& b = lanes_.boxes[e];
    if (!same(b.x, x) || !same(b.y, y) || !same(b.z, z)) continue;
    // The field tape's choices, at their positions in the all tape; the
    // all tape's other choices (material and surface only) stay undecided.
    choices.assign(scene_->all.instrs.size(), kBoth);
    lanes_.of_box(e, scene_->field_in_all, choices);  // empty field_in_all: the same positions
    return true;
  }
  return false;
}

std::unique_ptr<TapeField> TapeField::specialized(const render::Region& region) const {
  ThreadScratch& t = scratch();
  if (recorded_choices(region, t.choices)) {
    ++from_boxes_;
  } else {
    t.choices.resize(scene_->all.instrs.size());
    t.vm.choices(scene_->all, region, inputs(), t.choices);
  }
  records_ = true;
  std::shared_ptr<const Scene> s = specialize_scene(*scene_, t.choices, t.tape);
  auto f = std::make_unique<TapeField>(s ? s : scene_, s ? (base_ ? base_ : scene_) : base_, defaults_);
  f->t_ = t_;
  f->params_ = params_;
  f->records_ = true;
  return f;
}

std::unique_ptr<render::Field> TapeField::specialize(const render::Region& region) const {
  return specialized(region);
}

void TapeField::points(render::PointBatch<double> p, std::span<double> out) {
  check_sizes(p, out.size());
  vm().points(scene_->field(), 0, p, out, inputs());
}
void TapeField::points(render::PointBatch<float> p, std::span<float> out) {
  check_sizes(p, out.size());
  vm().points(scene_->field(), 0, p, out, inputs());
}
void TapeField::boxes(render::BoxBatch<double> b, std::span<ia::Interval<double>> out) {
  check_sizes(b, out.size());
  vm().boxes(scene_->field(), b, out, inputs());
}
void TapeField::boxes(render::BoxBatch<float> b, std::span<ia::Interval<float>> out) {
  check_sizes(b, out.size());
  const bool record = records_ && scene_->float_box_decides;
  vm().boxes8(scene_->field(), b, out, inputs(), record ? &lanes_ : nullptr);
}
void TapeField::gradients(render::PointBatch<double> p, std::span<render::FieldGradient<double>> out) {
  check_sizes(p, out.size());
  vm().gradients(scene_->field(), p, out, inputs());
}
void TapeField::gradients(render::PointBatch<float> p, std::span<render::FieldGradient<float>> out) {
  check_sizes(p, out.size());
  vm().gradients(scene_->field(), p, out, inputs());
}
void TapeField::surface_points(render::PointBatch<double> p, std::span<double> out) {
  check_sizes(p, out.size());
  vm().points(scene_->all, kAllSurface, p, out, inputs());
}
void TapeField::materials(render::PointBatch<double> p, std::span<double> out) {
  check_sizes(p, out.size());
  vm().points(scene_->all, kAllMaterial, p, out, inputs());
}

void TapeField::colours(render::PointBatch<double> p, std::span<render::PointColour> out) {
  check_sizes(p, out.size());
  if (scene_->colour.num_results == 0) throw std::logic_error("TapeField: the scene has no colour result");
  channel_.resize(out.size());
  for (std::size_t k = 0; k < 4; ++k) {
    vm().points(scene_->colour, k, p, std::span<double>(channel_), inputs());
    for (std::size_t i = 0; i < out.size(); ++i) out[i].channel[k] = channel_[i];
  }
}

std::unique_ptr<TapeField> tape_field(const ir::Module& module, const ir::Function& fn, double t,
                                      std::span<const double> params) {
#if defined(__x86_64__) || defined(__i386__)
  if (vm_uses_avx2() && !__builtin_cpu_supports("avx2"))
    throw std::runtime_error("this build's tape VM uses AVX2, which this CPU lacks (configure with CSG_EVAL_AVX2=OFF)");
#endif
  auto f = std::make_unique<TapeField>(make_scene(fn), nullptr, ir::default_params(module));
  f->set_inputs(t, params);
  return f;
}

}  // namespace csg::eval
