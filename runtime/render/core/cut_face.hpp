#pragma once
// Step 1 of the bisection, the bounds as a cut through the solid
// (docs/rendering.md): a primary ray that enters the bounds box through a
// face where the field is proven negative hits there, on the face, with the
// face's outward normal. Every CPU renderer decides it through here (the
// GLSL cast_ray keeps the same rule); RenderJob::open_bounds turns it off.
#include <cstdint>
#include <span>

#include "runtime/render/core/camera.hpp"
#include "runtime/render/core/field.hpp"
#include "runtime/render/core/ray_clip.hpp"

namespace csg::render {

// Whether the span starts on a face (the ray came from outside the box) and
// the field's enclosure over that entry point, the degenerate segment box
// segment_box(ray, t0, t0) (outward rounded, double), lies below 0: the
// real field is negative there. An enclosure that holds 0, a NaN bound or
// an empty one leaves the ray to the bisection, whose first leaf then holds
// the entry and answers a hit within eps of it.
bool enters_solid(Field& field, const Ray& ray, const Span& span);

// The same for n rays: out[i] for rays[i] over spans[i] (equal lengths),
// the same answers from one Field call over the hull of the entry points
// where it proves f >= 0 there, else one batch call.
void enters_solid(Field& field, std::span<const Ray> rays, std::span<const Span> spans, std::span<std::uint8_t> out);

}  // namespace csg::render
