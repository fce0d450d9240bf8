#include "wavemaker/two_signal_inlet.hpp"

#include "wavemaker/state_bytes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace coflume::wavemaker {

namespace {

constexpr std::uint64_t kStateMagic = 0x4346325349474e4cULL;  // "CF2SIGNL"

TwoSignalInletConfig validated(TwoSignalInletConfig c) {
  c.absorber.hold = VelocityHold::ramp;
  const std::string& m = c.drift.method;
  if (m != "pi_position_loop" && m != "leaky_integrator" && m != "none")
    throw std::invalid_argument("two-signal inlet: drift.method: expected pi_position_loop, leaky_integrator or none, got '" +
                                m + "'");
  if (c.drift.fold_period_s != 0.0)
    throw std::invalid_argument("two-signal inlet: drift.fold_period_s: expected 0 (the fold corrects a filter; the "
                                "two-signal kernels have none)");
  return c;
}

template <class T>
void put(std::vector<std::byte>& out, const T& v) { put_state(out, v); }
template <class T>
T get(std::span<const std::byte>& in) {
  T v;
  get_state(in, v, "two-signal inlet: state bytes are truncated");
  return v;
}

}  // namespace

double two_signal_default_sample_step_s(double depth_m, double g) { return 0.0275 * std::sqrt(depth_m / g); }
double two_signal_default_kernel_duration_s(double depth_m, double g) { return 44.0 * std::sqrt(depth_m / g); }

TwoSignalInlet::TwoSignalInlet(TwoSignalInletConfig config)
    : config_(validated(std::move(config))), absorber_(config_.absorber), drift_(config_.drift) {}

double TwoSignalInlet::ramp_velocity(double t) const {
  const double s = (t - ramp_start_s_) / config_.absorber.sample_step_s;
  if (s >= 1.0) return ramp_to_m_s_;
  return ramp_from_m_s_ + (ramp_to_m_s_ - ramp_from_m_s_) * s;
}

double TwoSignalInlet::ramp_integral(double a, double b) const {
  const double end = ramp_start_s_ + config_.absorber.sample_step_s;
  if (a >= end) return ramp_to_m_s_ * (b - a);
  const double m = std::min(b, end);
  const double ramped = 0.5 * (ramp_velocity(a) + ramp_velocity(m)) * (m - a);   // exact for a line
  return ramped + ramp_to_m_s_ * (b - m);
}

void TwoSignalInlet::do_step(double t, double h, const SectionSignals& near, const SectionSignals& far) {
  const double dt = config_.absorber.sample_step_s;
  if (!(h > 0.0)) throw std::invalid_argument("two-signal inlet: a step needs h_s > 0");
  if (h > dt * (1.0 + 1e-9))
    throw std::invalid_argument("two-signal inlet: a communication step of " + std::to_string(h) +
                                " s is longer than the sample step " + std::to_string(dt) +
                                " s (samples would be skipped); shorten the step or lengthen sample_step_s");
  if (std::abs(t - time_s_) > 1e-9)
    throw std::logic_error("two-signal inlet: do_step at t = " + std::to_string(t) + " s, the inlet is at " +
                           std::to_string(time_s_) + " s");
  if (t >= next_sample_s_ - 1e-9 * dt) {
    const double at = next_sample_s_;
    // Weight of this step's inputs at the sample time (1 when the step starts on it, or at t = 0).
    const double w = t > last_time_s_ ? std::clamp((at - last_time_s_) / (t - last_time_s_), 0.0, 1.0) : 1.0;
    const auto mix = [w](double last, double now) { return last + w * (now - last); };
    const double eta = mix(last_near_.elevation_m - last_far_.elevation_m, near.elevation_m - far.elevation_m);
    const double q = mix(last_near_.flux_m2_per_s + last_far_.flux_m2_per_s, near.flux_m2_per_s + far.flux_m2_per_s);
    const double now = ramp_velocity(at);
    ramp_to_m_s_ = absorber_.step(eta, q);
    ramp_from_m_s_ = now;
    ramp_start_s_ = at;
    next_sample_s_ += dt;
  }
  last_near_ = near;
  last_far_ = far;
  last_time_s_ = t;
  const double x0 = x_m_;
  const double* y = &y_;
  double dy = 0.0;
  const double moved = ramp_integral(t, t + h) - h * drift_.restoring_velocity(x0, y);
  x_m_ = x0 + moved;
  if (drift_.state_count() > 0) {
    drift_.derivative(x_m_, y, &dy);
    y_ += h * dy;
  }
  time_s_ = t + h;
  u_mean_m_s_ = moved / h;
  u_end_m_s_ = ramp_velocity(time_s_) - drift_.restoring_velocity(x_m_, &y_);
}

std::vector<std::byte> TwoSignalInlet::get_state() const {
  std::vector<std::byte> out;
  const TwoSignalAbsorber::State a = absorber_.state();
  out.reserve(128 + 16 * a.elevation.size());
  put(out, kStateMagic);
  put(out, static_cast<std::uint64_t>(a.elevation.size()));
  for (double v : {time_s_, next_sample_s_, ramp_start_s_, ramp_from_m_s_, ramp_to_m_s_, x_m_, y_, u_end_m_s_, u_mean_m_s_,
                   last_near_.elevation_m, last_near_.flux_m2_per_s, last_far_.elevation_m, last_far_.flux_m2_per_s,
                   last_time_s_})
    put(out, v);
  for (double v : a.elevation) put(out, v);
  for (double v : a.flux) put(out, v);
  return out;
}

void TwoSignalInlet::set_state(std::span<const std::byte> in) {
  if (get<std::uint64_t>(in) != kStateMagic) throw std::invalid_argument("two-signal inlet: not a two-signal inlet state");
  const auto taps = get<std::uint64_t>(in);
  if (taps != absorber_.elevation_kernel().size())
    throw std::invalid_argument("two-signal inlet: the saved kernels have " + std::to_string(taps) + " taps, these " +
                                std::to_string(absorber_.elevation_kernel().size()) +
                                " (another sample step or kernel length)");
  double held[14];
  for (double& v : held) v = get<double>(in);
  TwoSignalAbsorber::State a{std::vector<double>(taps), std::vector<double>(taps)};
  for (double& v : a.elevation) v = get<double>(in);
  for (double& v : a.flux) v = get<double>(in);
  if (!in.empty()) throw std::invalid_argument("two-signal inlet: state bytes are longer than expected");
  absorber_.set_state(a);
  time_s_ = held[0]; next_sample_s_ = held[1]; ramp_start_s_ = held[2]; ramp_from_m_s_ = held[3]; ramp_to_m_s_ = held[4];
  x_m_ = held[5]; y_ = held[6]; u_end_m_s_ = held[7]; u_mean_m_s_ = held[8];
  last_near_ = {held[9], held[10]};
  last_far_ = {held[11], held[12]};
  last_time_s_ = held[13];
}

}  // namespace coflume::wavemaker
