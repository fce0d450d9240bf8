#include "sph/physics/symplectic.hpp"

#include "sph/core/thread_split.hpp"
#include "sph/physics/time_integrator.hpp"

#include <algorithm>
#include <cstddef>

namespace coflume::sph {

void Symplectic::predict(const IntegrationTerms& terms, const ThreadSplit& split,
                         double dt_s, ParticleStore& ps) const {
  const double half = 0.5 * dt_s;
  const bool xsph = terms.xsph;
  for_each_fluid_particle(split, [&](std::uint32_t i) {
    const double vx = ps.u0[i] + (xsph ? double(ps.xsph_u[i]) : 0.0);
    const double vz = ps.w0[i] + (xsph ? double(ps.xsph_w[i]) : 0.0);
    ps.x[i] = ps.x0[i] + half * vx;
    ps.z[i] = ps.z0[i] + half * vz;
    ps.u[i] = ps.u0[i] + half * double(ps.ax[i]);
    ps.w[i] = ps.w0[i] + half * double(ps.az[i]);
    ps.rho[i] = ps.rho0[i] + half * double(ps.drho[i]);
  });
  if (terms.boundary_density) {
    for (std::size_t i = ps.fluid_count; i < ps.size; ++i) {
      ps.rho[i] = std::max(ps.rho0[i] + half * double(ps.drho[i]), terms.rho0_kg_m3);
    }
  }
}

void Symplectic::correct(const IntegrationTerms& terms, const ThreadSplit& split,
                         double dt_s, ParticleStore& ps) const {
  const bool xsph = terms.xsph;
  for_each_fluid_particle(split, [&](std::uint32_t i) {
    // Position Verlet: the force at the half step kicks the velocity over the whole step.
    const double u1 = ps.u0[i] + dt_s * double(ps.ax[i]);
    const double w1 = ps.w0[i] + dt_s * double(ps.az[i]);
    const double cx = xsph ? double(ps.xsph_u[i]) : 0.0;
    const double cz = xsph ? double(ps.xsph_w[i]) : 0.0;
    ps.x[i] = ps.x0[i] + dt_s * (0.5 * (u1 + ps.u0[i]) + cx);
    ps.z[i] = ps.z0[i] + dt_s * (0.5 * (w1 + ps.w0[i]) + cz);
    ps.u[i] = u1;
    ps.w[i] = w1;
    const double eps = -double(ps.drho[i]) / ps.rho[i] * dt_s;
    ps.rho[i] = ps.rho0[i] * (2.0 - eps) / (2.0 + eps);
  });
  if (terms.boundary_density) {
    for (std::size_t i = ps.fluid_count; i < ps.size; ++i) {
      const double eps = -double(ps.drho[i]) / ps.rho[i] * dt_s;
      ps.rho[i] = std::max(ps.rho0[i] * (2.0 - eps) / (2.0 + eps), terms.rho0_kg_m3);
    }
  }
}

}  // namespace coflume::sph
