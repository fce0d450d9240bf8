#pragma once
// The piston controller (wavemaker/piston_controller.hpp) as a co-simulation component.
//
// Variables (value reference, causality, unit):
//   eta_measured_m     1  input      m    elevation at the absorption gauge, at the step's start
//   paddle_x_m        10  output     m    paddle displacement X (positive into the flume)
//   paddle_u_m_s      11  output     m/s  paddle velocity U
//   eta_target_m      12  output     m    elevation the generated wave alone gives at the gauge
//   depth_m          100  parameter  m    still-water depth at the paddle
//   gauge_distance_m 101  parameter  m    absorption gauge distance in front of the paddle
//   gravity_m_s2     102  parameter  m/s2 gravity
//   ramp_duration_s  103  parameter  s    raised-cosine ramp-up
//   and, only when the generation signal is "regular" or "regular_second_order":
//   period_s         104  parameter  s    wave period
//   height_m         105  parameter  m    wave height
//   phase_rad        106  parameter  rad  phase of the paddle sine
// The names (signal, absorption filter, drift correction, ODE solver) and the limits come from the
// `base` configuration given to the constructor; the parameters above override its fields. Starts are
// the base values, which must be finite for every listed parameter (else std::invalid_argument).
//
// Life cycle: the PistonController is built at enter_initialisation from the parameters (rebuilt if a
// parameter changes during initialisation); a configuration error is a ComponentError naming the
// field. Outputs in initialisation are those of time 0. do_step(t, h) hands the measured elevation
// (the input as last set, i.e. the fluid's value at t under Gauss-Seidel with the controller first)
// to the controller and steps it; the outputs are then at t + h. The state is the controller's full
// dynamic state (PistonController::get_state), bit-identical on restore.

#include "coupling/cosim/component.hpp"
#include "wavemaker/piston_controller.hpp"

#include <memory>

namespace coflume::cosim {

// The configuration build/coflume_piston_controller.fmu is built with (its parameters' start values):
// regular waves T = 1.6 s, H = 0.05 m in 0.5 m depth (kh about 1), 5 s ramp, gauge at the paddle,
// absorption rational_fit order 1 (docs/theory.md G1), drift pi_position_loop, CVODE.
wavemaker::PistonControllerConfig exported_controller_configuration();

class ControllerComponent final : public Component {
 public:
  explicit ControllerComponent(wavemaker::PistonControllerConfig base,
                               std::string model_name = "coflume_piston_controller");
  ~ControllerComponent() override;

  static ComponentDescription make_description(const wavemaker::PistonControllerConfig& base,
                                               std::string model_name);
  // The controller (warnings, limiter counts); valid from enter_initialisation on.
  const wavemaker::PistonController& controller() const;
  // The configuration with the parameters applied.
  wavemaker::PistonControllerConfig configuration() const;

 protected:
  void do_setup_experiment(TimePoint, std::optional<TimePoint>) override {}
  void do_enter_initialisation() override;
  void do_exit_initialisation() override;
  void do_do_step(TimePoint t, Duration h) override;
  void do_terminate() override {}
  void do_get_real(std::span<const ValueReference> references, std::span<double> values) const override;
  void do_set_real(std::span<const ValueReference> references, std::span<const double> values) override;
  std::vector<std::uint8_t> do_get_state() const override;
  void do_set_state(std::span<const std::uint8_t> bytes) override;
  bool saves_state_in_every_state() const override { return true; }

 private:
  // Builds the controller from the current parameters. Const because get_real in initialisation
  // may need it after a parameter changed (a lazily rebuilt cache of the configuration).
  void build_controller() const;
  wavemaker::PistonControllerConfig base_;
  double eta_measured_m_ = 0.0;
  std::vector<std::pair<ValueReference, double>> parameters_;  // current parameter values
  mutable std::unique_ptr<wavemaker::PistonController> controller_;
  mutable bool parameters_changed_ = false;
};

}  // namespace coflume::cosim
