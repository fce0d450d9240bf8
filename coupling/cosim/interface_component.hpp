#pragma once
// The hybrid fluid's interface (docs/coupling.md, "Hybrid fluid"): the linear far field from the real
// paddle to x_i (wavemaker/linear_far_field.hpp) and the near field's inlet, a virtual piston at x_i
// whose absorbing controller (wavemaker::PistonController with target_from_input) sends on the wave
// the far field brings and absorbs what the near field sends back. It stands between the real
// paddle's controller and the near-field fluid: to the controller it is the fluid, to the near field
// it is the controller.
//
// Variables (value reference, causality, unit):
//   paddle_x_m          1  input   m    real paddle displacement at the end of the step
//   paddle_u_m_s        2  input   m/s  real paddle velocity at the end of the step
//   eta_inlet_m         3  input   m    near-field elevation at the inlet's gauge (far_field.inlet_gauge_distance_m
//                                       in front of it), at the step's start
//   q_inlet_m2_per_s    4  input   m2/s near-field depth-integrated flux at the inlet's gauge (two-signal inlet only)
//   eta_paddle_gauge_m 10  output  m    far-field elevation at the real paddle's absorption gauge
//   inlet_x_m          11  output  m    inlet piston displacement (positive into the near field)
//   inlet_u_m_s        12  output  m/s  inlet piston velocity
//   eta_incident_m     13  output  m    eta_I: the wave arriving at x_i from the paddle side
//   eta_returned_m     14  output  m    the far field at x_i less eta_I (what the inlet sends back)
//   eta_<probe>_m    20+i  output  m    far-field elevation at each probe (0 <= x <= x_i)
// The inlet is one of two kinds:
//   filter      a wavemaker::PistonController with target_from_input: U = G (tau - eta_m), tau the far
//               field's 2 eta_I at the gauge (linear_far_field.hpp);
//   two_signal  a wavemaker::TwoSignalInlet (two_signal_inlet.hpp, when `two_signal` is set): eta and Q at
//               the near-field gauge and at the far field's mirror point x_i - x_g, x_g the section distance.
// A step from t to t + h (Gauss-Seidel: real controller, interface, near field): the inlet steps with
// the near field's signals and the far field's of time t; then the far field steps with the mean of
// the real paddle's velocity at both ends of the step (trapezoidal, as LinearFlumeComponent) and the
// inlet's mean velocity over it (the controller's trapezoid; the two-signal inlet's exact mean).
// State: the held inputs, both velocities at the step's start, the far field's modal state and the
// inlet's state; restoring it and stepping on is bit-identical.

#include "coupling/cosim/component.hpp"
#include "wavemaker/linear_far_field.hpp"
#include "wavemaker/piston_controller.hpp"
#include "wavemaker/two_signal_inlet.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace coflume::cosim {

struct FarFieldProbe {
  std::string name;  // output "eta_<name>_m"
  double x_m = 0.0;  // 0 <= x <= interface_x_m
};

struct InterfaceComponentConfig {
  wavemaker::LinearFarFieldConfig far_field;
  double paddle_gauge_distance_m = 0.0;  // the real paddle's absorption gauge
  bool paddle_gauge_moves = true;
  std::vector<FarFieldProbe> probes;
  wavemaker::PistonControllerConfig inlet;  // the filter inlet, built into wavemaker::inlet_controller_config
  // The two-signal inlet instead (its absorber's depth, section distance and gravity are the far
  // field's: depth_m, inlet_gauge_distance_m, gravity_m_per_s2).
  std::optional<wavemaker::TwoSignalInletConfig> two_signal;
};

class InterfaceComponent final : public Component {
 public:
  // Throws std::invalid_argument naming the field (far field, probes, inlet controller).
  explicit InterfaceComponent(InterfaceComponentConfig config, std::string model_name = "coflume_hybrid_interface");
  ~InterfaceComponent() override;

  const wavemaker::LinearFarField& far_field() const { return far_; }
  // The filter inlet (std::logic_error for a two-signal one) and the two-signal inlet (nullptr for a
  // filter one).
  const wavemaker::PistonController& inlet() const;
  const wavemaker::TwoSignalInlet* two_signal_inlet() const { return two_.get(); }
  const InterfaceComponentConfig& config() const { return config_; }

 protected:
  void do_setup_experiment(TimePoint start, std::optional<TimePoint> stop) override;
  void do_enter_initialisation() override {}
  void do_exit_initialisation() override;
  void do_do_step(TimePoint t, Duration h) override;
  void do_terminate() override {}
  void do_get_real(std::span<const ValueReference> references, std::span<double> values) const override;
  void do_set_real(std::span<const ValueReference> references, std::span<const double> values) override;
  std::vector<std::uint8_t> do_get_state() const override;
  void do_set_state(std::span<const std::uint8_t> bytes) override;

 private:
  static ComponentDescription make_description(const InterfaceComponentConfig& config, std::string model_name);
  InterfaceComponentConfig config_;
  wavemaker::LinearFarField far_;
  std::unique_ptr<wavemaker::PistonController> inlet_;
  std::unique_ptr<wavemaker::TwoSignalInlet> two_;
  int paddle_gauge_ = -1;
  std::vector<int> probe_gauges_;
  double x_end_m_ = 0.0, u_end_m_s_ = 0.0, eta_inlet_m_ = 0.0, q_inlet_m2_s_ = 0.0;  // inputs
  double u_start_m_s_ = 0.0, inlet_u_start_m_s_ = 0.0;         // velocities at the coming step's start
};

}  // namespace coflume::cosim
