#include "coupling/cosim/linear_flume_component.hpp"
#include "coupling/cosim/linear_flume_state_bytes.hpp"
#include "coupling/cosim/state_bytes.hpp"

#include <fmt/format.h>

#include <string>

namespace coflume::cosim {

namespace {
constexpr ValueReference paddle_x_reference = 1;
constexpr ValueReference paddle_u_reference = 2;
constexpr ValueReference paddle_gauge_reference = 10;
constexpr ValueReference paddle_gauge_flux_reference = 11;
constexpr ValueReference first_probe_reference = 20;
}  // namespace

ComponentDescription LinearFlumeComponent::make_description(const LinearFlumeComponentConfig& config,
                                                            std::string model_name) {
  ComponentDescription d{std::move(model_name),
                         "modal linear flume surrogate (docs/theory.md section 4)",
                         {{"paddle_x_m", paddle_x_reference, Causality::input, "m", 0.0, "paddle displacement"},
                          {"paddle_u_m_s", paddle_u_reference, Causality::input, "m/s", 0.0, "paddle velocity"},
                          {"eta_paddle_gauge_m", paddle_gauge_reference, Causality::output, "m", 0.0,
                           "elevation at the absorption gauge"},
                          {"q_paddle_gauge_m2_per_s", paddle_gauge_flux_reference, Causality::output, "m2/s", 0.0,
                           "depth-integrated flux at the absorption gauge"}}};
  for (std::size_t i = 0; i < config.probes.size(); ++i) {
    d.variables.push_back({"eta_" + config.probes[i].name + "_m", first_probe_reference + static_cast<ValueReference>(i),
                           Causality::output, "m", 0.0, fmt::format("elevation at x = {} m", config.probes[i].x_m)});
  }
  return d;
}

LinearFlumeComponent::LinearFlumeComponent(LinearFlumeComponentConfig config, std::string model_name)
    : Component(make_description(config, std::move(model_name))), config_(std::move(config)), flume_(config_.flume) {
  if (config_.max_step <= Duration::zero()) {
    throw std::invalid_argument("LinearFlumeComponentConfig.max_step must be positive");
  }
  if (config_.paddle_gauge_distance_m < 0.0 || config_.paddle_gauge_distance_m > config_.flume.length_m) {
    throw std::invalid_argument(fmt::format("LinearFlumeComponentConfig.paddle_gauge_distance_m = {} must be in [0, {}]",
                                            config_.paddle_gauge_distance_m, config_.flume.length_m));
  }
  paddle_gauge_ = flume_.add_gauge(config_.paddle_gauge_distance_m, config_.paddle_gauge_moves);
  for (const auto& p : config_.probes) {
    if (p.x_m < 0.0 || p.x_m > config_.flume.length_m) {
      throw std::invalid_argument(fmt::format("LinearFlumeComponentConfig.probes '{}': x_m = {} must be in [0, {}]",
                                              p.name, p.x_m, config_.flume.length_m));
    }
    probe_gauges_.push_back(flume_.add_gauge(p.x_m, false));
  }
}

void LinearFlumeComponent::do_exit_initialisation() {
  // The paddle velocity set in initialisation is the one at the start time.
  u_start_m_s_ = u_end_m_s_;
}

void LinearFlumeComponent::do_do_step(TimePoint, Duration h) {
  flume_.step(0.5 * (u_start_m_s_ + u_end_m_s_), to_seconds(h));
  u_start_m_s_ = u_end_m_s_;
}

void LinearFlumeComponent::do_get_real(std::span<const ValueReference> references, std::span<double> values) const {
  for (std::size_t i = 0; i < references.size(); ++i) {
    const ValueReference r = references[i];
    if (r == paddle_x_reference) {
      values[i] = x_end_m_;
    } else if (r == paddle_u_reference) {
      values[i] = u_end_m_s_;
    } else if (r == paddle_gauge_reference) {
      values[i] = flume_.gauge_elevation_m(paddle_gauge_);
    } else if (r == paddle_gauge_flux_reference) {
      const double x = config_.paddle_gauge_distance_m + (config_.paddle_gauge_moves ? flume_.paddle_position_m() : 0.0);
      values[i] = flume_.flux_m2_per_s(x, u_start_m_s_);
    } else {
      values[i] = flume_.gauge_elevation_m(probe_gauges_[r - first_probe_reference]);
    }
  }
}

void LinearFlumeComponent::do_set_real(std::span<const ValueReference> references, std::span<const double> values) {
  for (std::size_t i = 0; i < references.size(); ++i) {
    (references[i] == paddle_x_reference ? x_end_m_ : u_end_m_s_) = values[i];
  }
}

namespace {
constexpr std::uint64_t kStateMagic = 0x31464c4e494c4643ULL;  // "CFLINLF1"

template <class T>
void put(std::vector<std::uint8_t>& out, const T& value) { put_bytes(out, value); }
template <class T>
T take(std::span<const std::uint8_t>& in) { return take_bytes<T>(in, "linear flume surrogate: state is truncated"); }
}  // namespace

// State: magic, the held inputs, then the flume's modal state (wavemaker::LinearFlume::State).
std::vector<std::uint8_t> LinearFlumeComponent::do_get_state() const {
  const wavemaker::LinearFlume::State s = flume_.state();
  std::vector<std::uint8_t> out;
  put(out, kStateMagic);
  for (double v : {u_start_m_s_, x_end_m_, u_end_m_s_}) put(out, v);
  put_linear_flume_state(out, s);
  return out;
}

void LinearFlumeComponent::do_set_state(std::span<const std::uint8_t> bytes) {
  // Decoded completely before anything changes: a bad payload leaves the component as it was.
  if (take<std::uint64_t>(bytes) != kStateMagic)
    throw std::invalid_argument("linear flume surrogate: not a linear flume state");
  const double u_start = take<double>(bytes), x_end = take<double>(bytes), u_end = take<double>(bytes);
  const auto does_not_fit = [&](std::uint64_t saved) {
    return "linear flume surrogate: the state does not fit this flume (" + std::to_string(saved) + " modes saved, " +
           std::to_string(flume_.mode_count()) + " here)";
  };
  const wavemaker::LinearFlume::State s = take_linear_flume_state(
      bytes, flume_.mode_count(), "linear flume surrogate: state is truncated", does_not_fit);
  if (!bytes.empty()) throw std::invalid_argument(does_not_fit(s.eta.size()));
  flume_.set_state(s);
  u_start_m_s_ = u_start;
  x_end_m_ = x_end;
  u_end_m_s_ = u_end;
}

}  // namespace coflume::cosim
