#pragma once
// Paddle drift correction (docs/theory.md section 3). The correction acts on the absorption part of the
// paddle motion, X_c = X - X_target, so the generated wave is not filtered:
//   X_c' = U_c - r(X_c, Y) + v_return(t)
//   pi_position_loop  r = 2 zeta omega_c X_c + omega_c^2 Y,  Y' = X_c   (drives the mean X_c to zero)
//   leaky_integrator  r = X_c / tau_d                                  (bounded)
//   event_return      r = 0; when |X_c| exceeds return_threshold_m at a step end, v_return eases
//                     X_c back to zero along a raised-cosine ramp over return_duration_s
//   none              r = 0
// The linear methods turn the absorption gain G into G H(i omega) with
//   H = s^2/(s^2 + 2 zeta omega_c s + omega_c^2) (PI) or s/(s + 1/tau_d) (leaky), s = i omega.
// Fold (docs/theory.md section 3, "fold it into the filter design"): with fold_period_s = T_f > 0 the
// absorption filter gets the gain 1/|H(i omega_f)| and an all-pass lag of arg H(i omega_f), so the loop
// gain at omega_f = 2 pi / T_f is G(i omega_f) exactly and a faster corner costs no reflection there.

#include "wavemaker/absorption_filter.hpp"

#include <complex>
#include <limits>
#include <string>

namespace coflume::wavemaker {

struct DriftConfig {
  // Name from known_drift_corrections(). Default "pi_position_loop".
  std::string method = "pi_position_loop";
  // pi_position_loop: corner period 2 pi / omega_c [s]. Default 50 s; bounds > 0. It trades drift
  // against long-wave absorption (docs/theory.md section 3, "Drift under a gauge bias"): a constant
  // 1 mm bias moves the paddle's mean up to 0.0726 sqrt(g/h) T_c mm (16 mm at h = 0.5 m, 20 mm at
  // 0.325 m), while |R| below kh ~ 0.3 grows as the corner gets faster. Ignored when
  // corner_frequency_rad_per_s is set.
  double corner_period_s = 50.0;
  // pi_position_loop: corner frequency omega_c [rad/s]; NaN (default) = use corner_period_s.
  double corner_frequency_rad_per_s = std::numeric_limits<double>::quiet_NaN();
  // pi_position_loop: damping ratio zeta [-]. Default 1/sqrt(2); bounds (0, 2].
  double damping_ratio = 0.70710678118654752;
  // leaky_integrator: time constant tau_d [s]. Default 30 s; bounds > 0.
  double time_constant_s = 30.0;
  // event_return: |X_c| [m] above which the paddle is eased back. Default 0.05 m; bounds > 0.
  double return_threshold_m = 0.05;
  // event_return: duration of the return ramp [s] (about one wave period). Default 2 s; bounds > 0.
  double return_duration_s = 2.0;
  // pi_position_loop, leaky_integrator: design period T_f [s] of the fold (above); 0 (default) = off.
  // Bounds >= 0; must be shorter than the loop's own period (arg H(i omega_f) < 90 degrees).
  double fold_period_s = 0.0;

  bool operator==(const DriftConfig&) const = default;
};

// Raised-cosine return in progress (part of the controller state).
struct ReturnEvent {
  bool active = false;
  double start_s = 0.0;
  double start_offset_m = 0.0;  // X_c when the return began
};

class DriftCorrection {
 public:
  explicit DriftCorrection(const DriftConfig& config);

  const std::string& method() const { return method_; }
  int state_count() const { return method_ == "pi_position_loop" ? 1 : 0; }
  double corner_frequency_rad_per_s() const { return omega_c_; }
  double damping_ratio() const { return zeta_; }
  double time_constant_s() const { return tau_d_; }

  // r(X_c, Y) [m/s]; y points at the drift states (state_count() of them).
  double restoring_velocity(double x_c_m, const double* y) const;
  // dy for the drift states.
  void derivative(double x_c_m, const double* y, double* dy) const;
  // v_return(t) [m/s] of the event-driven return (0 when none is active).
  double return_velocity(const ReturnEvent& event, double t_s) const;
  // Whether a return should start at a step end with correction offset x_c; returns the new event.
  bool should_start_return(const ReturnEvent& event, double t_s, double x_c_m) const;
  bool return_finished(const ReturnEvent& event, double t_s) const;
  // H(i omega): paddle velocity over the absorption correction U_c.
  std::complex<double> velocity_transfer(double omega_rad_per_s) const;
  // The absorption filter's fold correction (gain 1, delay 0 when the fold is off).
  InBandCorrection fold_correction() const { return fold_; }

 private:
  std::string method_;
  double omega_c_ = 0.0;
  double zeta_ = 0.0;
  double tau_d_ = 0.0;
  double threshold_m_ = 0.0;
  double return_s_ = 0.0;
  InBandCorrection fold_;

  InBandCorrection fold_for(double period_s) const;
};

}  // namespace coflume::wavemaker
