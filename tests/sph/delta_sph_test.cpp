// Delta-SPH's pair term (sph/physics/delta_sph.hpp) against its formula, and its hydrostatic
// correction: a pair in the hydrostatic column of the Tait fluid is not diffused (to the O(dz^3) of
// the trapezoid), with the correction's constant-slope predecessor it was by the Tait curvature, and
// without the correction it is; the non-hydrostatic part is diffused as a density difference.

#include "sph/physics/delta_sph.hpp"
#include "sph/physics/tait_equation_of_state.hpp"
#include "tait_column.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace coflume::sph {
namespace {

constexpr double kRho0 = 1000.0, kG = 9.81, kC0 = 14.0;

DeltaSph plain_delta() { return DeltaSph{0.1 * 0.013 * kC0, 1.7e-6, 0.0, 1.0 / (kC0 * kC0)}; }
DeltaSph corrected_delta() { return DeltaSph{0.1 * 0.013 * kC0, 1.7e-6, kG, 1.0 / (kC0 * kC0)}; }

// The density of the Tait column at a depth, integrated numerically (RK4 in 10 um steps,
// tests/sph/tait_column.hpp).
double hydrostatic_density(double depth_m) {
  const test::TaitColumn column = test::tait_column_for(kC0, kRho0, 7.0, kG);
  return column.density_kg_m3(column.pressure_by_rk4_pa(depth_m));
}

TEST(DeltaSph, PairTermFollowsMolteniAndColagrossi) {
  const DeltaSph d = plain_delta();
  const double rho_a = 1001.0, rho_b = 1003.5, m_b = 0.1, r2 = 1.2e-4, F = -35.0;
  const double expected = d.coefficient_m2_s * (-2.0) * (rho_b - rho_a) * r2 * F / (r2 + d.eta2_m2) * m_b / rho_b;
  EXPECT_DOUBLE_EQ(d.rate(rho_a, rho_b, 0.0, 0.0, 0.007, m_b, r2, F), expected);
  EXPECT_GT(d.rate(rho_a, rho_b, 0.0, 0.0, 0.007, m_b, r2, F), 0.0);   // the lighter particle gains density
}

TEST(DeltaSph, HydrostaticCorrectionLeavesAPairOfTheTaitColumnUndiffused) {
  // c0 = 10 sqrt(g H), H = 0.2 m (the still-water tank): a pair near the floor, b 1 cm below a.
  const TaitEquationOfState eos(kRho0, 7.0, kC0);
  const double depth_a = 0.19, dz = 0.01;
  const double rho_a = hydrostatic_density(depth_a), rho_b = hydrostatic_density(depth_a + dz);
  const double p_a = eos.pressure_pa(rho_a), p_b = eos.pressure_pa(rho_b);
  const DeltaSph plain = plain_delta(), corrected = corrected_delta();
  const double r2 = dz * dz, F = -35.0, m_b = 0.1;
  const double plain_rate = plain.rate(rho_a, rho_b, p_a, p_b, dz, m_b, r2, F);
  const double corrected_rate = corrected.rate(rho_a, rho_b, p_a, p_b, dz, m_b, r2, F);
  // The constant slope rho0 g / c0^2 misses the column's difference by the Tait curvature, about 5 %
  // here: what the pair diffused before.
  const double constant_slope_residual = rho_b - rho_a - kRho0 * kG / (kC0 * kC0) * dz;
  EXPECT_LT(constant_slope_residual, -0.03 * (rho_b - rho_a));
  EXPECT_GT(plain_rate, 0.0);   // plain diffusion takes density from the deeper particle b to a
  EXPECT_LT(std::abs(corrected.difference(rho_a, rho_b, p_a, p_b, dz)), 1e-4 * std::abs(constant_slope_residual));
  EXPECT_LT(std::abs(corrected_rate), 1e-4 * std::abs(plain_rate));
}

TEST(DeltaSph, HydrostaticCorrectionDiffusesTheNonHydrostaticPartAsADensityDifference) {
  const TaitEquationOfState eos(kRho0, 7.0, kC0);
  const double dz = 0.01, rho_a = hydrostatic_density(0.1), rho_b = hydrostatic_density(0.1 + dz);
  const double rho_b1 = rho_b + 0.05;   // one small excess on b, linear in the equation of state
  const DeltaSph d = corrected_delta();
  const double excess = d.difference(rho_a, rho_b1, eos.pressure_pa(rho_a), eos.pressure_pa(rho_b1), dz);
  // (p(rho_b + e) - p(rho_b)) / c0^2 = e (rho_b/rho0)^6 (1 + O(e)), less half of g dz e / c0^2.
  const double expected = 0.05 * std::pow(rho_b / kRho0, 6.0) - 0.5 * kG * 0.05 * dz / (kC0 * kC0);
  EXPECT_NEAR(excess, expected, 1e-3 * 0.05);
  // Antisymmetric: the pair seen from b is the same difference reversed.
  EXPECT_NEAR(d.difference(rho_b1, rho_a, eos.pressure_pa(rho_b1), eos.pressure_pa(rho_a), -dz), -excess, 1e-12);
}

}  // namespace
}  // namespace coflume::sph
