// The run-time monitors (sph/monitors/step_monitors.hpp): each check trips on a state made to fail
// it, the report names the monitor, the step, the worst particle and its neighbourhood, the last good
// state is a real earlier state that restores, and the monitors never change the solution.

#include "sph/fluid.hpp"
#include "test_tank.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace coflume::sph {
namespace {

constexpr double kD0_m = 0.01;
constexpr std::size_t kStateHeaderBytes = 105;  // save_state(): magic, counts, times, paddle, flag, paddle acceleration

// A column 0.2 m high and fill_length_m wide in a tank length_m long and 0.3 m high, lattice d0_m,
// artificial viscosity.
FluidSetup dam_break(const MonitorConfig& monitors, double length_m, double fill_length_m, double d0_m,
                     int threads) {
  PhysicsConfig physics;
  physics.viscosity.name = "artificial_viscosity";
  physics.viscosity.alpha = 0.1;
  physics.threads = threads;
  physics.monitors = monitors;
  test::TankSpec tank;
  tank.length_m = length_m;
  tank.height_m = 0.3;
  tank.fill_length_m = fill_length_m;
  tank.depth_m = 0.2;
  tank.d0_m = d0_m;
  tank.hydrostatic_boundary = false;
  return test::make_tank(tank, physics);
}

// A 0.1 m wide, 0.2 m high column in a 0.4 m tank (200 particles): breaks within ~0.1 s.
FluidSetup small_dam_break(const MonitorConfig& monitors) { return dam_break(monitors, 0.4, 0.1, kD0_m, 1); }

// Steps until t_end or a trip; returns the trip (monitor empty when none).
TripReport run_until_trip(Fluid& fluid, double t_end_s) {
  try {
    while (fluid.time_s() < t_end_s) fluid.step(fluid.stable_time_step());
  } catch (const MonitorTrip& trip) {
    return trip.report();
  }
  return {};
}

// Overwrites one double of one particle in save_state() bytes (array k: 0 x, 1 z, 2 u, 3 w, 4 rho).
void poke(std::vector<std::uint8_t>& bytes, std::size_t n, int array, std::size_t i, double v) {
  std::memcpy(bytes.data() + kStateHeaderBytes + 8 * (array * n + i), &v, sizeof v);
}

TEST(MonitorTrip, DensityAboveBoundTripsWithWorstParticleAndNeighbourhood) {
  MonitorConfig m;
  m.density_ratio_max = 1.015;   // hydrostatic at t = 0: up to 1.009; the collapse compresses more
  Fluid fluid(small_dam_break(m));
  const TripReport r = run_until_trip(fluid, 0.3);
  ASSERT_EQ(r.monitor, "density");
  EXPECT_EQ(r.step, fluid.steps());
  EXPECT_EQ(r.time_s, fluid.time_s());
  EXPECT_GT(r.value, 1.015);
  EXPECT_GT(r.step, 2 * m.full_check_every_n_steps);   // a trip well into the run, not at start
  EXPECT_EQ(r.limit, 1.015);
  ASSERT_TRUE(r.worst.present);
  EXPECT_EQ(r.worst.role, ParticleRole::fluid);
  const ParticleView v = fluid.particles();
  // The worst particle is the densest fluid particle of the failed state.
  double rho_max = 0.0;
  for (std::size_t i = 0; i < v.size; ++i)
    if (v.role[i] == ParticleRole::fluid) rho_max = std::max(rho_max, v.rho[i]);
  EXPECT_EQ(r.worst.density_kg_m3, rho_max);
  EXPECT_EQ(v.id[r.worst.index], r.worst.id);
  EXPECT_EQ(r.value, rho_max / 1000.0);
  // Neighbourhood by brute force over all particles within 2h.
  const double radius = 2.0 * fluid.smoothing_length_m();
  std::size_t count = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < v.size; ++j) {
    if (j == r.worst.index) continue;
    const double d = std::hypot(v.x[j] - r.worst.position_m.x(), v.z[j] - r.worst.position_m.y());
    if (d <= radius) {
      ++count;
      nearest = std::min(nearest, d);
    }
  }
  EXPECT_EQ(r.neighbourhood.count, count);
  ASSERT_FALSE(r.neighbourhood.nearest_m.empty());
  EXPECT_DOUBLE_EQ(r.neighbourhood.nearest_m.front(), nearest);
  EXPECT_TRUE(std::is_sorted(r.neighbourhood.nearest_m.begin(), r.neighbourhood.nearest_m.end()));
  // The last good state is earlier, at most full_check_every_n_steps back, and the message says all.
  EXPECT_LT(r.last_good_step, r.step);
  EXPECT_GE(r.last_good_step, r.step - m.full_check_every_n_steps);
  const std::string what = MonitorTrip(r).what();
  for (const char* part : {"density", "step", "worst particle", "neighbourhood", "last good state"})
    EXPECT_NE(what.find(part), std::string::npos) << part << " missing in:\n" << what;
}

TEST(MonitorTrip, LastGoodStateRestoresAndItsViewMatches) {
  MonitorConfig m;
  m.density_ratio_max = 1.015;
  const FluidSetup setup = small_dam_break(m);
  Fluid fluid(setup);
  const TripReport r = run_until_trip(fluid, 0.3);
  ASSERT_EQ(r.monitor, "density");
  const ParticleView good = fluid.last_good_particles();
  Fluid restored(setup);
  restored.restore_state(fluid.last_good_state());
  EXPECT_EQ(restored.steps(), r.last_good_step);
  EXPECT_EQ(restored.time_s(), r.last_good_time_s);
  const ParticleView v = restored.particles();
  ASSERT_EQ(good.size, v.size);
  for (std::size_t i = 0; i < v.size; ++i) {
    ASSERT_EQ(good.x[i], v.x[i]);
    ASSERT_EQ(good.rho[i], v.rho[i]);
    ASSERT_EQ(good.id[i], v.id[i]);
    // p from the Tait equation of rho: the same as the solver's to round-off (relative 1e-9 of B).
    ASSERT_NEAR(good.p[i], v.p[i], 1e-6);
  }
  // The good state passes: stepping it again goes to the same trip at the same step.
  const TripReport again = run_until_trip(restored, 0.3);
  EXPECT_EQ(again.monitor, "density");
  EXPECT_EQ(again.step, r.step);
}

TEST(MonitorTrip, TimeStepCollapseTrips) {
  MonitorConfig m;
  m.dt_collapse_fraction = 0.9;   // the falling column's accelerations cut the force limit below
  Fluid fluid(small_dam_break(m));
  const TripReport r = run_until_trip(fluid, 0.3);
  ASSERT_EQ(r.monitor, "time_step");
  EXPECT_LT(r.value, 0.9);
  EXPECT_TRUE(r.worst.present);
}

TEST(MonitorTrip, LostParticlesTrip) {
  // The domain ends 5 cm past the column inside the tank: the front runs out of it.
  FluidSetup setup = small_dam_break(MonitorConfig{});
  setup.domain.x_max_m = 0.15;
  Fluid fluid(setup);
  const TripReport r = run_until_trip(fluid, 0.3);
  ASSERT_EQ(r.monitor, "lost");
  EXPECT_GE(r.value, 1.0);   // the first step that loses any (one or a few)
  EXPECT_GT(r.worst.position_m.x(), 0.15);   // lost: outside the domain where it left
}

TEST(MonitorTrip, NonFiniteVelocityTrips) {
  const FluidSetup setup = small_dam_break(MonitorConfig{});
  Fluid fluid(setup);
  std::vector<std::uint8_t> bytes = fluid.save_state();
  poke(bytes, fluid.particles().size, 2, 50, std::numeric_limits<double>::quiet_NaN());
  fluid.restore_state(bytes);
  const TripReport r = run_until_trip(fluid, 0.01);
  ASSERT_EQ(r.monitor, "finite");
  EXPECT_EQ(r.step, 1);
  ASSERT_TRUE(r.worst.present);
  const bool bad = !std::isfinite(r.worst.position_m.x()) || !std::isfinite(r.worst.position_m.y()) ||
                   !std::isfinite(r.worst.velocity_m_s.x()) ||
                   !std::isfinite(r.worst.velocity_m_s.y()) || !std::isfinite(r.worst.density_kg_m3);
  EXPECT_TRUE(bad);
}

TEST(MonitorTrip, ParticleBehindTheFloorTrips) {
  MonitorConfig m;
  m.full_check_every_n_steps = 1;
  const FluidSetup setup = small_dam_break(m);
  Fluid fluid(setup);
  std::vector<std::uint8_t> bytes = fluid.save_state();
  poke(bytes, fluid.particles().size, 1, 0, -0.3 * kD0_m);   // fluid particle 0 under the floor line
  fluid.restore_state(bytes);
  const TripReport r = run_until_trip(fluid, 0.01);
  ASSERT_EQ(r.monitor, "in_walls");
  EXPECT_LT(r.worst.position_m.y(), 0.0);
  EXPECT_EQ(r.worst.id, 0u);
}

// A particle just outside the right side wall's line counts as in the wall only within the wall's
// extent: beside it (z = 0.25 m, under the wall's top at 0.3 m) it is; above the wall's free end,
// 0.3, 0.85 or 1.5 d0 over the last boundary particle, it has gone over the top (a jet leaving the
// tank), which the normal of that particle alone would call behind the line. 0.3 d0 under the top
// the wall goes on past the particle's nearest boundary particle: in the wall.
TEST(MonitorTrip, AParticleOverAWallsFreeEndIsNotInTheWall) {
  MonitorConfig m;
  const FluidSetup setup = small_dam_break(m);
  Fluid fluid(setup);
  const std::vector<std::uint8_t> built = fluid.save_state();
  const std::size_t n = fluid.particles().size;
  double wall_x = -1e9, wall_top = -1e9;
  const ParticleView v = fluid.particles();
  for (std::size_t k = 0; k < v.size; ++k) {
    if (v.role[k] == ParticleRole::fluid) continue;
    wall_x = std::max(wall_x, v.x[k]);
    wall_top = std::max(wall_top, v.z[k]);
  }
  ASSERT_GT(wall_top, 0.25);
  std::size_t fluid_index = 0;
  while (v.role[fluid_index] != ParticleRole::fluid) ++fluid_index;
  for (const double z : {0.25, wall_top - 0.3 * kD0_m, wall_top + 0.3 * kD0_m, wall_top + 0.85 * kD0_m,
                         wall_top + 1.5 * kD0_m}) {
    std::vector<std::uint8_t> bytes = built;
    poke(bytes, n, 0, fluid_index, wall_x + 0.2 * kD0_m);
    poke(bytes, n, 1, fluid_index, z);
    fluid.restore_state(bytes);
    EXPECT_EQ(fluid.diagnostics().particles_in_walls, z < wall_top ? 1 : 0) << "z = " << z;
  }
}

// With several particles behind a wall the report names the deepest, how far it is behind and which
// wall: one fluid particle is put 0.1 d0 under the floor line and another 0.3 d0.
TEST(MonitorTrip, ParticlesBehindTheFloorAreReportedByTheDeepest) {
  MonitorConfig m;
  m.full_check_every_n_steps = 1;
  m.max_particles_in_walls = 1;
  const FluidSetup setup = small_dam_break(m);
  Fluid fluid(setup);
  std::vector<std::uint8_t> bytes = fluid.save_state();
  poke(bytes, fluid.particles().size, 1, 0, -0.1 * kD0_m);
  poke(bytes, fluid.particles().size, 1, 1, -0.3 * kD0_m);
  fluid.restore_state(bytes);
  const ParticleView v = fluid.particles();
  std::size_t lowest = 0;   // the fluid particle 0.3 d0 under the floor line
  for (std::size_t k = 0; k < v.size; ++k)
    if (v.role[k] == ParticleRole::fluid && v.z[k] < v.z[lowest]) lowest = k;
  const std::uint32_t deepest_id = v.id[lowest];
  const TripReport r = run_until_trip(fluid, 0.01);
  ASSERT_EQ(r.monitor, "in_walls");
  EXPECT_EQ(r.value, 2.0);
  EXPECT_EQ(r.worst.id, deepest_id);
  EXPECT_NEAR(r.worst.position_m.y(), -0.3 * kD0_m, 0.01 * kD0_m);   // one step after the poke
  EXPECT_NE(r.detail.find("d0) behind the line of wall '" + setup.structure_names.at(0) + "'"), std::string::npos)
      << r.detail;
  EXPECT_NE(r.detail.find("(0.29"), std::string::npos) << r.detail;
}

TEST(MonitorTrip, EnergyCreatedFromCompressedWaterTrips) {
  // Water seeded 4 % compressed everywhere (no hydrostatic profile) expands: elastic energy
  // ~ c0^2 (0.04)^2 / 2 = 0.17 J/kg becomes kinetic energy, well above 2 % of g D = 0.04 J/kg. The
  // mechanical energy E_kin + E_pot grows without a source: the energy monitor must see it.
  FluidSetup setup = small_dam_break(MonitorConfig{});
  for (auto& p : setup.particles)
    if (p.role == ParticleRole::fluid) p.density_kg_m3 = 1040.0;
  Fluid fluid(setup);
  const TripReport r = run_until_trip(fluid, 0.1);
  ASSERT_EQ(r.monitor, "energy");
  EXPECT_GT(r.value, r.limit);
}

TEST(MonitorTrip, DisabledMonitorsNeitherTripNorKeepAState) {
  MonitorConfig m;
  m.enabled = false;
  m.density_ratio_max = 1.002;
  Fluid fluid(small_dam_break(m));
  const TripReport r = run_until_trip(fluid, 0.05);
  EXPECT_EQ(r.monitor, "");
  EXPECT_TRUE(fluid.last_good_state().empty());
  EXPECT_EQ(fluid.last_good_step(), -1);
}

TEST(MonitorTrip, MonitorsDoNotChangeTheSolution) {
  MonitorConfig off;
  off.enabled = false;
  Fluid with(small_dam_break(MonitorConfig{}));
  Fluid without(small_dam_break(off));
  for (int k = 0; k < 200; ++k) {
    with.step(with.stable_time_step());
    without.step(without.stable_time_step());
  }
  // The particle state is the same; the monitored fluid's checkpoint adds its energy budget after it.
  const std::vector<std::uint8_t> a = with.save_state(), b = without.save_state();
  ASSERT_GT(a.size(), b.size());
  EXPECT_TRUE(std::equal(b.begin(), b.end(), a.begin()));
}

TEST(MonitorTrip, BadConfigurationIsRefusedByName) {
  MonitorConfig m;
  m.full_check_every_n_steps = 0;
  try {
    Fluid fluid(small_dam_break(m));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("full_check_every_n_steps"), std::string::npos);
  }
  MonitorConfig d;
  d.density_ratio_min = 1.1;
  EXPECT_THROW(Fluid(small_dam_break(d)), std::invalid_argument);
}


void advance(Fluid& fluid, int steps) {
  for (int i = 0; i < steps; ++i) fluid.step(fluid.stable_time_step());
}

// The sweep behind the energy budget and the density bounds sums its particles in chunks of at
// least 8192 on every thread: with about 25,000 fluid particles (four chunks) the budget after some
// steps must be the same on one, two and three threads, bit for bit.
TEST(MonitorTrip, EnergyBudgetIsTheSameOnEveryThreadCount) {
  const auto budget_after_steps = [](int threads) {
    Fluid fluid(dam_break(MonitorConfig{}, 1.0, 0.5, 0.002, threads));
    const ParticleView v = fluid.particles();
    EXPECT_GT(std::count(v.role.begin(), v.role.end(), ParticleRole::fluid), 3 * 8192);
    advance(fluid, 8);
    return fluid.energy_budget_excess_J_m();
  };
  const double one = budget_after_steps(1);
  ASSERT_NE(one, 0.0);
  EXPECT_EQ(budget_after_steps(2), one);
  EXPECT_EQ(budget_after_steps(3), one);
}

// A checkpoint (save_state) carries the energy budget: the resumed fluid's budget after further
// steps equals the uninterrupted one's bit for bit. A last good state carries none: restoring it
// starts the budget afresh (excess 0 at the restored state).
TEST(MonitorTrip, CheckpointContinuesTheEnergyBudgetAndLastGoodStateRebasesIt) {
  const FluidSetup setup = small_dam_break(MonitorConfig{});
  Fluid straight(setup);
  advance(straight, 30);
  const std::vector<std::uint8_t> checkpoint = straight.save_state();
  advance(straight, 30);
  ASSERT_NE(straight.energy_budget_excess_J_m(), 0.0);

  Fluid resumed(setup);
  resumed.restore_state(checkpoint);
  advance(resumed, 30);
  EXPECT_EQ(resumed.energy_budget_excess_J_m(), straight.energy_budget_excess_J_m());

  Fluid rolled_back(setup);
  rolled_back.restore_state(straight.last_good_state());
  EXPECT_EQ(rolled_back.energy_budget_excess_J_m(), 0.0);
  EXPECT_EQ(rolled_back.steps(), straight.last_good_step());
}

}  // namespace
}  // namespace coflume::sph
