#pragma once
// The state of every boundary particle under mdbc_walls (sph/physics/mdbc_walls.hpp): density from
// the first-order interpolation at its ghost node extrapolated to it, pressure from the equation of
// state, P/rho^2 and the mirrored velocity. Runs where adami_wall_pass runs (after the equation of
// state, before the density pass). Each thread fills the boundary particles of its own columns; every
// sum belongs to one boundary particle and is taken in cell order, so the result is the same on any
// thread count.

#include "sph/core/adami_wall_pass.hpp"
#include "sph/core/rate_evaluation.hpp"

namespace coflume::sph {

template <class K>
void mdbc_wall_pass(const RateModel& m, const K& kernel, const NeighbourLists& lists, ParticleStore& ps) {
  const AdamiWalls& walls = *m.adami_walls;
  const MdbcWalls& mdbc = *m.mdbc_walls;
  const CellGrid& grid = m.grid;
  const std::uint32_t* fs = lists.fluid->start.data();
  const std::uint32_t* bs = lists.boundary->start.data();
  const double support2 = kernel.support_m() * kernel.support_m();
  for_each_particle_by_cell(*lists.split, grid, bs, [&](int, int, std::uint32_t j) {
    const double ox = mdbc.ghost_dx_by_id[ps.id[j]], oz = mdbc.ghost_dz_by_id[ps.id[j]];
    const double xg = ps.x[j] + ox, zg = ps.z[j] + oz;
    MdbcWalls::Sums sums;
    // The cells around the ghost's own hold its whole support (a cell is the support wide).
    for_each_neighbour_range(grid, fs, grid.column_of(xg), grid.row_of(zg), [&](std::uint32_t b, std::uint32_t e, int) {
      for (std::uint32_t k = b; k < e; ++k) {
        const double dx = ps.x[k] - xg, dz = ps.z[k] - zg;   // r_f - r_g
        const double r2 = dx * dx + dz * dz;
        if (r2 >= support2) continue;
        const double f = kernel.grad_factor(r2);              // grad_f W = (r_f - r_g) f
        sums.add(ps.mass[k], ps.rho[k], ps.p[k], ps.u[k], ps.w[k], dx, dz, kernel.w(r2), dx * f, dz * f);
      }
    });
    const double ax = walls.wall_acceleration_x(ps.role[j]);
    const MdbcWalls::State b =
        MdbcWalls::boundary_state(sums, -ox, -oz, -ax, -walls.gravity_m_s2, kernel.support_m(), m.eos, walls);
    set_boundary_state(walls, j, b.p_pa, b.p_pa, b.rho_kg_m3, sums.a(0, 0), sums.u, sums.w, walls.wall_velocity_x(ps.role[j]),
                       ps);
  });
}

}  // namespace coflume::sph
