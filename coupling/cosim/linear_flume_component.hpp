#pragma once
// The modal linear flume surrogate (wavemaker/linear_flume.hpp) as the fluid component: a fast
// stand-in for the SPH fluid with the same paddle interface, for controller tests and long runs.
//
// Variables (value reference, causality, unit):
//   paddle_x_m          1  input   m    paddle displacement at the end of the step
//   paddle_u_m_s        2  input   m/s  paddle velocity at the end of the step
//   eta_paddle_gauge_m 10  output  m    elevation at the absorption gauge (paddle_gauge_distance_m in
//                                       front of the paddle, moving with it if paddle_gauge_moves)
//   q_paddle_gauge_m2_per_s 11 output m2/s depth-integrated flux there (LinearFlume::flux_m2_per_s, with the
//                                       paddle velocity at the end of the step)
//   eta_<probe>_m  20+i    output  m    elevation at each fixed probe, in the order configured
// The inputs are values at the end of the step (Gauss-Seidel, controller first); the component keeps
// those of the previous step as the values at its start. LinearFlume's exact zero-order-hold step
// takes one constant velocity, so a step uses the mean of U at both ends (trapezoidal: second order in
// h, exact for a linear U). paddle_x_m is accepted for parity with the SPH fluid and not used: the
// surrogate integrates U itself, so a consistent controller gives the same X.
// Step size: it reports `max_step` as its next stable step (StepSizeReporter); the modal solution is
// exact per step, the limit is only for the accuracy of the held velocity.
// State: the held paddle inputs and the flume's modal state (wavemaker::LinearFlume::State); restoring
// it and stepping on is bit-identical to not stopping. A state of another mode count is refused with
// std::invalid_argument before anything changes.

#include "coupling/cosim/component.hpp"
#include "wavemaker/linear_flume.hpp"

#include <optional>
#include <string>
#include <vector>

namespace coflume::cosim {

struct LinearFlumeProbe {
  std::string name;  // output "eta_<name>_m"
  double x_m = 0.0;  // fixed position, 0 <= x <= length
};

struct LinearFlumeComponentConfig {
  wavemaker::LinearFlumeConfig flume;
  double paddle_gauge_distance_m = 0.0;
  bool paddle_gauge_moves = true;
  std::vector<LinearFlumeProbe> probes;
  Duration max_step = Duration(10'000'000);  // 10 ms
};

class LinearFlumeComponent final : public Component, public StepSizeReporter {
 public:
  // Throws std::invalid_argument naming the field (the flume's own checks, probe positions, max_step).
  explicit LinearFlumeComponent(LinearFlumeComponentConfig config, std::string model_name = "coflume_linear_flume");
  Duration next_stable_step() const override { return config_.max_step; }
  const wavemaker::LinearFlume& flume() const { return flume_; }

 protected:
  void do_setup_experiment(TimePoint, std::optional<TimePoint>) override {}
  void do_enter_initialisation() override {}
  void do_exit_initialisation() override;
  void do_do_step(TimePoint t, Duration h) override;
  void do_terminate() override {}
  void do_get_real(std::span<const ValueReference> references, std::span<double> values) const override;
  void do_set_real(std::span<const ValueReference> references, std::span<const double> values) override;
  std::vector<std::uint8_t> do_get_state() const override;
  void do_set_state(std::span<const std::uint8_t> bytes) override;

 private:
  static ComponentDescription make_description(const LinearFlumeComponentConfig& config, std::string model_name);
  LinearFlumeComponentConfig config_;
  wavemaker::LinearFlume flume_;
  int paddle_gauge_ = -1;
  std::vector<int> probe_gauges_;
  double x_end_m_ = 0.0, u_end_m_s_ = 0.0;  // inputs (end of the coming step)
  double u_start_m_s_ = 0.0;                // the velocity at the start of the coming step
};

}  // namespace coflume::cosim
