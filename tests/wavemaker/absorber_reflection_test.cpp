// absorber_reflection against synthetic records built from linear theory with a prescribed paddle
// reflection R(f) = 0.03 + 0.05 (f / f_p - 1)^2 and phase: a JONSWAP-like sea arriving at the paddle,
// a generated sea of its own (a wave 0.3 times the arriving one), and the paddle motion that
// re-reflects exactly R(f). Recovered within 0.001 (3e-4 seen: the Hann taper mixes neighbouring bins,
// whose R differ by under 0.001) where the arriving density is above 5 % of its peak, with the gauge at
// the paddle and 0.1 m in front of it; the bulk K_r within 0.001 of the density-weighted truth.
#include "wavemaker/analysis/absorber_reflection.hpp"
#include "wavemaker/reflection_coefficient.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

namespace coflume::wavemaker {
namespace {

using Complex = std::complex<double>;
constexpr double depth = 0.325, g = 9.81, fp = 1.0 / 1.3, dt = 0.013;
constexpr std::size_t segment = 4096, samples = 8 * segment;

double true_reflection(double f) { return 0.03 + 0.05 * (f / fp - 1.0) * (f / fp - 1.0); }
double shape(double f) {  // a peaked spectrum shape (JONSWAP-like, not normalised)
  const double sigma = f <= fp ? 0.07 : 0.09;
  return std::pow(fp / f, 5.0) * std::exp(-1.25 * std::pow(fp / f, 4.0)) *
         std::pow(3.3, std::exp(-(f - fp) * (f - fp) / (2.0 * sigma * sigma * fp * fp)));
}

struct Records {
  std::vector<double> eta, x, x_target;
  double bulk_truth;
};

Records synthesise(double gauge_distance) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  Records r{std::vector<double>(samples, 0.0), std::vector<double>(samples, 0.0), std::vector<double>(samples, 0.0), 0.0};
  const double df = 1.0 / (segment * dt);
  double m_in = 0.0, m_out = 0.0;
  for (std::size_t j = 1; j < segment / 2; ++j) {
    const double f = df * static_cast<double>(j);
    if (f < 0.4 * fp || f > 3.0 * fp) continue;
    const double omega = 2.0 * std::numbers::pi * f;
    const PaddleGaugeSite site = paddle_gauge_site(omega, depth, gauge_distance, 400, g);
    const double kx = site.wave_number_per_m * gauge_distance;
    const Complex ic0(0.0, site.c0);
    const Complex transfer = ic0 * std::exp(Complex(0.0, -kx)) + site.evanescent_at_gauge;
    const double a = 0.004 * std::sqrt(shape(f) / shape(fp));
    const Complex arriving = std::polar(a, phase(random));
    const Complex target = std::polar(0.3 * a / site.c0, phase(random));  // the paddle's own sea
    const Complex leaving = true_reflection(f) * std::polar(1.0, 0.3 + f) * arriving;
    const Complex correction = (leaving - arriving) / ic0;  // B = A_in + i c0 X_c
    const Complex x = target + correction;
    const Complex eta = 2.0 * std::cos(kx) * arriving + transfer * x;
    for (std::size_t n = 0; n < samples; ++n) {
      const Complex e = std::exp(Complex(0.0, omega * dt * static_cast<double>(n)));
      r.eta[n] += (eta * e).real();
      r.x[n] += (x * e).real();
      r.x_target[n] += (target * e).real();
    }
    if (a * a >= 0.05 * 0.004 * 0.004) {
      m_in += a * a;
      m_out += std::norm(leaving);
    }
  }
  r.bulk_truth = std::sqrt(m_out / m_in);
  return r;
}

TEST(AbsorberReflection, RecoversAPrescribedReflectionAtThePaddleAndAtADistance) {
  for (double gauge_distance : {0.0, 0.1}) {
    const Records rec = synthesise(gauge_distance);
    AbsorberReflectionOptions o;
    o.depth_m = depth;
    o.gauge_distance_m = gauge_distance;
    o.segment_s = segment * dt;
    const AbsorberReflection r = absorber_reflection(rec.eta, rec.x, rec.x_target, dt, o);
    EXPECT_EQ(r.segments, 15u);
    double peak = 0.0;
    for (const auto& b : r.bins)
      if (!b.singular) peak = std::max(peak, b.s_incoming_m2_per_hz);
    int checked = 0;
    for (const auto& b : r.bins) {
      if (b.singular || b.s_incoming_m2_per_hz < 0.05 * peak) continue;
      EXPECT_NEAR(b.reflection, true_reflection(b.f_hz), 0.001) << "x_g " << gauge_distance << " f " << b.f_hz;
      ++checked;
    }
    EXPECT_GT(checked, 30) << gauge_distance;  // bins with the sea in them (about 40 of 2047)
    EXPECT_NEAR(r.bulk_reflection, rec.bulk_truth, 0.001) << gauge_distance;
  }
}

// A slow fall of the mean level (what an SPH flume that loses depth gives the gauge: 1 mm per 10 s,
// seen arriving at the paddle) puts its energy into the lowest bins, above 5 % of the sea's peak, where
// the paddle reflects it whole; with the bulk band at the sea's 0.5-3 f_p the bulk figure is the sea's
// again, within 0.001 of the truth, and no bin outside the band counts.
TEST(AbsorberReflection, TheBulkBandKeepsADriftingMeanLevelOutOfTheSeasReflection) {
  Records rec = synthesise(0.0);
  for (std::size_t n = 0; n < samples; ++n) rec.eta[n] -= 1e-4 * dt * static_cast<double>(n);
  AbsorberReflectionOptions o;
  o.depth_m = depth;
  o.segment_s = segment * dt;
  const AbsorberReflection everything = absorber_reflection(rec.eta, rec.x, rec.x_target, dt, o);
  EXPECT_LT(everything.bulk_lo_hz, 0.4 * fp);  // the drift's bins count
  EXPECT_GT(std::abs(everything.bulk_reflection - rec.bulk_truth), 0.01);
  o.band_lo_hz = 0.5 * fp;
  o.band_hi_hz = 3.0 * fp;
  const AbsorberReflection sea = absorber_reflection(rec.eta, rec.x, rec.x_target, dt, o);
  EXPECT_GE(sea.bulk_lo_hz, 0.5 * fp);
  EXPECT_LE(sea.bulk_hi_hz, 3.0 * fp);
  EXPECT_NEAR(sea.bulk_reflection, rec.bulk_truth, 0.001);
  for (const auto& b : sea.bins)
    if (b.in_bulk) {
      EXPECT_GE(b.f_hz, 0.5 * fp);
      EXPECT_LE(b.f_hz, 3.0 * fp);
    }
  o.band_hi_hz = 0.1 * fp;  // lo above hi
  EXPECT_THROW(absorber_reflection(rec.eta, rec.x, rec.x_target, dt, o), std::invalid_argument);
}

TEST(AbsorberReflection, RecordsThatDoNotFitAreRefusedWithTheReason) {
  std::vector<double> a(100, 0.0), b(99, 0.0);
  AbsorberReflectionOptions o;
  o.depth_m = depth;
  EXPECT_THROW(absorber_reflection(a, b, a, dt, o), std::invalid_argument);
  std::vector<double> short_record(10, 0.0);
  EXPECT_THROW(absorber_reflection(short_record, short_record, short_record, dt, o), std::invalid_argument);
  o.depth_m = 0.0;
  EXPECT_THROW(absorber_reflection(a, a, a, dt, o), std::invalid_argument);
}

}  // namespace
}  // namespace coflume::wavemaker
