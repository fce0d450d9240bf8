#pragma once
// The hybrid fluid's two-signal inlet (docs/theory.md section 7, "Two-signal inlet"): a virtual piston
// at the interface x_i that reads the elevation eta and the depth-integrated flux Q at two sections a
// distance x_s from it, one in the near field in front of it (N, at x_i + x_s) and one in the far field
// behind it (F, at x_i - x_s). In linear theory the wave arriving from the paddle is the far section's
// right-going part (eta_F + Q_F/c)/2, the wave coming back from the structure the near section's
// left-going part (eta_N - Q_N/c)/2; both reach the piston after x_s / c, and the piston velocity that
// sends the first on and absorbs the second is
//   U_c = K_eta * (eta_N - eta_F) + K_Q * (Q_N + Q_F),
// with K_eta and K_Q the causal kernels of wavemaker::TwoSignalAbsorber (two_signal_absorber.hpp) at the
// sample step dt: one absorber fed the sums. The piston's far face then radiates into the far field the
// near field's returned wave and cancels the incident wave's reflection, so the interface is
// transparent both ways up to the kernels' truncation. U_c ramps from one sample's value to the next
// over a sample step (continuous, VelocityHold::ramp), and the steady part of the kernels is held by
// the drift loop of drift_correction.hpp on the inlet position X:
//   X' = U_c - r(X, Y),  Y' = X,   U = X'   (pi_position_loop; leaky_integrator r = X / tau_d; none)
// integrated per communication step with U_c's ramp exactly and r explicitly (the loop's corner is
// thousands of steps long).
// Samples: on the grid t = n dt. The communication step may follow the fluid's and need not divide dt:
// the first step that starts at or after a sample time interpolates the signals linearly between its
// start and the previous step's to that time, and U_c's ramp starts there (a sample taken late by up to
// a step would shift the loop's phase by omega times that: 0.3 % at kh 1 with T/1000 steps). A step
// longer than dt is refused, since samples would be skipped.
// State: the kernels' sample history, the ramp, the position and drift states; set_state(get_state())
// continues bit-identically.

#include "wavemaker/drift_correction.hpp"
#include "wavemaker/two_signal_absorber.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace coflume::wavemaker {

struct TwoSignalInletConfig {
  TwoSignalAbsorberConfig absorber;  // depth, x_s, dt, kernel length and band; hold is set to ramp
  DriftConfig drift;                 // pi_position_loop, leaky_integrator or none; no fold
};

// Defaults that scale with the depth h (sqrt(h/g) the time unit): the sample step 0.0275 sqrt(h/g)
// and the kernels 44 sqrt(h/g) long (5 ms and 8 s at h = 0.325 m, where the modal flume measured |R|
// 0.08-0.24 % over kh 0.3-2 with x_s = 3 h).
double two_signal_default_sample_step_s(double depth_m, double gravity_m_per_s2);
double two_signal_default_kernel_duration_s(double depth_m, double gravity_m_per_s2);

struct SectionSignals {
  double elevation_m = 0.0;
  double flux_m2_per_s = 0.0;  // positive towards the structure (+x)
};

class TwoSignalInlet {
 public:
  // Throws std::invalid_argument naming the field.
  explicit TwoSignalInlet(TwoSignalInletConfig config);

  // Advance from t_s (time_s() within 1e-9 s) to t_s + h_s with the sections' signals of time t_s.
  // Throws std::invalid_argument for h_s <= 0 or h_s longer than the sample step, std::logic_error for
  // another t_s.
  void do_step(double t_s, double h_s, const SectionSignals& near, const SectionSignals& far);

  double time_s() const { return time_s_; }
  double position_m() const { return x_m_; }
  double velocity_m_per_s() const { return u_end_m_s_; }
  // (X(t + h) - X(t)) / h over the last step: the velocity the far field steps with.
  double mean_velocity_m_per_s() const { return u_mean_m_s_; }
  const TwoSignalAbsorber& absorber() const { return absorber_; }
  const DriftCorrection& drift() const { return drift_; }
  const TwoSignalInletConfig& config() const { return config_; }

  std::vector<std::byte> get_state() const;
  // Throws std::invalid_argument, changing nothing, for bytes of another configuration.
  void set_state(std::span<const std::byte> bytes);

 private:
  double ramp_velocity(double t_s) const;       // U_c(t)
  double ramp_integral(double a_s, double b_s) const;

  TwoSignalInletConfig config_;
  TwoSignalAbsorber absorber_;
  DriftCorrection drift_;
  double time_s_ = 0.0;
  double next_sample_s_ = 0.0;
  double ramp_start_s_ = 0.0, ramp_from_m_s_ = 0.0, ramp_to_m_s_ = 0.0;
  double x_m_ = 0.0, y_ = 0.0;  // position and the pi loop's integral (unused by the other methods)
  SectionSignals last_near_, last_far_;  // the previous step's inputs, at last_time_s_
  double last_time_s_ = 0.0;
  double u_end_m_s_ = 0.0, u_mean_m_s_ = 0.0;
};

}  // namespace coflume::wavemaker
