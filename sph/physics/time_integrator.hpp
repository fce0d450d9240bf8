#pragma once
// The time integrators. Both take two rate evaluations per step: the rates at t^n (kept from the
// end of the previous step) and at the half step. Fluid particles in [0, fluid_active) move; lost
// particles are frozen; dynamic boundary particles integrate their density only (their positions
// are imposed: walls fixed, the paddle moved by the solver).

#include "sph/core/particle_store.hpp"
#include "sph/core/thread_split.hpp"
#include "sph/physics/predictor_corrector.hpp"
#include "sph/physics/symplectic.hpp"

#include <string>
#include <variant>

namespace coflume::sph {

// What the integrators need to know about the active terms.
struct IntegrationTerms {
  bool xsph = false;                 // positions move with u + XSPH correction
  bool boundary_density = false;     // dynamic boundary: integrate boundary density
  double rho0_kg_m3 = 1000.0;        // dynamic boundary density floor
};

using TimeIntegrator = std::variant<PredictorCorrector, Symplectic>;

// Throws std::invalid_argument listing the known integrators.
TimeIntegrator make_time_integrator(const std::string& name);

// Copies the state at t^n into the start-of-step arrays (x0, z0, u0, w0, rho0), each thread its
// fluid particles of split.
void save_step_start(const IntegrationTerms& terms, const ThreadSplit& split, ParticleStore& particles);

}  // namespace coflume::sph
