// The two-signal absorber (wavemaker/two_signal_absorber.hpp) and the modal flume's flux it reads
// (LinearFlume::flux_m2_per_s), against independent oracles: continuity for the flux, the exact
// zero-frequency limits for the kernels, and packets in the modal flume for the absorption
// (docs/studies/2026-12-24-two-signal-inlet.md, whose Python prototype measured the same).
#include "wavemaker/absorption_experiment.hpp"
#include "wavemaker/linear_flume.hpp"
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/two_signal_absorber.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <complex>
#include <numeric>
#include <stdexcept>

namespace coflume::wavemaker {
namespace {

constexpr double kDepth = 0.325;

// d eta/dt = -dQ/dx: the flux's x-derivative by central differences against the elevation's rate
// from two tiny steps of a copy, on a state of many modes with the paddle moving, with the far end
// fixed and moving (the hybrid far field's inlet).
TEST(TwoSignalAbsorber, TheModalFluxObeysContinuity) {
  LinearFlume f({kDepth, 6.0, 1500, 9.81});
  for (int i = 0; i < f.mode_count(); ++i) {
    const double decay = std::exp(-f.mode_wave_number_per_m(i) / 20.0);
    f.eta_modes()[static_cast<std::size_t>(i)] = 1e-3 * decay * std::sin(1.7 * i + 0.3);
    f.psi_modes()[static_cast<std::size_t>(i)] = 1e-3 * decay * std::cos(2.3 * i);
  }
  const double u = 0.02, dt = 1e-7, dx = 1e-5;
  for (double v : {0.0, -0.013})
  for (double x : {0.3, 1.0, 2.5, 5.7}) {
    LinearFlume ahead = f, behind = f;
    ahead.step(u, dt, v);
    const double rate = (ahead.elevation_m(x) - behind.elevation_m(x)) / dt;
    const double dqdx = (f.flux_m2_per_s(x + dx, u, v) - f.flux_m2_per_s(x - dx, u, v)) / (2.0 * dx);
    EXPECT_NEAR(rate, -dqdx, 1e-4 * std::abs(dqdx)) << "x = " << x << " v = " << v;
  }
  // At the paddle the flux is the paddle's, u h; at the far end the end's, -v h.
  EXPECT_NEAR(f.flux_m2_per_s(0.0, u), u * kDepth, 1e-15);
  EXPECT_NEAR(f.flux_m2_per_s(6.0, u, -0.013), 0.013 * kDepth, 1e-15);
}

// (The packet experiment sets the sample step to its own T / steps_per_period.)
TwoSignalAbsorberConfig config(double section_depths, double step_s) {
  TwoSignalAbsorberConfig c;
  c.depth_m = kDepth;
  c.section_distance_m = section_depths * kDepth;
  c.sample_step_s = step_s;
  return c;
}

// The kernels' sums are their zero-frequency gains: -sqrt(g h)/(2 h) on eta and 1/(2 h) on Q in the
// limit kh -> 0, less what the truncation drops (under 2 % at x_s = 5 h).
TEST(TwoSignalAbsorber, TheKernelsSumToTheZeroFrequencyGains) {
  const TwoSignalAbsorber a(config(5.0, 1.3 / 200.0));
  const double se = std::accumulate(a.elevation_kernel().begin(), a.elevation_kernel().end(), 0.0);
  const double sq = std::accumulate(a.flux_kernel().begin(), a.flux_kernel().end(), 0.0);
  EXPECT_NEAR(se, -0.5 * std::sqrt(9.81 * kDepth) / kDepth, 0.02 * 0.5 * std::sqrt(9.81 * kDepth) / kDepth);
  EXPECT_NEAR(sq, 0.5 / kDepth, 0.02 * 0.5 / kDepth);
  EXPECT_EQ(a.elevation_kernel().size(), 1231u);   // 8 s at 6.5 ms
  EXPECT_LT(a.elevation_kernel_noncausal_share(), 0.005);
  EXPECT_LT(a.flux_kernel_noncausal_share(), 0.005);
}

// The kernels' frequency response (their discrete-time Fourier sums) against the exact absorber at the
// wave's frequency (T = 1.3 s, kh 1.01) with each hold's inverse: within 0.25 % at x_s = 5 h, the
// truncation's share.
TEST(TwoSignalAbsorber, TheKernelsFollowTheExactResponseWithTheirHold) {
  const double omega = 2.0 * std::numbers::pi / 1.3, k = wave_number_per_m(omega, kDepth, 9.81);
  const double hs = piston_height_to_stroke(k * kDepth);
  for (VelocityHold hold : {VelocityHold::zero_order, VelocityHold::ramp}) {
    TwoSignalAbsorberConfig c = config(5.0, 0.005);
    c.hold = hold;
    const TwoSignalAbsorber a(c);
    const double dt = c.sample_step_s, half = 0.5 * omega * dt, sinc = std::sin(half) / half;
    const std::complex<double> delay = hold == VelocityHold::zero_order
                                           ? std::polar(1.0, -k * c.section_distance_m + half)
                                           : std::polar(1.0 / (sinc * sinc), -k * c.section_distance_m + 2.0 * half);
    std::complex<double> re{}, rq{};
    for (std::size_t m = 0; m < a.elevation_kernel().size(); ++m) {
      const auto e = std::polar(1.0, -omega * static_cast<double>(m) * dt);
      re += a.elevation_kernel()[m] * e;
      rq += a.flux_kernel()[m] * e;
    }
    const std::complex<double> ie = -(omega / (2.0 * hs)) * delay, iq = (k / (2.0 * hs)) * delay;
    EXPECT_LT(std::abs(re - ie) / std::abs(ie), 0.0025);
    EXPECT_LT(std::abs(rq - iq) / std::abs(iq), 0.0025);
  }
}

// Packets at kh 0.3, 1 and 2 (T/200, 100 modes per depth, 8 s kernels) come back with |R| < 0.5 % at
// x_s = 3 h and 5 h (the prototype: 0.08-0.24 % and 0.09-0.13 %), against the order-4 fit's 1.7-3.3 % with
// its gauge on the piston; at x_s = 2 h the dropped non-causal part (3.7-5 % of the kernels) leaves
// 1.3-2.3 %.
TEST(TwoSignalAbsorber, PacketsComeBackUnderHalfAPercentWithTheSectionThreeDepthsOut) {
  for (double section : {3.0, 5.0}) {
    for (double kh : {0.3, 1.0, 2.0}) {
      PacketExperimentConfig e;
      e.kh = kh;
      e.steps_per_period = 200.0;
      e.modes_per_depth = 100.0;
      const auto r = run_two_signal_packet_absorption(config(section, 1.0), e);
      EXPECT_LT(r.measured, 0.005) << "x_s " << section << " h, kh " << kh;
      ::testing::Test::RecordProperty("x_s" + std::to_string(section) + "_kh" + std::to_string(kh), std::to_string(r.measured));
    }
  }
  PacketExperimentConfig e;
  e.kh = 1.0;
  e.steps_per_period = 200.0;
  e.modes_per_depth = 100.0;
  const auto near = run_two_signal_packet_absorption(config(2.0, 1.0), e);
  EXPECT_GT(near.measured, 0.01);
  EXPECT_GT(near.elevation_kernel_noncausal_share, 0.03);
}

TEST(TwoSignalAbsorber, AStateRestoresBitIdenticallyAndABadOneIsRefused) {
  TwoSignalAbsorber a(config(3.0, 0.01)), b(config(3.0, 0.01));
  for (int n = 0; n < 500; ++n) a.step(0.01 * std::sin(0.05 * n), 0.003 * std::cos(0.07 * n));
  b.set_state(a.state());
  for (int n = 0; n < 100; ++n) {
    const double eta = 0.01 * std::sin(0.3 * n), q = 0.002 * std::cos(0.2 * n);
    ASSERT_EQ(a.step(eta, q), b.step(eta, q)) << n;
  }
  TwoSignalAbsorber::State bad = a.state();
  bad.flux.pop_back();
  EXPECT_THROW(b.set_state(bad), std::invalid_argument);
  TwoSignalAbsorberConfig c = config(3.0, 0.01);
  c.taper_ratio = 1.0;
  EXPECT_THROW(TwoSignalAbsorber{c}, std::invalid_argument);
}

}  // namespace
}  // namespace coflume::wavemaker
