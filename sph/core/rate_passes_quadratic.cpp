// The rate passes with the quadratic kernel (the seed's): every option's loops for this kernel
// (sph/core/rate_passes.hpp; one unit per kernel, so the build compiles them in parallel).

#include "sph/core/rate_passes.hpp"

namespace coflume::sph {

TimeStepLimits evaluate_rates_with(const RateModel& model, const QuadraticKernel& kernel,
                                   const NeighbourLists& lists, ParticleStore& particles) {
  return rate_passes::evaluate_after_equation_of_state(model, kernel, lists, particles);
}

}  // namespace coflume::sph
