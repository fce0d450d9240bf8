#include "wavemaker/absorption_experiment.hpp"

#include "wavemaker/linear_flume.hpp"
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/reflection_coefficient.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace coflume::wavemaker {

namespace {
// Packet extent counted on each side of its centre, in envelope sigmas (amplitude e^-18 there).
constexpr double kPacketHalfWidthSigmas = 6.0;
// Modes whose wave number lies within this many 1/sigma of k0 carry all the packet energy.
constexpr double kBandSigmas = 7.0;
}  // namespace

double analytic_reflection(const PistonController& ctrl, double omega, double step_s, int modes) {
  const auto& c = ctrl.config();
  const auto site = paddle_gauge_site(omega, c.depth_m, c.gauge_distance_m, modes, c.gravity_m_per_s2);
  std::complex<double> g = ctrl.loop_gain(omega);
  if (step_s > 0.0) g *= coupling_hold_factor(omega, step_s);
  return std::abs(paddle_reflection_coefficient(g, site));
}

PacketExperimentResult run_packet_absorption(const PistonControllerConfig& controller_config,
                                             const PacketExperimentConfig& ex) {
  if (!(ex.kh > 0.0)) throw std::invalid_argument("wavemaker: packet kh must be > 0");
  if (!(ex.steps_per_period >= 4.0)) throw std::invalid_argument("wavemaker: packet steps_per_period must be >= 4");
  PistonControllerConfig cfg = controller_config;
  cfg.generation = GenerationConfig{};
  cfg.generation.signal = "none";
  PistonController ctrl(cfg);
  const double d = cfg.depth_m, g = cfg.gravity_m_per_s2;
  const double k0 = ex.kh / d;
  const double omega0 = angular_frequency_rad_per_s(k0, d, g);
  const double period = 2.0 * std::numbers::pi / omega0;
  const double wavelength = 2.0 * std::numbers::pi / k0;
  const double sigma = ex.packet_sigma_wavelengths * wavelength;
  const double margin = 3.0 * d + cfg.gauge_distance_m;
  const double half = kPacketHalfWidthSigmas * sigma;
  const double length = 2.0 * half + 2.0 * margin + sigma;
  const double x0 = margin + half + 0.5 * sigma;
  const int modes = static_cast<int>(std::ceil(ex.modes_per_depth / d * length / std::numbers::pi));
  LinearFlume flume({d, length, modes, g});
  const int gauge = flume.add_gauge(cfg.gauge_distance_m, false);

  // Left-going packet A exp(-(x-x0)^2/(2 sigma^2)) cos(k0 (x - x0) + w t) projected on cos(kappa_i x):
  // f_i = (2/l) A sqrt(2 pi) sigma / 2 [e^{i kappa x0} e^{-(k0+kappa)^2 s^2/2} + e^{-i kappa x0} e^{-(k0-kappa)^2 s^2/2}],
  // eta_i = Re f_i, psi_i = -g Im f_i / omega_i (so that eta_i(t) = Re[f_i e^{i omega_i t}]).
  const double pref = (2.0 / length) * ex.amplitude_m * std::sqrt(2.0 * std::numbers::pi) * sigma * 0.5;
  double weight_sum = 0.0, weighted_r2 = 0.0;
  auto& eta = flume.eta_modes();
  auto& psi = flume.psi_modes();
  for (int i = 0; i < modes; ++i) {
    const double kap = flume.mode_wave_number_per_m(i);
    const double w = flume.mode_frequency_rad_per_s(i);
    const double ap = (k0 + kap) * sigma, am = (k0 - kap) * sigma;
    const std::complex<double> f = pref * (std::polar(std::exp(-0.5 * ap * ap), kap * x0) +
                                           std::polar(std::exp(-0.5 * am * am), -kap * x0));
    eta[static_cast<std::size_t>(i)] = f.real();
    psi[static_cast<std::size_t>(i)] = -g * f.imag() / w;
    if (std::abs(kap - k0) * sigma < kBandSigmas) {
      const double wgt = std::norm(f);
      const double r = analytic_reflection(ctrl, w, period / ex.steps_per_period);
      weight_sum += wgt;
      weighted_r2 += wgt * r * r;
    }
  }
  const double e_in = flume.wave_energy();

  // Run until the packet's tail (x0 + half) has reached the paddle, been re-reflected and left the
  // near field, with 15 % allowance for the slowest group velocity in the band and 3 periods for the
  // controller's transients.
  const double cg = group_velocity_m_per_s(omega0, d, g);
  const double t_end = 1.15 * (x0 + half + margin) / cg + 3.0 * period;
  const double h = period / ex.steps_per_period;
  const long steps = static_cast<long>(std::ceil(t_end / h));
  double x_prev = ctrl.paddle_position_m();
  double max_x = 0.0;
  for (long n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * h;
    ctrl.set_measured_elevation_m(flume.gauge_elevation_m(gauge));
    ctrl.do_step(ctrl.time_s(), h);
    (void)t;
    const double x = ctrl.paddle_position_m();
    flume.step((x - x_prev) / h, h);  // the paddle moves on the straight line between step ends
    x_prev = x;
    max_x = std::max(max_x, std::abs(x));
  }
  PacketExperimentResult r{};
  r.kh = ex.kh;
  r.period_s = period;
  r.step_s = h;
  r.flume_length_m = length;
  r.simulated_s = static_cast<double>(steps) * h;
  r.mode_count = modes;
  r.measured = std::sqrt(flume.wave_energy() / e_in);
  r.predicted = std::sqrt(weighted_r2 / weight_sum);
  r.predicted_carrier = analytic_reflection(ctrl, omega0, h);
  r.continuous_carrier = analytic_reflection(ctrl, omega0, 0.0);
  r.max_paddle_excursion_m = max_x;
  return r;
}

BiasDriftResult run_held_bias_drift(const PistonControllerConfig& controller_config, double bias_m, double step_s,
                                    double duration_s) {
  if (!std::isfinite(bias_m)) throw std::invalid_argument("wavemaker: the gauge bias must be finite");
  if (!(step_s > 0.0)) throw std::invalid_argument("wavemaker: the bias-drift step must be > 0");
  PistonControllerConfig cfg = controller_config;
  cfg.generation = GenerationConfig{};
  cfg.generation.signal = "none";
  PistonController ctrl(cfg);
  if (!(duration_s > 0.0)) {
    const auto& drift = ctrl.drift();
    if (drift.method() == "pi_position_loop") {
      duration_s = 10.0 * 2.0 * std::numbers::pi / drift.corner_frequency_rad_per_s();
    } else if (drift.method() == "leaky_integrator") {
      duration_s = 10.0 * drift.time_constant_s();
    } else {
      duration_s = 600.0;
    }
  }
  BiasDriftResult r{bias_m, step_s, duration_s, 0.0, 0.0, 0.0};
  const auto steps = static_cast<long>(std::ceil(duration_s / step_s));
  for (long n = 0; n < steps; ++n) {
    ctrl.set_measured_elevation_m(bias_m);
    ctrl.do_step(ctrl.time_s(), step_s);
    const double x = ctrl.paddle_position_m();
    if (std::abs(x) > r.peak_m) {
      r.peak_m = std::abs(x);
      r.peak_time_s = ctrl.time_s();
    }
    r.end_m = x;
  }
  return r;
}

}  // namespace coflume::wavemaker
