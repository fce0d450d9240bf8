#include "sph/monitors/particles_in_walls.hpp"

#include "sph/core/fluid_state.hpp"

#include <cmath>

namespace coflume::sph {

namespace {

// Whether the wall of boundary particle `j` goes on past it towards `toward` (+1 or -1 along its
// tangent t = (-n_z, n_x)): some boundary particle of the cells around j lies more than half a
// spacing beyond it that way (the next particle of its line, of a deeper layer, or of a wall that
// meets it at a corner). It does not at a wall's free end: the end vertex carries the last particle
// of every layer, offset straight back along the end segment's normal.
bool wall_goes_on(const FluidState& s, const std::uint32_t* boundary_start, std::size_t j, double toward,
                  double spacing) {
  const ParticleStore& ps = s.particles;
  const CellGrid& grid = s.model.grid;
  const std::size_t kj = j - ps.fluid_count;
  const double tx = -ps.normal_z[kj], tz = ps.normal_x[kj];
  bool goes_on = false;
  for_each_neighbour_range(grid, boundary_start, grid.column_of(ps.x[j]), grid.row_of(ps.z[j]),
                           [&](std::uint32_t b, std::uint32_t e, int) {
                             for (std::uint32_t k = b; k < e && !goes_on; ++k)
                               goes_on = toward * ((ps.x[k] - ps.x[j]) * tx + (ps.z[k] - ps.z[j]) * tz) > 0.5 * spacing;
                           });
  return goes_on;
}

}  // namespace

InWallsCount count_particles_in_walls(const FluidState& s) {
  const ParticleStore& ps = s.particles;
  const CellGrid& grid = s.model.grid;
  const double reach2 = s.model.h_m * s.model.h_m * 4.0;
  const std::uint32_t* bs = s.boundary_cells.start.data();
  // Along the wall the nearest boundary particle of a particle over the wall lies within half a
  // spacing (about 0.7 of one at a vertex): farther than a whole spacing along the wall is past the
  // end of its boundary particles. Nearer, a particle beside the last boundary particle of a wall's
  // free end, on the far side of it from the rest of the wall, has gone over the end (a jet leaving
  // a tank over its top), not into the wall, however that particle's normal reads.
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
    if (nearest == ps.size) continue;
    const std::size_t k = nearest - ps.fluid_count;
    const double dx = ps.x[i] - ps.x[nearest], dz = ps.z[i] - ps.z[nearest];
    const double side = dx * ps.normal_x[k] + dz * ps.normal_z[k];
    const double along = -dx * ps.normal_z[k] + dz * ps.normal_x[k];
    if (side >= 0.0 || std::abs(along) > spacing) continue;
    if (along != 0.0 && !wall_goes_on(s, bs, nearest, along > 0.0 ? 1.0 : -1.0, spacing)) continue;
    if (out.count == 0 || -side > out.deepest_m) {
      out.deepest_index = i;
      out.deepest_m = -side;
      out.deepest_wall_index = nearest;
    }
    ++out.count;
  }
  return out;
}

}  // namespace coflume::sph
