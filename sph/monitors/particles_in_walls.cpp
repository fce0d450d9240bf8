#include "sph/monitors/particles_in_walls.hpp"

#include "sph/core/fluid_state.hpp"

namespace coflume::sph {

InWallsCount count_particles_in_walls(const FluidState& s) {
  const ParticleStore& ps = s.particles;
  const CellGrid& grid = s.model.grid;
  const double reach2 = s.model.h_m * s.model.h_m * 4.0;
  const std::uint32_t* bs = s.boundary_cells.start.data();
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
      const double side = (ps.x[i] - ps.x[nearest]) * ps.normal_x[k] +
                          (ps.z[i] - ps.z[nearest]) * ps.normal_z[k];
      if (side < 0.0) {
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
