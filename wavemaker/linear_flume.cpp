#include "wavemaker/linear_flume.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace coflume::wavemaker {

LinearFlume::LinearFlume(const LinearFlumeConfig& c) : config_(c) {
  if (!(c.depth_m > 0.0)) throw std::invalid_argument("wavemaker: linear flume depth_m must be > 0");
  if (!(c.length_m > 0.0)) throw std::invalid_argument("wavemaker: linear flume length_m must be > 0");
  if (c.mode_count < 1) throw std::invalid_argument("wavemaker: linear flume mode_count must be >= 1");
  if (!(c.gravity_m_per_s2 > 0.0)) throw std::invalid_argument("wavemaker: linear flume gravity_m_per_s2 must be > 0");
  const auto n = static_cast<std::size_t>(c.mode_count);
  kappa_.resize(n); omega_.resize(n); beta_.resize(n);
  eta_.assign(n, 0.0); psi_.assign(n, 0.0);
  c_.resize(n); a_.resize(n); b_.resize(n); cp_.resize(n); dp_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double kap = static_cast<double>(i + 1) * std::numbers::pi / c.length_m;
    const double th = std::tanh(kap * c.depth_m);
    kappa_[i] = kap;
    omega_[i] = std::sqrt(c.gravity_m_per_s2 * kap * th);
    beta_[i] = 2.0 * th / (kap * c.length_m);
  }
}

void LinearFlume::cache(double dt) {
  const double g = config_.gravity_m_per_s2;
  for (std::size_t i = 0; i < omega_.size(); ++i) {
    const double w = omega_[i];
    const double cs = std::cos(w * dt), sn = std::sin(w * dt);
    c_[i] = cs;
    a_[i] = (w / g) * sn;                         // eta <- psi
    b_[i] = beta_[i] * sn / w;                    // eta <- U
    cp_[i] = -(g / w) * sn;                       // psi <- eta
    // 1 - cos(w dt) = 2 sin^2(w dt / 2) avoids cancellation for slow modes.
    const double half = std::sin(0.5 * w * dt);
    dp_[i] = -beta_[i] * g * 2.0 * half * half / (w * w);  // psi <- U
  }
  cached_dt_ = dt;
}

void LinearFlume::step(double u, double dt, double v) {
  if (!(dt > 0.0)) throw std::invalid_argument("wavemaker: linear flume step needs dt_s > 0");
  if (dt != cached_dt_) cache(dt);
  const std::size_t n = eta_.size();
  double* eta = eta_.data();
  double* psi = psi_.data();
  if (v == 0.0) {
    for (std::size_t i = 0; i < n; ++i) {
      const double e = eta[i], p = psi[i];
      eta[i] = c_[i] * e + a_[i] * p + b_[i] * u;
      psi[i] = cp_[i] * e + c_[i] * p + dp_[i] * u;
    }
  } else {
    // Mode i = 1, 2, ... (index 0, 1, ...) sees u + (-1)^i v.
    const double forcing[2] = {u - v, u + v};
    for (std::size_t i = 0; i < n; ++i) {
      const double e = eta[i], p = psi[i], f = forcing[i & 1U];
      eta[i] = c_[i] * e + a_[i] * p + b_[i] * f;
      psi[i] = cp_[i] * e + c_[i] * p + dp_[i] * f;
    }
  }
  eta0_ += config_.depth_m / config_.length_m * (u + v) * dt;
  paddle_m_ += u * dt;
  time_s_ += dt;
}

double LinearFlume::flux_m2_per_s(double x, double u, double v) const {
  const double d = config_.depth_m, l = config_.length_m, g = config_.gravity_m_per_s2;
  double sum = u * d - (u + v) * d * x / l;
  for (std::size_t i = 0; i < eta_.size(); ++i) {
    const double ends = i % 2 == 0 ? u - v : u + v;   // mode i + 1: (-1)^(i+1) v
    const double rate = omega_[i] * omega_[i] / g * psi_[i] + beta_[i] * ends;   // d eta_i / dt
    sum -= rate * std::sin(kappa_[i] * x) / kappa_[i];
  }
  return sum;
}

double LinearFlume::elevation_m(double x) const {
  double sum = eta0_;
  // cos(kappa_i x) by the recurrence cos((i+1)t) = 2 cos t cos(i t) - cos((i-1)t), t = pi x / l.
  const double t = std::numbers::pi * x / config_.length_m;
  const double c1 = std::cos(t);
  double cm1 = 1.0, ci = c1;
  for (std::size_t i = 0; i < eta_.size(); ++i) {
    sum += eta_[i] * ci;
    const double next = 2.0 * c1 * ci - cm1;
    cm1 = ci;
    ci = next;
  }
  return sum;
}

int LinearFlume::add_gauge(double x, bool moving) {
  if (!(x >= 0.0 && x <= config_.length_m)) throw std::invalid_argument("wavemaker: gauge x_m must lie in [0, length_m]");
  Gauge g{x, moving, {}};
  if (!moving) {
    g.cosines.resize(kappa_.size());
    for (std::size_t i = 0; i < kappa_.size(); ++i) g.cosines[i] = std::cos(kappa_[i] * x);
  }
  gauges_.push_back(std::move(g));
  return static_cast<int>(gauges_.size()) - 1;
}

double LinearFlume::gauge_elevation_m(int index) const {
  const Gauge& g = gauges_.at(static_cast<std::size_t>(index));
  if (g.moving) {
    const double x = std::min(std::max(paddle_m_ + g.x_m, 0.0), config_.length_m);
    return elevation_m(x);
  }
  double sum = eta0_;
  for (std::size_t i = 0; i < eta_.size(); ++i) sum += eta_[i] * g.cosines[i];
  return sum;
}

double LinearFlume::wave_energy() const {
  const double g = config_.gravity_m_per_s2;
  double e = 0.0;
  for (std::size_t i = 0; i < eta_.size(); ++i)
    e += 0.5 * g * eta_[i] * eta_[i] + omega_[i] * omega_[i] / (2.0 * g) * psi_[i] * psi_[i];
  return 0.5 * config_.length_m * e;
}

void LinearFlume::set_state(const State& state) {
  if (state.eta.size() != eta_.size() || state.psi.size() != psi_.size()) {
    throw std::invalid_argument("LinearFlume::set_state: the state has " + std::to_string(state.eta.size()) +
                                " modes, this flume " + std::to_string(eta_.size()));
  }
  eta_ = state.eta;
  psi_ = state.psi;
  eta0_ = state.mean_level_m;
  paddle_m_ = state.paddle_m;
  time_s_ = state.time_s;
}

}  // namespace coflume::wavemaker
