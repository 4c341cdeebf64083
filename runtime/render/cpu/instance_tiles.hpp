#pragma once
// A tile's primary rays over a scene of placed instances: the instances
// whose boxes meet the tile's frustum box (the hull of its rays' spans in the
// bounds; InstanceBvh::box_query) are visited near to far by the tile's
// first entry t into each, and each is cast by the TileCaster over the rays
// that cross its box, through its PlacedField, every ray's span clipped to
// that box and cut at its best hit so far (its packets and region culling
// per instance), on the rect of pixels whose rays cross it. The nearest hit
// of each ray wins.
#include <cstdint>
#include <optional>
#include <vector>

#include "runtime/render/core/instance_walk.hpp"
#include "runtime/render/core/ray_clip.hpp"
#include "runtime/render/cpu/tile_caster.hpp"

namespace csg::render::cpu {

class InstanceTiles {
 public:
  explicit InstanceTiles(TileCaster& tiles) : tiles_(&tiles) {}
  // rays: w x h, row-major, spans clipped to the scene's bounds (as
  // TileCaster::cast takes them); on return each holds its nearest hit over
  // the instances, and instance_of[k] the instance rays[k] hit.
  void cast(InstanceWalk& walk, std::vector<TileRay>& rays, int w, int h, std::vector<std::uint32_t>& instance_of);

 private:
  struct Entry {
    std::uint32_t instance;
    double t0;  // the first entry t of the tile's rays into its box
  };
  TileCaster* tiles_;
  std::vector<std::uint32_t> candidates_;
  std::vector<Entry> order_;
  std::vector<std::optional<Span>> spans_;  // each ray's span in one instance's box
  std::vector<TileRay> placed_rays_;          // the rect of rays that cross it
};

}  // namespace csg::render::cpu
