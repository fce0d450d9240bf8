#include "coupling/cosim/controller_component.hpp"

#include <cmath>
#include <cstring>
#include <fmt/format.h>

namespace coflume::cosim {

namespace {

enum Reference : ValueReference {
  eta_measured = 1,
  paddle_x = 10,
  paddle_u = 11,
  eta_target = 12,
  depth = 100,
  gauge_distance = 101,
  gravity = 102,
  ramp_duration = 103,
  period = 104,
  height = 105,
  phase = 106,
};

bool is_regular(const wavemaker::PistonControllerConfig& c) {
  return c.generation.signal == "regular" || c.generation.signal == "regular_second_order";
}

// The config field a parameter overrides.
double& field(wavemaker::PistonControllerConfig& c, ValueReference r) {
  switch (r) {
    case depth: return c.depth_m;
    case gauge_distance: return c.gauge_distance_m;
    case gravity: return c.gravity_m_per_s2;
    case ramp_duration: return c.generation.ramp_duration_s;
    case period: return c.generation.period_s;
    case height: return c.generation.height_m;
    default: return c.generation.phase_rad;  // phase
  }
}

}  // namespace

wavemaker::PistonControllerConfig exported_controller_configuration() {
  wavemaker::PistonControllerConfig config;
  config.depth_m = 0.5;
  config.gauge_distance_m = 0.0;
  config.generation.signal = "regular";
  config.generation.period_s = 1.6;
  config.generation.height_m = 0.05;
  config.generation.ramp_duration_s = 5.0;
  config.absorption.filter = "rational_fit";
  config.absorption.rational_fit_order = 1;
  config.drift.method = "pi_position_loop";
  config.solver.method = "cvode";
  return config;
}

ComponentDescription ControllerComponent::make_description(const wavemaker::PistonControllerConfig& base,
                                                           std::string model_name) {
  ComponentDescription d{std::move(model_name),
                         "CoFlume piston-wavemaker controller: generation, active absorption, drift correction",
                         {{"eta_measured_m", eta_measured, Causality::input, "m", 0.0,
                           "elevation measured at the absorption gauge"},
                          {"paddle_x_m", paddle_x, Causality::output, "m", 0.0, "paddle displacement"},
                          {"paddle_u_m_s", paddle_u, Causality::output, "m/s", 0.0, "paddle velocity"},
                          {"eta_target_m", eta_target, Causality::output, "m", 0.0,
                           "elevation of the generated wave alone at the gauge"}}};
  const auto add = [&](const char* name, ValueReference r, const char* unit, double value, const char* what) {
    if (!std::isfinite(value)) {
      throw std::invalid_argument(
          fmt::format("ControllerComponent: base configuration field for parameter '{}' is {}, expected a finite "
                      "value",
                      name, value));
    }
    d.variables.push_back({name, r, Causality::parameter, unit, value, what});
  };
  add("depth_m", depth, "m", base.depth_m, "still-water depth at the paddle");
  add("gauge_distance_m", gauge_distance, "m", base.gauge_distance_m, "absorption gauge distance from the paddle");
  add("gravity_m_s2", gravity, "m/s2", base.gravity_m_per_s2, "gravity");
  add("ramp_duration_s", ramp_duration, "s", base.generation.ramp_duration_s, "raised-cosine ramp-up duration");
  if (is_regular(base)) {
    add("period_s", period, "s", base.generation.period_s, "wave period");
    add("height_m", height, "m", base.generation.height_m, "wave height");
    add("phase_rad", phase, "rad", base.generation.phase_rad, "phase of the paddle sine");
  }
  return d;
}

ControllerComponent::ControllerComponent(wavemaker::PistonControllerConfig base, std::string model_name)
    : Component(make_description(base, std::move(model_name))), base_(std::move(base)) {
  for (const auto& v : description().variables) {
    if (v.causality == Causality::parameter) parameters_.emplace_back(v.reference, v.start);
  }
}

ControllerComponent::~ControllerComponent() = default;

wavemaker::PistonControllerConfig ControllerComponent::configuration() const {
  auto config = base_;
  for (const auto& [reference, value] : parameters_) field(config, reference) = value;
  return config;
}

const wavemaker::PistonController& ControllerComponent::controller() const {
  if (!controller_) throw CallOrderError("ControllerComponent: controller() before enter_initialisation");
  return *controller_;
}

void ControllerComponent::build_controller() const {
  try {
    controller_ = std::make_unique<wavemaker::PistonController>(configuration());
  } catch (const std::invalid_argument& e) {
    throw ComponentError(fmt::format("piston controller configuration: {}", e.what()));
  }
  parameters_changed_ = false;
}

void ControllerComponent::do_enter_initialisation() { build_controller(); }

void ControllerComponent::do_exit_initialisation() {
  if (parameters_changed_) build_controller();
}

void ControllerComponent::do_do_step(TimePoint t, Duration h) {
  controller_->set_measured_elevation_m(eta_measured_m_);
  controller_->do_step(to_seconds(t), to_seconds(h));
}

void ControllerComponent::do_get_real(std::span<const ValueReference> references, std::span<double> values) const {
  if (parameters_changed_) build_controller();  // outputs of the configuration as it is now
  for (std::size_t i = 0; i < references.size(); ++i) {
    switch (references[i]) {
      case eta_measured: values[i] = eta_measured_m_; break;
      case paddle_x: values[i] = controller_->paddle_position_m(); break;
      case paddle_u: values[i] = controller_->paddle_velocity_m_per_s(); break;
      case eta_target: values[i] = controller_->target_elevation_m(); break;
      default:
        for (const auto& [reference, value] : parameters_) {
          if (reference == references[i]) values[i] = value;
        }
    }
  }
}

void ControllerComponent::do_set_real(std::span<const ValueReference> references, std::span<const double> values) {
  for (std::size_t i = 0; i < references.size(); ++i) {
    if (references[i] == eta_measured) {
      eta_measured_m_ = values[i];
      continue;
    }
    for (auto& [reference, value] : parameters_) {
      if (reference == references[i] && value != values[i]) {
        value = values[i];
        parameters_changed_ = controller_ != nullptr;  // before initialisation the build comes anyway
      }
    }
  }
}

// State: "CFCTRL2" and a NUL, the held input, u32 parameter count, (u32 reference, f64 value) per
// parameter, u8 controller built, u8 parameters changed, then the controller's own bytes if built.
// A payload without the tag is the layout of earlier versions (the held input, then the controller's
// bytes, saved in stepping), still read so that older checkpoints resume.
namespace {
constexpr char controller_state_tag[8] = {'C', 'F', 'C', 'T', 'R', 'L', '2', '\0'};
}

std::vector<std::uint8_t> ControllerComponent::do_get_state() const {
  std::vector<std::uint8_t> bytes(controller_state_tag, controller_state_tag + sizeof controller_state_tag);
  const auto append = [&](const auto& value) {
    const std::size_t at = bytes.size();
    bytes.resize(at + sizeof value);
    std::memcpy(bytes.data() + at, &value, sizeof value);
  };
  append(eta_measured_m_);
  append(static_cast<std::uint32_t>(parameters_.size()));
  for (const auto& [reference, value] : parameters_) {
    append(static_cast<std::uint32_t>(reference));
    append(value);
  }
  append(static_cast<std::uint8_t>(controller_ != nullptr));
  append(static_cast<std::uint8_t>(parameters_changed_));
  if (controller_) {
    const auto inner = controller_->get_state();
    const auto* begin = reinterpret_cast<const std::uint8_t*>(inner.data());
    bytes.insert(bytes.end(), begin, begin + inner.size());
  }
  return bytes;
}

void ControllerComponent::do_set_state(std::span<const std::uint8_t> bytes) {
  const bool tagged = bytes.size() >= sizeof controller_state_tag &&
                      std::memcmp(bytes.data(), controller_state_tag, sizeof controller_state_tag) == 0;
  if (!tagged) {  // the layout of earlier versions: always saved with the controller built
    if (bytes.size() < sizeof eta_measured_m_) throw std::invalid_argument("controller state is truncated");
    if (!controller_) build_controller();
    controller_->set_state(std::as_bytes(bytes.subspan(sizeof eta_measured_m_)));  // throws before changing
    std::memcpy(&eta_measured_m_, bytes.data(), sizeof eta_measured_m_);
    return;
  }
  std::size_t at = sizeof controller_state_tag;
  const auto read = [&](auto& value) {
    if (bytes.size() < at + sizeof value) throw std::invalid_argument("controller state is truncated");
    std::memcpy(&value, bytes.data() + at, sizeof value);
    at += sizeof value;
  };
  double eta = 0.0;
  read(eta);
  std::uint32_t count = 0;
  read(count);
  if (count != parameters_.size()) {
    throw std::invalid_argument(
        fmt::format("controller state has {} parameters, this controller {}", count, parameters_.size()));
  }
  auto parameters = parameters_;
  for (auto& [reference, value] : parameters) {
    std::uint32_t saved_reference = 0;
    read(saved_reference);
    read(value);
    if (saved_reference != reference) {
      throw std::invalid_argument(fmt::format("controller state has parameter reference {} where this controller has {}",
                                              saved_reference, reference));
    }
  }
  std::uint8_t built = 0, changed = 0;
  read(built);
  read(changed);
  // Build the restored controller aside, so a payload that does not fit changes nothing.
  std::unique_ptr<wavemaker::PistonController> controller;
  if (built != 0) {
    auto config = base_;
    for (const auto& [reference, value] : parameters) field(config, reference) = value;
    controller = std::make_unique<wavemaker::PistonController>(config);  // invalid_argument if it does not fit
    controller->set_state(std::as_bytes(bytes.subspan(at)));
  } else if (at != bytes.size()) {
    throw std::invalid_argument("controller state has bytes after an unbuilt controller");
  }
  eta_measured_m_ = eta;
  parameters_ = std::move(parameters);
  controller_ = std::move(controller);
  parameters_changed_ = changed != 0;
}

}  // namespace coflume::cosim
