#include "sph/physics/predictor_corrector.hpp"

#include "sph/core/thread_split.hpp"
#include "sph/physics/time_integrator.hpp"

#include <algorithm>
#include <cstddef>

namespace coflume::sph {

void save_step_start(const IntegrationTerms& terms, const ThreadSplit& split, ParticleStore& ps) {
  for_each_fluid_particle(split, [&](std::uint32_t i) {
    ps.x0[i] = ps.x[i];
    ps.z0[i] = ps.z[i];
    ps.u0[i] = ps.u[i];
    ps.w0[i] = ps.w[i];
    ps.rho0[i] = ps.rho[i];
  });
  if (terms.boundary_density) {
    for (std::size_t i = ps.fluid_count; i < ps.size; ++i) ps.rho0[i] = ps.rho[i];
  }
}

void PredictorCorrector::predict(const IntegrationTerms& terms, const ThreadSplit& split,
                                 double dt_s, ParticleStore& ps) const {
  const double half = 0.5 * dt_s;
  const bool xsph = terms.xsph;
  for_each_fluid_particle(split, [&](std::uint32_t i) {
    const double vx = ps.u0[i] + (xsph ? double(ps.xsph_u[i]) : 0.0);
    const double vz = ps.w0[i] + (xsph ? double(ps.xsph_w[i]) : 0.0);
    ps.u[i] = ps.u0[i] + half * double(ps.ax[i]);
    ps.w[i] = ps.w0[i] + half * double(ps.az[i]);
    ps.x[i] = ps.x0[i] + half * vx;
    ps.z[i] = ps.z0[i] + half * vz;
    ps.rho[i] = ps.rho0[i] + half * double(ps.drho[i]);
  });
  if (terms.boundary_density) {
    for (std::size_t i = ps.fluid_count; i < ps.size; ++i) {
      ps.rho[i] = std::max(ps.rho0[i] + half * double(ps.drho[i]), terms.rho0_kg_m3);
    }
  }
}

void PredictorCorrector::correct(const IntegrationTerms& terms, const ThreadSplit& split,
                                 double dt_s, ParticleStore& ps) const {
  const double half = 0.5 * dt_s;
  const bool xsph = terms.xsph;
  for_each_fluid_particle(split, [&](std::uint32_t i) {
    const double uc = ps.u0[i] + half * double(ps.ax[i]);
    const double wc = ps.w0[i] + half * double(ps.az[i]);
    const double vx = uc + (xsph ? double(ps.xsph_u[i]) : 0.0);
    const double vz = wc + (xsph ? double(ps.xsph_w[i]) : 0.0);
    const double xc = ps.x0[i] + half * vx;
    const double zc = ps.z0[i] + half * vz;
    const double rc = ps.rho0[i] + half * double(ps.drho[i]);
    ps.u[i] = 2.0 * uc - ps.u0[i];
    ps.w[i] = 2.0 * wc - ps.w0[i];
    ps.x[i] = 2.0 * xc - ps.x0[i];
    ps.z[i] = 2.0 * zc - ps.z0[i];
    ps.rho[i] = 2.0 * rc - ps.rho0[i];
  });
  if (terms.boundary_density) {
    for (std::size_t i = ps.fluid_count; i < ps.size; ++i) {
      const double rc = ps.rho0[i] + half * double(ps.drho[i]);
      ps.rho[i] = std::max(2.0 * rc - ps.rho0[i], terms.rho0_kg_m3);
    }
  }
}

}  // namespace coflume::sph
