#pragma once
// Second-order mean-level compensation of the absorption gauge (docs/wavemaker.md section 3,
// "Mean-level compensation").
// In front of a reflecting structure the incident and the reflected wave raise a second-order mean
// water level at the gauge, g eta_mean = <w^2 - u^2>/2 at the surface, which a linear absorber reads
// as a slow reflected wave and answers with a mean paddle velocity (the paddle drifts). Written with
// the linear surface velocities of the incident wave eta_I (u = omega coth(kh) eta_I) and the
// reflected wave eta_R (u = -omega coth(kh) eta_R) and omega^2 = g k tanh(kh), the part of it that
// varies along the flume is the cross term
//   b = 2 k coth(2kh) <eta_I eta_R>,
// which for eta_I = eta_R (a standing wave) is (A^2 k / 4) coth(2kh) cos(2kx)
// (standing_wave_mean_level_m). The controller knows eta_I at the gauge (the target elevation eta_t)
// and measures eta_R = eta_m - eta_t, so it estimates b causally with a first-order low-pass of the
// product (which also carries the same amount at twice the wave frequency):
//   b' = (2 k coth(2kh) eta_t (eta_m - eta_t) - b) / tau
// and feeds the absorber eta_t - (eta_m - b) instead of eta_t - eta_m. k is the wavenumber of one
// design period (regular waves: their period; a spectrum: its peak). The uniform self terms of each
// wave are left out: in a closed flume the volume sets the mean level's constant.

// Configured by AbsorptionConfig::mean_level_period_s and mean_level_time_constant_s.

namespace coflume::wavemaker {

class MeanLevelEstimator {
 public:
  // period_s: the design period T (0 = off); time_constant_s: tau, NaN = T/2 (the twice-frequency
  // ripple is then 1/sqrt(1 + (2 pi)^2) = 16 % of the cross term's amplitude k a_I a_R coth(2kh),
  // which is the mean only at an antinode of the mean level). Throws std::invalid_argument naming
  // the field on a negative or non-finite period, or a time constant (given, or T/2) not > 0.
  MeanLevelEstimator(double period_s, double time_constant_s, double depth_m, double gravity_m_per_s2);

  bool active() const { return coefficient_per_m_ > 0.0; }
  int state_count() const { return active() ? 1 : 0; }
  // 2 k coth(2kh) [1/m] (0 when off).
  double coefficient_per_m() const { return coefficient_per_m_; }
  double time_constant_s() const { return time_constant_s_; }
  // db/dt for the estimate b [m] given the held target and measured elevations [m].
  double derivative(double estimate_m, double target_m, double measured_m) const {
    return (coefficient_per_m_ * target_m * (measured_m - target_m) - estimate_m) / time_constant_s_;
  }

 private:
  double coefficient_per_m_ = 0.0;
  double time_constant_s_ = 1.0;
};

}  // namespace coflume::wavemaker
