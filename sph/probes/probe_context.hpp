#pragma once
// What a probe reads: the particle arrays and a few solver quantities, passed as plain data so that
// probes do not depend on the solver object. The coupling layer fills one from a Fluid after a step:
//   ProbeContext c{fluid.particles(),
//                  [&](auto& p, double r, auto& visit) { fluid.neighbours_of_point(p, r, visit); },
//                  [&](double r) { return fluid.kernel_w(r); },
//                  fluid.smoothing_length_m(), 2.0 * fluid.smoothing_length_m(), fluid.d0_m(),
//                  setup.physics.eos.rho0_kg_m3, fluid.time_s(), fluid.paddle(), paddle_rest_x_m};
// The context only borrows: the view and the callbacks must outlive every evaluate() that uses it.

#include "sph/fluid.hpp"

#include <cstddef>
#include <functional>
#include <string>

namespace coflume::sph {

struct ProbeContext {
  ParticleView particles;
  // Visits every particle (any role) within radius_m of point, with its index into `particles` and its
  // distance; the order does not matter to any probe.
  std::function<void(const Vec2&, double, const std::function<void(std::size_t, double)>&)> neighbours;
  std::function<double(double)> kernel_w;  // W(r) of the active kernel [1/m^2], zero for r >= support
  double h_m = 0.0;                        // smoothing length
  double support_radius_m = 0.0;           // kernel support: 2 h for every registered kernel
  double d0_m = 0.0;                       // initial particle spacing
  double rho0_kg_m3 = 0.0;
  double time_s = 0.0;
  PaddleMotion paddle;                     // current paddle displacement X and velocity U
  double paddle_rest_x_m = 0.0;
  // adami_walls, mdbc_walls: the pressure probe reads what the wall model imposes at its point, the fluid's
  // pressure extrapolated hydrostatically to it with gravity_m_s2 (sph/probes/point_pressure.hpp).
  bool extrapolate_wall_pressure = false;
  double gravity_m_s2 = 0.0;
};

// Throws std::invalid_argument when a field a probe needs is missing or non-positive (callbacks set,
// h, support, d0 > 0). `probe` names the probe in the message.
void validate_context(const ProbeContext& context, const std::string& probe);

}  // namespace coflume::sph
