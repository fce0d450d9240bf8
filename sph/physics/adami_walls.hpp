#pragma once
// Generalized wall boundary of Adami, Hu & Adams (2012, J. Comput. Phys. 231, 7057-7075): layers of
// boundary particles behind the wall line fill the kernel support of the fluid near a wall, and at
// every rate evaluation each boundary particle w takes the state the fluid imposes on it:
//   p_w   = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f (r_w - r_f) W_wf ] / sum_f W_wf     (eq. 27)
//   rho_w = rho0 (1 + p_w / B)^(1/gamma)          (the Tait equation of state inverted, eq. 28)
//   u~    = sum_f u_f W_wf / sum_f W_wf           (the fluid's velocity seen from w, eq. 22)
//   u_w   = 2 v_w - u~                              no_slip   (eq. 23: the velocity mirrored)
//   u_w   = u~ + 2 ((v_w - u~) . n) n               free_slip (the normal part mirrored only)
// over the fluid particles f within the support of w; g = (0, -g) and v_w, a_w the wall's own
// velocity and acceleration (zero for fixed walls, the paddle's for paddle particles). Both slips
// mirror the normal velocity, so the continuity sum sees the wall as impermeable; no_slip mirrors
// the tangential part too (the viscous term then holds the fluid at the wall's velocity), free_slip
// gives no shear at the wall (a flume floor without friction).
// The boundary particles then take part in the fluid's density, momentum, gradient-correction and
// Shepard sums as ordinary neighbours with that state; they obey no equation of their own. p_w is
// kept >= 0 (the wall pushes, never pulls: a splash leaving a wall is not held to it by tension);
// delta-SPH's hydrostatic correction compares the extrapolation itself (the boundary particle's p,
// set_boundary_state in sph/core/adami_wall_pass.hpp), negative above the water.
// A boundary particle with no fluid in its support takes p = 0, rho = rho0 and u = v_w.
//
// Continuity at the wall (walls.continuity_velocity): by default (`wall`) the fluid's continuity sum
// takes the boundary particles at the wall's own velocity v_w, the velocity they move with, so that
// drho_a/dt - d/dt sum_b m_b W_ab is delta-SPH's term alone. With `mirrored` it takes u_w, so that
// the density of a particle moving towards the wall rises as if the mirrored fluid came to meet it;
// then drho_a/dt is no longer the rate of the kernel sum of the positions, and under oscillating flow
// the particles near a wall pack closer than their density says (measured under waves:
// docs/physics.md, "Level under waves"). The momentum and viscous sums keep u_w (the slip) either way.
//
// Guard: pressure alone does not keep every particle out of the wall. The pair force of a kernel
// whose gradient vanishes at r = 0 weakens as a particle closes on a boundary particle, and in a thin
// jet or sheet along a wall (p ~ 0) nothing pushes it back: measured, a run-up jet particle slid into
// the first layer of the dam break's far wall at d0 = 6 mm, an impacting one at 10 mm. So each boundary
// particle b also repels a fluid particle a within r0 = 0.75 d0 (closer than the lattice spacing d0
// between the first fluid row and the first layer, so the built state and a fluid resting on the wall
// never feel it) with the potential
//   Phi(r) = e (1 - r/r0)^2,  a_a = 2 e (1 - r/r0) / r0  (r_a - r_b)/r,  e = (s c0)^2 / 2,
// which stops a particle arriving at s c0, s = walls.guard_speed_coef (default 0.25: 5 sqrt(gH) at
// c0 = 20 sqrt(gH), above a dam-break front's 2 sqrt(gH); 4.5 m/s at the LNEC scenes' c0 =
// 10 sqrt(g d), above the 3.1 m/s of their overtopping falling 0.42 m into the dry tank, which went
// through the tank floor at s = 0.14). guard_acceleration; summed in add_adami_guard
// (sph/core/adami_wall_pass.hpp).
//
// Geometry (sph/setup/boundary_particles.cpp): layer k sits (k + 1/2) d0 behind the wall line, so
// that the boundary particles continue the fluid lattice across it (the first fluid row sits d0/2
// in front); the builder lays at least as many layers as a fluid particle on the wall line reaches
// (layers_to_fill_support: 3 for h_coef 0.92, 4 for 1.3). The pass that fills the state: adami_wall_pass (sph/core/adami_wall_pass.hpp).

#include "sph/fluid_setup.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace coflume::sph {

enum class WallSlip { no_slip, free_slip };

struct AdamiWalls {
  static constexpr const char* kName = "adami_walls";
  static constexpr double kFirstLayerOffsetInD0 = 0.5;   // layer k at (k + 1/2) d0 behind the line

  WallSlip slip = WallSlip::free_slip;
  double rho0_kg_m3 = 1000.0;
  double b_pa = 1.0;        // Tait B = c0^2 rho0 / gamma
  double gamma = 7.0;
  double gravity_m_s2 = 9.81;
  // The paddle's velocity and acceleration at the state the rates are evaluated at (set by
  // FluidState::place_paddle); fixed walls are at rest.
  double paddle_u_m_s = 0.0;
  double paddle_a_m_s2 = 0.0;
  double guard_range_m = 0.0;         // r0 = kGuardRangeInD0 d0
  double guard_energy_m2_s2 = 0.0;    // e = (walls.guard_speed_coef c0)^2 / 2 (guard_energy_of)
  // delta-SPH's diffusion between fluid and boundary particles (walls.delta_sph_across_wall).
  bool delta_sph_across_wall = true;
  // The continuity sum takes the boundary particles at the wall's own velocity (v_w) instead of u_w
  // (walls.continuity_velocity: wall; see "Continuity at the wall" above).
  bool continuity_at_wall_velocity = false;

  static constexpr double kGuardRangeInD0 = 0.75;

  // The horizontal velocity of a boundary particle's wall: the paddle's, or 0 for a fixed wall (no
  // wall moves vertically). Its horizontal acceleration likewise.
  double wall_velocity_x(ParticleRole role) const { return role == ParticleRole::paddle ? paddle_u_m_s : 0.0; }
  double wall_acceleration_x(ParticleRole role) const { return role == ParticleRole::paddle ? paddle_a_m_s2 : 0.0; }

  // The guard's energy e = (s c0)^2 / 2 that stops a particle arriving at s c0 (walls.guard_speed_coef).
  static double guard_energy_of(double speed_coef, double c0_m_s) {
    const double stop_speed = speed_coef * c0_m_s;
    return 0.5 * stop_speed * stop_speed;
  }

  // walls.continuity_velocity: true for "wall", false for "mirrored".
  static bool parse_continuity_velocity(const std::string& name) {
    if (name == "wall") return true;
    if (name == "mirrored") return false;
    throw std::invalid_argument("walls.continuity_velocity: expected 'mirrored' or 'wall', got '" + name + "'");
  }

  static WallSlip parse_slip(const std::string& name) {
    if (name == "no_slip") return WallSlip::no_slip;
    if (name == "free_slip") return WallSlip::free_slip;
    throw std::invalid_argument("walls.slip: expected 'no_slip' or 'free_slip', got '" + name + "'");
  }

  // Layers of boundary particles within the support 2h of a fluid particle on the wall line, the
  // nearest one comes: layer k at (k + 1/2) d0 behind the line, so k + 1/2 < 2h/d0. The first fluid
  // row (d0/2 in front) reaches one layer less deep; the last layer then carries p = 0 until a
  // particle comes closer.
  static int layers_to_fill_support(double support_m, double d0_m) {
    return std::max(1, static_cast<int>(std::ceil(support_m / d0_m - 0.5 - 1.0e-9)));
  }

  // The guard's acceleration magnitude [m/s^2] at distance r < r0 from a boundary particle (away from it).
  double guard_acceleration(double r_m) const {
    return 2.0 * guard_energy_m2_s2 * (1.0 - r_m / guard_range_m) / guard_range_m;
  }

  // The pressure the fluid extrapolates to the wall, from the sums over the fluid:
  // sum_pw = sum_f (p_f + rho_f (g - a_w).(r_w - r_f)) W_wf (negative above the water).
  static double extrapolated_pressure(double sum_pw, double sum_w) { return sum_w > 0.0 ? sum_pw / sum_w : 0.0; }
  // The pressure the wall pushes with: the extrapolation, kept >= 0.
  static double wall_pressure(double sum_pw, double sum_w) { return std::max(extrapolated_pressure(sum_pw, sum_w), 0.0); }
  // The density the equation of state gives p_w (p_w >= 0, so the base is >= 1).
  double density_of(double p_pa) const {
    if (p_pa == 0.0) return rho0_kg_m3;
    return rho0_kg_m3 * std::pow(1.0 + p_pa / b_pa, 1.0 / gamma);
  }
  // The boundary particle's velocity from the fluid's u~ (ux, uz), the wall velocity (vx, vz) and
  // the wall normal n (into the fluid).
  void mirrored_velocity(double ux, double uz, double vx, double vz, double nx, double nz,
                         double& out_x, double& out_z) const {
    if (slip == WallSlip::no_slip) {
      out_x = 2.0 * vx - ux;
      out_z = 2.0 * vz - uz;
    } else {
      const double normal = (vx - ux) * nx + (vz - uz) * nz;
      out_x = ux + 2.0 * normal * nx;
      out_z = uz + 2.0 * normal * nz;
    }
  }
};

}  // namespace coflume::sph
