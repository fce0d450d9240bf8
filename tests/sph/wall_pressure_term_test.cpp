// The repulsive walls' pressure term (walls.pressure_term, sph/physics/repulsive_walls.hpp) rests on
// two sums along a line of wall particles standing in for integrals over the region behind the wall:
//   sum_w W(|r_a - r_w|) l_w          for the line integral  int_wall W dS,
//   sum_w missing_volume(r_a - r_w)   for the kernel volume  int_{behind} W dA.
// Oracle: the same integrals by brute-force quadrature on a grid 400 times finer than h, for a
// particle psi = 0.5 .. 2 d0 from a straight wall (the quadratic kernel, h = 0.92 sqrt 2 d0).

#include "sph/physics/quadratic_kernel.hpp"
#include "sph/physics/repulsive_walls.hpp"
#include "sph/core/fluid_state.hpp"
#include "sph/setup/geometry.hpp"
#include "setup_test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace coflume::sph {
namespace {

constexpr double kD0 = 0.01;
const double kH = 0.92 * std::sqrt(2.0) * kD0;

double w_masked(const QuadraticKernel& k, double r2) {
  return r2 < k.support_m() * k.support_m() ? k.w(r2) : 0.0;
}

// A wall along z = 0 (normal +z), particles every d0 from -4h to 4h, particle a at (x_a, psi).
struct WallSums {
  double line = 0.0, volume = 0.0;
};
WallSums wall_sums(const QuadraticKernel& k, double x_a, double psi) {
  WallSums s;
  const double support2 = k.support_m() * k.support_m();
  for (int i = -40; i <= 40; ++i) {
    const double dx = x_a - i * kD0, dz = psi;
    const double r2 = dx * dx + dz * dz;
    if (r2 >= support2) continue;
    s.line += k.w(r2) * kD0;
    s.volume += RepulsiveWalls::missing_volume(k, dx, dz, 0.0, 1.0, support2, kD0);
  }
  return s;
}

WallSums brute_force(const QuadraticKernel& k, double psi) {
  const double step = k.h / 400.0, reach = k.support_m();
  WallSums s;
  for (double x = -reach + 0.5 * step; x < reach; x += step) {
    s.line += w_masked(k, x * x + psi * psi) * step;
    for (double z = -0.5 * step; z > -reach; z -= step) {
      const double dz = psi - z;
      s.volume += w_masked(k, x * x + dz * dz) * step * step;
    }
  }
  return s;
}

// Tolerance: judged against each quantity at the first fluid row (psi = d0/2, where the term does its
// work: line integral 38.9 1/m, volume 0.275): within 1 % of that, 0.39 1/m and 0.0028. The sums
// are a midpoint rule of spacing d0 along the wall (about 0.77 h) and of eight steps of h/4 into it;
// measured errors are at most 0.3 1/m and 0.0016 (the printout). The line sum here is the formula
// the solver sums (its use there: the resting-column test below); the wall lengths at corners are
// checked by SetupBoundary.WallLengthsTileTheWallLine.
TEST(WallPressureTerm, WallSumsMatchTheIntegralsBehindAStraightWall) {
  const QuadraticKernel k(kH);
  const WallSums first_row = brute_force(k, 0.5 * kD0);
  for (double psi_d0 : {0.5, 1.0, 1.5, 2.0}) {
    const double psi = psi_d0 * kD0;
    const WallSums exact = brute_force(k, psi);
    for (double x_a : {0.0, 0.25 * kD0, 0.5 * kD0}) {   // on, between and halfway to a particle
      const WallSums sum = wall_sums(k, x_a, psi);
      std::printf("[wall sums] psi %.1f d0, x %.2f d0: line %.4f (exact %.4f) 1/m, volume %.5f "
                  "(exact %.5f)\n",
                  psi_d0, x_a / kD0, sum.line, exact.line, sum.volume, exact.volume);
      EXPECT_NEAR(sum.line, exact.line, 0.01 * first_row.line) << psi_d0;
      EXPECT_NEAR(sum.volume, exact.volume, 0.01 * first_row.volume) << psi_d0;
    }
  }
}

// The wall pushes, never pulls: a tensile particle next to an empty wall gets no pressure force, and
// the force is the mean of the two pressures times the line weight.
TEST(WallPressureTerm, PressureAccelerationPushesOnlyAndAveragesBothPressures) {
  EXPECT_EQ(RepulsiveWalls::pressure_acceleration(-500.0, 0.0, 1000.0, 30.0 * 0.01), 0.0);
  EXPECT_NEAR(RepulsiveWalls::pressure_acceleration(1000.0, 1200.0, 1000.0, 30.0 * 0.01),
              2200.0 / 1000.0 * 30.0 * 0.01, 1e-12);
}

}  // namespace
}  // namespace coflume::sph

namespace coflume::sph {
namespace {

// The terms inside the solver, on the builder's still-water tank at t = 0 (0.4 m x 0.145 m,
// d0 = 0.01 m, paddle line, floor and end wall; the first row d0/2 above the floor).
FluidState built_tank(bool pressure_term, int layers = 1) {
  FluidSetup setup;
  setup.physics.walls.layers = layers;
  setup.d0_m = kD0;
  setup.still_water_level_m = 0.145;
  setup.physics.eos.depth_ref_m = 0.145;
  setup.physics.walls.pressure_term = pressure_term;
  setup.physics.threads = 1;
  Geometry g = test::paddle_tank(0.4, 0.3, 0.145);
  g.lattice_origin_m = Vec2(0.0, 0.0);
  build_initial_state(g, setup);
  return FluidState(setup);
}

// Mean of f over the fluid particles of the row at height z (mid-tank, 0.1 < x < 0.3 m).
template <class F>
double row_mean(const FluidState& s, double z, F f) {
  const ParticleStore& ps = s.particles;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < ps.fluid_count; ++i) {
    if (std::abs(ps.z[i] - z) < 0.1 * kD0 && ps.x[i] > 0.1 && ps.x[i] < 0.3) {
      sum += f(i);
      ++n;
    }
  }
  EXPECT_GT(n, 10);
  return sum / n;
}

// Oracles: hydrostatics and the force balance of a resting column. The wall pressure of a floor
// particle is rho0 g H (the fluid's pressures extrapolated to z = 0; Tait's density is within 0.7 %
// of rho0 at this depth): within 1 %. The net acceleration of the first two rows, which without the
// term is -157 m/s^2 of one-sided pull at 0.2 m depth before the repulsion: within g/2 with it (a
// flipped pressure term gives about -300 m/s^2, a flipped volume term about -10 m/s^2).
TEST(WallPressureTerm, RestingColumnIsHeldByThePressureTermAndWallPressureIsHydrostatic) {
  const FluidState s = built_tank(true);
  const ParticleStore& ps = s.particles;
  const double rho_g_h = 1000.0 * 9.81 * 0.145;
  int floor_walls = 0;
  for (std::size_t k = 0; k < ps.boundary_count(); ++k) {
    const std::size_t j = ps.fluid_count + k;
    if (ps.role[j] != ParticleRole::wall || std::abs(ps.z[j]) > 1e-12 || ps.x[j] < 0.1 || ps.x[j] > 0.3) continue;
    ++floor_walls;
    EXPECT_NEAR(ps.wall_p[k], rho_g_h, 0.01 * rho_g_h) << "floor particle at x = " << ps.x[j];
  }
  EXPECT_GT(floor_walls, 10);
  for (double z : {0.5 * kD0, 1.5 * kD0}) {
    const double az = row_mean(s, z, [&](std::size_t i) { return double(ps.az[i]); });
    std::printf("[resting column] row z = %.3f m: mean az %.3f m/s^2\n", z, az);
    EXPECT_LT(std::abs(az), 0.5 * 9.81) << z;
  }
}

// The continuity term: a first-row particle moving towards the floor is compressed by
// rho_a |w| sum_w W_aw l_w more than without the term (the wall's missing fluid at rest), one moving
// away (its density above rho0) relaxed by as much. Oracle: that line sum computed here from the
// positions and the builder's wall lengths; tolerance 1e-3 relative (drho is stored in float).
TEST(WallPressureTerm, ContinuityTermCompressesTowardsTheWallAndRelaxesAway) {
  for (double w : {-0.05, 0.05}) {
    FluidState on = built_tank(true), off = built_tank(false);
    std::size_t a = 0;
    for (std::size_t i = 0; i < on.particles.fluid_count; ++i) {
      if (std::abs(on.particles.x[i] - 0.205) < 1e-9 && std::abs(on.particles.z[i] - 0.005) < 1e-9) a = i;
    }
    ASSERT_NEAR(on.particles.z[a], 0.005, 1e-9);
    ASSERT_EQ(off.particles.x[a], on.particles.x[a]);
    on.particles.w[a] = w;
    off.particles.w[a] = w;
    on.evaluate_rates_now();
    off.evaluate_rates_now();
    const QuadraticKernel k(kH);
    double line = 0.0;
    const ParticleStore& ps = on.particles;
    for (std::size_t j = ps.fluid_count; j < ps.size; ++j) {
      const double dx = ps.x[a] - ps.x[j], dz = ps.z[a] - ps.z[j];
      const double nz = ps.normal_z[j - ps.fluid_count], nx = ps.normal_x[j - ps.fluid_count];
      if (dx * nx + dz * nz <= 0.0 || dx * dx + dz * dz >= k.support_m() * k.support_m()) continue;
      line += k.w(dx * dx + dz * dz) * 0.01 * (0.0 - w) * nz;   // floor particles: l_w = d0, n = +z
    }
    const double expected = ps.rho[a] * line;
    const double diff = double(on.particles.drho[a]) - double(off.particles.drho[a]);
    std::printf("[continuity term] w = %+.2f m/s: drho difference %.3f, expected %.3f kg/m^3/s\n", w,
                diff, expected);
    EXPECT_NEAR(diff, expected, 1e-3 * std::abs(expected));
    EXPECT_GT(diff * -w, 0.0);   // compresses when moving down (w < 0), relaxes when moving up
  }
}

// The sums along the wall line stand for all the fluid behind it: a second layer of wall particles
// would count it twice, so the setup is refused with the key named.
TEST(WallPressureTerm, RefusesMoreThanOneWallLayer) {
  try {
    built_tank(true, 2);
    FAIL() << "a two-layer repulsive wall with the pressure term was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("walls.pressure_term"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("layers"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace coflume::sph
