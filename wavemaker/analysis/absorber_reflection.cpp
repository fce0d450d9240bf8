#include "wavemaker/analysis/absorber_reflection.hpp"

#include "wavemaker/analysis/spectral_separation.hpp"
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/reflection_coefficient.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace coflume::wavemaker {

namespace {
using Complex = std::complex<double>;
constexpr double kSingularCosine = 0.1;  // |cos k x_g| below this: the gauge is near a node
}  // namespace

AbsorberReflection absorber_reflection(std::span<const double> eta_m, std::span<const double> x,
                                       std::span<const double> x_target, double dt_s,
                                       const AbsorberReflectionOptions& o) {
  const std::size_t samples = eta_m.size();
  if (x.size() != samples || x_target.size() != samples) {
    throw std::invalid_argument("absorber reflection: the gauge, paddle and target records differ in length");
  }
  if (samples < 64) throw std::invalid_argument("absorber reflection: need at least 64 samples");
  if (!(dt_s > 0.0) || !(o.depth_m > 0.0) || !(o.gauge_distance_m >= 0.0)) {
    throw std::invalid_argument("absorber reflection: need dt > 0, a depth > 0 and a gauge distance >= 0");
  }
  if ((o.band_lo_hz != 0.0 || o.band_hi_hz != 0.0) && !(o.band_lo_hz >= 0.0 && o.band_hi_hz > o.band_lo_hz))
    throw std::invalid_argument("absorber reflection: the bulk band needs 0 <= lo < hi (or both 0)");
  const std::size_t n = o.segment_s > 0.0 ? static_cast<std::size_t>(std::llround(o.segment_s / dt_s))
                                          : default_segment_samples(samples);
  if (n < 16 || n > samples) {
    throw std::invalid_argument("absorber reflection: a segment of " + std::to_string(n) +
                                " samples does not fit the " + std::to_string(samples) + " samples of the record");
  }
  const std::size_t hop = n / 2, segments = 1 + (samples - n) / hop, bins = n / 2 - 1;
  const std::vector<double> window = hann_window(n);
  double w2 = 0.0;
  for (double w : window) w2 += w * w;
  const double df = 1.0 / (static_cast<double>(n) * dt_s);

  // The arriving wave a(t) and the leaving one b(t) (besides the generated wave) as records: the
  // transfers applied to the whole record's Fourier transform, so that the Welch taper below sees
  // a(t) and b(t) themselves (tapering eta and X first would leak the large generated wave through
  // the transfer's change from bin to bin). The transfers are smooth in f: evaluated on a grid of
  // kTransferPoints up to Nyquist and interpolated.
  Eigen::FFT<double> fft;
  std::vector<Complex> e_full, x_full, t_full;
  const std::vector<double> eta_v(eta_m.begin(), eta_m.end()), x_v(x.begin(), x.end()),
      t_v(x_target.begin(), x_target.end());
  fft.fwd(e_full, eta_v);
  fft.fwd(x_full, x_v);
  fft.fwd(t_full, t_v);
  const std::size_t half = samples / 2;
  const double df_full = 1.0 / (static_cast<double>(samples) * dt_s), f_nyquist = 0.5 / dt_s;
  constexpr int kTransferPoints = 2000;
  std::vector<Complex> grid_transfer(kTransferPoints + 1), grid_radiated(kTransferPoints + 1);
  std::vector<double> grid_cosine(kTransferPoints + 1);
  for (int i = 0; i <= kTransferPoints; ++i) {
    const double f = f_nyquist * std::max(i, 1) / kTransferPoints;
    const PaddleGaugeSite site = paddle_gauge_site(2.0 * std::numbers::pi * f, o.depth_m, o.gauge_distance_m,
                                                   o.evanescent_modes, o.gravity_m_s2);
    const double kx = site.wave_number_per_m * o.gauge_distance_m;
    grid_radiated[i] = Complex(0.0, site.c0);
    grid_transfer[i] = grid_radiated[i] * std::exp(Complex(0.0, -kx)) + site.evanescent_at_gauge;
    grid_cosine[i] = std::cos(kx);
  }
  const auto at = [&](const auto& grid, double f) {
    const double u = std::clamp(f / f_nyquist * kTransferPoints, 0.0, static_cast<double>(kTransferPoints));
    const auto i = std::min(static_cast<int>(u), kTransferPoints - 1);
    const double w = u - i;
    return grid[static_cast<std::size_t>(i)] * (1.0 - w) + grid[static_cast<std::size_t>(i) + 1] * w;
  };
  std::vector<Complex> a_full(samples, 0.0), b_full(samples, 0.0);
  for (std::size_t m = 1; m < half; ++m) {
    const double f = df_full * static_cast<double>(m);
    const double cosine = at(grid_cosine, f);
    if (std::abs(cosine) < kSingularCosine) continue;
    const Complex arriving = (e_full[m] - at(grid_transfer, f) * x_full[m]) / (2.0 * cosine);
    const Complex leaving = arriving + at(grid_radiated, f) * (x_full[m] - t_full[m]);
    a_full[m] = arriving;
    b_full[m] = leaving;
    a_full[samples - m] = std::conj(arriving);
    b_full[samples - m] = std::conj(leaving);
  }
  std::vector<double> a_t, b_t;
  fft.inv(a_t, a_full);
  fft.inv(b_t, b_full);

  // Welch densities of a(t) and b(t).
  std::vector<double> kh(bins), cosine(bins);
  for (std::size_t j = 0; j < bins; ++j) {
    const double f = df * static_cast<double>(j + 1);
    const double k = wave_number_per_m(2.0 * std::numbers::pi * f, o.depth_m, o.gravity_m_s2);
    kh[j] = k * o.depth_m;
    cosine[j] = std::cos(k * o.gauge_distance_m);
  }
  std::vector<double> segment(n), sum_in(bins, 0.0), sum_out(bins, 0.0);
  std::vector<Complex> a_hat, b_hat;
  for (std::size_t s = 0; s < segments; ++s) {
    for (std::size_t i = 0; i < n; ++i) segment[i] = window[i] * a_t[s * hop + i];
    fft.fwd(a_hat, segment);
    for (std::size_t i = 0; i < n; ++i) segment[i] = window[i] * b_t[s * hop + i];
    fft.fwd(b_hat, segment);
    for (std::size_t j = 0; j < bins; ++j) {
      sum_in[j] += std::norm(a_hat[j + 1]);
      sum_out[j] += std::norm(b_hat[j + 1]);
    }
  }

  AbsorberReflection r;
  r.dt_s = dt_s;
  r.df_hz = df;
  r.segment_samples = n;
  r.segments = segments;
  const double scale = 2.0 * dt_s / (w2 * static_cast<double>(segments));
  const bool banded = o.band_lo_hz > 0.0 || o.band_hi_hz > 0.0;
  const auto in_band = [&](double f) { return !banded || (f >= o.band_lo_hz && f <= o.band_hi_hz); };
  double peak = 0.0;
  for (std::size_t j = 0; j < bins; ++j) {
    AbsorberReflectionBin b;
    b.f_hz = df * static_cast<double>(j + 1);
    b.kh = kh[j];
    b.singular = std::abs(cosine[j]) < kSingularCosine;
    if (b.singular) {
      b.s_incoming_m2_per_hz = b.s_outgoing_m2_per_hz = b.reflection = std::numeric_limits<double>::quiet_NaN();
    } else {
      b.s_incoming_m2_per_hz = scale * sum_in[j];
      b.s_outgoing_m2_per_hz = scale * sum_out[j];
      b.reflection = b.s_incoming_m2_per_hz > 0.0 ? std::sqrt(b.s_outgoing_m2_per_hz / b.s_incoming_m2_per_hz) : 0.0;
      if (in_band(b.f_hz)) peak = std::max(peak, b.s_incoming_m2_per_hz);
    }
    r.bins.push_back(b);
  }
  double m_in = 0.0, m_out = 0.0;
  for (auto& b : r.bins) {
    b.in_bulk = !b.singular && in_band(b.f_hz) && b.s_incoming_m2_per_hz >= o.bulk_threshold * peak;
    if (!b.in_bulk) continue;
    if (r.bulk_lo_hz == 0.0) r.bulk_lo_hz = b.f_hz;
    r.bulk_hi_hz = b.f_hz;
    m_in += b.s_incoming_m2_per_hz;
    m_out += b.s_outgoing_m2_per_hz;
  }
  if (!(m_in > 0.0))
    throw std::invalid_argument("absorber reflection: no wave arrives at the paddle in the record (or in the bulk band)");
  r.bulk_reflection = std::sqrt(m_out / m_in);
  return r;
}

}  // namespace coflume::wavemaker
