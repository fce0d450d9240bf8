#pragma once
// The hybrid fluid's linear far field (docs/theory.md section 7): from the real paddle at x = 0 to the
// interface x_i, where the near field (SPH) begins behind a virtual piston, the inlet.
//
// Two modal flumes (linear_flume.hpp), stepped with the same inlet velocity U_i (positive towards the
// near field, i.e. out of the far field):
//   the far field  F: length x_i, the real paddle at x = 0, its far end moving with the inlet (velocity
//                     -U_i into F);
//   the face model Z: the inlet's motion alone (velocity -U_i into Z) at the end of a flume so long that
//                     nothing it sends comes back before valid_until_s.
// With Z[U] the elevation a piston's own motion U gives at its face (the outgoing wave and the
// evanescent near field), linear superposition at the interface gives
//   eta_F(x_i) = 2 eta_I - Z[U_i],   eta_Z(face) = -Z[U_i],   so   eta_I = (eta_F(x_i) - eta_Z) / 2,
// the wave arriving at x_i from the paddle side (what the inlet must pass on), exact in linear theory
// with full dispersion; and F carries exactly the wave the inlet's motion sends back towards the paddle
// (eta_F's left-going part is 2 eta_I - (eta_I + Z's outgoing part) = what the inlet absorbed as
// reflection). Both flumes resolve the same kappa_max, so their mode-sum error at the face cancels.
// The inlet's absorber measures at a gauge x_g in front of the inlet (in the near field); its target
// there is what the gauge would read if the inlet held still and the wave met it as a wall,
//   tau = eta_F(x_i - x_g) - eta_Z(x_g)   (= 2 eta_I at x_g = 0, 2 cos(k x_g) eta_I for a regular wave),
// the target with which U = G (tau - eta_m) and the ideal gain G for a gauge at x_g pass eta_I on and
// absorb what returns (docs/theory.md section 7).
// Cost per step: O(modes of F + modes of Z), Z growing with valid_until_s (2 sqrt(g d) per second).

#include "wavemaker/linear_flume.hpp"
#include "wavemaker/piston_controller.hpp"
#include "wavemaker/two_signal_inlet.hpp"

#include <utility>

namespace coflume::wavemaker {

struct LinearFarFieldConfig {
  double depth_m = 0.0;             // still-water depth of the far field (flat bed), > 0
  double interface_x_m = 0.0;       // x_i: distance from the real paddle's rest position, > 0
  double modes_per_depth = 80.0;    // kappa_max d: 80 resolves the near field at a piston face; >= 10
  double valid_until_s = 0.0;       // the face model is exact up to this time [s], > 0
  double inlet_gauge_distance_m = 0.0;  // x_g of the inlet's absorber, 0 <= x_g < x_i
  double gravity_m_per_s2 = 9.81;
};

class LinearFarField {
 public:
  // Throws std::invalid_argument naming the field.
  explicit LinearFarField(const LinearFarFieldConfig& config);
  // The mode counts of the far field and the face model this configuration builds, without building
  // them (the face model is at least 10 d longer than the inlet gauge's distance).
  static std::pair<int, int> mode_counts(const LinearFarFieldConfig& config);

  // Advance by dt_s with the real paddle's velocity u and the inlet's velocity u_inlet held.
  void step(double paddle_velocity_m_per_s, double inlet_velocity_m_per_s, double dt_s);

  // A gauge in the far field at 0 <= x <= x_i (fixed) or at X + x (moving with the real paddle).
  int add_gauge(double x_m, bool moves_with_paddle) { return far_.add_gauge(x_m, moves_with_paddle); }
  double gauge_elevation_m(int gauge) const { return far_.gauge_elevation_m(gauge); }
  // eta_I at the interface: the wave arriving from the paddle side [m].
  double incident_elevation_m() const;
  // tau: the inlet absorber's target at its gauge [m].
  double inlet_target_elevation_m() const;
  // eta_F(x_i) - eta_I: what the far field holds at the interface besides the incident wave (the wave
  // sent back towards the paddle and the inlet's near field) [m].
  double returned_elevation_m() const;
  // The far field at x_i - x_g, where tau's mirror gauge sits (the two-signal inlet's far section,
  // two_signal_inlet.hpp): the elevation, and the flux with the real paddle's and the inlet's
  // velocities held now (LinearFlume::flux_m2_per_s; the inlet moves away from the far field's water).
  double mirror_elevation_m() const { return far_.gauge_elevation_m(far_mirror_gauge_); }
  double mirror_flux_m2_per_s(double paddle_velocity_m_per_s, double inlet_velocity_m_per_s) const;

  double time_s() const { return far_.time_s(); }
  double valid_until_s() const { return config_.valid_until_s; }
  const LinearFarFieldConfig& config() const { return config_; }
  const LinearFlume& far_field() const { return far_; }
  const LinearFlume& face_model() const { return face_; }

  struct State {
    LinearFlume::State far, face;
  };
  State state() const { return {far_.state(), face_.state()}; }
  // Throws std::invalid_argument, changing nothing, if the mode counts differ.
  void set_state(const State& state);

 private:
  LinearFarFieldConfig config_;
  LinearFlume far_;
  LinearFlume face_;
  int far_interface_gauge_ = -1;
  int face_gauge_ = -1;
  int far_mirror_gauge_ = -1;  // x_i - x_g in F
  int face_inlet_gauge_ = -1;  // x_g in Z
};

// The face model's length for a far field of this depth valid until t: nothing sent from the face comes
// back before t (shallow-water speed, the fastest linear wave, plus 10 depths of margin for the
// modal truncation's precursor).
double face_model_length_m(double depth_m, double valid_until_s, double gravity_m_per_s2);

// The inlet's absorbing controller built from `base` (its absorption, drift and solver): the target
// taken as an input (tau), no generation, the far field's depth, gravity and inlet gauge distance.
PistonControllerConfig inlet_controller_config(PistonControllerConfig base, const LinearFarFieldConfig& far);

// The two-signal inlet built from `base` (its sample step, kernel length, response band, taper and
// drift): the far field's depth, gravity and inlet gauge distance as the section distance; a sample
// step or kernel duration of 0 takes two_signal_default_sample_step_s / _kernel_duration_s there.
TwoSignalInletConfig two_signal_inlet_config(TwoSignalInletConfig base, const LinearFarFieldConfig& far);

}  // namespace coflume::wavemaker
