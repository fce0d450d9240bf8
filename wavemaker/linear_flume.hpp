#pragma once
// Linear modal closed flume (docs/theory.md section 4; after Paprota 2023, Ocean Eng. 272:113919): a fluid
// stand-in with full dispersion and the evanescent near field, driven only by the paddle velocity U.
// Piston at x = 0, wall at x = l, depth d, modes i = 1..I, kappa_i = i pi / l,
// omega_i^2 = g kappa_i tanh(kappa_i d), beta_i = 2 tanh(kappa_i d)/(kappa_i l):
//   eta_0' = (d/l) U,  eta_i' = (omega_i^2/g) psi_i + beta_i U,  psi_i' = -g eta_i,
//   eta(x, t) = eta_0 + sum_i eta_i cos(kappa_i x).
// The wall at x = l may move too, as a second piston with velocity V into the water (the hybrid
// fluid's far field, linear_far_field.hpp): by the mirror x -> l - x, cos(kappa_i (l - x)) =
// (-1)^i cos(kappa_i x), it adds (d/l) V to eta_0' and (-1)^i beta_i V to eta_i'.
// step() is the exact zero-order-hold solution over dt for a constant U (no time-step error).
// Energy per unit width and density, U = 0: E = (l/2) sum_i [(g/2) eta_i^2 + (omega_i^2/(2g)) psi_i^2].
// Mode count: kappa_max = I pi / l of about 25/d resolves the far field; about 80/d or more where a
// gauge sits at the paddle (the mode sum converges slowly at x = 0).

#include <vector>

namespace coflume::wavemaker {

struct LinearFlumeConfig {
  double depth_m = 0.0;      // d > 0
  double length_m = 0.0;     // l > 0
  int mode_count = 0;        // I >= 1
  double gravity_m_per_s2 = 9.81;
};

class LinearFlume {
 public:
  explicit LinearFlume(const LinearFlumeConfig& config);

  // Advance by dt_s with the paddle velocity held at u [m/s] (and the far end's velocity into the
  // water at v [m/s], 0 for the fixed wall). The paddle position (integral of U) is tracked for
  // gauges that move with the paddle. Coefficients are cached per dt (no allocation).
  void step(double paddle_velocity_m_per_s, double dt_s, double far_end_velocity_m_per_s = 0.0);

  double time_s() const { return time_s_; }
  double paddle_position_m() const { return paddle_m_; }
  // eta(x) for 0 <= x <= l [m].
  double elevation_m(double x_m) const;
  // The depth-integrated flux Q(x) = integral of u dz [m^2/s] for 0 <= x <= l with the paddle velocity u
  // and the far end's velocity v into the water held now, from continuity d eta/dt + dQ/dx = 0 and
  // Q(0) = u d (so Q(l) = -v d):
  //   Q(x) = u d - (u + v) d x/l - sum_i [(omega_i^2/g) psi_i + beta_i (u + (-1)^i v)] sin(kappa_i x) / kappa_i.
  // A right-going progressive wave has Q = c eta, a left-going one Q = -c eta (c = omega/k).
  double flux_m2_per_s(double x_m, double paddle_velocity_m_per_s, double far_end_velocity_m_per_s = 0.0) const;
  // A gauge at x_m (fixed) or at X + x_m (moving with the paddle): register once, read fast.
  int add_gauge(double x_m, bool moves_with_paddle);
  double gauge_elevation_m(int gauge) const;
  // Wave energy per unit width over water density [m^3/s^2] (modes i >= 1).
  double wave_energy() const;

  // Modal state access (initial conditions, analysis).
  int mode_count() const { return static_cast<int>(kappa_.size()); }
  double mode_wave_number_per_m(int i) const { return kappa_[static_cast<std::size_t>(i)]; }
  double mode_frequency_rad_per_s(int i) const { return omega_[static_cast<std::size_t>(i)]; }
  std::vector<double>& eta_modes() { return eta_; }
  std::vector<double>& psi_modes() { return psi_; }
  double& mean_level_m() { return eta0_; }
  const LinearFlumeConfig& config() const { return config_; }

  // Everything that evolves (for checkpoints): set_state(state()) and the same steps give bit-identical
  // results. set_state throws std::invalid_argument, changing nothing, if the mode counts differ.
  struct State {
    std::vector<double> eta, psi;
    double mean_level_m = 0.0, paddle_m = 0.0, time_s = 0.0;
  };
  State state() const { return {eta_, psi_, eta0_, paddle_m_, time_s_}; }
  void set_state(const State& state);

 private:
  void cache(double dt);
  LinearFlumeConfig config_;
  std::vector<double> kappa_, omega_, beta_;
  std::vector<double> eta_, psi_;
  // ZOH coefficients for the cached dt.
  double cached_dt_ = -1.0;
  std::vector<double> c_, a_, b_, cp_, dp_;
  struct Gauge { double x_m; bool moving; std::vector<double> cosines; };
  std::vector<Gauge> gauges_;
  double eta0_ = 0.0;
  double paddle_m_ = 0.0;
  double time_s_ = 0.0;
};

}  // namespace coflume::wavemaker
