// Second-order mean-level compensation (wavemaker/mean_level_compensation.hpp): the controller's
// estimate b of the mean level that an incident and a reflected wave raise at its gauge, checked
// against the standing wave's period-averaged Bernoulli mean level (standing_wave_mean_level_m, which
// has its own brute-force test), the low-pass ripple against its transfer function, the absorber's
// drift with and without it, and a state round trip with the extra state.
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/piston_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace coflume::wavemaker {
namespace {

constexpr double kDepth = 0.325, kPeriod = 1.3, kHeight = 0.1;
constexpr int kStepsPerPeriod = 400;

PistonControllerConfig compensated_config(bool compensate) {
  PistonControllerConfig c;
  c.depth_m = kDepth;
  c.gauge_distance_m = 0.06;
  c.generation.signal = "regular";
  c.generation.period_s = kPeriod;
  c.generation.height_m = kHeight;
  c.generation.ramp_duration_s = 4.0 * kPeriod;
  c.absorption.compensate_gauge_distance = true;
  if (compensate) c.absorption.mean_level_period_s = kPeriod;
  c.drift.corner_period_s = 9.75;
  c.drift.damping_ratio = 1.0;
  c.drift.fold_period_s = kPeriod;
  return c;
}

// Open loop: the gauge reads the target (incident) wave, its reflection from a wall `wall_m` beyond
// the gauge (the target delayed by the travel time 2 d / c, full reflection) and, when `with_bias`,
// the mean level that pair raises (the period average of 2k coth(2kh) eta_I eta_R, the
// physics the estimator assumes, computed here by brute force from the histories).
struct OpenLoopRun {
  std::vector<double> estimate, correction;
  double dt = 0.0;
  double wall_m = 0.0;  // the distance the whole-step delay stands for
  double incident_amplitude_m = 0.0;  // of the target at the gauge over the last period (evanescent modes included)
};

OpenLoopRun run_open_loop(bool compensate, bool with_bias, double wall_m, double duration_s) {
  PistonController ctl(compensated_config(compensate));
  const double omega = 2.0 * std::numbers::pi / kPeriod;
  const double k = wave_number_per_m(omega, kDepth);
  const double c = omega / k;
  OpenLoopRun out;
  out.dt = kPeriod / kStepsPerPeriod;
  const auto delay = static_cast<std::size_t>(std::lround(2.0 * wall_m / c / out.dt));
  out.wall_m = 0.5 * c * out.dt * static_cast<double>(delay);
  const double coefficient = 2.0 * k / std::tanh(2.0 * k * kDepth);
  std::vector<double> incident, product;
  const auto steps = static_cast<std::size_t>(std::lround(duration_s / out.dt));
  double product_sum = 0.0;
  for (std::size_t n = 0; n < steps; ++n) {
    const double eta_i = ctl.target_elevation_m();
    incident.push_back(eta_i);
    const double eta_r = n >= delay ? incident[n - delay] : 0.0;
    product.push_back(eta_i * eta_r);
    product_sum += product.back();
    if (n >= kStepsPerPeriod) product_sum -= product[n - kStepsPerPeriod];
    const double bias = with_bias ? coefficient * product_sum / kStepsPerPeriod : 0.0;
    ctl.set_measured_elevation_m(eta_i + eta_r + bias);
    ctl.do_step(ctl.time_s(), out.dt);
    out.estimate.push_back(ctl.mean_level_estimate_m());
    out.correction.push_back(ctl.correction_position_m());
  }
  double square_sum = 0.0;
  for (std::size_t i = incident.size() - kStepsPerPeriod; i < incident.size(); ++i) square_sum += incident[i] * incident[i];
  out.incident_amplitude_m = std::sqrt(2.0 * square_sum / kStepsPerPeriod);
  return out;
}

double mean_of_last_period(const std::vector<double>& v) {
  double s = 0.0;
  for (std::size_t i = v.size() - kStepsPerPeriod; i < v.size(); ++i) s += v[i];
  return s / kStepsPerPeriod;
}

double largest_period_mean(const std::vector<double>& v) {
  double s = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    s += v[i];
    if (i >= kStepsPerPeriod) s -= v[i - kStepsPerPeriod];
    if (i + 1 >= kStepsPerPeriod) largest = std::max(largest, std::abs(s / kStepsPerPeriod));
  }
  return largest;
}

TEST(MeanLevelCompensation, EstimateConvergesToTheStandingWavesMeanLevelAtTheGauge) {
  const double omega = 2.0 * std::numbers::pi / kPeriod;
  const double k = wave_number_per_m(omega, kDepth);
  // Three gauge-to-wall distances: near a crest of the mean level (cos 2kd = +0.98), near a node
  // (+0.08) and on a trough (-0.75).
  for (double wall_m : {1.0, 1.25, 1.4}) {
    const OpenLoopRun run = run_open_loop(true, false, wall_m, 30.0);
    const double expected = standing_wave_mean_level_m(run.wall_m, k, kDepth, 2.0 * run.incident_amplitude_m);
    const double measured = mean_of_last_period(run.estimate);
    // 0.2 % (measured: agreement to 4 digits): in steady state the period mean of the sampled
    // product is exact up to the sampling (400 per period); coth(kh) in place of coth(2kh) would be
    // 26 % off.
    EXPECT_NEAR(measured, expected, 0.002 * std::abs(expected) + 1e-7) << "wall at " << wall_m << " m";
    // The twice-frequency ripple through the first-order low-pass at tau = T/2:
    // amplitude (k a^2 coth 2kh) / sqrt(1 + (2 omega tau)^2), whatever the distance.
    const auto last = run.estimate.end() - kStepsPerPeriod;
    const double ripple = 0.5 * (*std::max_element(last, run.estimate.end()) - *std::min_element(last, run.estimate.end()));
    const double a = run.incident_amplitude_m;
    const double tau = 0.5 * kPeriod;
    const double expected_ripple = k * a * a / std::tanh(2.0 * k * kDepth) / std::hypot(1.0, 2.0 * omega * tau);
    EXPECT_NEAR(ripple, expected_ripple, 0.01 * expected_ripple) << "wall at " << wall_m << " m";
  }
}

TEST(MeanLevelCompensation, AbsorberNoLongerDriftsOnTheMeanLevelItPredicts) {
  // A wall 1.0 m beyond the gauge puts it near an antinode of the mean level (+7.8 mm).
  const OpenLoopRun plain = run_open_loop(false, true, 1.0, 40.0);
  const OpenLoopRun compensated = run_open_loop(true, true, 1.0, 40.0);
  // The same gauge record without the mean level: what the reflected wave alone does to the paddle.
  const OpenLoopRun clean = run_open_loop(false, false, 1.0, 40.0);
  const double drift_plain = largest_period_mean(plain.correction);
  const double drift_compensated = largest_period_mean(compensated.correction);
  const double drift_clean = largest_period_mean(clean.correction);
  // Measured: largest one-period mean of X_c 20.7 mm plain, 3.49 mm compensated, 3.30 mm with no
  // mean level in the record: the compensation takes 99 % of the mean level's excursion away; 97 %
  // is asked, with margin for the estimator's first-order lag against the record's box average in
  // the ramp (3 %; 10 % of the excursion left would already be a wrong coefficient of 0.9).
  EXPECT_GT(drift_plain - drift_clean, 0.01);
  EXPECT_LT(std::abs(drift_compensated - drift_clean), 0.03 * (drift_plain - drift_clean));
}

TEST(MeanLevelCompensation, StateWithTheEstimateContinuesBitIdentically) {
  PistonController a(compensated_config(true)), b(compensated_config(true));
  EXPECT_EQ(a.ode_state_count(), PistonController(compensated_config(false)).ode_state_count() + 1);
  const double dt = 0.01;
  auto gauge = [](double t) { return 0.04 * std::sin(4.8 * t + 0.3) + 0.002; };
  for (int n = 0; n < 500; ++n) { a.set_measured_elevation_m(gauge(a.time_s())); a.do_step(a.time_s(), dt); }
  const auto saved = a.get_state();
  std::vector<double> xs;
  for (int n = 0; n < 300; ++n) { a.set_measured_elevation_m(gauge(a.time_s())); a.do_step(a.time_s(), dt); xs.push_back(a.paddle_position_m()); }
  b.set_state(saved);
  for (int n = 0; n < 300; ++n) {
    b.set_measured_elevation_m(gauge(b.time_s()));
    b.do_step(b.time_s(), dt);
    ASSERT_EQ(b.paddle_position_m(), xs[static_cast<std::size_t>(n)]) << "step " << n;
  }
  EXPECT_NE(a.mean_level_estimate_m(), 0.0);
  // A plain controller's state does not fit.
  PistonController plain(compensated_config(false));
  EXPECT_THROW(b.set_state(plain.get_state()), std::invalid_argument);
}

TEST(MeanLevelCompensation, BadSettingsNameTheirKey) {
  auto cfg = compensated_config(true);
  cfg.absorption.mean_level_period_s = -1.0;
  try {
    PistonController c(cfg);
    FAIL() << "a negative period was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mean_level_period_s"), std::string::npos) << e.what();
  }
  cfg.absorption.mean_level_period_s = kPeriod;
  cfg.absorption.mean_level_time_constant_s = 0.0;
  try {
    PistonController c(cfg);
    FAIL() << "a zero time constant was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mean_level_time_constant_s"), std::string::npos) << e.what();
  }
  // Also with the compensation off: a bad value is not silently kept for later.
  cfg.absorption.mean_level_period_s = 0.0;
  cfg.absorption.mean_level_time_constant_s = -1.0;
  EXPECT_THROW(PistonController{cfg}, std::invalid_argument);
  cfg.absorption.mean_level_time_constant_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NO_THROW(PistonController{cfg});
}

}  // namespace
}  // namespace coflume::wavemaker
