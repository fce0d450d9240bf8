// check_absorption and reflection_band (what `flume check` reports about a scene's absorption)
// against a brute-force scan of analytic_reflection: the band's edges are where |R| crosses the
// limit on the 0.01 kh grid, and the warning appears exactly when the wave leaves the band.
#include "wavemaker/absorption_experiment.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace coflume::wavemaker {
namespace {

constexpr double depth_m = 0.5, g = 9.81;

PistonControllerConfig controller(const char* filter, int order = 1) {
  PistonControllerConfig c;
  c.depth_m = depth_m;
  c.generation.signal = "regular";
  c.generation.height_m = 0.02;
  c.absorption.filter = filter;
  c.absorption.rational_fit_order = order;
  c.drift.method = "none";
  return c;
}

// The controller as analysed: no wave of its own.
PistonController still(const char* filter, int order = 1) {
  auto c = controller(filter, order);
  c.generation.signal = "none";
  return PistonController(c);
}

double period_of(double kh) { return 2.0 * std::numbers::pi / angular_frequency_rad_per_s(kh / depth_m, depth_m, g); }

double reflection(const PistonController& ctrl, double kh) {
  return analytic_reflection(ctrl, angular_frequency_rad_per_s(kh / depth_m, depth_m, g), 0.0);
}

TEST(AbsorptionCheck, BandEdgesAreWhereTheAnalyticReflectionCrossesTheLimit) {
  auto c = controller("shallow_water_gain");
  c.generation.signal = "none";
  const PistonController ctrl(c);
  const auto band = reflection_band(ctrl, 0.05);
  ASSERT_TRUE(band.has_value());
  EXPECT_DOUBLE_EQ(band->lo, 0.02);  // the shallow-water gain is exact as kh -> 0
  EXPECT_LE(reflection(ctrl, band->hi), 0.05);
  EXPECT_GT(reflection(ctrl, band->hi + 0.01), 0.05);
  EXPECT_GT(band->hi, 0.5);  // docs/theory.md: 1.9 % at kh 0.5 (h = 0.325 m; |R| depends on kh only)
  EXPECT_LT(band->hi, 1.5);
}

TEST(AbsorptionCheck, ARegularWaveInsideTheBandGivesItsReflectionAndNoWarning) {
  auto c = controller("rational_fit", 2);
  c.generation.period_s = period_of(1.0);
  const auto check = check_absorption(c);
  ASSERT_TRUE(check.has_value());
  EXPECT_NEAR(check->kh_lo, 1.0, 1e-6);
  EXPECT_EQ(check->kh_lo, check->kh_hi);
  EXPECT_NEAR(check->worst_reflection, reflection(still("rational_fit", 2), 1.0), 1e-9);
  EXPECT_LT(check->bulk_reflection, 0.0);  // not a spectrum
  EXPECT_TRUE(check->warning.empty()) << check->warning;
}

TEST(AbsorptionCheck, TheShallowWaterGainInDeepWaterIsWarnedAbout) {
  auto c = controller("shallow_water_gain");
  c.generation.period_s = period_of(2.5);
  const auto check = check_absorption(c);
  ASSERT_TRUE(check.has_value());
  EXPECT_GT(check->worst_reflection, 0.05);
  EXPECT_NE(check->warning.find("leaves the band"), std::string::npos) << check->warning;
}

TEST(AbsorptionCheck, ASpectrumIsCheckedOverTheKhWhereItCarriesEnergy) {
  auto c = controller("rational_fit", 1);
  c.generation.signal = "jonswap";
  c.generation.significant_height_m = 0.05;
  c.generation.peak_period_s = period_of(1.0);
  const auto check = check_absorption(c);
  ASSERT_TRUE(check.has_value());
  EXPECT_LT(check->kh_lo, 1.0);
  EXPECT_GT(check->kh_hi, 1.0);
  EXPECT_GE(check->bulk_reflection, 0.0);
  EXPECT_LE(check->bulk_reflection, check->worst_reflection);
  const PistonController ctrl = still("rational_fit", 1);
  EXPECT_GE(check->worst_reflection, reflection(ctrl, 1.0) - 1e-12);
}

TEST(AbsorptionCheck, NothingToSayWithoutAbsorptionOrWithoutAFrequency) {
  EXPECT_FALSE(check_absorption(controller("none")).has_value());
  auto c = controller("rational_fit");
  c.generation.signal = "none";
  EXPECT_FALSE(check_absorption(c).has_value());
}

// The fitted filters' largest |R| over kh 0.05-2 (gauge at the paddle, no drift loop, continuous loop)
// as analytic_reflection computes it, against what scripts/fit_rational_absorption.py (numpy, its
// own implementation of the same formula) reports for the coefficients: order 2 4.42 %, order 4
// 2.74 %, each to the 0.01 % its printout rounds to; the fit of order 4 halves the reflection of
// order 1 (6.54 %).
TEST(AbsorptionCheck, FittedFiltersReflectWhatTheFitScriptReports) {
  const double expected[] = {0.0654, 0.0442, 0.0, 0.0274};
  for (int order : {1, 2, 4}) {
    const PistonController ctrl = still("rational_fit", order);
    double worst = 0.0;
    for (int i = 0; i <= 390; ++i) worst = std::max(worst, reflection(ctrl, 0.05 + 0.005 * i));
    EXPECT_NEAR(worst, expected[order - 1], 0.00011) << "order " << order;
  }
}

}  // namespace
}  // namespace coflume::wavemaker
