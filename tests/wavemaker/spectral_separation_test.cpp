// Spectral separation (wavemaker/analysis/spectral_separation.hpp) on synthetic irregular records
// whose answer is known: a JONSWAP sea of 1,536 components with random phases travelling to +x, and
// its reflection with a prescribed R(f) = 0.2 + 0.15 f/Hz and phase, summed at the gauges with the
// linear dispersion relation. The separated spectra must return that R(f) and that H_m0.
#include "wavemaker/analysis/spectral_separation.hpp"
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/wave_spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace coflume::wavemaker {
namespace {

constexpr double kDepth = 0.5, kG = 9.81, kTp = 1.6, kHm0 = 0.05, kDt = 0.1;
constexpr double kDuration = 1024.0;
constexpr double kFmin = 0.25, kFmax = 1.75;
constexpr int kComponents = 1536;   // one per 1/1024 Hz: the record's own frequency resolution
double known_r(double f_hz) { return 0.2 + 0.15 * f_hz; }
constexpr double kReflectionPhase = 1.3;

struct Sea {
  std::vector<double> f, a, phase;
};

Sea make_sea(unsigned seed) {
  Sea s;
  s.a = jonswap_component_amplitudes_m(kHm0, kTp, 3.3, kFmin, kFmax, kComponents);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 2.0 * std::numbers::pi);
  const double df = (kFmax - kFmin) / kComponents;
  for (int c = 0; c < kComponents; ++c) {
    s.f.push_back(kFmin + (c + 0.5) * df);
    s.phase.push_back(u(rng));
  }
  return s;
}

std::vector<double> record_at(const Sea& s, double x_m, double noise_m, std::mt19937& rng) {
  const auto n = static_cast<std::size_t>(kDuration / kDt);
  std::vector<double> eta(n, 0.0);
  for (std::size_t c = 0; c < s.f.size(); ++c) {
    const double w = 2.0 * std::numbers::pi * s.f[c];
    const double k = wave_number_per_m(w, kDepth, kG);
    const double r = known_r(s.f[c]);
    for (std::size_t i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) * kDt;
      eta[i] += s.a[c] * (std::cos(w * t - k * x_m + s.phase[c]) + r * std::cos(w * t + k * x_m + s.phase[c] + kReflectionPhase));
    }
  }
  std::normal_distribution<double> noise(0.0, noise_m);
  if (noise_m > 0.0)
    for (double& e : eta) e += noise(rng);
  return eta;
}

SpectralSeparation separate(const std::vector<double>& x, double noise_m) {
  const Sea sea = make_sea(7);
  std::mt19937 rng(11);
  std::vector<std::vector<double>> eta;
  for (const double xp : x) eta.push_back(record_at(sea, xp, noise_m, rng));
  SpectralSeparationOptions o;
  o.depth_m = kDepth;
  o.gravity_m_s2 = kG;
  return separate_spectra(x, eta, kDt, o);
}

// Where the incident density is at least 5 % of its peak and the bin is not singular, R(f) within
// 0.01 of the prescribed one (the Hann leakage mixes neighbours +-2 bins, 0.0003 apart in R);
// H_m0 of the incident wave within 2 % of the generated 0.05 m (the band [f_p/2, 3 f_p] holds
// all but 0.2 % of the JONSWAP energy, the rest is segment-to-segment variance), and K_r the
// energy-weighted R.
void expect_known_reflection(const SpectralSeparation& r, double r_tolerance, double hm0_tolerance) {
  double peak = 0.0;
  for (const auto& b : r.bins) if (!b.singular) peak = std::max(peak, b.s_incident_m2_per_hz);
  int checked = 0;
  double num = 0.0, den = 0.0;
  for (const auto& b : r.bins) {
    if (b.singular || b.s_incident_m2_per_hz < 0.05 * peak) continue;
    ++checked;
    EXPECT_NEAR(b.reflection, known_r(b.f_hz), r_tolerance) << "f = " << b.f_hz;
    num += known_r(b.f_hz) * known_r(b.f_hz) * b.s_incident_m2_per_hz;
    den += b.s_incident_m2_per_hz;
  }
  EXPECT_GT(checked, 50);
  EXPECT_NEAR(r.incident.hm0_m, kHm0, hm0_tolerance * kHm0);
  EXPECT_NEAR(r.incident.tp_s, kTp, 0.1 * kTp);
  EXPECT_NEAR(r.bulk_reflection, std::sqrt(num / den), 2.0 * r_tolerance);
}

TEST(SpectralSeparation, TwoGaugesReturnTheKnownReflectionSpectrum) {
  const SpectralSeparation r = separate({1.0, 1.35}, 0.0);
  EXPECT_EQ(r.segment_samples, 2048u);
  EXPECT_EQ(r.segments, 9u);
  expect_known_reflection(r, 0.01, 0.02);
  // 0.35 m apart: singular where 0.35 / L is 0.5 (L = 0.7 m, f = 1.49 Hz) within the Goda & Suzuki
  // margin, and those bins are flagged.
  bool flagged = false;
  for (const auto& b : r.bins) {
    const double ratio = 0.35 * wave_number_per_m(2 * std::numbers::pi * b.f_hz, kDepth, kG) / (2 * std::numbers::pi);
    const double m = ratio - std::floor(ratio * 2.0) / 2.0;   // distance above the last multiple of 1/2
    EXPECT_EQ(b.singular, m < 0.05 || m > 0.45) << b.f_hz;
    flagged = flagged || b.singular;
  }
  EXPECT_TRUE(flagged);
}

TEST(SpectralSeparation, ThreeGaugesByLeastSquaresReturnTheKnownReflectionSpectrum) {
  expect_known_reflection(separate({1.0, 1.35, 1.8}, 0.0), 0.01, 0.02);
}

// Independent white noise of 1 mm rms at each gauge (8 % of the incident wave's rms): it adds about
// 2 dt sigma^2 = 2e-7 m^2/Hz to every bin, which biases R up where the incident density is small;
// where it is at least 20 % of its peak (about 1e-4 m^2/Hz, 500 times the noise) R stays within 0.02.
TEST(SpectralSeparation, GaugeNoiseBiasesRByLessThanTwoHundredthsOverTheSpectrumsBody) {
  const SpectralSeparation r = separate({1.0, 1.35, 1.8}, 0.001);
  double peak = 0.0;
  for (const auto& b : r.bins) if (!b.singular) peak = std::max(peak, b.s_incident_m2_per_hz);
  int checked = 0;
  for (const auto& b : r.bins) {
    if (b.singular || b.s_incident_m2_per_hz < 0.2 * peak) continue;
    ++checked;
    EXPECT_NEAR(b.reflection, known_r(b.f_hz), 0.02) << "f = " << b.f_hz;
  }
  EXPECT_GT(checked, 30);
  EXPECT_NEAR(r.incident.hm0_m, kHm0, 0.03 * kHm0);
}

TEST(SpectralSeparation, RefusesWhatItCannotSeparate) {
  const std::vector<double> x{1.0};
  EXPECT_THROW(separate_spectra(x, {std::vector<double>(1000, 0.0)}, 0.1, {.depth_m = 0.5}), std::invalid_argument);
  const std::vector<double> x2{1.0, 2.0};
  EXPECT_THROW(separate_spectra(x2, {std::vector<double>(1000, 0.0), std::vector<double>(999, 0.0)}, 0.1, {.depth_m = 0.5}),
               std::invalid_argument);
  EXPECT_THROW(separate_spectra(x2, {std::vector<double>(1000, 0.0), std::vector<double>(1000, 0.0)}, 0.1,
                                {.segment_s = 500.0, .depth_m = 0.5}),
               std::invalid_argument);
}

TEST(SpectralSeparation, ResamplingIsLinearAndRefusesAShortRecord) {
  const std::vector<double> t{0.0, 0.3, 1.0}, y{0.0, 3.0, 10.0};
  const std::vector<double> r = resample_uniform(t, y, 0.0, 0.25, 5);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_DOUBLE_EQ(r[1], 2.5);
  EXPECT_NEAR(r[2], 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(r[4], 10.0);
  EXPECT_THROW(resample_uniform(t, y, 0.0, 0.3, 5), std::invalid_argument);
}

}  // namespace
}  // namespace coflume::wavemaker
