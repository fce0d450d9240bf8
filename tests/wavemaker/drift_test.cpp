// Oracle 7: the drift formulas of docs/theory.md section 3 to 1e-6 relative (feedback models named in each
// test), the PI loop's effect on |R|, and the mean paddle position over 1000 periods with a biased
// gauge in the closed modal flume.
#include "wavemaker/absorption_experiment.hpp"
#include "wavemaker/drift_correction.hpp"
#include "wavemaker/linear_flume.hpp"
#include "wavemaker/ode_integrator.hpp"
#include "wavemaker/piston_controller.hpp"
#include "wavemaker/reflection_coefficient.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

namespace coflume::wavemaker {
namespace {

constexpr double g = 9.81, h = 0.325, delta = 1e-3;
const double K = std::sqrt(g / h);

// Feedback model (a): controller alone, no fluid feedback, error held at -delta (eta_m = delta,
// target 0), shallow-water gain; the real PistonController with CVODE.
double model_a_position(const DriftConfig& drift, double t_end) {
  PistonControllerConfig c;
  c.depth_m = h;
  c.generation.signal = "none";
  c.absorption.filter = "shallow_water_gain";
  c.drift = drift;
  c.solver.relative_tolerance = 1e-11;
  c.solver.absolute_tolerance = 1e-15;
  PistonController ctrl(c);
  const double dt = 0.1;
  for (int n = 0; n < static_cast<int>(std::lround(t_end / dt)); ++n) {
    ctrl.set_measured_elevation_m(delta);
    ctrl.do_step(ctrl.time_s(), dt);
  }
  return ctrl.paddle_position_m();
}

TEST(DriftModelA, NoCorrectionLeakyAndPiMatchExactFormulas) {
  DriftConfig none;
  none.method = "none";
  EXPECT_NEAR(model_a_position(none, 60.0) / (-K * delta * 60.0), 1.0, 1e-6);
  DriftConfig leaky;
  leaky.method = "leaky_integrator";
  leaky.time_constant_s = 13.0;
  const double x_leaky = model_a_position(leaky, 60.0);
  EXPECT_NEAR(x_leaky / (-K * delta * 13.0 * (1.0 - std::exp(-60.0 / 13.0))), 1.0, 1e-6);
  EXPECT_NEAR(x_leaky, -70.72e-3, 0.005e-3);  // docs/theory.md: -70.72 mm at 60 s
  DriftConfig pi;
  pi.method = "pi_position_loop";
  pi.corner_period_s = 30.0;
  pi.damping_ratio = 1.0 / std::sqrt(2.0);
  const double wc = 2.0 * std::numbers::pi / 30.0, z = pi.damping_ratio, wd = wc * std::sqrt(1.0 - z * z);
  for (double t : {7.0, 20.0}) {
    EXPECT_NEAR(model_a_position(pi, t) / (-(K * delta / wd) * std::exp(-z * wc * t) * std::sin(wd * t)), 1.0, 1e-6) << t;
  }
}

// Feedback model (b): semi-infinite flume, the gauge also sees the paddle's own long wave
// eta = X'/K, so e = -delta - X'/K and X' = K e - r(X, Y) is solved for X' (the algebraic loop):
// X' = (-K delta - r) / 2. The drift correction's own r and Y' are integrated by CVODE.
double model_b_position(const DriftConfig& cfg, double t_end) {
  const DriftCorrection drift(cfg);
  const int n = 1 + drift.state_count();
  OdeSolverConfig sc;
  sc.relative_tolerance = 1e-11;
  sc.absolute_tolerance = 1e-15;
  OdeIntegrator ode(n, [&](double, const double* y, double* dy) {
    dy[0] = 0.5 * (-K * delta - drift.restoring_velocity(y[0], y + 1));
    drift.derivative(y[0], y + 1, dy + 1);
  }, sc);
  std::vector<double> y(static_cast<std::size_t>(n), 0.0);
  ode.advance(0.0, t_end, y.data());
  return y[0];
}

TEST(DriftModelB, NoCorrectionLeakyAndPiMatchExactFormulas) {
  DriftConfig none;
  none.method = "none";
  EXPECT_NEAR(model_b_position(none, 60.0) / (-K * delta * 30.0), 1.0, 1e-6);
  DriftConfig leaky;
  leaky.method = "leaky_integrator";
  leaky.time_constant_s = 13.0;
  const double x_leaky = model_b_position(leaky, 60.0);
  EXPECT_NEAR(x_leaky / (-K * delta * 13.0 * (1.0 - std::exp(-60.0 / 26.0))), 1.0, 1e-6);
  EXPECT_NEAR(x_leaky, -64.32e-3, 0.005e-3);  // docs/theory.md: -64.32 mm
  DriftConfig pi;
  pi.method = "pi_position_loop";
  pi.corner_period_s = 30.0;
  const double wc = 2.0 * std::numbers::pi / 30.0, z = pi.damping_ratio;
  const double wd = wc * std::sqrt(0.5 - z * z / 4.0);
  for (double t : {7.0, 20.0}) {
    EXPECT_NEAR(model_b_position(pi, t) / (-(K * delta / (2.0 * wd)) * std::exp(-z * wc * t / 2.0) * std::sin(wd * t)), 1.0, 1e-6);
  }
}

TEST(DriftPiLoop, ReflectionPenaltyMatchesTheory) {
  // docs/theory.md section 3 (seed case, shallow-water gain, gauge at paddle, no coupling hold):
  // zeta = 1/sqrt(2): 7.5 % at omega_c = omega/50, 11.8 % at omega/10; zeta = 1: 7.8 %, 14.1 %.
  const double omega = 2.0 * std::numbers::pi / 1.3;
  const double expected[2][2] = {{0.075, 0.118}, {0.078, 0.141}};
  const double zetas[2] = {1.0 / std::sqrt(2.0), 1.0};
  const double ratios[2] = {50.0, 10.0};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      PistonControllerConfig c;
      c.depth_m = h;
      c.generation.signal = "none";
      c.absorption.filter = "shallow_water_gain";
      c.drift.damping_ratio = zetas[i];
      c.drift.corner_frequency_rad_per_s = omega / ratios[j];
      PistonController ctrl(c);
      EXPECT_NEAR(analytic_reflection(ctrl, omega, 0.0), expected[i][j], 0.0006) << zetas[i] << " " << ratios[j];
    }
}

double mean_position_over_last_periods(const char* drift_method, int periods) {
  // Closed modal flume l = 20 m, seed wave T = 1.3 s (H = 0.1 m), rational_fit absorption, gauge at
  // the paddle, and a 1 mm bias added to the measured elevation; dt = T/100.
  const double period = 1.3, l = 20.0;
  PistonControllerConfig c;
  c.depth_m = h;
  c.generation.signal = "regular";
  c.generation.period_s = period;
  c.generation.height_m = 0.1;
  c.generation.ramp_duration_s = 3 * period;
  c.drift.method = drift_method;
  c.drift.corner_period_s = 50.0 * period;  // omega_c = omega/50
  PistonController ctrl(c);
  LinearFlume flume({h, l, static_cast<int>(30.0 / h * l / std::numbers::pi), g});
  const int gauge = flume.add_gauge(0.0, false);
  const double dt = period / 100.0;
  double x_prev = ctrl.paddle_position_m(), sum = 0.0;
  long count = 0;
  const long steps = 100L * periods;
  for (long n = 0; n < steps; ++n) {
    ctrl.set_measured_elevation_m(flume.gauge_elevation_m(gauge) + delta);
    ctrl.do_step(ctrl.time_s(), dt);
    flume.step((ctrl.paddle_position_m() - x_prev) / dt, dt);
    x_prev = ctrl.paddle_position_m();
    if (n >= steps - 100L * 50) { sum += x_prev; ++count; }  // mean over the last 50 periods
  }
  return sum / static_cast<double>(count);
}

TEST(DriftClosedFlume, PiLoopKeepsMeanPositionBelowTenthOfStrokeOver1000Periods) {
  const double stroke = 0.1 / 0.9913132869329071;
  const double mean_pi = mean_position_over_last_periods("pi_position_loop", 1000);
  EXPECT_LT(std::abs(mean_pi), 0.1 * stroke) << "mean " << mean_pi;
  // Without correction the mean levels off near -delta l / d = -62 mm (> 0.1 S): the test can fail.
  const double mean_none = mean_position_over_last_periods("none", 300);
  EXPECT_GT(std::abs(mean_none), 0.1 * stroke) << "mean " << mean_none;
  // ... and it levels off at docs/theory.md's closed-flume value -delta l / d (within 1 %).
  EXPECT_NEAR(mean_none / (-delta * 20.0 / h), 1.0, 0.01);
  std::ostringstream text;
  text << std::scientific << "mean PI " << mean_pi << " m, mean none " << mean_none << " m, stroke " << stroke << " m";
  RecordProperty("drift_means", text.str());
}

// run_held_bias_drift (what `flume controller` reports per mm of bias) against model (a)'s closed
// form: with the shallow-water gain the excursion is -(K delta / omega_d) e^{-zeta omega_c t}
// sin(omega_d t), largest at omega_d t* = atan(omega_d / (zeta omega_c)). Sampled every 0.05 s, the
// peak is found within (0.05 s)^2 of curvature: 1e-4 relative.
TEST(DriftUnderBias, HeldBiasPeakMatchesModelAForTheDefaultLoop) {
  PistonControllerConfig c;
  c.depth_m = h;
  c.absorption.filter = "shallow_water_gain";
  const auto r = run_held_bias_drift(c, delta, 0.05);
  const DriftConfig defaults;
  const double wc = 2.0 * std::numbers::pi / defaults.corner_period_s, z = defaults.damping_ratio;
  const double wd = wc * std::sqrt(1.0 - z * z);
  const double t_peak = std::atan(wd / (z * wc)) / wd;
  const double peak = (K * delta / wd) * std::exp(-z * wc * t_peak) * std::sin(wd * t_peak);
  EXPECT_NEAR(r.peak_m / peak, 1.0, 1e-4);
  EXPECT_NEAR(r.peak_time_s, t_peak, 0.05);
  EXPECT_DOUBLE_EQ(r.duration_s, 10.0 * defaults.corner_period_s);
  EXPECT_LT(std::abs(r.end_m), 1e-3 * r.peak_m);  // the loop brings the paddle back
}

// The default loop's bound, as docs/theory.md states it: 0.0726 K T_c per unit bias (zeta = 1/sqrt 2),
// i.e. 20 mm per mm of bias at h = 0.325 m with the 50 s corner, half the 40 mm of the earlier 100 s.
TEST(DriftUnderBias, DefaultLoopMovesThePaddleAtMost20MillimetresPerMillimetreOfBias) {
  PistonControllerConfig c;
  c.depth_m = h;
  c.absorption.filter = "shallow_water_gain";
  const auto r = run_held_bias_drift(c, delta, 0.05);
  EXPECT_NEAR(r.peak_m, 0.0726 * K * DriftConfig{}.corner_period_s * delta, 0.001 * r.peak_m);
  EXPECT_LT(r.peak_m / delta, 20.0);
}

}  // namespace
}  // namespace coflume::wavemaker

