#pragma once
// Fluid particles behind a wall: on the wrong side of the nearest boundary particle's normal (the
// nearest within the kernel support 2h), within one wall spacing of it along the wall, and not beyond
// it when it is the last particle of a wall's free end (there a particle has gone over the end, not
// into the wall). Shared by Fluid::diagnostics() and the in_walls monitor, whose report names the
// deepest of them.

#include <cstddef>
#include <cstdint>

namespace coflume::sph {

struct FluidState;

struct InWallsCount {
  std::int64_t count = 0;
  // The particle farthest behind its nearest boundary particle's line (the first of equals), how far,
  // and that boundary particle's index (all valid when count > 0).
  std::size_t deepest_index = 0;
  double deepest_m = 0.0;
  std::size_t deepest_wall_index = 0;
};

InWallsCount count_particles_in_walls(const FluidState& state);

}  // namespace coflume::sph
