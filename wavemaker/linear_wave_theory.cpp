#include "wavemaker/linear_wave_theory.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace coflume::wavemaker {

namespace {

constexpr double kPi = std::numbers::pi;
// Above this kh, exp(-2kh) < 4e-18: the deep-water forms below are exact to double precision.
constexpr double kDeepWaterKh = 20.0;
constexpr int kMaxNewtonIterations = 60;

void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("wavemaker: ") + name + " must be a finite number > 0, got " +
                                std::to_string(value));
  }
}

void check_site(double omega, double depth, double gravity) {
  require_positive(omega, "omega_rad_per_s");
  require_positive(depth, "depth_m");
  require_positive(gravity, "gravity_m_per_s2");
}

}  // namespace

double fenton_mckee_wave_number_per_m(double omega, double depth, double gravity) {
  check_site(omega, depth, gravity);
  // Fenton & McKee (1990), eq. for L; Omega = omega sqrt(h/g) = 2 pi sqrt(h/g) / T.
  const double big_omega = omega * std::sqrt(depth / gravity);
  const double t = std::tanh(std::pow(big_omega, 1.5));
  return omega * omega / (gravity * std::pow(t, 2.0 / 3.0));
}

double wave_number_per_m(double omega, double depth, double gravity) {
  // Newton on F(y) = y tanh y - Omega^2 with y = kh (docs/theory.md section 1), which is
  // f(k) = g k tanh(kh) - omega^2 scaled by h/g.
  const double k0 = fenton_mckee_wave_number_per_m(omega, depth, gravity);
  const double omega2 = omega * omega * depth / gravity;
  double y = k0 * depth;
  for (int it = 0; it < kMaxNewtonIterations; ++it) {
    const double th = std::tanh(y);
    const double sech = 1.0 / std::cosh(std::min(y, 350.0));
    const double f = y * th - omega2;
    const double df = th + y * sech * sech;
    const double dy = f / df;
    y -= dy;
    if (std::abs(dy) <= 1e-16 * y) break;
  }
  return y / depth;
}

double angular_frequency_rad_per_s(double k, double depth, double gravity) {
  require_positive(k, "wave_number_per_m");
  require_positive(depth, "depth_m");
  require_positive(gravity, "gravity_m_per_s2");
  return std::sqrt(gravity * k * std::tanh(k * depth));
}

double evanescent_wave_number_per_m(int n, double omega, double depth, double gravity) {
  check_site(omega, depth, gravity);
  if (n < 1) throw std::invalid_argument("wavemaker: evanescent mode index n must be >= 1, got " + std::to_string(n));
  // k_n h = n pi - eps, eps in (0, pi/2): (n pi - eps) tan(eps) = Omega^2, increasing in eps.
  const double omega2 = omega * omega * depth / gravity;
  const double npi = n * kPi;
  double lo = 0.0;
  double hi = kPi / 2.0;
  double eps = std::atan(omega2 / npi);  // exact when eps << n pi
  for (int it = 0; it < 200; ++it) {
    const double te = std::tan(eps);
    const double g = (npi - eps) * te - omega2;
    if (g > 0.0) hi = eps; else lo = eps;
    const double ce = std::cos(eps);
    const double dg = (npi - eps) / (ce * ce) - te;
    double next = eps - g / dg;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard: stay in the bracket
    const double step = std::abs(next - eps);
    eps = next;
    if (step <= 1e-16 * std::max(eps, 1e-300) || hi - lo <= 1e-17) break;
  }
  return (npi - eps) / depth;
}

std::vector<double> evanescent_wave_numbers_per_m(int mode_count, double omega, double depth, double gravity) {
  if (mode_count < 0) throw std::invalid_argument("wavemaker: mode_count must be >= 0");
  std::vector<double> k(static_cast<std::size_t>(mode_count));
  for (int n = 1; n <= mode_count; ++n) k[static_cast<std::size_t>(n - 1)] = evanescent_wave_number_per_m(n, omega, depth, gravity);
  return k;
}

double group_velocity_m_per_s(double omega, double depth, double gravity) {
  const double k = wave_number_per_m(omega, depth, gravity);
  const double y = k * depth;
  const double ratio = (y > kDeepWaterKh) ? 0.0 : 2.0 * y / std::sinh(2.0 * y);
  return (omega / k) * 0.5 * (1.0 + ratio);
}

double piston_height_to_stroke(double kh) {
  require_positive(kh, "kh");
  // c0 = 4 sinh^2 y / (sinh 2y + 2y) = 2 tanh y / (1 + 2y / sinh 2y).
  if (kh > kDeepWaterKh) return 2.0 * std::tanh(kh) / (1.0 + 4.0 * kh * std::exp(-2.0 * kh));
  const double s = std::sinh(kh);
  return 4.0 * s * s / (std::sinh(2.0 * kh) + 2.0 * kh);
}

double flap_height_to_stroke(double y) {
  require_positive(y, "kh");
  if (y > kDeepWaterKh) {
    const double q = std::exp(-2.0 * y);
    return (2.0 / y) * (1.0 - q) * (y * (1.0 - q) - (1.0 + q) + 2.0 * std::exp(-y)) /
           ((1.0 - q * q) + 4.0 * y * q);
  }
  const double s = std::sinh(y);
  const double sh = std::sinh(0.5 * y);
  // cosh y - 1 = 2 sinh^2(y/2) avoids the cancellation for small kh.
  return 4.0 * (s / y) * (y * s - 2.0 * sh * sh) / (std::sinh(2.0 * y) + 2.0 * y);
}

double piston_evanescent_coefficient(double kn_h) {
  const double s = std::sin(kn_h);
  return 4.0 * s * s / (std::sin(2.0 * kn_h) + 2.0 * kn_h);
}

double PistonNearField::evanescent_sum(double x_m) const {
  if (x_m < 0.0) throw std::invalid_argument("wavemaker: E(x) needs x_m >= 0");
  // Sum from the smallest term up for accuracy.
  double sum = 0.0;
  for (std::size_t i = coefficients.size(); i-- > 0;) sum += coefficients[i] * std::exp(-wave_numbers_per_m[i] * x_m);
  return sum;
}

PistonNearField piston_near_field(double omega, double depth, int mode_count, double gravity) {
  PistonNearField nf;
  nf.wave_numbers_per_m = evanescent_wave_numbers_per_m(mode_count, omega, depth, gravity);
  nf.coefficients.resize(nf.wave_numbers_per_m.size());
  for (std::size_t i = 0; i < nf.coefficients.size(); ++i)
    nf.coefficients[i] = piston_evanescent_coefficient(nf.wave_numbers_per_m[i] * depth);
  return nf;
}

double piston_evanescent_sum(double omega, double depth, int mode_count, double gravity) {
  return piston_near_field(omega, depth, mode_count, gravity).evanescent_sum(0.0);
}

double stokes_second_harmonic_amplitude_m(double k, double depth, double height) {
  require_positive(k, "wave_number_per_m");
  require_positive(depth, "depth_m");
  const double y = k * depth;
  // cosh y (2 + cosh 2y) / sinh^3 y = coth y (2 + 3 / sinh^2 y): no overflow in deep water.
  const double s = std::sinh(std::min(y, 350.0));
  return k * height * height / 16.0 * (1.0 / std::tanh(y)) * (2.0 + 3.0 / (s * s));
}

double stokes_second_order_elevation_m(double x, double t, double omega, double k, double depth, double height) {
  const double theta = k * x - omega * t;
  return 0.5 * height * std::cos(theta) + stokes_second_harmonic_amplitude_m(k, depth, height) * std::cos(2.0 * theta);
}

double standing_wave_mean_level_m(double x, double k, double depth, double amplitude) {
  require_positive(k, "wave_number_per_m");
  require_positive(depth, "depth_m");
  // <cos^2> and <sin^2> terms: (A^2 omega^2 / 4g) (cos^2 kx - coth^2(kh) sin^2 kx); the cos 2kx part is
  // (A^2 k / 8)(tanh kh + coth kh) = (A^2 k / 4) coth 2kh.
  return 0.25 * amplitude * amplitude * k / std::tanh(2.0 * std::min(k * depth, 350.0)) * std::cos(2.0 * k * x);
}

RegularWaveTheory regular_wave_theory(double period_s, double depth_m, double height_m, int mode_count,
                                      double gravity) {
  require_positive(period_s, "period_s");
  if (!(height_m >= 0.0) || !std::isfinite(height_m))
    throw std::invalid_argument("wavemaker: height_m must be a finite number >= 0");
  RegularWaveTheory r{};
  r.period_s = period_s;
  r.depth_m = depth_m;
  r.height_m = height_m;
  r.gravity_m_per_s2 = gravity;
  r.omega_rad_per_s = 2.0 * kPi / period_s;
  r.wave_number_per_m = wave_number_per_m(r.omega_rad_per_s, depth_m, gravity);
  r.wavelength_m = 2.0 * kPi / r.wave_number_per_m;
  r.kh = r.wave_number_per_m * depth_m;
  r.phase_speed_m_per_s = r.omega_rad_per_s / r.wave_number_per_m;
  r.group_velocity_m_per_s = group_velocity_m_per_s(r.omega_rad_per_s, depth_m, gravity);
  r.piston_height_to_stroke = piston_height_to_stroke(r.kh);
  r.stroke_m = height_m / r.piston_height_to_stroke;
  r.evanescent_sum = piston_evanescent_sum(r.omega_rad_per_s, depth_m, mode_count, gravity);
  r.first_evanescent_wave_number_per_m = evanescent_wave_number_per_m(1, r.omega_rad_per_s, depth_m, gravity);
  r.ursell_number = height_m * r.wavelength_m * r.wavelength_m / (depth_m * depth_m * depth_m);
  return r;
}

}  // namespace coflume::wavemaker
