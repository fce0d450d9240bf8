#pragma once
// The state of every boundary particle under adami_walls (sph/physics/adami_walls.hpp): pressure,
// density, P/rho^2 and the mirrored velocity, from the fluid in its support. Runs after the equation
// of state and before the density pass, which, with the momentum pass, then sums the boundary
// particles as neighbours. Each thread fills the boundary particles of its own columns; every sum
// belongs to one boundary particle and is taken in cell order, so the result is the same on any
// thread count.

#include "sph/core/rate_evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace coflume::sph {


// Writes boundary particle j's state: the pressure p_fluid the fluid extrapolates to it (ps.p, what
// delta-SPH's hydrostatic correction compares with the fluid's, sph/physics/delta_sph.hpp), the
// pressure p it pushes with (P/rho^2; p >= 0) and its density rho, and the velocity mirrored
// (AdamiWalls::mirrored_velocity) from the fluid's mean (sum_u, sum_v) / sum_w about the wall's
// velocity (vx, 0); with no fluid in reach (sum_w = 0) the wall's own. The last step of both
// adami_wall_pass and mdbc_wall_pass (sph/core/mdbc_wall_pass.hpp).
inline void set_boundary_state(const AdamiWalls& walls, std::uint32_t j, double p_fluid, double p, double rho,
                               double sum_w, double sum_u, double sum_v, double vx, ParticleStore& ps) {
  const std::size_t nf = ps.fluid_count;
  ps.p[j] = p_fluid;
  ps.rho[j] = rho;
  ps.p_over_rho2[j] = p / (rho * rho);
  if (sum_w > 0.0) {
    walls.mirrored_velocity(sum_u / sum_w, sum_v / sum_w, vx, 0.0, ps.normal_x[j - nf], ps.normal_z[j - nf],
                            ps.u[j], ps.w[j]);
  } else {
    ps.u[j] = vx;
    ps.w[j] = 0.0;
  }
}

template <class K>
void adami_wall_pass(const RateModel& m, const K& kernel, const NeighbourLists& lists, ParticleStore& ps) {
  const AdamiWalls& walls = *m.adami_walls;
  const CellGrid& grid = m.grid;
  const std::uint32_t* fs = lists.fluid->start.data();
  const std::uint32_t* bs = lists.boundary->start.data();
  const double support2 = kernel.support_m() * kernel.support_m(), g = walls.gravity_m_s2;
  for_each_particle_by_cell(*lists.split, grid, bs, [&](int col, int row, std::uint32_t j) {
    const double vx = walls.wall_velocity_x(ps.role[j]);
    const double ax = walls.wall_acceleration_x(ps.role[j]);
    const double xw = ps.x[j], zw = ps.z[j];
    double sum_w = 0.0, sum_pw = 0.0, sum_u = 0.0, sum_v = 0.0;
    for_each_neighbour_range(grid, fs, col, row, [&](std::uint32_t b, std::uint32_t e, int) {
      for (std::uint32_t k = b; k < e; ++k) {
        const double dx = ps.x[k] - xw, dz = ps.z[k] - zw;   // r_f - r_w
        const double r2 = dx * dx + dz * dz;
        if (r2 >= support2) continue;
        const double wk = kernel.w(r2);
        // (g - a_w) . (r_w - r_f) with g = (0, -g), a_w = (a_x, 0): a_x dx + g dz.
        sum_pw += (ps.p[k] + ps.rho[k] * (ax * dx + g * dz)) * wk;
        sum_u += ps.u[k] * wk;
        sum_v += ps.w[k] * wk;
        sum_w += wk;
      }
    });
    // The wall pushes with p >= 0; delta-SPH sees the extrapolation itself, negative above the water
    // (the hydrostatic continuation), so a wall beside the free surface diffuses no density into it.
    const double p = AdamiWalls::wall_pressure(sum_pw, sum_w);
    set_boundary_state(walls, j, AdamiWalls::extrapolated_pressure(sum_pw, sum_w), p, walls.density_of(p), sum_w,
                       sum_u, sum_v, vx, ps);
  });
}

// The guard of the Adami walls (adami_walls.hpp) on fluid particle i in cell (col, row), added to
// its acceleration (ax, az) in the order of the boundary particles: only a particle within r0 of a
// boundary particle feels it. Called by momentum_column (sph/core/rate_passes.hpp).
[[gnu::always_inline]] inline void add_adami_guard(const AdamiWalls& guard, const CellGrid& grid,
                                                   const std::uint32_t* bs, int col, int row,
                                                   std::uint32_t i, const ParticleStore& ps, double& ax,
                                                   double& az) {
  const std::size_t nf = ps.fluid_count;
  const double r02 = guard.guard_range_m * guard.guard_range_m;
  const double xa = ps.x[i], za = ps.z[i];
  for_each_neighbour_range(grid, bs, col, row, [&](std::uint32_t b, std::uint32_t e, int) {
    for (std::uint32_t j = b; j < e; ++j) {
      const double dx = xa - ps.x[j], dz = za - ps.z[j];
      const double r2 = dx * dx + dz * dz;
      if (r2 >= r02) continue;
      const double r = std::sqrt(r2);
      const double acc = guard.guard_acceleration(r);
      if (r > 1.0e-6 * guard.guard_range_m) {
        ax += acc * dx / r;
        az += acc * dz / r;
      } else {   // on top of it: along its normal
        ax += acc * ps.normal_x[j - nf];
        az += acc * ps.normal_z[j - nf];
      }
    }
  });
}

}  // namespace coflume::sph
