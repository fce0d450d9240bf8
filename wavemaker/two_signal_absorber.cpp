#include "wavemaker/two_signal_absorber.hpp"

#include "wavemaker/linear_wave_theory.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>

namespace coflume::wavemaker {

namespace {

void require(bool ok, const char* field, const char* expected) {
  if (!ok) throw std::invalid_argument(std::string("two-signal absorber: ") + field + ": expected " + expected);
}

// sqrt(sum of squares of v[from, to)).
double norm_of(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double s = 0.0;
  for (std::size_t i = from; i < to; ++i) s += v[i] * v[i];
  return std::sqrt(s);
}

}  // namespace

TwoSignalAbsorber::TwoSignalAbsorber(const TwoSignalAbsorberConfig& c) : config_(c) {
  require(c.depth_m > 0.0, "depth_m", "> 0");
  require(c.section_distance_m > 0.0, "section_distance_m", "> 0");
  require(c.sample_step_s > 0.0, "sample_step_s", "> 0");
  require(c.kernel_duration_s >= c.sample_step_s, "kernel_duration_s", ">= sample_step_s");
  require(c.full_response_kh > 0.0, "full_response_kh", "> 0");
  require(c.taper_ratio > 1.0, "taper_ratio", "> 1");
  require(c.gravity_m_per_s2 > 0.0, "gravity_m_per_s2", "> 0");
  const double h = c.depth_m, g = c.gravity_m_per_s2, dt = c.sample_step_s, xs = c.section_distance_m;
  const std::size_t taps = static_cast<std::size_t>(std::max(1.0, std::round(c.kernel_duration_s / dt)));
  std::size_t n = 2;
  while (n < 8 * taps) n *= 2;   // room for the kernels' tails, so that the circular transform does not fold them
  const double kh_zero = c.taper_ratio * c.full_response_kh;
  std::vector<std::complex<double>> fe(n), fq(n);
  // Zero frequency: omega / (H/S) -> sqrt(g h) / h and k / (H/S) -> 1 / h as kh -> 0.
  fe[0] = -0.5 * std::sqrt(g * h) / h;
  fq[0] = 0.5 / h;
  for (std::size_t j = 1; j <= n / 2; ++j) {
    const double omega = 2.0 * std::numbers::pi * static_cast<double>(j) / (static_cast<double>(n) * dt);
    if (omega * omega / g * h >= kh_zero) break;   // k > omega^2 / g: the window is zero from here on
    const double k = wave_number_per_m(omega, h, g), kh = k * h;
    if (kh >= kh_zero) break;
    const double ramp = std::clamp((kh_zero - kh) / (kh_zero - c.full_response_kh), 0.0, 1.0);
    const double window = 0.5 - 0.5 * std::cos(std::numbers::pi * ramp);
    const double hs = piston_height_to_stroke(kh);
    const double half = 0.5 * omega * dt, sinc = std::sin(half) / half;
    const std::complex<double> delay = c.hold == VelocityHold::zero_order
                                           ? std::polar(1.0, -k * xs + half)
                                           : std::polar(1.0 / (sinc * sinc), -k * xs + 2.0 * half);
    fe[j] = -(omega / (2.0 * hs)) * window * delay;
    fq[j] = (k / (2.0 * hs)) * window * delay;
    if (j == n / 2) {   // the Nyquist bin of a real signal is real
      fe[j] = fe[j].real();
      fq[j] = fq[j].real();
    } else {
      fe[n - j] = std::conj(fe[j]);
      fq[n - j] = std::conj(fq[j]);
    }
  }
  Eigen::FFT<double> fft;
  for (auto [response, kernel, share] : {std::tuple{&fe, &h_eta_, &noncausal_eta_}, std::tuple{&fq, &h_q_, &noncausal_q_}}) {
    std::vector<std::complex<double>> t;
    fft.inv(t, *response);   // scaled by 1/n: t[m] = (1/n) sum_j F_j e^{+i omega_j m dt}
    std::vector<double> full(n);
    for (std::size_t m = 0; m < n; ++m) full[m] = t[m].real();
    *share = norm_of(full, n / 2, n) / norm_of(full, 0, n);   // the second half: negative times
    kernel->assign(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(taps));
  }
  eta_ring_.assign(taps, 0.0);
  q_ring_.assign(taps, 0.0);
}

double TwoSignalAbsorber::step(double elevation_m, double flux_m2_per_s) {
  const std::size_t taps = h_eta_.size();
  head_ = (head_ + taps - 1) % taps;
  eta_ring_[head_] = elevation_m;
  q_ring_[head_] = flux_m2_per_s;
  double u = 0.0;
  std::size_t k = head_;
  for (std::size_t m = 0; m < taps; ++m) {
    u += h_eta_[m] * eta_ring_[k] + h_q_[m] * q_ring_[k];
    if (++k == taps) k = 0;
  }
  return u;
}

TwoSignalAbsorber::State TwoSignalAbsorber::state() const {
  const std::size_t taps = h_eta_.size();
  State s{std::vector<double>(taps), std::vector<double>(taps)};
  for (std::size_t m = 0; m < taps; ++m) {
    s.elevation[m] = eta_ring_[(head_ + m) % taps];
    s.flux[m] = q_ring_[(head_ + m) % taps];
  }
  return s;
}

void TwoSignalAbsorber::set_state(const State& s) {
  const std::size_t taps = h_eta_.size();
  if (s.elevation.size() != taps || s.flux.size() != taps)
    throw std::invalid_argument("two-signal absorber: a state of " + std::to_string(s.elevation.size()) + " and " +
                                std::to_string(s.flux.size()) + " samples for kernels of " + std::to_string(taps));
  eta_ring_ = s.elevation;
  q_ring_ = s.flux;
  head_ = 0;
}

}  // namespace coflume::wavemaker
