// The repulsive walls' pressure term (walls.pressure_term, sph/physics/repulsive_walls.hpp) rests on
// two sums along a line of wall particles standing in for integrals over the region behind the wall:
//   sum_w W(|r_a - r_w|) l_w          for the line integral  int_wall W dS,
//   sum_w missing_volume(r_a - r_w)   for the kernel volume  int_{behind} W dA.
// Oracle: the same integrals by brute-force quadrature on a grid 400 times finer than h, for a
// particle psi = 0.5 .. 2 d0 from a straight wall (the quadratic kernel, h = 0.92 sqrt 2 d0).

#include "sph/physics/quadratic_kernel.hpp"
#include "sph/physics/repulsive_walls.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
// measured errors are at most 0.3 1/m and 0.0016 (the printout). A half segment missing at a corner,
// or a term on the wrong side of the wall, is off by 50-100 %.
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
  EXPECT_EQ(RepulsiveWalls::pressure_acceleration(-500.0, 0.0, 1000.0, 30.0, 0.01), 0.0);
  EXPECT_NEAR(RepulsiveWalls::pressure_acceleration(1000.0, 1200.0, 1000.0, 30.0, 0.01),
              2200.0 / 1000.0 * 30.0 * 0.01, 1e-12);
}

}  // namespace
}  // namespace coflume::sph
