#include "coupling/cosim/interface_component.hpp"
#include "coupling/cosim/linear_flume_state_bytes.hpp"
#include "coupling/cosim/state_bytes.hpp"

#include <fmt/format.h>

#include <cstring>

namespace coflume::cosim {

namespace {
constexpr ValueReference paddle_x_reference = 1;
constexpr ValueReference paddle_u_reference = 2;
constexpr ValueReference eta_inlet_reference = 3;
constexpr ValueReference q_inlet_reference = 4;
constexpr ValueReference paddle_gauge_reference = 10;
constexpr ValueReference inlet_x_reference = 11;
constexpr ValueReference inlet_u_reference = 12;
constexpr ValueReference incident_reference = 13;
constexpr ValueReference returned_reference = 14;
constexpr ValueReference first_probe_reference = 20;
constexpr std::uint64_t kStateMagic = 0x4346484946414345ULL;  // "CFHIFACE"

template <class T>
T take(std::span<const std::uint8_t>& in) {
  return take_bytes<T>(in, "hybrid interface: state bytes are truncated");
}

}  // namespace

ComponentDescription InterfaceComponent::make_description(const InterfaceComponentConfig& config,
                                                          std::string model_name) {
  ComponentDescription d{
      std::move(model_name),
      "hybrid fluid interface: linear far field and the near field's absorbing inlet (docs/theory.md section 7)",
      {{"paddle_x_m", paddle_x_reference, Causality::input, "m", 0.0, "real paddle displacement"},
       {"paddle_u_m_s", paddle_u_reference, Causality::input, "m/s", 0.0, "real paddle velocity"},
       {"eta_inlet_m", eta_inlet_reference, Causality::input, "m", 0.0, "near-field elevation at the inlet gauge"},
       {"eta_paddle_gauge_m", paddle_gauge_reference, Causality::output, "m", 0.0,
        "far-field elevation at the real paddle's absorption gauge"},
       {"inlet_x_m", inlet_x_reference, Causality::output, "m", 0.0, "inlet piston displacement"},
       {"inlet_u_m_s", inlet_u_reference, Causality::output, "m/s", 0.0, "inlet piston velocity"},
       {"eta_incident_m", incident_reference, Causality::output, "m", 0.0, "wave arriving at the interface"},
       {"eta_returned_m", returned_reference, Causality::output, "m", 0.0,
        "far field at the interface less the incident wave"}}};
  if (config.two_signal) {
    d.variables.insert(d.variables.begin() + 3, {"q_inlet_m2_per_s", q_inlet_reference, Causality::input, "m2/s", 0.0,
                                                 "near-field depth-integrated flux at the inlet gauge"});
  }
  for (std::size_t i = 0; i < config.probes.size(); ++i) {
    d.variables.push_back({"eta_" + config.probes[i].name + "_m", first_probe_reference + static_cast<ValueReference>(i),
                           Causality::output, "m", 0.0,
                           fmt::format("far-field elevation at x = {} m", config.probes[i].x_m)});
  }
  return d;
}

InterfaceComponent::InterfaceComponent(InterfaceComponentConfig config, std::string model_name)
    : Component(make_description(config, std::move(model_name))), config_(std::move(config)), far_(config_.far_field) {
  if (config_.two_signal) {
    config_.two_signal = wavemaker::two_signal_inlet_config(*config_.two_signal, config_.far_field);
    two_ = std::make_unique<wavemaker::TwoSignalInlet>(*config_.two_signal);
  } else {
    config_.inlet = wavemaker::inlet_controller_config(config_.inlet, config_.far_field);
    inlet_ = std::make_unique<wavemaker::PistonController>(config_.inlet);
  }
  const double xi = config_.far_field.interface_x_m;
  if (!(config_.paddle_gauge_distance_m >= 0.0 && config_.paddle_gauge_distance_m <= xi)) {
    throw std::invalid_argument(fmt::format(
        "InterfaceComponentConfig.paddle_gauge_distance_m = {} must be in [0, {}] (the far field)",
        config_.paddle_gauge_distance_m, xi));
  }
  paddle_gauge_ = far_.add_gauge(config_.paddle_gauge_distance_m, config_.paddle_gauge_moves);
  for (const auto& p : config_.probes) {
    if (!(p.x_m >= 0.0 && p.x_m <= xi)) {
      throw std::invalid_argument(
          fmt::format("InterfaceComponentConfig.probes '{}': x_m = {} must be in [0, {}] (the far field)", p.name, p.x_m, xi));
    }
    probe_gauges_.push_back(far_.add_gauge(p.x_m, false));
  }
}

InterfaceComponent::~InterfaceComponent() = default;

const wavemaker::PistonController& InterfaceComponent::inlet() const {
  if (!inlet_) throw std::logic_error("hybrid interface: a two-signal inlet has no filter controller");
  return *inlet_;
}

void InterfaceComponent::do_setup_experiment(TimePoint start, std::optional<TimePoint> stop) {
  if (start != time_zero) throw ComponentError("hybrid interface: the far field starts at rest at t = 0");
  if (!stop || to_seconds(*stop) > far_.valid_until_s() + 1e-9) {
    throw ComponentError(fmt::format(
        "hybrid interface: the far field's face model is exact until t = {} s; the run ends at {} (build the "
        "interface with valid_until_s at least the end time)",
        far_.valid_until_s(), stop ? fmt::format("{} s", to_seconds(*stop)) : std::string("no fixed time")));
  }
}

void InterfaceComponent::do_exit_initialisation() {
  u_start_m_s_ = u_end_m_s_;
  inlet_u_start_m_s_ = two_ ? two_->velocity_m_per_s() : inlet_->paddle_velocity_m_per_s();
}

void InterfaceComponent::do_do_step(TimePoint t, Duration h) {
  const double t_s = to_seconds(t), h_s = to_seconds(h);
  if (two_) {
    const wavemaker::SectionSignals near{eta_inlet_m_, q_inlet_m2_s_};
    const wavemaker::SectionSignals far{far_.mirror_elevation_m(),
                                        far_.mirror_flux_m2_per_s(u_start_m_s_, inlet_u_start_m_s_)};
    try {
      two_->do_step(t_s, h_s, near, far);
    } catch (const std::invalid_argument& e) {
      throw ComponentError(std::string("hybrid interface: ") + e.what());
    }
    far_.step(0.5 * (u_start_m_s_ + u_end_m_s_), two_->mean_velocity_m_per_s(), h_s);
    u_start_m_s_ = u_end_m_s_;
    inlet_u_start_m_s_ = two_->velocity_m_per_s();
    return;
  }
  inlet_->set_measured_elevation_m(eta_inlet_m_);
  inlet_->set_target_elevation_m(far_.inlet_target_elevation_m());
  inlet_->do_step(t_s, h_s);
  const double inlet_u_end = inlet_->paddle_velocity_m_per_s();
  far_.step(0.5 * (u_start_m_s_ + u_end_m_s_), 0.5 * (inlet_u_start_m_s_ + inlet_u_end), h_s);
  u_start_m_s_ = u_end_m_s_;
  inlet_u_start_m_s_ = inlet_u_end;
}

void InterfaceComponent::do_get_real(std::span<const ValueReference> references, std::span<double> values) const {
  for (std::size_t i = 0; i < references.size(); ++i) {
    switch (const ValueReference r = references[i]) {
      case paddle_x_reference: values[i] = x_end_m_; break;
      case paddle_u_reference: values[i] = u_end_m_s_; break;
      case eta_inlet_reference: values[i] = eta_inlet_m_; break;
      case q_inlet_reference: values[i] = q_inlet_m2_s_; break;
      case paddle_gauge_reference: values[i] = far_.gauge_elevation_m(paddle_gauge_); break;
      case inlet_x_reference: values[i] = two_ ? two_->position_m() : inlet_->paddle_position_m(); break;
      case inlet_u_reference: values[i] = two_ ? two_->velocity_m_per_s() : inlet_->paddle_velocity_m_per_s(); break;
      case incident_reference: values[i] = far_.incident_elevation_m(); break;
      case returned_reference: values[i] = far_.returned_elevation_m(); break;
      default: values[i] = far_.gauge_elevation_m(probe_gauges_[r - first_probe_reference]);
    }
  }
}

void InterfaceComponent::do_set_real(std::span<const ValueReference> references, std::span<const double> values) {
  for (std::size_t i = 0; i < references.size(); ++i) {
    switch (references[i]) {
      case paddle_x_reference: x_end_m_ = values[i]; break;
      case paddle_u_reference: u_end_m_s_ = values[i]; break;
      case q_inlet_reference: q_inlet_m2_s_ = values[i]; break;
      default: eta_inlet_m_ = values[i];
    }
  }
}

std::vector<std::uint8_t> InterfaceComponent::do_get_state() const {
  std::vector<std::uint8_t> out;
  out.reserve(256 + 16 * static_cast<std::size_t>(far_.far_field().mode_count() + far_.face_model().mode_count()));
  put_bytes(out, kStateMagic);
  for (double v : {x_end_m_, u_end_m_s_, eta_inlet_m_, u_start_m_s_, inlet_u_start_m_s_}) put_bytes(out, v);
  if (two_) put_bytes(out, q_inlet_m2_s_);
  const auto s = far_.state();
  put_linear_flume_state(out, s.far);
  put_linear_flume_state(out, s.face);
  const auto inlet = two_ ? two_->get_state() : inlet_->get_state();
  put_bytes(out, static_cast<std::uint64_t>(inlet.size()));
  const std::size_t at = out.size();
  out.resize(at + inlet.size());
  if (!inlet.empty()) std::memcpy(out.data() + at, inlet.data(), inlet.size());
  return out;
}

void InterfaceComponent::do_set_state(std::span<const std::uint8_t> bytes) {
  // Decoded and checked completely before anything changes.
  if (take<std::uint64_t>(bytes) != kStateMagic) throw std::invalid_argument("hybrid interface: not an interface state");
  double held[5];
  for (double& v : held) v = take<double>(bytes);
  const double q = two_ ? take<double>(bytes) : 0.0;
  wavemaker::LinearFarField::State s;
  const auto flume = [&](int expected, const char* which) {
    return take_linear_flume_state(bytes, expected, "hybrid interface: state bytes are truncated", [&](std::uint64_t saved) {
      return fmt::format("hybrid interface: the saved {} has {} modes, this one {} (a far field sized for another "
                         "interface_x_m, depth or end time)",
                         which, saved, expected);
    });
  };
  s.far = flume(far_.far_field().mode_count(), "far field");
  s.face = flume(far_.face_model().mode_count(), "face model");
  const auto inlet_size = take<std::uint64_t>(bytes);
  if (bytes.size() != inlet_size) throw std::invalid_argument("hybrid interface: the inlet controller's state does not fit");
  if (two_) {
    two_->set_state(std::as_bytes(bytes));   // checks everything before it changes anything
  } else {
    inlet_->set_state(std::as_bytes(bytes));
  }
  far_.set_state(s);                         // cannot fail: the mode counts were checked
  x_end_m_ = held[0]; u_end_m_s_ = held[1]; eta_inlet_m_ = held[2]; u_start_m_s_ = held[3]; inlet_u_start_m_s_ = held[4];
  q_inlet_m2_s_ = q;
}

}  // namespace coflume::cosim
