// The depth-integrated flux and volume on a vertical line (sph/probes/depth_integrated_flux.hpp) on
// hand-built lattices: a uniform current reads u0 times the lattice's water depth to rounding (the
// raised cosine sums to 1/d0 over a lattice's columns), a sinusoidal velocity reads its depth
// integral times the smoothing's exact factor sin(kR)/(kR)/(1 - (kR/pi)^2), and the line's range and
// the particles' role are respected.

#include "probe_test_particles.hpp"
#include "sph/probes/depth_integrated_flux.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace coflume::sph {
namespace {

constexpr double d0 = 0.01;

// sum over the rows of one column of V_b / d0 (V_b = m_b / rho_b): the depth the volume sum must give.
double column_depth(const test::ParticleStore& s, double x_column) {
  double depth = 0.0;
  for (std::size_t b = 0; b < s.x.size(); ++b)
    if (std::abs(s.x[b] - x_column) < 1e-9 && s.role[b] == ParticleRole::fluid) depth += s.mass[b] / s.rho[b] / d0;
  return depth;
}

TEST(DepthIntegratedFlux, AUniformCurrentReadsItsVelocityTimesTheDepth) {
  test::ParticleStore store;
  test::add_still_water(store, 0.0, 100, 0.0, 0.3, d0);   // 100 x 30 particles
  for (auto& u : store.u) u = 0.12;
  const ProbeContext c = test::make_context(store, d0);
  const double depth = column_depth(store, 0.505);
  EXPECT_NEAR(depth, 0.3, 0.3 * 1e-2);   // hydrostatic compression (mean 0.45 %): V_b a little under d0^2
  for (double x : {0.5, 0.5037, 0.512}) {
    EXPECT_NEAR(depth_integrated_volume_m(c, x, 0.0, 1.0), depth, 1e-12) << x;
    EXPECT_NEAR(depth_integrated_flux_m2_per_s(c, x, 0.0, 1.0), 0.12 * depth, 1e-12) << x;
  }
  // The range bounds the line: the lower half only.
  double lower = 0.0;
  for (std::size_t b = 0; b < store.x.size(); ++b)
    if (std::abs(store.x[b] - 0.505) < 1e-9 && store.z[b] <= 0.15) lower += store.mass[b] / store.rho[b] / d0;
  EXPECT_NEAR(depth_integrated_volume_m(c, 0.5, 0.0, 0.15), lower, 1e-12);
}

// The smoothing's transform w^(q) = sin(qR)/(qR) / (1 - (qR/pi)^2); on a lattice of spacing d0 the sum
// over columns adds the aliases w^(k + 2 pi n/d0) (Poisson summation), which bound the difference.
double smoothing_transform(double q) {
  const double qr = q * flux_smoothing_over_d0 * d0;
  return std::sin(qr) / qr / (1.0 - (qr / std::numbers::pi) * (qr / std::numbers::pi));
}

TEST(DepthIntegratedFlux, ASinusoidalVelocityReadsItsIntegralTimesTheSmoothingFactor) {
  test::ParticleStore store;
  test::add_still_water(store, 0.0, 300, 0.0, 0.2, d0);
  const double k = 2.0 * std::numbers::pi / 0.3;   // L = 30 d0
  for (std::size_t b = 0; b < store.x.size(); ++b) store.u[b] = 0.05 * std::cos(k * store.x[b]);
  const ProbeContext c = test::make_context(store, d0);
  const double depth = column_depth(store, 1.505);
  const double factor = smoothing_transform(k);
  double aliases = 0.0;
  for (int n : {-3, -2, -1, 1, 2, 3}) aliases += std::abs(smoothing_transform(k + 2.0 * std::numbers::pi * n / d0));
  EXPECT_LT(1.0 - factor, 0.02);
  EXPECT_GT(1.0 - factor, 2.0 * aliases);   // the smoothing is visible against the aliases' bound
  for (double x : {1.5, 1.53, 1.61}) {
    const double want = 0.05 * depth * std::cos(k * x) * factor;
    EXPECT_NEAR(depth_integrated_flux_m2_per_s(c, x, 0.0, 1.0), want, aliases * 0.05 * depth) << x;
  }
}

TEST(DepthIntegratedFlux, WallParticlesAreNotCounted) {
  test::ParticleStore store;
  test::add_still_water(store, 0.0, 100, 0.0, 0.3, d0);
  const ProbeContext before = test::make_context(store, d0);
  const double fluid_only = depth_integrated_volume_m(before, 0.5, -1.0, 1.0);
  for (int i = 0; i < 100; ++i) store.add((i + 0.5) * d0, -0.5 * d0, ParticleRole::wall, 1000.0, 0.0, 1000.0 * d0 * d0);
  const ProbeContext after = test::make_context(store, d0);
  EXPECT_EQ(depth_integrated_volume_m(after, 0.5, -1.0, 1.0), fluid_only);
}

}  // namespace
}  // namespace coflume::sph
