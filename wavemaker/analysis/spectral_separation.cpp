#include "wavemaker/analysis/spectral_separation.hpp"

#include "wavemaker/analysis/wave_separation.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace coflume::wavemaker {

namespace {

// sin^2(0.1 pi): the Goda & Suzuki range 0.05 < dl/L < 0.45 for two gauges.
const double kSingularBelow = std::pow(std::sin(0.1 * std::numbers::pi), 2);

double relative_determinant(std::span<const double> x_m, double k) {
  Complex c = 0.0;
  for (const double x : x_m) c += std::exp(Complex(0.0, 2.0 * k * x));
  const double p = static_cast<double>(x_m.size());
  return 1.0 - std::norm(c) / (p * p);
}

SpectralWaves bulk(const std::vector<SpectralBin>& bins, double df, double lo, double hi, bool incident) {
  double m0 = 0.0, m1 = 0.0, peak = -1.0, f_peak = 0.0;
  for (const auto& b : bins) {
    if (b.singular || b.f_hz < lo || b.f_hz > hi) continue;
    const double s = incident ? b.s_incident_m2_per_hz : b.s_reflected_m2_per_hz;
    m0 += s * df;
    m1 += s * b.f_hz * df;
    if (s > peak) peak = s, f_peak = b.f_hz;
  }
  SpectralWaves w;
  w.hm0_m = 4.0 * std::sqrt(m0);
  w.tm01_s = m1 > 0.0 ? m0 / m1 : 0.0;
  w.tp_s = f_peak > 0.0 ? 1.0 / f_peak : 0.0;
  return w;
}

}  // namespace

std::vector<double> resample_uniform(std::span<const double> t_s, std::span<const double> y, double t0_s,
                                     double dt_s, std::size_t count) {
  if (t_s.size() != y.size() || t_s.size() < 2 || count == 0)
    throw std::invalid_argument("resample_uniform: need matching samples");
  const double t_last = t0_s + static_cast<double>(count - 1) * dt_s;
  if (t_s.front() > t0_s + 1e-9 * dt_s || t_s.back() < t_last - 1e-9 * dt_s)
    throw std::invalid_argument("resample_uniform: the record does not cover the window");
  std::vector<double> out(count);
  std::size_t j = 1;
  for (std::size_t n = 0; n < count; ++n) {
    const double t = std::min(t0_s + static_cast<double>(n) * dt_s, t_s.back());
    while (j + 1 < t_s.size() && t_s[j] < t) ++j;
    const double w = t_s[j] > t_s[j - 1] ? std::clamp((t - t_s[j - 1]) / (t_s[j] - t_s[j - 1]), 0.0, 1.0) : 1.0;
    out[n] = (1.0 - w) * y[j - 1] + w * y[j];
  }
  return out;
}

std::size_t default_segment_samples(std::size_t samples) {
  std::size_t n = 64;
  while (2 * n <= samples / 4) n *= 2;
  return n;
}

std::vector<double> hann_window(std::size_t n) {
  std::vector<double> window(n);
  for (std::size_t i = 0; i < n; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n));
  }
  return window;
}

SpectralSeparation separate_spectra(std::span<const double> x_m, const std::vector<std::vector<double>>& eta,
                                    double dt_s, const SpectralSeparationOptions& o) {
  const std::size_t gauges = x_m.size();
  if (gauges < 2 || eta.size() != gauges)
    throw std::invalid_argument("spectral separation: need at least two gauges, one record each");
  const std::size_t samples = eta[0].size();
  for (const auto& e : eta)
    if (e.size() != samples) throw std::invalid_argument("spectral separation: the records differ in length");
  if (samples < 64) throw std::invalid_argument("spectral separation: need at least 64 samples in the window");
  if (!(dt_s > 0.0) || !(o.depth_m > 0.0)) throw std::invalid_argument("spectral separation: need dt > 0 and a depth");
  const std::size_t n = o.segment_s > 0.0 ? static_cast<std::size_t>(std::llround(o.segment_s / dt_s)) : default_segment_samples(samples);
  if (n < 16 || n > samples)
    throw std::invalid_argument("spectral separation: a segment of " + std::to_string(n) + " samples does not fit the " +
                                std::to_string(samples) + " samples of the window");
  const std::size_t hop = n / 2;
  const std::size_t segments = 1 + (samples - n) / hop;

  const std::vector<double> window = hann_window(n);
  double w2 = 0.0;
  for (double w : window) w2 += w * w;
  const std::size_t bins = n / 2 - 1;
  std::vector<double> sum_i(bins, 0.0), sum_r(bins, 0.0);
  std::vector<double> k(bins), det(bins);
  const double df = 1.0 / (static_cast<double>(n) * dt_s);
  for (std::size_t j = 0; j < bins; ++j) {
    const double omega = 2.0 * std::numbers::pi * df * static_cast<double>(j + 1);
    k[j] = wave_number_per_m(omega, o.depth_m, o.gravity_m_s2);
    det[j] = relative_determinant(x_m, k[j]);
  }
  Eigen::FFT<double> fft;
  std::vector<double> segment(n);
  std::vector<std::vector<Complex>> spectra(gauges);
  std::vector<Complex> z(gauges);
  for (std::size_t s = 0; s < segments; ++s) {
    for (std::size_t p = 0; p < gauges; ++p) {
      for (std::size_t i = 0; i < n; ++i) segment[i] = window[i] * eta[p][s * hop + i];
      fft.fwd(spectra[p], segment);
    }
    for (std::size_t j = 0; j < bins; ++j) {
      if (det[j] < 1e-10) continue;
      for (std::size_t p = 0; p < gauges; ++p) z[p] = spectra[p][j + 1];
      const SeparatedWaves w = separate_waves(x_m, z, k[j]);
      sum_i[j] += std::norm(w.incident);
      sum_r[j] += std::norm(w.reflected);
    }
  }
  SpectralSeparation out;
  out.dt_s = dt_s;
  out.df_hz = df;
  out.segment_samples = n;
  out.segments = segments;
  const double scale = 2.0 * dt_s / (w2 * static_cast<double>(segments));
  for (std::size_t j = 0; j < bins; ++j) {
    SpectralBin b;
    b.f_hz = df * static_cast<double>(j + 1);
    b.singular = det[j] < kSingularBelow;
    if (det[j] < 1e-10) {
      b.s_incident_m2_per_hz = b.s_reflected_m2_per_hz = b.reflection = std::numeric_limits<double>::quiet_NaN();
    } else {
      b.s_incident_m2_per_hz = scale * sum_i[j];
      b.s_reflected_m2_per_hz = scale * sum_r[j];
      b.reflection = b.s_incident_m2_per_hz > 0.0 ? std::sqrt(b.s_reflected_m2_per_hz / b.s_incident_m2_per_hz) : 0.0;
    }
    out.bins.push_back(b);
  }
  // The band: the caller's, or half to three times the incident peak (unflagged bins).
  double lo = o.band_lo_hz, hi = o.band_hi_hz;
  if (!(lo > 0.0) && !(hi > 0.0)) {
    const SpectralWaves all = bulk(out.bins, df, 0.0, std::numeric_limits<double>::infinity(), true);
    if (!(all.tp_s > 0.0)) throw std::invalid_argument("spectral separation: no usable bin (every bin singular)");
    lo = 0.5 / all.tp_s;
    hi = 3.0 / all.tp_s;
  }
  out.band_lo_hz = lo;
  out.band_hi_hz = hi;
  for (const auto& b : out.bins)
    if (b.singular && b.f_hz >= lo && b.f_hz <= hi) ++out.singular_bins_in_band;
  out.incident = bulk(out.bins, df, lo, hi, true);
  out.reflected = bulk(out.bins, df, lo, hi, false);
  if (!(out.incident.hm0_m > 0.0))
    throw std::invalid_argument("spectral separation: no incident energy in the band [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "] Hz");
  out.bulk_reflection = out.reflected.hm0_m / out.incident.hm0_m;
  return out;
}

}  // namespace coflume::wavemaker
