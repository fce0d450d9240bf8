#pragma once
// Predictor-corrector (Monaghan 1989), in the form of SPHysics (Gomez-Gesteira et al. 2012, eqs.
// 23-25 there), used by the seed:
//   predictor: u^{n+1/2} = u^n + dt/2 F^n,   r^{n+1/2} = r^n + dt/2 u^n,   rho^{n+1/2} = rho^n + dt/2 D^n
//   corrector: u^c = u^n + dt/2 F^{n+1/2},   r^c = r^n + dt/2 u^c,          rho^c = rho^n + dt/2 D^{n+1/2}
//   final:     phi^{n+1} = 2 phi^c - phi^n.

namespace coflume::sph {

struct ParticleStore;
struct IntegrationTerms;
struct ThreadSplit;

struct PredictorCorrector {
  static constexpr const char* kName = "predictor_corrector";
  void predict(const IntegrationTerms& terms, const ThreadSplit& split, double dt_s,
               ParticleStore& particles) const;
  void correct(const IntegrationTerms& terms, const ThreadSplit& split, double dt_s,
               ParticleStore& particles) const;
};

}  // namespace coflume::sph
