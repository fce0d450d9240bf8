// check_amplification (the "amplifies:" line of `flume check`): the band where an absorber reflects
// more than it receives, against a brute-force recomputation of |R| and the deep-water round trip, and
// against the packet experiment in the modal flume, which measures |R| without the analytic formula.
#include "wavemaker/absorption_experiment.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace coflume::wavemaker {
namespace {

constexpr double depth_m = 0.325, g = 9.81;

// The SPH semi-infinite flume's absorber (rational fit order 1, PI loop at 7.8 s, zeta 1, folded at
// 1.3 s) with its gauge 0.06 m in front of the paddle, without the gauge-delay compensation.
PistonControllerConfig gauge_ahead_of_the_paddle() {
  PistonControllerConfig c;
  c.depth_m = depth_m;
  c.gauge_distance_m = 0.06;
  c.absorption.filter = "rational_fit";
  c.drift.method = "pi_position_loop";
  c.drift.corner_period_s = 7.8;
  c.drift.damping_ratio = 1.0;
  c.drift.fold_period_s = 1.3;
  return c;
}

// The modal flume of cases/semi_infinite_flume at its T/100 step: 5.865 m, up to 8 Hz.
FlumeExtent flume() { return {.length_m = 5.865, .max_frequency_hz = 8.0, .step_s = 0.013}; }

TEST(AmplificationCheck, FindsWhereTheGaugeDistanceTurnsAbsorptionIntoGain) {
  const auto config = gauge_ahead_of_the_paddle();
  const auto a = check_amplification(config, flume());
  ASSERT_TRUE(a.has_value());
  // The brute-force |R| of the same loop at the reported frequency and just outside the band.
  const PistonController still = [&] {
    auto c = config;
    c.generation.signal = "none";
    return PistonController(c);
  }();
  const auto reflection = [&](double f) { return analytic_reflection(still, 2.0 * std::numbers::pi * f, 0.013); };
  EXPECT_NEAR(a->reflection, reflection(a->f_hz), 1e-12);
  EXPECT_GT(a->reflection, 2.0);  // measured by packets below
  EXPECT_GT(a->f_hz, 2.5);
  EXPECT_LT(a->f_hz, 3.3);
  EXPECT_LE(a->f_lo_hz, a->f_hz);
  EXPECT_GE(a->f_hi_hz, a->f_hz);
  // One grid step (a factor (8 / f_lo)^(1/3999) < 1.001) outside the band |R| is back at or below 1.
  EXPECT_LE(reflection(a->f_lo_hz / 1.001), 1.0 + 1e-3);
  EXPECT_LE(reflection(a->f_hi_hz * 1.001), 1.0 + 1e-3);
  // The round trip in deep water (kh ~ 10: tanh kh = 1 to 1e-8), c_g = g / (2 omega).
  const double omega = 2.0 * std::numbers::pi * a->f_hz;
  EXPECT_GT(a->kh, 9.0);
  EXPECT_NEAR(a->kh, omega * omega * depth_m / g, 1e-6 * a->kh);
  const double round_trip_s = 2.0 * 5.865 / (g / (2.0 * omega));
  EXPECT_NEAR(a->efold_time_s, round_trip_s / std::log(a->reflection), 1e-6 * a->efold_time_s);

  // The modal flume's packet at that kh and step comes back twice as large as it went in. Its carrier
  // sits at the peak of |R|; the packet's spectrum (sigma = 2 wavelengths) averages it over its band,
  // so it returns at most the peak, and within 2 % of the packet-averaged formula (PacketAbsorption).
  PacketExperimentConfig e;
  e.kh = a->kh;
  e.steps_per_period = 2.0 * std::numbers::pi / omega / 0.013;
  const PacketExperimentResult p = run_packet_absorption(config, e);
  EXPECT_FALSE(p.diverged);
  EXPECT_GT(p.measured, 1.9);
  EXPECT_LE(p.measured, a->reflection);
  EXPECT_NEAR(p.measured, p.predicted, 0.02 * p.predicted);
}

TEST(AmplificationCheck, ReportsNothingWhereTheAbsorberNeverGivesBackMoreThanItReceives) {
  // The same design with its gauge on the paddle amplifies only above 3.9 Hz at this step (kh ~ 20;
  // 4.7 Hz continuous): a flume that carries waves up to 3.5 Hz (13 cm) has nothing to grow.
  auto on_paddle = gauge_ahead_of_the_paddle();
  on_paddle.gauge_distance_m = 0.0;
  EXPECT_FALSE(check_amplification(on_paddle, {.length_m = 5.865, .max_frequency_hz = 3.5, .step_s = 0.013}));
  const auto above = check_amplification(on_paddle, flume());
  ASSERT_TRUE(above.has_value());
  EXPECT_GT(above->f_lo_hz, 3.5);
  auto none = gauge_ahead_of_the_paddle();
  none.absorption.filter = "none";
  EXPECT_FALSE(check_amplification(none, flume()));
}

TEST(AmplificationCheck, RefusesAFlumeWithoutDepthLengthOrBand) {
  const auto c = gauge_ahead_of_the_paddle();
  EXPECT_THROW(check_amplification(c, {.length_m = 0.0, .max_frequency_hz = 8.0}), std::invalid_argument);
  auto no_depth = c;
  no_depth.depth_m = 0.0;
  EXPECT_THROW(check_amplification(no_depth, flume()), std::invalid_argument);
  // The lowest seiche of a 5.865 m flume 0.325 m deep is sqrt(g h) / (2 L) = 0.152 Hz.
  EXPECT_THROW(check_amplification(c, {.length_m = 5.865, .max_frequency_hz = 0.15}), std::invalid_argument);
}

}  // namespace
}  // namespace coflume::wavemaker
