#include "wavemaker/linear_far_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace coflume::wavemaker {

namespace {

LinearFarFieldConfig validated(const LinearFarFieldConfig& c) {
  const auto bad = [](const char* field, double value, const char* expected) {
    throw std::invalid_argument(std::string("wavemaker: linear far field ") + field + " = " + std::to_string(value) +
                                ", expected " + expected);
  };
  if (!(c.depth_m > 0.0)) bad("depth_m", c.depth_m, "> 0");
  if (!(c.interface_x_m > 0.0)) bad("interface_x_m", c.interface_x_m, "> 0");
  if (!(c.modes_per_depth >= 10.0)) bad("modes_per_depth", c.modes_per_depth, ">= 10");
  if (!(c.valid_until_s > 0.0)) bad("valid_until_s", c.valid_until_s, "> 0");
  if (!(c.gravity_m_per_s2 > 0.0)) bad("gravity_m_per_s2", c.gravity_m_per_s2, "> 0");
  if (!(c.inlet_gauge_distance_m >= 0.0 && c.inlet_gauge_distance_m < c.interface_x_m))
    bad("inlet_gauge_distance_m", c.inlet_gauge_distance_m, "in [0, interface_x_m)");
  return c;
}

int modes_for(double length_m, const LinearFarFieldConfig& c) {
  const double kappa_max = c.modes_per_depth / c.depth_m;
  return static_cast<int>(std::ceil(kappa_max * length_m / std::numbers::pi));
}

LinearFlumeConfig flume_config(double length_m, const LinearFarFieldConfig& c) {
  return {c.depth_m, length_m, modes_for(length_m, c), c.gravity_m_per_s2};
}

double face_length_for(const LinearFarFieldConfig& c) {  // and at least 10 d beyond the inlet's gauge
  return std::max(face_model_length_m(c.depth_m, c.valid_until_s, c.gravity_m_per_s2),
                  c.inlet_gauge_distance_m + 10.0 * c.depth_m);
}

}  // namespace

PistonControllerConfig inlet_controller_config(PistonControllerConfig c, const LinearFarFieldConfig& far) {
  c.target_from_input = true;
  c.generation.signal = "none";
  c.depth_m = far.depth_m;
  c.gauge_distance_m = far.inlet_gauge_distance_m;
  c.gravity_m_per_s2 = far.gravity_m_per_s2;
  return c;
}

TwoSignalInletConfig two_signal_inlet_config(TwoSignalInletConfig c, const LinearFarFieldConfig& far) {
  TwoSignalAbsorberConfig& a = c.absorber;
  a.depth_m = far.depth_m;
  a.section_distance_m = far.inlet_gauge_distance_m;
  a.gravity_m_per_s2 = far.gravity_m_per_s2;
  if (!(a.sample_step_s > 0.0)) a.sample_step_s = two_signal_default_sample_step_s(a.depth_m, a.gravity_m_per_s2);
  if (!(a.kernel_duration_s > 0.0))
    a.kernel_duration_s = two_signal_default_kernel_duration_s(a.depth_m, a.gravity_m_per_s2);
  return c;
}

double face_model_length_m(double depth_m, double valid_until_s, double gravity_m_per_s2) {
  return 0.5 * std::sqrt(gravity_m_per_s2 * depth_m) * valid_until_s + 10.0 * depth_m;
}

std::pair<int, int> LinearFarField::mode_counts(const LinearFarFieldConfig& config) {
  const LinearFarFieldConfig c = validated(config);
  return {modes_for(c.interface_x_m, c), modes_for(face_length_for(c), c)};
}

LinearFarField::LinearFarField(const LinearFarFieldConfig& config)
    : config_(validated(config)),
      far_(flume_config(config_.interface_x_m, config_)),
      face_(flume_config(face_length_for(config_), config_)) {
  far_interface_gauge_ = far_.add_gauge(config_.interface_x_m, false);
  face_gauge_ = face_.add_gauge(0.0, false);
  far_mirror_gauge_ = far_.add_gauge(config_.interface_x_m - config_.inlet_gauge_distance_m, false);
  face_inlet_gauge_ = face_.add_gauge(config_.inlet_gauge_distance_m, false);
}

void LinearFarField::step(double u, double u_inlet, double dt) {
  far_.step(u, dt, -u_inlet);
  face_.step(-u_inlet, dt);
}

double LinearFarField::incident_elevation_m() const {
  return 0.5 * (far_.gauge_elevation_m(far_interface_gauge_) - face_.gauge_elevation_m(face_gauge_));
}

double LinearFarField::mirror_flux_m2_per_s(double u, double u_inlet) const {
  return far_.flux_m2_per_s(config_.interface_x_m - config_.inlet_gauge_distance_m, u, -u_inlet);
}

double LinearFarField::inlet_target_elevation_m() const {
  return far_.gauge_elevation_m(far_mirror_gauge_) - face_.gauge_elevation_m(face_inlet_gauge_);
}

double LinearFarField::returned_elevation_m() const {
  return far_.gauge_elevation_m(far_interface_gauge_) - incident_elevation_m();
}

void LinearFarField::set_state(const State& state) {
  const auto fits = [](const LinearFlume::State& st, const LinearFlume& f) {
    return st.eta.size() == static_cast<std::size_t>(f.mode_count()) && st.psi.size() == st.eta.size();
  };
  if (!fits(state.far, far_) || !fits(state.face, face_)) {
    throw std::invalid_argument("LinearFarField::set_state: the state has " + std::to_string(state.far.eta.size()) +
                                " + " + std::to_string(state.face.eta.size()) + " modes, this far field " +
                                std::to_string(far_.mode_count()) + " + " + std::to_string(face_.mode_count()));
  }
  far_.set_state(state.far);
  face_.set_state(state.face);
}

}  // namespace coflume::wavemaker
