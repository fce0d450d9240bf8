// The solver on an initial state made by sph/setup's build_initial_state (the builder the scene loader
// uses): a tank with a paddle at x = 0, still water, both wall models. The builder gives boundary
// particles the density rho0, so this also covers the start-up transient the hand-built tanks avoid.

#include "sph/fluid.hpp"
#include "sph/setup/geometry.hpp"
#include "setup_test_scenes.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace coflume::sph {
namespace {

FluidSetup tank_from_geometry(const std::string& walls) {
  const double d0 = 0.01, length = 0.4, height = 0.3, level = 0.145;
  FluidSetup setup;
  setup.d0_m = d0;
  setup.still_water_level_m = level;
  setup.physics.walls.name = walls;
  setup.physics.walls.layers = walls == "dynamic_boundary" ? 3 : 1;
  setup.physics.eos.depth_ref_m = level;
  setup.physics.viscosity.name = "artificial_viscosity";
  setup.physics.viscosity.alpha = 0.1;
  setup.physics.density.name = "delta_sph";
  setup.physics.threads = 1;
  Geometry g = test::paddle_tank(length, height, level);
  // Fluid on x, z = i d0 (i >= 1): the first row and column d0 from the wall lines.
  g.lattice_origin_m = Vec2(-0.5 * d0, -0.5 * d0);
  g.wall_clearance_coef = 1.0;
  build_initial_state(g, setup);
  return setup;
}

// 0.5 s of still water: no particle lost or inside a wall, density within [990, 1020] kg/m^3 (the
// hydrostatic range at this depth is 1000-1006.8 with c0 = 10 sqrt(g H)), and the kinetic energy
// left below 1e-3 of the potential energy (the start-up transient must not grow).
TEST(FluidFromGeometry, StillWaterStaysCalmWithBothWallModels) {
  for (const char* walls : {"repulsive_walls", "dynamic_boundary"}) {
    Fluid fluid(tank_from_geometry(walls));
    while (fluid.time_s() < 0.5) fluid.step(fluid.stable_time_step());
    const Diagnostics d = fluid.diagnostics();
    std::printf("[geometry tank %s] t %.3f s: KE %.3e J/m, PE %.3e J/m, rho %.2f..%.2f, in walls "
                "%lld, lost %lld\n",
                walls, d.time_s, d.kinetic_energy_J_m, d.potential_energy_J_m, d.rho_min_kg_m3,
                d.rho_max_kg_m3, static_cast<long long>(d.particles_in_walls),
                static_cast<long long>(d.particles_lost));
    EXPECT_EQ(d.particles_lost, 0) << walls;
    EXPECT_EQ(d.particles_in_walls, 0) << walls;
    EXPECT_GT(d.rho_min_kg_m3, 990.0) << walls;
    EXPECT_LT(d.rho_max_kg_m3, 1020.0) << walls;
    EXPECT_LT(d.kinetic_energy_J_m, 1e-3 * d.potential_energy_J_m) << walls;
  }
}

}  // namespace
}  // namespace coflume::sph
