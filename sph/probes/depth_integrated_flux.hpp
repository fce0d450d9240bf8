#pragma once
// The depth-integrated flux Q(x) = integral of u dz through a vertical line, the second signal of a
// two-signal absorbing inlet (wavemaker/two_signal_absorber.hpp), from the fluid particles:
//   Q(x) = sum_b V_b u_b w(x - x_b),  V_b = m_b / rho_b,
//   w(s) = (1 + cos(pi s / R)) / (2 R) for |s| < R, R = 2 d0,
// the volume flux of a strip smoothed in x by a one-dimensional raised cosine (integral 1). No surface
// search is needed, and on a lattice of spacing d0 the shifted w sum to exactly 1/d0 (R a whole number of
// d0), so a uniform current u0 over a depth H of lattice rows reads u0 H to rounding. The smoothing
// multiplies a wave of wave number k by sin(kR)/(kR) / (1 - (kR/pi)^2) = 1 - 0.065 (kR)^2 + ...: 0.3 %
// at L = 60 d0, 0.03 % at L = 200 d0. The same sum without u_b (depth_integrated_volume_m) is the local
// water depth. The probe kind `depth_integrated_flux` records Q at a fixed x.

#include "sph/probes/probe_context.hpp"

#include <string>

namespace coflume::sph {

struct DepthIntegratedFluxSpec {
  std::string name;
  double x_m = 0.0;          // the vertical line
  double z_bottom_m = 0.0;   // the particles counted: z in [z_bottom_m, z_top_m] (the domain's z range)
  double z_top_m = 0.0;
};

// Throws std::invalid_argument naming the probe when z_top_m <= z_bottom_m.
void validate(const DepthIntegratedFluxSpec& spec);
// Q [m^2/s] (depth_integrated_flux_m2_per_s).
double evaluate(const DepthIntegratedFluxSpec& spec, const ProbeContext& context);

// The raised cosine's half-width R in units of d0.
inline constexpr double flux_smoothing_over_d0 = 2.0;

// Q [m^2/s] through the line at x_m over the fluid particles with z in [z_bottom_m, z_top_m].
double depth_integrated_flux_m2_per_s(const ProbeContext& context, double x_m, double z_bottom_m, double z_top_m);
// sum_b V_b w(x - x_b) [m] over the same particles: the water depth on the line.
double depth_integrated_volume_m(const ProbeContext& context, double x_m, double z_bottom_m, double z_top_m);

}  // namespace coflume::sph
