// Oracle 6b: a narrow-band packet re-reflected by the absorbing paddle in the modal flume gives |R|
// within 0.01 of the formula (with the coupling's hold) at dt = T/100 and within 0.005 at dt = T/400,
// for kh 0.3 to 2, for the shallow-water gain and the rational fits of order 1 and 4 (gauge at the
// paddle).
#include "wavemaker/absorption_experiment.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace coflume::wavemaker {
namespace {

void check_filter(const char* filter, double steps_per_period, double tolerance, double modes_per_depth,
                  int order = 1) {
  PistonControllerConfig c;
  c.depth_m = 0.325;
  c.absorption.filter = filter;
  c.absorption.rational_fit_order = order;
  c.drift.method = "none";
  for (double kh : {0.3, 0.6, 1.0, 1.5, 2.0}) {
    PacketExperimentConfig e;
    e.kh = kh;
    e.steps_per_period = steps_per_period;
    e.modes_per_depth = modes_per_depth;
    const auto r = run_packet_absorption(c, e);
    EXPECT_NEAR(r.measured, r.predicted, tolerance) << filter << " kh " << kh << " T/" << steps_per_period;
    ::testing::Test::RecordProperty(std::string(filter) + "_kh" + std::to_string(kh) + "_T" + std::to_string(int(steps_per_period)),
                   std::to_string(r.measured) + " vs " + std::to_string(r.predicted));
  }
}

// kappa_max d = 100 at T/100 and 200 at T/400: the surrogate's near field at x = 0 converges slowly
// with the mode count (docs/theory.md section 4); 200/d brings its own error below 0.0015.
TEST(PacketAbsorption, ShallowWaterGainAtT100) { check_filter("shallow_water_gain", 100.0, 0.01, 100.0); }
TEST(PacketAbsorption, ShallowWaterGainAtT400) { check_filter("shallow_water_gain", 400.0, 0.005, 200.0); }
TEST(PacketAbsorption, RationalFitAtT100) { check_filter("rational_fit", 100.0, 0.01, 100.0); }
TEST(PacketAbsorption, RationalFitAtT400) { check_filter("rational_fit", 400.0, 0.005, 200.0); }
TEST(PacketAbsorption, RationalFitOrder4AtT400) { check_filter("rational_fit", 400.0, 0.005, 200.0, 4); }

TEST(PacketAbsorption, PiDriftLoopAndGaugeDistanceAreInTheFormula) {
  // The PI high-pass (omega_c = omega/10, strong on purpose) and a gauge 5 cm out: still within 0.01.
  PistonControllerConfig c;
  c.depth_m = 0.325;
  c.gauge_distance_m = 0.05;
  c.absorption.filter = "shallow_water_gain";
  c.drift.method = "pi_position_loop";
  PacketExperimentConfig e;
  e.kh = 1.0;
  const double omega = std::sqrt(9.81 * (1.0 / 0.325) * std::tanh(1.0));
  c.drift.corner_frequency_rad_per_s = omega / 10.0;
  const auto r = run_packet_absorption(c, e);
  EXPECT_NEAR(r.measured, r.predicted, 0.01);
  EXPECT_GT(r.predicted, 0.12);  // the strong loop really changes |R| (docs/theory.md section 3: 11.8 % at x_g = 0)
}

// A sampled loop that is unstable at the experiment's step stops as diverged (|R| infinite) instead of
// running on until the controller's solver fails. The sixth-order passive fit of the absorber study
// (docs/studies/2026-12-24-absorber-fits-beyond-order-four.md; a real pole at 4.93 sqrt(g/h) = 27 rad/s)
// grows in the kh 0.3 packet with the hold at T/100 (dt = 0.056 s) at 100, 200 and 400 modes per depth,
// and at T/200 the same packet comes back with the formula's |R|: the step, not the surrogate, decides.
PistonControllerConfig sixth_order_fit() {
  PistonControllerConfig c;
  c.depth_m = 0.325;
  c.absorption.filter = "user_rational";
  c.absorption.user_numerator = {1, 2.8871888967894996, 4.195145354529611, 3.560933098706246,
                                 2.1760494060122664, 0.7688844764680748, 0.2888226770247949};
  c.absorption.user_denominator = {1, 3.049186692877119, 4.293487616139402, 3.7822588986430885,
                                   1.9010346769572233, 0.6980573769205394, 0.08870060743089453};
  c.drift.method = "none";
  return c;
}

TEST(PacketAbsorption, AnUnstableSampledLoopStopsAsDivergedAndAStableOneDoesNot) {
  const PistonControllerConfig c = sixth_order_fit();
  PacketExperimentConfig e;
  e.kh = 0.3;
  e.steps_per_period = 100.0;
  for (const double modes : {100.0, 200.0, 400.0}) {
    e.modes_per_depth = modes;
    const auto unstable = run_packet_absorption(c, e);
    EXPECT_TRUE(unstable.diverged) << modes << " modes per depth";
    EXPECT_TRUE(std::isinf(unstable.measured));
    EXPECT_GT(unstable.diverged_at_s, 0.0);
    EXPECT_EQ(unstable.simulated_s, unstable.diverged_at_s);
    EXPECT_TRUE(std::isfinite(unstable.predicted));  // the formula knows nothing of the sampled loop's poles
  }
  e.modes_per_depth = PacketExperimentConfig{}.modes_per_depth;
  e.steps_per_period = 200.0;
  const auto stable = run_packet_absorption(c, e);
  EXPECT_FALSE(stable.diverged);
  EXPECT_NEAR(stable.measured, stable.predicted, 0.005);
}

// The surrogate must resolve the near field at the paddle for a design with a high gain at high
// frequency: the order-4 fit with a PI loop at 9.75 s folded at 1.3 s grows without bound in the kh 2
// packet with 100 modes per depth whatever the step (T/100 and T/1000), and with 150, 200 or 300 it
// is stable at T/100 and within 0.005 of the formula with the hold. The packet experiment's default
// (200 per depth) is on the resolved side.
TEST(PacketAbsorption, AFoldedOrderFourLoopIsStableOnceTheSurrogateResolvesTheNearField) {
  PistonControllerConfig c;
  c.depth_m = 0.325;
  c.absorption.rational_fit_order = 4;
  c.drift.method = "pi_position_loop";
  c.drift.corner_period_s = 9.75;
  c.drift.damping_ratio = 1.0;
  c.drift.fold_period_s = 1.3;
  PacketExperimentConfig e;
  e.kh = 2.0;
  e.modes_per_depth = 100.0;
  for (const double steps : {100.0, 1000.0}) {
    e.steps_per_period = steps;
    EXPECT_TRUE(run_packet_absorption(c, e).diverged) << "under-resolved near field at T/" << steps;
  }
  e.steps_per_period = 100.0;
  for (const double modes : {150.0, PacketExperimentConfig{}.modes_per_depth, 300.0}) {
    e.modes_per_depth = modes;
    const auto resolved = run_packet_absorption(c, e);
    EXPECT_FALSE(resolved.diverged) << modes << " modes per depth";
    EXPECT_NEAR(resolved.measured, resolved.predicted, 0.005) << modes << " modes per depth";
  }
}


// A truncated surrogate whose top mode sits near the step's Nyquist frequency pi/h resonates with the
// hold: the order-4 fit's kh 0.3 packet at T/100 (pi/h = 81 rad/s) diverged with 200-250 modes per
// depth (top mode at 0.96-1.07 pi/h) and came back with the formula's |R| at 150-180 and 270-400. The
// experiment now raises such a mode count until the top mode lies 15 % above pi/h.
TEST(PacketAbsorption, TheSurrogatesTopModeIsKeptAwayFromTheStepsNyquistFrequency) {
  PistonControllerConfig c;
  c.depth_m = 0.325;
  c.absorption.rational_fit_order = 4;
  c.drift.method = "none";
  PacketExperimentConfig e;
  e.kh = 0.3;
  e.steps_per_period = 100.0;
  for (const double modes : {200.0, 220.0, 250.0}) {
    e.modes_per_depth = modes;
    const auto r = run_packet_absorption(c, e);
    const double top = angular_frequency_rad_per_s(r.mode_count * std::numbers::pi / r.flume_length_m, c.depth_m);
    EXPECT_GE(top, 1.15 * std::numbers::pi / r.step_s * (1.0 - 1e-9)) << modes << " modes per depth";
    EXPECT_GT(r.mode_count, std::ceil(modes / c.depth_m * r.flume_length_m / std::numbers::pi)) << modes;
    EXPECT_FALSE(r.diverged) << modes << " modes per depth";
    EXPECT_NEAR(r.measured, r.predicted, 0.005) << modes << " modes per depth";
  }
  e.modes_per_depth = 400.0;   // top mode at 1.42 pi/h: kept as asked
  const auto r = run_packet_absorption(c, e);
  EXPECT_EQ(r.mode_count, static_cast<int>(std::ceil(400.0 / c.depth_m * r.flume_length_m / std::numbers::pi)));
  EXPECT_NEAR(r.measured, r.predicted, 0.005);
}

}  // namespace
}  // namespace coflume::wavemaker
