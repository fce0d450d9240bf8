// The modal flume surrogate (docs/theory.md section 4) and oracle 6: generation amplitude against Biesel,
// energy conservation, exact ZOH stepping, second-order generation without the spurious free wave.
#include "wavemaker/linear_flume.hpp"
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/piston_controller.hpp"
#include "wavemaker/second_order_piston.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace coflume::wavemaker {
namespace {

constexpr double g = 9.81, d = 0.325;
constexpr double kPi = std::numbers::pi;

TEST(LinearFlume, FreeEvolutionConservesEnergyAndStepSizeDoesNotMatter) {
  LinearFlume a({d, 10.0, 300, g}), b({d, 10.0, 300, g});
  for (int i = 0; i < 300; ++i) {
    a.eta_modes()[static_cast<std::size_t>(i)] = b.eta_modes()[static_cast<std::size_t>(i)] = 1e-3 / (1 + i);
    a.psi_modes()[static_cast<std::size_t>(i)] = b.psi_modes()[static_cast<std::size_t>(i)] = 1e-4 * std::sin(i);
  }
  const double e0 = a.wave_energy();
  for (int n = 0; n < 1000; ++n) a.step(0.0, 0.01);
  for (int n = 0; n < 10; ++n) b.step(0.0, 1.0);
  // Exact rotation per mode: energy to round-off, and 1000 x 0.01 s equals 10 x 1 s.
  EXPECT_NEAR(a.wave_energy() / e0, 1.0, 1e-12);
  for (double x : {0.0, 1.7, 5.0}) EXPECT_NEAR(a.elevation_m(x), b.elevation_m(x), 1e-13);
}

TEST(LinearFlume, ZeroOrderHoldStepIsExactForConstantPaddleVelocity) {
  // One step of 0.5 s against 5000 steps of 1e-4 s with the same U: identical to round-off.
  LinearFlume a({d, 5.0, 200, g}), b({d, 5.0, 200, g});
  a.step(0.01, 0.5);
  for (int n = 0; n < 5000; ++n) b.step(0.01, 1e-4);
  for (double x : {0.0, 0.3, 2.0}) EXPECT_NEAR(a.elevation_m(x), b.elevation_m(x), 1e-14);
  // Volume: eta_0 = (d/l) X.
  EXPECT_NEAR(a.mean_level_m(), d / 5.0 * 0.005, 1e-16);
  const int moving = a.add_gauge(0.1, true);
  EXPECT_NEAR(a.gauge_elevation_m(moving), a.elevation_m(0.105), 1e-15);
}

TEST(LinearFlume, FarEndPistonIsTheMirrorImageOfThePaddle) {
  // The far end moving with V into the water (the hybrid far field's inlet) gives eta(x) of a flume
  // whose paddle moves with V, read at l - x: the (-1)^i mode signs and the volume term.
  const double l = 3.0;
  LinearFlume right({d, l, 240, g}), left({d, l, 240, g});
  for (int n = 0; n < 300; ++n) {
    const double v = 0.01 * std::sin(5.0 * 0.01 * n);
    right.step(0.0, 0.01, v);
    left.step(v, 0.01);
  }
  for (double x : {0.0, 0.5, 1.5, 2.9, 3.0}) EXPECT_NEAR(right.elevation_m(x), left.elevation_m(l - x), 1e-15) << x;
  EXPECT_NEAR(right.mean_level_m(), left.mean_level_m(), 1e-18);
  EXPECT_GT(std::abs(right.elevation_m(3.0)), 1e-3);  // the far end did make waves
}

// Least-squares amplitude of eta(x, t) at frequency w over the samples.
double amplitude_at(const std::vector<double>& t, const std::vector<double>& eta, double w) {
  double cc = 0, ss = 0, cs = 0, ec = 0, es = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double c = std::cos(w * t[i]), s = std::sin(w * t[i]);
    cc += c * c; ss += s * s; cs += c * s; ec += eta[i] * c; es += eta[i] * s;
  }
  const double det = cc * ss - cs * cs;
  const double a = (ec * ss - es * cs) / det, b = (es * cc - ec * cs) / det;
  return std::hypot(a, b);
}

TEST(ClosedLoopSurrogate, GeneratedFarFieldAmplitudeMatchesBiesel) {
  // Oracle 6a: regular generation (seed wave T = 1.3 s, H = 0.02 m) with the default absorption on,
  // far-field amplitude / paddle amplitude = c0 within 0.5 %. l = 40 m, kappa_max = 25/d, dt = T/100.
  PistonControllerConfig c;
  c.depth_m = d;
  c.generation.signal = "regular";
  c.generation.period_s = 1.3;
  c.generation.height_m = 0.02;
  c.generation.ramp_duration_s = 3.9;
  c.drift.corner_period_s = 100.0;
  PistonController ctrl(c);
  const double l = 40.0;
  LinearFlume flume({d, l, static_cast<int>(25.0 / d * l / kPi), g});
  const int paddle_gauge = flume.add_gauge(0.0, false);
  const int far = flume.add_gauge(6.0, false);
  const double h = 1.3 / 100.0;
  std::vector<double> ts, etas;
  double x_prev = ctrl.paddle_position_m();
  // Front at c_g ~ 1.2 m/s: full amplitude at x = 6 m after ~ 9 s; the wall's reflection returns
  // there after ~ 62 s. Fit 20 periods in [18 s, 44 s].
  for (int n = 0; n < 3400; ++n) {
    ctrl.set_measured_elevation_m(flume.gauge_elevation_m(paddle_gauge));
    ctrl.do_step(ctrl.time_s(), h);
    flume.step((ctrl.paddle_position_m() - x_prev) / h, h);
    x_prev = ctrl.paddle_position_m();
    const double t = (n + 1) * h;
    if (t >= 18.0 && t < 18.0 + 20 * 1.3) { ts.push_back(t); etas.push_back(flume.gauge_elevation_m(far)); }
  }
  const double omega = 2.0 * kPi / 1.3;
  const double kh = wave_number_per_m(omega, d, g) * d;
  const double stroke = 0.02 / piston_height_to_stroke(kh);
  const double ratio = amplitude_at(ts, etas, omega) / (0.5 * stroke);
  EXPECT_NEAR(ratio / piston_height_to_stroke(kh), 1.0, 0.005) << "ratio " << ratio;
}

TEST(ClosedLoopSurrogate, SecondOrderGenerationRemovesTheSpuriousFreeHarmonic) {
  // In the linear surrogate the Madsen paddle term X2 sin(2wt) radiates a free wave at 2w. Madsen's
  // theory says the first-order motion radiates the opposite free wave, so the total second harmonic
  // far away = surrogate's response to X1 + X2 + the (analytic) bound Stokes wave + the (analytic)
  // spurious free wave. We check (i) the surrogate's 2w far field equals Biesel at 2w times X2 (the
  // linear chain the correction relies on), and (ii) adding the analytic spurious wave leaves a
  // second-harmonic amplitude constant along the flume (no beat over 2 pi/|k2 - 2k| = 1.88 m).
  const double period = 1.3, height = 0.14, omega = 2.0 * kPi / period;
  PistonControllerConfig c;
  c.depth_m = d;
  c.generation.signal = "regular_second_order";
  c.generation.period_s = period;
  c.generation.height_m = height;
  c.generation.ramp_duration_s = 2.6;
  c.absorption.filter = "none";
  c.drift.method = "none";
  PistonController ctrl(c);
  const double l = 40.0;
  LinearFlume flume({d, l, static_cast<int>(40.0 / d * l / kPi), g});
  std::vector<int> gauges;
  std::vector<double> xs;
  for (double x = 4.0; x <= 6.0 + 1e-9; x += 0.1) { xs.push_back(x); gauges.push_back(flume.add_gauge(x, false)); }
  const double h = period / 200.0;
  std::vector<double> ts;
  std::vector<std::vector<double>> rec(gauges.size());
  double x_prev = ctrl.paddle_position_m();
  // The 2w free wave travels at c_g(2w) ~ 0.6 m/s: full at x = 6 m after ~ 13 s; fit 15 periods from 20 s.
  for (int n = 0; n < static_cast<int>((20.0 + 15 * period) / h); ++n) {
    ctrl.do_step(ctrl.time_s(), h);
    flume.step((ctrl.paddle_position_m() - x_prev) / h, h);
    x_prev = ctrl.paddle_position_m();
    const double t = (n + 1) * h;
    if (t >= 20.0) {
      ts.push_back(t);
      for (std::size_t j = 0; j < gauges.size(); ++j) rec[j].push_back(flume.gauge_elevation_m(gauges[j]));
    }
  }
  const double k = wave_number_per_m(omega, d, g), k2 = wave_number_per_m(2 * omega, d, g);
  const double x2 = madsen_second_order_paddle_amplitude_m(k * d, d, height);
  const double a_free_x2 = std::abs(x2) * piston_height_to_stroke(k2 * d);
  const double a_bound = stokes_second_harmonic_amplitude_m(k, d, height);
  const double a_spurious = madsen_spurious_free_wave_amplitude_m(omega, d, height, g);
  double min_total = 1e9, max_total = 0.0;
  for (std::size_t j = 0; j < gauges.size(); ++j) {
    EXPECT_NEAR(amplitude_at(ts, rec[j], 2 * omega) / a_free_x2, 1.0, 0.01) << "x = " << xs[j];
    // Complex 2w amplitude of the surrogate field, then the analytic bound + spurious parts
    // (e^{+i 2 w t} convention: a cos(K x - 2 w t) -> a e^{-i K x}).
    double cc = 0, cs = 0;
    for (std::size_t i = 0; i < ts.size(); ++i) {
      cc += rec[j][i] * std::cos(2 * omega * ts[i]);
      cs += rec[j][i] * std::sin(2 * omega * ts[i]);
    }
    const std::complex<double> lin = 2.0 * std::complex<double>(cc, -cs) / static_cast<double>(ts.size());
    const std::complex<double> i(0.0, 1.0);
    const std::complex<double> total = lin + a_bound * std::exp(-i * 2.0 * k * xs[j]) + a_spurious * std::exp(-i * k2 * xs[j]);
    min_total = std::min(min_total, std::abs(total));
    max_total = std::max(max_total, std::abs(total));
    // Without the correction (first-order motion only) the free part is a_spurious alone: the beat
    // modulation would be 2 |a_spurious| from crest to trough of the envelope.
  }
  // With the correction: modulation below 2 % of the bound amplitude (vs 2 a_spurious / a_bound without).
  EXPECT_LT((max_total - min_total) / a_bound, 0.02) << "bound " << a_bound << " spurious " << a_spurious;
  EXPECT_GT(2.0 * std::abs(a_spurious) / a_bound, 0.1);  // the beat we removed is not negligible
}

}  // namespace
}  // namespace coflume::wavemaker
