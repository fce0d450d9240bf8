#include "wavemaker/absorption_experiment.hpp"

#include "wavemaker/linear_flume.hpp"
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/reflection_coefficient.hpp"
#include "wavemaker/wave_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace coflume::wavemaker {

namespace {
// Packet extent counted on each side of its centre, in envelope sigmas (amplitude e^-18 there).
constexpr double kPacketHalfWidthSigmas = 6.0;
// Modes whose wave number lies within this many 1/sigma of k0 carry all the packet energy.
constexpr double kBandSigmas = 7.0;
}  // namespace

PistonControllerConfig without_generation(PistonControllerConfig c) {
  c.generation = GenerationConfig{};
  c.generation.signal = "none";
  return c;
}

double lowest_seiche_hz(double depth_m, double length_m, double g) { return std::sqrt(g * depth_m) / (2.0 * length_m); }

double analytic_reflection(const PistonController& ctrl, double omega, double step_s, int modes) {
  const auto& c = ctrl.config();
  const auto site = paddle_gauge_site(omega, c.depth_m, c.gauge_distance_m, modes, c.gravity_m_per_s2);
  std::complex<double> g = ctrl.loop_gain(omega);
  if (step_s > 0.0) g *= coupling_hold_factor(omega, step_s);
  return std::abs(paddle_reflection_coefficient(g, site));
}

namespace {

// The packet experiment's flume: long enough for the packet (half-width kPacketHalfWidthSigmas sigma)
// to run to the paddle and back, `margin` m kept clear in front of the paddle, a left-going packet
// A exp(-(x-x0)^2/(2 sigma^2)) cos(k0 (x - x0) + w t) in its modal state, projected on cos(kappa_i x):
// f_i = (2/l) A sqrt(2 pi) sigma / 2 [e^{i kappa x0} e^{-(k0+kappa)^2 s^2/2} + e^{-i kappa x0} e^{-(k0-kappa)^2 s^2/2}],
// eta_i = Re f_i, psi_i = -g Im f_i / omega_i (so that eta_i(t) = Re[f_i e^{i omega_i t}]).
struct PacketFlume {
  LinearFlume flume;
  double k0, omega0, period, sigma, margin, half, x0, e_in;
  // Until the packet's tail (x0 + half) has reached the paddle, been re-reflected and left the near
  // field, with 15 % allowance for the slowest group velocity in the band and 3 periods for the
  // absorber's transients.
  double run_time_s() const {
    const LinearFlumeConfig& c = flume.config();
    return 1.15 * (x0 + half + margin) / group_velocity_m_per_s(omega0, c.depth_m, c.gravity_m_per_s2) + 3.0 * period;
  }
};

// A truncated modal flume's top mode resonates with the loop's hold when its frequency lies near the
// step's Nyquist frequency pi/h. Measured with the order-4 fit, kh 0.3 at T/100 (pi/h = 81 rad/s): the
// packet comes back with 0.039 (0.042 predicted) for a top mode at 0.86-0.88 or 1.11-1.17 pi/h, with
// 0.056 and 0.062 at 0.93 and 1.09, and diverges at 0.96-1.07; at 400 modes per depth (1.42) it is
// 0.039 again. So a mode count whose top mode would lie within this factor of pi/h is raised until it
// lies this factor above.
constexpr double kTopModeNyquistClearance = 1.15;

int packet_mode_count(double modes_per_depth, double d, double g, double length_m, double step_s) {
  int modes = static_cast<int>(std::ceil(modes_per_depth / d * length_m / std::numbers::pi));
  const double nyquist = std::numbers::pi / step_s;
  const double top = angular_frequency_rad_per_s(modes * std::numbers::pi / length_m, d, g);
  if (top > nyquist / kTopModeNyquistClearance && top < nyquist * kTopModeNyquistClearance) {
    const double kappa = wave_number_per_m(kTopModeNyquistClearance * nyquist, d, g);
    modes = static_cast<int>(std::ceil(kappa * length_m / std::numbers::pi));
  }
  return modes;
}

PacketFlume packet_flume(double d, double g, double gauge_distance_m, const PacketExperimentConfig& ex) {
  if (!(ex.kh > 0.0)) throw std::invalid_argument("wavemaker: packet kh must be > 0");
  if (!(ex.steps_per_period >= 4.0)) throw std::invalid_argument("wavemaker: packet steps_per_period must be >= 4");
  const double k0 = ex.kh / d;
  const double omega0 = angular_frequency_rad_per_s(k0, d, g);
  const double sigma = ex.packet_sigma_wavelengths * 2.0 * std::numbers::pi / k0;
  const double margin = 3.0 * d + gauge_distance_m;
  const double half = kPacketHalfWidthSigmas * sigma;
  const double length = 2.0 * half + 2.0 * margin + sigma;
  const double x0 = margin + half + 0.5 * sigma;
  const double period = 2.0 * std::numbers::pi / omega0;
  const int modes = packet_mode_count(ex.modes_per_depth, d, g, length, period / ex.steps_per_period);
  PacketFlume p{LinearFlume({d, length, modes, g}), k0, omega0, period, sigma, margin, half, x0, 0.0};
  const double pref = (2.0 / length) * ex.amplitude_m * std::sqrt(2.0 * std::numbers::pi) * sigma * 0.5;
  auto& eta = p.flume.eta_modes();
  auto& psi = p.flume.psi_modes();
  for (int i = 0; i < modes; ++i) {
    const double kap = p.flume.mode_wave_number_per_m(i);
    const double ap = (k0 + kap) * sigma, am = (k0 - kap) * sigma;
    const std::complex<double> f = pref * (std::polar(std::exp(-0.5 * ap * ap), kap * x0) +
                                           std::polar(std::exp(-0.5 * am * am), -kap * x0));
    eta[static_cast<std::size_t>(i)] = f.real();
    psi[static_cast<std::size_t>(i)] = -g * f.imag() / p.flume.mode_frequency_rad_per_s(i);
  }
  p.e_in = p.flume.wave_energy();
  return p;
}

}  // namespace

PacketExperimentResult run_packet_absorption(const PistonControllerConfig& controller_config,
                                             const PacketExperimentConfig& ex) {
  const PistonControllerConfig cfg = without_generation(controller_config);
  PistonController ctrl(cfg);
  const double d = cfg.depth_m, g = cfg.gravity_m_per_s2;
  PacketFlume p = packet_flume(d, g, cfg.gauge_distance_m, ex);
  LinearFlume& flume = p.flume;
  const double period = p.period, e_in = p.e_in;
  const int gauge = flume.add_gauge(cfg.gauge_distance_m, false);
  // The prediction: |R| with the hold weighted by the modes' energy |f_i|^2 = eta_i^2 + (omega_i psi_i / g)^2.
  double weight_sum = 0.0, weighted_r2 = 0.0;
  for (int i = 0; i < flume.mode_count(); ++i) {
    const double kap = flume.mode_wave_number_per_m(i), w = flume.mode_frequency_rad_per_s(i);
    if (std::abs(kap - p.k0) * p.sigma >= kBandSigmas) continue;
    const double e = flume.eta_modes()[static_cast<std::size_t>(i)], q = w * flume.psi_modes()[static_cast<std::size_t>(i)] / g;
    const double wgt = e * e + q * q;
    const double r = analytic_reflection(ctrl, w, period / ex.steps_per_period);
    weight_sum += wgt;
    weighted_r2 += wgt * r * r;
  }

  const double h = period / ex.steps_per_period;
  const long steps = static_cast<long>(std::ceil(p.run_time_s() / h));
  double x_prev = ctrl.paddle_position_m();
  double max_x = 0.0;
  PacketExperimentResult r{};
  // Divergence is checked once a period (the energy sum is O(modes)) and when the solver fails.
  const long check_every = std::max(1L, static_cast<long>(ex.steps_per_period));
  auto grown = [&](double ratio) {
    const double e = flume.wave_energy();
    return !std::isfinite(e) || e > ratio * e_in;
  };
  for (long n = 0; n < steps; ++n) {
    ctrl.set_measured_elevation_m(flume.gauge_elevation_m(gauge));
    try {
      ctrl.do_step(ctrl.time_s(), h);
    } catch (const std::runtime_error&) {
      if (!grown(1.0)) throw;
      r.diverged = true;
    }
    if (!r.diverged) {
      const double x = ctrl.paddle_position_m();
      flume.step((x - x_prev) / h, h);  // the paddle moves on the straight line between step ends
      x_prev = x;
      max_x = std::max(max_x, std::abs(x));
      r.diverged = ((n + 1) % check_every == 0) && grown(kDivergedEnergyRatio);
    }
    if (r.diverged) {
      r.diverged_at_s = static_cast<double>(n + 1) * h;
      break;
    }
  }
  r.kh = ex.kh;
  r.period_s = period;
  r.step_s = h;
  r.flume_length_m = flume.config().length_m;
  r.simulated_s = r.diverged ? r.diverged_at_s : static_cast<double>(steps) * h;
  r.mode_count = flume.mode_count();
  r.measured = r.diverged ? std::numeric_limits<double>::infinity() : std::sqrt(flume.wave_energy() / e_in);
  r.predicted = std::sqrt(weighted_r2 / weight_sum);
  r.predicted_carrier = analytic_reflection(ctrl, p.omega0, h);
  r.continuous_carrier = analytic_reflection(ctrl, p.omega0, 0.0);
  r.max_paddle_excursion_m = max_x;
  return r;
}

TwoSignalPacketResult run_two_signal_packet_absorption(const TwoSignalAbsorberConfig& absorber_config,
                                                       const PacketExperimentConfig& ex) {
  const double d = absorber_config.depth_m, g = absorber_config.gravity_m_per_s2;
  const double xs = absorber_config.section_distance_m;
  PacketFlume p = packet_flume(d, g, xs, ex);
  TwoSignalAbsorberConfig ac = absorber_config;
  ac.sample_step_s = p.period / ex.steps_per_period;
  TwoSignalAbsorber absorber(ac);
  const int gauge = p.flume.add_gauge(xs, false);
  const double h = ac.sample_step_s;
  const long steps = static_cast<long>(std::ceil(p.run_time_s() / h));
  double u = 0.0;
  TwoSignalPacketResult r{};
  for (long n = 0; n < steps; ++n) {
    u = absorber.step(p.flume.gauge_elevation_m(gauge), p.flume.flux_m2_per_s(xs, u));
    p.flume.step(u, h);
    r.max_paddle_excursion_m = std::max(r.max_paddle_excursion_m, std::abs(p.flume.paddle_position_m()));
  }
  r.kh = ex.kh;
  r.period_s = p.period;
  r.step_s = h;
  r.measured = std::sqrt(p.flume.wave_energy() / p.e_in);
  r.elevation_kernel_noncausal_share = absorber.elevation_kernel_noncausal_share();
  r.flux_kernel_noncausal_share = absorber.flux_kernel_noncausal_share();
  return r;
}

BiasDriftResult run_held_bias_drift(const PistonControllerConfig& controller_config, double bias_m, double step_s,
                                    double duration_s) {
  if (!std::isfinite(bias_m)) throw std::invalid_argument("wavemaker: the gauge bias must be finite");
  if (!(step_s > 0.0)) throw std::invalid_argument("wavemaker: the bias-drift step must be > 0");
  const PistonControllerConfig cfg = without_generation(controller_config);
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

std::optional<KhBand> reflection_band(const PistonController& controller, double limit) {
  const double d = controller.config().depth_m, g = controller.config().gravity_m_per_s2;
  const auto reflection = [&](double kh) {
    return analytic_reflection(controller, angular_frequency_rad_per_s(kh / d, d, g), 0.0);
  };
  constexpr double lo = 0.02, hi = 4.0, step = 0.01;
  const int n = static_cast<int>(std::lround((hi - lo) / step)) + 1;
  std::vector<double> r(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) r[static_cast<std::size_t>(i)] = reflection(lo + step * i);
  const auto best = static_cast<int>(std::min_element(r.begin(), r.end()) - r.begin());
  if (r[static_cast<std::size_t>(best)] > limit) return std::nullopt;
  int a = best, b = best;
  while (a > 0 && r[static_cast<std::size_t>(a - 1)] <= limit) --a;
  while (b + 1 < n && r[static_cast<std::size_t>(b + 1)] <= limit) ++b;
  return KhBand{lo + step * a, lo + step * b};
}

std::optional<AbsorptionCheck> check_absorption(const PistonControllerConfig& config) {
  if (config.absorption.filter == "none") return std::nullopt;
  const auto& gen = config.generation;
  const bool regular = gen.signal == "regular" || gen.signal == "regular_second_order";
  const bool spectrum = gen.signal == "jonswap" || gen.signal == "pierson_moskowitz";
  if (!regular && !spectrum) return std::nullopt;
  const PistonControllerConfig analysed = without_generation(config);
  const PistonController controller(analysed);
  const double d = config.depth_m, g = config.gravity_m_per_s2;
  const auto kh_of = [&](double f_hz) { return wave_number_per_m(2.0 * std::numbers::pi * f_hz, d, g) * d; };
  const auto reflection_at = [&](double f_hz) {
    return analytic_reflection(controller, 2.0 * std::numbers::pi * f_hz, 0.0);
  };
  AbsorptionCheck c;
  if (regular) {
    const double f = 1.0 / gen.period_s;
    c.kh_lo = c.kh_hi = kh_of(f);
    c.worst_reflection = reflection_at(f);
  } else {
    const double tp = gen.peak_period_s, gamma = gen.signal == "jonswap" ? gen.peak_enhancement : 1.0;
    const double f_lo = std::isnan(gen.min_frequency_hz) ? 0.5 / tp : gen.min_frequency_hz;
    const double f_hi = std::isnan(gen.max_frequency_hz) ? 3.0 / tp : gen.max_frequency_hz;
    const double peak = jonswap_shape(1.0 / tp, tp, gamma);
    double f_first = 0.0, f_last = 0.0;
    constexpr int bins = 400;
    for (int i = 0; i <= bins; ++i) {
      const double f = f_lo + (f_hi - f_lo) * i / bins;
      if (jonswap_shape(f, tp, gamma) < 0.05 * peak) continue;
      if (f_first == 0.0) f_first = f;
      f_last = f;
      c.worst_reflection = std::max(c.worst_reflection, reflection_at(f));
    }
    c.kh_lo = kh_of(f_first);
    c.kh_hi = kh_of(f_last);
    SpectralBand band;
    band.lo_over_fp = f_lo * tp;
    band.hi_over_fp = f_hi * tp;
    c.bulk_reflection = spectrum_weighted_reflection(reflection_at, tp, gamma, band);
  }
  constexpr double limit = 0.05;
  c.band = reflection_band(controller, limit);
  if (!c.band) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "absorption filter %s reflects more than %.0f %% at every kh of 0.02-4 with this gauge and drift "
                  "loop",
                  config.absorption.filter.c_str(), 100 * limit);
    c.warning = text;
  } else if (c.kh_lo < c.band->lo || c.kh_hi > c.band->hi) {
    char kh[64], text[320];
    if (c.kh_lo == c.kh_hi) {
      std::snprintf(kh, sizeof kh, "kh %.3g", c.kh_lo);
    } else {
      std::snprintf(kh, sizeof kh, "kh %.3g-%.3g", c.kh_lo, c.kh_hi);
    }
    std::snprintf(text, sizeof text,
                  "the wave's %s leaves the band kh %.2f-%.2f where absorption filter %s (with this gauge and drift "
                  "loop) reflects at most %.0f %%: |R| up to %.1f %% there",
                  kh, c.band->lo, c.band->hi, config.absorption.filter.c_str(), 100 * limit, 100 * c.worst_reflection);
    c.warning = text;
  }
  return c;
}

std::optional<Amplification> check_amplification(const PistonControllerConfig& config, const FlumeExtent& flume) {
  const double d = config.depth_m, g = config.gravity_m_per_s2;
  const double f_lo = lowest_seiche_hz(d, flume.length_m, g);
  if (!(d > 0.0) || !(flume.length_m > 0.0) || !(flume.max_frequency_hz > f_lo))
    throw std::invalid_argument("check_amplification: expected a depth > 0, a flume length > 0 and a top frequency "
                                "above its lowest seiche");
  if (config.absorption.filter == "none") return std::nullopt;
  const PistonControllerConfig analysed = without_generation(config);
  const PistonController controller(analysed);
  const int n = kScannedFrequencies;
  const double ratio = std::pow(flume.max_frequency_hz / f_lo, 1.0 / (n - 1));
  std::vector<double> f(static_cast<std::size_t>(n)), r(f.size());
  int worst = -1;
  double worst_efold = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    f[u] = f_lo * std::pow(ratio, i);
    const double omega = 2.0 * std::numbers::pi * f[u];
    r[u] = analytic_reflection(controller, omega, flume.step_s);
    if (!(r[u] > 1.0)) continue;
    const double efold = 2.0 * flume.length_m / group_velocity_m_per_s(omega, d, g) / std::log(r[u]);
    if (efold < worst_efold) {
      worst_efold = efold;
      worst = i;
    }
  }
  if (worst < 0) return std::nullopt;
  int a = worst, b = worst;
  while (a > 0 && r[static_cast<std::size_t>(a - 1)] > 1.0) --a;
  while (b + 1 < n && r[static_cast<std::size_t>(b + 1)] > 1.0) ++b;
  const auto w = static_cast<std::size_t>(worst);
  const double omega = 2.0 * std::numbers::pi * f[w];
  return Amplification{f[static_cast<std::size_t>(a)], f[static_cast<std::size_t>(b)], f[w],
                       wave_number_per_m(omega, d, g) * d, r[w], worst_efold};
}

}  // namespace coflume::wavemaker
