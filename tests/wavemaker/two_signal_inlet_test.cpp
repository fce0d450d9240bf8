// The hybrid's two-signal inlet (wavemaker/two_signal_inlet.hpp) on its own: sampling on the grid
// whatever the communication step, the drift loop under a steady bias, its refusals and its state.
// The inlet in the hybrid interface against the whole flume is tested in
// tests/coupling/hybrid_interface_test.cpp.
#include "wavemaker/two_signal_inlet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>
#include <stdexcept>

namespace coflume::wavemaker {
namespace {

constexpr double kDepth = 0.325, kG = 9.81;

TwoSignalInletConfig config(const std::string& drift = "none") {
  TwoSignalInletConfig c;
  c.absorber.depth_m = kDepth;
  c.absorber.section_distance_m = 5.0 * kDepth;
  c.absorber.gravity_m_per_s2 = kG;
  c.absorber.sample_step_s = two_signal_default_sample_step_s(kDepth, kG);
  c.absorber.kernel_duration_s = two_signal_default_kernel_duration_s(kDepth, kG);
  c.drift.method = drift;
  return c;
}

// Signals that vary linearly in time between steps (a smooth wave, sampled finely enough that the
// interpolation is exact for them: straight lines).
SectionSignals near_at(double t) { return {1e-3 * std::sin(5.0 * t), 2e-3 * std::cos(4.0 * t)}; }
SectionSignals far_at(double t) { return {5e-4 * std::cos(3.0 * t), -1e-3 * std::sin(6.0 * t)}; }

// Linear interpolation of the signals to the sample grid: steps of 0.37 dt (late samples) must give the
// inlet the same samples, and so the same velocity, as steps that land on the grid, when the signals
// are straight lines between the irregular steps' ends (both runs get the straight-line interpolant
// of the irregular run's step ends). Tolerance: rounding (1e-15 m/s on a velocity of about 1e-4). The
// position may differ by what a late sample cannot undo: the ramp over the time between the grid
// point and the step that took it, at most |dU| h^2 / (2 dt) per sample; 0.1 % of the position here.
TEST(TwoSignalInlet, LateSamplesAreInterpolatedToTheGrid) {
  const TwoSignalInletConfig c = config();
  const double dt = c.absorber.sample_step_s, end = 200.0 * dt;
  std::vector<double> knots{0.0};
  while (knots.back() + 0.37 * dt < end) knots.push_back(knots.back() + 0.37 * dt);
  knots.push_back(end);
  const auto line = [&](double t, auto signal) {   // the piecewise-linear interpolant through the knots
    const auto it = std::upper_bound(knots.begin(), knots.end(), t);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - knots.begin()), knots.size() - 1) - 1;
    const double a = knots[i], b = knots[i + 1], w = (t - a) / (b - a);
    const SectionSignals sa = signal(a), sb = signal(b);
    return SectionSignals{sa.elevation_m + w * (sb.elevation_m - sa.elevation_m),
                          sa.flux_m2_per_s + w * (sb.flux_m2_per_s - sa.flux_m2_per_s)};
  };
  TwoSignalInlet irregular(c), regular(c);
  for (std::size_t i = 0; i + 1 < knots.size(); ++i)
    irregular.do_step(knots[i], knots[i + 1] - knots[i], near_at(knots[i]), far_at(knots[i]));
  for (int n = 0; n < 200; ++n) {
    const double t = n * dt;
    regular.do_step(t, dt, line(t, near_at), line(t, far_at));
  }
  EXPECT_NEAR(irregular.velocity_m_per_s(), regular.velocity_m_per_s(), 1e-15);
  EXPECT_NEAR(irregular.position_m(), regular.position_m(), 1e-3 * std::abs(regular.position_m()));
  EXPECT_GT(std::abs(regular.velocity_m_per_s()), 1e-5);   // the inlet moves
  EXPECT_GT(std::abs(regular.position_m()), 1e-5);
}

// A steady 1 mm difference between the sections' elevations (a gauge bias): without a drift loop the
// inlet walks away at the kernels' zero-frequency gain; the PI position loop (corner 20 s) brings it
// back, its largest excursion that of the loop's impulse response to the velocity it removes,
// U_inf / omega_d e^{-zeta omega t_p} sin(omega_d t_p) (within 15 %: the kernels reach U_inf over their
// 8 s, not at once), and after 200 s it is within 5 % of that peak of the rest position.
TEST(TwoSignalInlet, APiDriftLoopHoldsTheInletUnderASteadyBias) {
  const SectionSignals bias{1e-3, 0.0}, none{0.0, 0.0};
  auto run = [&](const std::string& drift, double& peak) {
    TwoSignalInletConfig c = config(drift);
    c.drift.corner_period_s = 20.0;
    TwoSignalInlet inlet(c);
    const double dt = c.absorber.sample_step_s;
    peak = 0.0;
    for (int n = 0; n < static_cast<int>(200.0 / dt); ++n) {
      inlet.do_step(n * dt, dt, bias, none);
      peak = std::max(peak, std::abs(inlet.position_m()));
    }
    return inlet.position_m();
  };
  double peak_free = 0.0, peak_pi = 0.0;
  const double free_end = run("none", peak_free), pi_end = run("pi_position_loop", peak_pi);
  const TwoSignalAbsorber a(config().absorber);
  double gain = 0.0;
  for (double k : a.elevation_kernel()) gain += k;
  const double u_inf = gain * 1e-3;
  const double w = 2.0 * std::numbers::pi / 20.0, zeta = DriftConfig{}.damping_ratio, wd = w * std::sqrt(1.0 - zeta * zeta);
  const double tp = std::atan(wd / (zeta * w)) / wd;
  const double predicted_peak = std::abs(u_inf) / wd * std::exp(-zeta * w * tp) * std::sin(wd * tp);
  EXPECT_NEAR(free_end, u_inf * (200.0 - 4.0), 0.05 * std::abs(u_inf) * 200.0);   // walks at U_inf
  EXPECT_NEAR(peak_pi, predicted_peak, 0.15 * predicted_peak);
  EXPECT_LT(std::abs(pi_end), 0.05 * peak_pi);
}

TEST(TwoSignalInlet, RefusesWhatItCannotDo) {
  TwoSignalInletConfig c = config("event_return");
  EXPECT_THROW(TwoSignalInlet{c}, std::invalid_argument);
  c = config("pi_position_loop");
  c.drift.fold_period_s = 1.3;
  EXPECT_THROW(TwoSignalInlet{c}, std::invalid_argument);
  TwoSignalInlet inlet(config());
  const double dt = inlet.config().absorber.sample_step_s;
  try {
    inlet.do_step(0.0, 1.5 * dt, {}, {});
    FAIL() << "a step longer than the sample step was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("longer than the sample step"), std::string::npos) << e.what();
  }
  EXPECT_THROW(inlet.do_step(1.0, 0.5 * dt, {}, {}), std::logic_error);   // not at its time
}

TEST(TwoSignalInlet, AStateRestoresBitIdenticallyAndAnotherKernelsIsRefused) {
  const TwoSignalInletConfig c = config("pi_position_loop");
  const double dt = c.absorber.sample_step_s, h = 0.41 * dt;
  TwoSignalInlet inlet(c);
  int n = 0;
  for (; n < 3000; ++n) inlet.do_step(n * h, h, near_at(n * h), far_at(n * h));
  const auto saved = inlet.get_state();
  std::vector<double> first;
  for (int k = n; k < n + 500; ++k) {
    inlet.do_step(k * h, h, near_at(k * h), far_at(k * h));
    first.push_back(inlet.position_m());
    first.push_back(inlet.velocity_m_per_s());
  }
  TwoSignalInlet restored(c);
  restored.set_state(saved);
  std::size_t i = 0;
  for (int k = n; k < n + 500; ++k) {
    restored.do_step(k * h, h, near_at(k * h), far_at(k * h));
    ASSERT_EQ(restored.position_m(), first[i++]);
    ASSERT_EQ(restored.velocity_m_per_s(), first[i++]);
  }
  TwoSignalInletConfig other = c;
  other.absorber.kernel_duration_s *= 0.5;
  TwoSignalInlet shorter(other);
  EXPECT_THROW(shorter.set_state(saved), std::invalid_argument);
}

}  // namespace
}  // namespace coflume::wavemaker
