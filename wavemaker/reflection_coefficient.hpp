#pragma once
// Re-reflection coefficient of an absorbing piston (docs/theory.md section 2) and the sampled-data factor
// of the explicit coupling, so analytic |R| can be compared with what a coupled run measures.

#include <complex>

namespace coflume::wavemaker {

// Linear-theory quantities of the paddle and its gauge at one frequency.
struct PaddleGaugeSite {
  double omega_rad_per_s;   // > 0
  double c0;                // Biesel piston H/S at this frequency
  double wave_number_per_m; // progressive k
  double gauge_distance_m;  // x_g >= 0
  double evanescent_at_gauge;  // E(x_g) = sum c_n exp(-k_n x_g)
};
PaddleGaugeSite paddle_gauge_site(double omega_rad_per_s, double depth_m, double gauge_distance_m,
                                  int evanescent_mode_count, double gravity_m_per_s2);

// R = 1 - 2 (G c0/omega) cos(k x_g) / [1 + (G/omega)(c0 exp(-i k x_g) - i E(x_g))] for the gain G(i omega).
// With x_g = 0 this is [omega - G (c0 + i c_e)] / [omega + G (c0 - i c_e)].
std::complex<double> paddle_reflection_coefficient(std::complex<double> gain, const PaddleGaugeSite& site);

// The gain that makes R = 0: G_id = omega / (c0 exp(i k x_g) + i E(x_g)).
std::complex<double> ideal_absorption_gain(const PaddleGaugeSite& site);

// The explicit coupling's effect on the loop at omega with communication step h: the gauge sample held
// over the step (exp(-i w h/2) sinc(w h/2)) and the fluid moving the paddle along the straight line
// between the controller's step-end positions (sinc^2): exp(-i w h/2) sinc^3(w h/2). Multiply G by it.
std::complex<double> coupling_hold_factor(double omega_rad_per_s, double step_s);

}  // namespace coflume::wavemaker
