// Env's frames (values.hpp): append-only, so every Env over a frame keeps
// seeing exactly the bindings it saw when it was made.
#include <unordered_map>

#include "compiler/lower/values.hpp"

namespace csg::lower {

struct EnvFrame {
  // A frame this small is scanned; a bigger one gets the index.
  static constexpr std::size_t kScanned = 8;

  Env outer;  // what the frame's bindings were made over
  std::vector<std::string> names;
  std::vector<Value> values;
  std::unordered_map<std::string, std::size_t> index;  // name -> position, once past kScanned

  // The position of `name` among the frame's bindings, or names.size().
  std::size_t position(const std::string& name) const {
    if (names.size() <= kScanned) {
      std::size_t i = 0;
      while (i < names.size() && names[i] != name) ++i;
      return i;
    }
    auto it = index.find(name);
    return it == index.end() ? names.size() : it->second;
  }

  void append(const std::string& name, Value value) {
    names.push_back(name);
    values.push_back(std::move(value));
    if (names.size() == kScanned + 1) {
      for (std::size_t i = 0; i < names.size(); ++i) index.emplace(names[i], i);
    } else if (names.size() > kScanned + 1) {
      index.emplace(name, names.size() - 1);
    }
  }
};

Env Env::bind(const std::string& name, Value value) const {
  // Extend this frame only from its newest view and only with a new name: an
  // older view would see a binding made after it, a repeated name would hide
  // the shadowed binding from the views that still see it.
  if (frame_ && visible_ == frame_->names.size() && frame_->position(name) == frame_->names.size()) {
    frame_->append(name, std::move(value));
    return Env(frame_, visible_ + 1);
  }
  auto frame = std::make_shared<EnvFrame>();
  frame->outer = *this;
  frame->append(name, std::move(value));
  return Env(std::move(frame), 1);
}

const Value* Env::find(const std::string& name) const {
  for (const Env* env = this; env->frame_; env = &env->frame_->outer) {
    const std::size_t i = env->frame_->position(name);
    if (i < env->visible_) return &env->frame_->values[i];
  }
  return nullptr;
}

}  // namespace csg::lower
