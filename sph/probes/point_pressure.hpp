#pragma once
// Pressure at a fixed point, SPH-interpolated over the fluid particles with Shepard normalisation
// (Shepard 1968; seed eqs. 12-13 use the same normalisation for density):
//   p(r) = sum_b p_b V_b W(|r - r_b|) / sum_b V_b W(|r - r_b|),   V_b = m_b / rho_b   [Pa].
// The normalisation makes a constant field exact and removes the deficit of a truncated support, but
// where the support is cut (a wall, the surface) the weights' centroid sits inside the fluid, so the
// sensor reads the pressure about h/2 inside: a floor sensor in still water reads low by rho g times
// 0.72 d0 (quadratic kernel) or 0.61 d0 (Wendland C2), measured in tests/sph/probe_pressure_test.cpp.
// With adami_walls or mdbc_walls (context.extrapolate_wall_pressure) the probe reads what the Adami
// wall model imposes on a boundary particle at its point (sph/physics/adami_walls.hpp, without the
// wall-acceleration term), for both models: the fluid pressures extrapolated hydrostatically to the point,
//   p(r) = max(sum_b (p_b + rho_b g (z_b - z)) W(|r - r_b|) / sum_b W(|r - r_b|), 0),
// so a sensor on the wall line (or a little in front of it) reads the pressure at the wall, as a
// flush-mounted transducer does, not the pressure h/2 inside; in the interior of the fluid the
// hydrostatic terms of a full support cancel. NaN when no fluid particle is within the support.

#include "sph/probes/probe_context.hpp"

#include <string>

namespace coflume::sph {

struct PointPressureSpec {
  std::string name;
  double x_m = 0.0;
  double z_m = 0.0;
};

// Throws std::invalid_argument naming the probe when x_m or z_m is not finite.
void validate(const PointPressureSpec& spec);

// p [Pa]; NaN when no fluid particle lies within the kernel support (a dry sensor).
double evaluate(const PointPressureSpec& spec, const ProbeContext& context);

// The extrapolated reading above at `point` [Pa] (NaN when dry).
double extrapolated_pressure(const ProbeContext& context, const Vec2& point);

}  // namespace coflume::sph
