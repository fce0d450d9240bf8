#include "wavemaker/analysis/wave_separation.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace coflume::wavemaker {

namespace {

double interpolate(std::span<const double> t, std::span<const double> y, double at) {
  const auto it = std::lower_bound(t.begin(), t.end(), at);
  const std::size_t j = static_cast<std::size_t>(it - t.begin());
  if (j == 0) return y[0];
  if (j >= t.size()) return y.back();
  const double w = (at - t[j - 1]) / (t[j] - t[j - 1]);
  return (1.0 - w) * y[j - 1] + w * y[j];
}

}  // namespace

Complex harmonic_amplitude(std::span<const double> t_s, std::span<const double> eta_m,
                           double omega_rad_per_s, double t_from_s, double t_to_s) {
  if (t_s.size() != eta_m.size() || t_s.size() < 2)
    throw std::invalid_argument("harmonic_amplitude: need matching time and elevation samples");
  const double period_s = 2.0 * std::numbers::pi / omega_rad_per_s;
  const double periods = std::floor((t_to_s - t_from_s) / period_s + 1e-9);
  if (periods < 1.0)
    throw std::invalid_argument("harmonic_amplitude: the window [" + std::to_string(t_from_s) +
                                ", " + std::to_string(t_to_s) + "] s is shorter than one period");
  const double t_end = t_from_s + periods * period_s;
  if (t_s.front() > t_from_s + 1e-12 || t_s.back() < t_end - 1e-12)
    throw std::invalid_argument("harmonic_amplitude: the record does not cover the window");
  // Trapezoidal integral of eta e^{-i w t} over [t_from, t_end]: A - iB = (2/T_w) int eta e^{-iwt} dt.
  Complex sum = 0.0;
  double t_prev = t_from_s;
  Complex f_prev = interpolate(t_s, eta_m, t_from_s) * std::exp(Complex(0.0, -omega_rad_per_s * t_prev));
  const auto begin = std::upper_bound(t_s.begin(), t_s.end(), t_from_s);
  for (auto it = begin; it != t_s.end() && *it < t_end; ++it) {
    const double t = *it;
    const Complex f = eta_m[static_cast<std::size_t>(it - t_s.begin())] *
                      std::exp(Complex(0.0, -omega_rad_per_s * t));
    sum += 0.5 * (f + f_prev) * (t - t_prev);
    t_prev = t;
    f_prev = f;
  }
  const Complex f_end = interpolate(t_s, eta_m, t_end) * std::exp(Complex(0.0, -omega_rad_per_s * t_end));
  sum += 0.5 * (f_end + f_prev) * (t_end - t_prev);
  return 2.0 * sum / (t_end - t_from_s);
}

SeparatedWaves separate_waves(std::span<const double> x_m, std::span<const Complex> z,
                              double wave_number_per_m) {
  const auto p = static_cast<Eigen::Index>(x_m.size());
  if (p < 2 || z.size() != x_m.size())
    throw std::invalid_argument("separate_waves: need at least two gauges with one amplitude each");
  Eigen::MatrixXcd m(p, 2);
  Eigen::VectorXcd b(p);
  for (Eigen::Index i = 0; i < p; ++i) {
    const double kx = wave_number_per_m * x_m[static_cast<std::size_t>(i)];
    m(i, 0) = std::exp(Complex(0.0, -kx));
    m(i, 1) = std::exp(Complex(0.0, kx));
    b(i) = z[static_cast<std::size_t>(i)];
  }
  // The layout is singular when every pair of gauges is a multiple of L/2 apart: the two columns are
  // then parallel. Measure it by the smallest singular value relative to the largest.
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  if (s(1) < 1e-6 * s(0))
    throw std::invalid_argument("separate_waves: the gauge spacings are multiples of half a wavelength; "
                                "incident and reflected waves cannot be told apart");
  const Eigen::VectorXcd a = svd.solve(b);
  SeparatedWaves w;
  w.incident = a(0);
  w.reflected = a(1);
  w.incident_amplitude_m = std::abs(a(0));
  w.reflected_amplitude_m = std::abs(a(1));
  w.reflection_coefficient = w.incident_amplitude_m > 0.0 ? w.reflected_amplitude_m / w.incident_amplitude_m : 0.0;
  w.rms_residual_m = std::sqrt((m * a - b).squaredNorm() / static_cast<double>(p));
  return w;
}

SeparatedWaves goda_suzuki(double x1_m, Complex z1, double x2_m, Complex z2,
                           double wave_number_per_m) {
  const double wavelength_m = 2.0 * std::numbers::pi / wave_number_per_m;
  const double ratio = std::abs(x2_m - x1_m) / wavelength_m;
  // docs/theory.md section 5: valid for 0.05 < dl/L < 0.45 (singular at dl = n L / 2).
  if (!(ratio > 0.05 && ratio < 0.45))
    throw std::invalid_argument("goda_suzuki: gauge spacing / wavelength = " + std::to_string(ratio) +
                                ", outside the valid range (0.05, 0.45)");
  const double x[2] = {x1_m, x2_m};
  const Complex zz[2] = {z1, z2};
  return separate_waves(x, zz, wave_number_per_m);
}

}  // namespace coflume::wavemaker
