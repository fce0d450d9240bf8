#pragma once
// The piston controller component: wave generation, active absorption and drift correction, all
// states integrated as one ODE system by SUNDIALS (ode_integrator.hpp). Knows nothing of SPH or of
// the coupling; the coupling layer wraps it as a co-simulation component.
//
// Variables (FMI-style):
//   input   measured_elevation_m    eta_m at the gauge x_g in front of the paddle [m]
//   output  paddle_position_m       X [m], positive into the water
//   output  paddle_velocity_m_per_s U [m/s]
//   output  target_elevation_m      eta_t at the gauge [m] (what the generated wave alone gives)
// Per communication step [t, t + h] the controller holds the inputs of time t (explicit coupling):
//   e = eta_t(t) - eta_m(t),   q' = A q + B e,   U_c = C q + D e              (absorption filter)
//   (with the mean-level compensation e + b, b' = (2k coth(2kh) eta_t (eta_m - eta_t) - b)/tau:
//   mean_level_compensation.hpp)
//   X_c' = U_c - r(X_c, Y) + v_return(t),  Y' = X_c                            (drift correction)
//   X = X_target(t) + X_c,  U = U_target(t) + X_c'                              (outputs at t + h)
// then applies the acceleration and stroke limits, recording a warning when one begins to bite.
//
// Life cycle: construct (validates the whole configuration, throws std::invalid_argument naming the
// field) -> outputs are those of time 0 -> repeatedly set_measured_elevation_m(eta(t)), do_step(t, h)
// with t equal to time_s() -> read outputs (now at t + h). get_state()/set_state() save and restore the
// complete dynamic state (time, ODE states, held input, outputs, return event, limiter state); after
// set_state the controller continues bit-identically. The warning list is a log and is not part of the
// state. Not thread-safe; one instance per paddle; neither copyable nor movable (the solver callback
// refers to the instance): hold it by std::unique_ptr.

#include "wavemaker/absorption_filter.hpp"
#include "wavemaker/drift_correction.hpp"
#include "wavemaker/generation_signal.hpp"
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/mean_level_compensation.hpp"
#include "wavemaker/ode_integrator.hpp"

#include <complex>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace coflume::wavemaker {

struct ControllerLimits {
  // Largest |X| [m] (half the machine stroke). Default +inf (no limit); bounds > 0.
  double max_displacement_m = std::numeric_limits<double>::infinity();
  // Largest |dU/dt| [m/s^2], estimated per communication step. Default +inf; bounds > 0.
  double max_acceleration_m_per_s2 = std::numeric_limits<double>::infinity();

  bool operator==(const ControllerLimits&) const = default;
};

struct PistonControllerConfig {
  // Still-water depth at the paddle [m]. Required (NaN by default); bounds > 0.
  double depth_m = std::numeric_limits<double>::quiet_NaN();
  // Gravity [m/s^2]. Default 9.81; bounds > 0.
  double gravity_m_per_s2 = kStandardGravity_m_per_s2;
  // Distance of the absorption gauge in front of the paddle [m]. Default 0; bounds >= 0.
  double gauge_distance_m = 0.0;
  GenerationConfig generation;   // generation_signal.hpp
  AbsorptionConfig absorption;   // absorption_filter.hpp
  DriftConfig drift;             // drift_correction.hpp
  ControllerLimits limits;
  OdeSolverConfig solver;        // ode_integrator.hpp
  // The hybrid fluid's inlet (linear_far_field.hpp, docs/theory.md section 7): the target elevation at
  // the gauge is an input (set_target_elevation_m), e = tau - eta_m, with no feed-forward motion
  // (generation.signal must be "none"). With tau the far field's (2 eta_I at a gauge on the inlet) an
  // ideal absorber sends eta_I on and absorbs what comes back; the filter's |R(kh)| is the error of
  // both. Default false.
  bool target_from_input = false;
};

// One episode of a limit biting (recorded once when it begins).
struct ControllerWarning {
  std::string limit;     // "stroke" or "acceleration"
  double time_s;         // end of the step at which it began
  double value;          // the unlimited value (m or m/s^2)
  double bound;          // the limit
  std::string message;
};

class PistonController {
 public:
  explicit PistonController(const PistonControllerConfig& config);
  ~PistonController();
  PistonController(const PistonController&) = delete;
  PistonController& operator=(const PistonController&) = delete;

  // Input: elevation measured at the gauge at the current time [m].
  void set_measured_elevation_m(double eta_m);
  // Input (target_from_input only, else std::logic_error): the target elevation at the gauge at the
  // current time [m].
  void set_target_elevation_m(double tau_m);
  // Advance from t_s (must equal time_s() within 1e-9 s) to t_s + h_s, h_s > 0.
  void do_step(double t_s, double h_s);

  double time_s() const { return time_s_; }
  double paddle_position_m() const { return position_m_; }
  double paddle_velocity_m_per_s() const { return velocity_m_per_s_; }
  double target_elevation_m() const { return target_elevation_m_; }
  // Absorption part of the paddle position, X - X_target [m].
  double correction_position_m() const;
  // The estimated second-order mean level b at the gauge [m] (0 when the compensation is off).
  double mean_level_estimate_m() const;

  // Complete dynamic state as bytes (checkpoints, rollback).
  std::vector<std::byte> get_state() const;
  // Restore a state from get_state() of a controller built with the same configuration. Throws
  // std::invalid_argument if the bytes do not fit.
  void set_state(std::span<const std::byte> bytes);

  // Warnings: one entry per episode of a limit biting; the callback (optional) is called at the same
  // moments. Counts of steps on which each limit bit.
  const std::vector<ControllerWarning>& warnings() const { return warnings_; }
  void set_warning_callback(std::function<void(const ControllerWarning&)> callback) { on_warning_ = std::move(callback); }
  long stroke_limited_steps() const { return stroke_steps_; }
  long acceleration_limited_steps() const { return accel_steps_; }

  // Linear-theory view of the loop: the absorption gain G(i w) times the drift high-pass H(i w)
  // (what the fluid sees from an elevation error, before the coupling's hold).
  std::complex<double> loop_gain(double omega_rad_per_s) const;

  const PistonControllerConfig& config() const { return config_; }
  const AbsorptionFilter& filter() const { return filter_; }
  const DriftCorrection& drift() const { return drift_; }
  const MeanLevelEstimator& mean_level() const { return mean_level_; }
  const GenerationSignal& signal() const { return *signal_; }
  int ode_state_count() const { return static_cast<int>(y_.size()); }
  long last_rhs_evaluations() const;
  // Solver work of the last do_step (right-hand sides, internal steps, iterations, setups).
  const OdeStepStatistics& last_solver_statistics() const;

 private:
  void rhs(double t, const double* y, double* ydot) const;
  void apply_limits(double h_s, const PaddleTarget& target_end);
  void note_limit(bool biting, bool& active, const char* name, double value, double bound, long& counter);

  PistonControllerConfig config_;
  std::unique_ptr<GenerationSignal> signal_;
  DriftCorrection drift_;       // before filter_: the filter takes the drift loop's fold
  AbsorptionFilter filter_;
  MeanLevelEstimator mean_level_;
  int nf_;                      // filter states; y_ = [q (nf_), X_c, drift states, b (if on)]
  int mean_level_index_;
  std::vector<double> y_;
  std::unique_ptr<OdeIntegrator> solver_;
  // Dynamic state (serialised).
  double time_s_ = 0.0;
  double measured_m_ = 0.0;
  double input_target_m_ = 0.0;
  double held_error_m_ = 0.0;
  double held_target_m_ = 0.0;   // set by every do_step before the solver uses it: not state
  double position_m_ = 0.0, velocity_m_per_s_ = 0.0, target_elevation_m_ = 0.0;
  double last_position_ = 0.0, last_velocity_ = 0.0;  // outputs after the limits, previous step
  ReturnEvent event_;
  bool stroke_active_ = false, accel_active_ = false;
  long stroke_steps_ = 0, accel_steps_ = 0;
  // Log.
  std::vector<ControllerWarning> warnings_;
  std::function<void(const ControllerWarning&)> on_warning_;
};

}  // namespace coflume::wavemaker
