// Oracles 1 and 2 of docs/theory.md section 6: dispersion, Biesel and the evanescent sum against the golden
// table, residuals, and the shallow/deep limits.
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/reflection_coefficient.hpp"
#include "wavemaker/second_order_piston.hpp"
#include "golden_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace coflume::wavemaker {
namespace {

constexpr double g = kStandardGravity_m_per_s2;
constexpr double kPi = std::numbers::pi;

TEST(LinearWaveTheory, DispersionMatchesGoldenTableTo1e10) {
  for (const auto& row : testing::read_golden_table()) {
    const double omega = 2.0 * kPi / row.period_s;
    const double k = wave_number_per_m(omega, row.depth_m, g);
    // Golden values printed to 17 significant digits; docs/theory.md oracle 1 asks 1e-10 relative.
    EXPECT_NEAR(k / row.k_per_m - 1.0, 0.0, 1e-10) << "T = " << row.period_s;
    EXPECT_NEAR(k * row.depth_m / row.kh - 1.0, 0.0, 1e-10);
    EXPECT_NEAR(2.0 * kPi / k / row.wavelength_m - 1.0, 0.0, 1e-10);
  }
}

TEST(LinearWaveTheory, DispersionResidualBelow1e13FromVeryShallowToDeep) {
  // k0 h from 1e-4 to 40 (docs/theory.md section 1), omega chosen from the deep-water k0 = omega^2/g.
  const double h = 0.325;
  for (double k0h = 1e-4; k0h <= 40.0; k0h *= 1.37) {
    const double omega = std::sqrt(g * k0h / h);
    const double k = wave_number_per_m(omega, h, g);
    const double residual = (g * k * std::tanh(k * h) - omega * omega) / (omega * omega);
    EXPECT_LT(std::abs(residual), 1e-13) << "k0h = " << k0h;
  }
}

TEST(LinearWaveTheory, FentonMcKeeStartIsWithinTwoPercent) {
  const double h = 0.325;
  for (double k0h = 1e-4; k0h <= 40.0; k0h *= 1.37) {
    const double omega = std::sqrt(g * k0h / h);
    // docs/theory.md: within 1.7 % of the exact k.
    EXPECT_LT(std::abs(fenton_mckee_wave_number_per_m(omega, h, g) / wave_number_per_m(omega, h, g) - 1.0), 0.017);
  }
}

TEST(LinearWaveTheory, ShallowAndDeepLimits) {
  const double h = 0.325;
  // Shallow: omega = k sqrt(g h) (1 - (kh)^2/6 + ...); at kh ~ 1e-4 the relative correction is ~1.7e-9.
  const double omega_shallow = 1e-4 * std::sqrt(g / h);
  const double k_shallow = wave_number_per_m(omega_shallow, h, g);
  EXPECT_NEAR(k_shallow * std::sqrt(g * h) / omega_shallow, 1.0, 1e-8);
  // Deep: k = omega^2/g when tanh kh = 1 to double precision (kh = 40).
  const double omega_deep = std::sqrt(g * 40.0 / h);
  EXPECT_NEAR(wave_number_per_m(omega_deep, h, g) * g / (omega_deep * omega_deep), 1.0, 1e-15);
  // Biesel limits: c0 -> kh (shallow) and -> 2 (deep); flap c0 -> kh/2 and -> 2.
  EXPECT_NEAR(piston_height_to_stroke(1e-4) / 1e-4, 1.0, 1e-8);
  EXPECT_NEAR(piston_height_to_stroke(40.0), 2.0, 1e-15);
  EXPECT_NEAR(flap_height_to_stroke(1e-4) / 0.5e-4, 1.0, 1e-4);
  EXPECT_NEAR(flap_height_to_stroke(400.0), 2.0 - 2.0 / 400.0, 1e-12);
  // Group velocity: sqrt(g h) shallow, half the phase speed deep.
  EXPECT_NEAR(group_velocity_m_per_s(omega_shallow, h, g) / std::sqrt(g * h), 1.0, 1e-8);
  EXPECT_NEAR(group_velocity_m_per_s(omega_deep, h, g) / (0.5 * g / omega_deep), 1.0, 1e-12);
  // Stokes bound harmonic deep-water limit: k H^2 / 8.
  EXPECT_NEAR(stokes_second_harmonic_amplitude_m(100.0, 1.0, 0.1) / (100.0 * 0.01 / 8.0), 1.0, 1e-12);
}

TEST(LinearWaveTheory, BieselAndEvanescentMatchGoldenTable) {
  for (const auto& row : testing::read_golden_table()) {
    const double omega = 2.0 * kPi / row.period_s;
    const double kh = wave_number_per_m(omega, row.depth_m, g) * row.depth_m;
    // Oracle 2: 1e-10 relative for c0; c_e with exactly 400 modes to 1e-6 absolute.
    EXPECT_NEAR(piston_height_to_stroke(kh) / row.c0_piston - 1.0, 0.0, 1e-10);
    EXPECT_NEAR(flap_height_to_stroke(kh) / row.c0_flap - 1.0, 0.0, 1e-10);
    EXPECT_NEAR(evanescent_wave_number_per_m(1, omega, row.depth_m, g) * row.depth_m / row.k1h - 1.0, 0.0, 1e-10);
    EXPECT_NEAR(piston_evanescent_sum(omega, row.depth_m, 400, g), row.c_e_400, 1e-6);
  }
}

TEST(LinearWaveTheory, EvanescentRootsLieInTheirIntervalsAndSolveTheRelation) {
  const double h = 0.325, omega = 2.0 * kPi / 1.3;
  const auto k = evanescent_wave_numbers_per_m(400, omega, h, g);
  for (int n = 1; n <= 400; ++n) {
    const double knh = k[static_cast<std::size_t>(n - 1)] * h;
    EXPECT_GT(knh, (n - 0.5) * kPi);
    EXPECT_LT(knh, n * kPi);
    const double residual = omega * omega + g * k[static_cast<std::size_t>(n - 1)] * std::tan(knh);
    EXPECT_LT(std::abs(residual) / (omega * omega), 1e-9) << n;  // tan is steep near (n-1/2) pi
  }
}

TEST(LinearWaveTheory, SeedWorkedExample) {
  // docs/theory.md section 1 worked example, printed to 6-7 digits.
  const auto r = regular_wave_theory(1.3, 0.325, 0.14);
  EXPECT_NEAR(r.wave_number_per_m, 3.108953, 1e-6);
  EXPECT_NEAR(r.kh, 1.010410, 1e-6);
  EXPECT_NEAR(r.wavelength_m, 2.020997, 1e-6);
  EXPECT_NEAR(r.piston_height_to_stroke, 0.991313, 1e-6);
  EXPECT_NEAR(r.stroke_m, 0.141227, 1e-6);
  EXPECT_NEAR(r.evanescent_sum, 0.0595, 5e-5);
  EXPECT_NEAR(1.0 / r.first_evanescent_wave_number_per_m, 0.113, 5e-4);
  EXPECT_NEAR(r.ursell_number, 16.7, 0.05);
  // Beat length of the spurious free second harmonic: 2 pi / |k2 - 2k| = 1.88 m.
  const double k2 = wave_number_per_m(2.0 * r.omega_rad_per_s, 0.325, g);
  EXPECT_NEAR(2.0 * kPi / std::abs(k2 - 2.0 * r.wave_number_per_m), 1.88, 0.005);
}

TEST(ReflectionCoefficient, ShallowWaterGainMatchesGoldenTable) {
  const double h = 0.325;
  for (const auto& row : testing::read_golden_table()) {
    const auto site = paddle_gauge_site(2.0 * kPi / row.period_s, h, 0.0, 400, g);
    const double r = std::abs(paddle_reflection_coefficient(std::sqrt(g / h), site));
    // Golden printed to 8 digits, but its last digit depends on the evanescent truncation: with 400
    // modes we land 1.6e-7 above it at T = 0.8 s (100 modes: 3e-6 below; converged: 3e-7 above), so
    // the column was evaluated with a truncation between 100 and 400 modes. 2e-7 covers that.
    EXPECT_NEAR(r, row.r_shallow, 2e-7);
  }
}

TEST(ReflectionCoefficient, ShallowWaterGainGaugeDistanceSensitivity) {
  // docs/theory.md section 2: x_g = 0 / 0.02 / 0.05 / 0.10 m gives 6.8 / 8.3 / 11.4 / 17.9 % (seed case).
  const double h = 0.325, omega = 2.0 * kPi / 1.3;
  const double expected[] = {0.068, 0.083, 0.114, 0.179};
  const double distance[] = {0.0, 0.02, 0.05, 0.10};
  for (int i = 0; i < 4; ++i) {
    const auto site = paddle_gauge_site(omega, h, distance[i], 400, g);
    EXPECT_NEAR(std::abs(paddle_reflection_coefficient(std::sqrt(g / h), site)), expected[i], 0.0006) << distance[i];
  }
}

TEST(ReflectionCoefficient, IdealGainAbsorbsCompletelyAndPassivityBound) {
  const double h = 0.325;
  for (double kh = 0.1; kh < 3.0; kh += 0.1) {
    const double omega = angular_frequency_rad_per_s(kh / h, h, g);
    for (double xg : {0.0, 0.05}) {
      const auto site = paddle_gauge_site(omega, h, xg, 400, g);
      EXPECT_LT(std::abs(paddle_reflection_coefficient(ideal_absorption_gain(site), site)), 1e-12);
    }
    // A purely reactive gain (Re G = 0) reflects fully at x_g = 0; a positive-real one less than fully.
    const auto site0 = paddle_gauge_site(omega, h, 0.0, 400, g);
    EXPECT_NEAR(std::abs(paddle_reflection_coefficient({0.0, 3.0}, site0)), 1.0, 1e-12);
    EXPECT_LT(std::abs(paddle_reflection_coefficient({0.5, 3.0}, site0)), 1.0);
  }
}

// The standing wave's mean level against a brute-force average of the surface Bernoulli terms of the
// linear potential phi = (g A / omega) cosh k(z + h) / cosh kh cos kx sin(omega t): u, w and phi_zt by
// central differences of phi (not the closed forms), averaged over a period on 400 points. The formula
// leaves the constant out, so differences between positions are compared. Finite differences of step
// 1e-4 / k leave about 1e-8 of the scale; 1e-6 of (A^2 k/4) coth 2kh is the bound.
TEST(LinearWaveTheory, StandingWaveMeanLevelMatchesTheAveragedBernoulliTerms) {
  for (const double kh : {0.3, 1.0104, 3.0}) {
    const double depth = 0.325, k = kh / depth, omega = angular_frequency_rad_per_s(k, depth, g), A = 0.1;
    const auto phi = [&](double x, double z, double t) {
      return g * A / omega * std::cosh(k * (z + depth)) / std::cosh(kh) * std::cos(k * x) * std::sin(omega * t);
    };
    const double d = 1e-4 / k, dt = 1e-4 / omega;
    const auto averaged_bernoulli = [&](double x) {
      const int n = 400;
      double sum = 0.0;
      for (int i = 0; i < n; ++i) {
        const double t = 2.0 * kPi / omega * i / n;
        const double u = (phi(x + d, 0.0, t) - phi(x - d, 0.0, t)) / (2.0 * d);
        const double w = (phi(x, d, t) - phi(x, -d, t)) / (2.0 * d);
        const double eta = -(phi(x, 0.0, t + dt) - phi(x, 0.0, t - dt)) / (2.0 * dt) / g;
        const double phi_zt = (phi(x, d, t + dt) - phi(x, -d, t + dt) - phi(x, d, t - dt) + phi(x, -d, t - dt)) /
                              (4.0 * d * dt);
        sum += (-0.5 * (u * u + w * w) - eta * phi_zt) / g;
      }
      return sum / n;
    };
    const double scale = 0.25 * A * A * k / std::tanh(2.0 * kh);
    const double x0 = 0.37 / k;
    for (const double x : {0.0, 0.5 / k, 1.3 / k, 2.9 / k}) {
      const double brute = averaged_bernoulli(x) - averaged_bernoulli(x0);
      const double formula = standing_wave_mean_level_m(x, k, depth, A) - standing_wave_mean_level_m(x0, k, depth, A);
      EXPECT_NEAR(formula, brute, 1e-6 * scale) << "kh " << kh << ", kx " << k * x;
    }
  }
}

TEST(SecondOrderPiston, MadsenCorrectionLimits) {
  // Deep water: 3 cosh/sinh^3 -> 0 and c0 -> 2, so X2 -> -H^2/(32 h).
  EXPECT_NEAR(madsen_second_order_paddle_amplitude_m(30.0, 1.0, 0.1), -0.01 / 32.0, 1e-12);
  // Shallow water: dominated by 3 H^2 / (32 h (kh)^3).
  const double kh = 0.01;
  EXPECT_NEAR(madsen_second_order_paddle_amplitude_m(kh, 1.0, 0.001) / (3e-6 / (32.0 * kh * kh * kh)), 1.0, 1e-3);
}

}  // namespace
}  // namespace coflume::wavemaker
