#include "wavemaker/wave_spectrum.hpp"

#include <cmath>
#include <stdexcept>

namespace coflume::wavemaker {

double jonswap_shape(double f, double tp, double gamma) {
  const double fp = 1.0 / tp;
  const double sigma = (f <= fp) ? 0.07 : 0.09;
  const double r = f / fp - 1.0;
  return std::pow(f, -5.0) * std::exp(-1.25 * std::pow(fp / f, 4.0)) *
         std::pow(gamma, std::exp(-r * r / (2.0 * sigma * sigma)));
}

std::vector<double> jonswap_component_amplitudes_m(double hs, double tp, double gamma, double fmin, double fmax, int n) {
  const double df = (fmax - fmin) / n;
  std::vector<double> a(static_cast<std::size_t>(n));
  double m0 = 0.0;
  for (int j = 0; j < n; ++j) {
    const double s = jonswap_shape(fmin + (j + 0.5) * df, tp, gamma);
    a[static_cast<std::size_t>(j)] = std::sqrt(2.0 * s * df);
    m0 += s * df;
  }
  const double scale = (hs / 4.0) / std::sqrt(m0);  // H_m0 = 4 sqrt(m0)
  for (double& v : a) v *= scale;
  return a;
}

double spectrum_weighted_reflection(const std::function<double(double)>& reflection_magnitude, double tp,
                                    double gamma, const SpectralBand& band) {
  if (!(tp > 0.0) || !(gamma >= 1.0) || !(band.lo_over_fp > 0.0 && band.hi_over_fp > band.lo_over_fp) ||
      band.bins < 1)
    throw std::invalid_argument("spectrum_weighted_reflection: expected T_p > 0, gamma >= 1, 0 < lo < hi, bins >= 1");
  const double fp = 1.0 / tp, f0 = band.lo_over_fp * fp, df = (band.hi_over_fp - band.lo_over_fp) * fp / band.bins;
  double m0 = 0.0, m0_reflected = 0.0;
  for (int j = 0; j < band.bins; ++j) {
    const double f = f0 + (j + 0.5) * df;
    const double s = jonswap_shape(f, tp, gamma);
    const double r = reflection_magnitude(f);
    m0 += s;
    m0_reflected += r * r * s;
  }
  return std::sqrt(m0_reflected / m0);
}

}  // namespace coflume::wavemaker
