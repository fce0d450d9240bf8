#include "sph/monitors/particles_in_walls.hpp"

#include "sph/core/fluid_state.hpp"

#include <cmath>

namespace coflume::sph {

InWallsCount count_particles_in_walls(const FluidState& s) {
  const ParticleStore& ps = s.particles;
  const CellGrid& grid = s.model.grid;
  const double reach2 = s.model.h_m * s.model.h_m * 4.0;
  const std::uint32_t* bs = s.boundary_cells.start.data();
  // Along the wall the nearest boundary particle of a particle over the wall lies within half a
  // spacing (about 0.7 of one at a vertex); farther than a whole spacing along the wall means past
  // the end of its boundary particles: a particle that went over a wall's free end (a jet leaving a
  // tank over its top) is not in the wall however its normal reads.
  const double spacing = s.setup.physics.walls.spacing_coef * s.d0_m;
  InWallsCount out;
  for (std::size_t i = 0; i < ps.fluid_active; ++i) {   // serial: a fixed order
    double best = reach2;
    std::size_t nearest = ps.size;
    for_each_neighbour_range(grid, bs, grid.column_of(ps.x[i]), grid.row_of(ps.z[i]),
                             [&](std::uint32_t b, std::uint32_t e, int) {
                               for (std::uint32_t j = b; j < e; ++j) {
                                 const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j];
                                 const double r2 = dx * dx + dz * dz;
                                 if (r2 < best) {
                                   best = r2;
                                   nearest = j;
                                 }
                               }
                             });
    if (nearest < ps.size) {
      const std::size_t k = nearest - ps.fluid_count;
      const double dx = ps.x[i] - ps.x[nearest], dz = ps.z[i] - ps.z[nearest];
      const double side = dx * ps.normal_x[k] + dz * ps.normal_z[k];
      const double along = -dx * ps.normal_z[k] + dz * ps.normal_x[k];
      if (side < 0.0 && std::abs(along) <= spacing) {
        if (out.count == 0 || -side > out.deepest_m) {
          out.deepest_index = i;
          out.deepest_m = -side;
          out.deepest_wall_index = nearest;
        }
        ++out.count;
      }
    }
  }
  return out;
}

}  // namespace coflume::sph
