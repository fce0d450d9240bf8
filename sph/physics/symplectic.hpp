#pragma once
// Symplectic position-Verlet scheme (Leimkuhler et al. 1996) in the DualSPHysics form (Crespo et
// al. 2015, Comput. Phys. Commun. 187, eqs. 27-29 there; the velocity kick as DualSPHysics codes it):
//   half step: rho^{n+1/2} = rho^n + dt/2 D^n,  r^{n+1/2} = r^n + dt/2 u^n,  u^{n+1/2} = u^n + dt/2 F^n
//              (u^{n+1/2} only serves the velocity-dependent terms of the half-step evaluation)
//   full step: u^{n+1} = u^n + dt F^{n+1/2},  r^{n+1} = r^n + dt (u^{n+1} + u^n)/2,
//              rho^{n+1} = rho^n (2 - eps)/(2 + eps),  eps = -(D^{n+1/2} / rho^{n+1/2}) dt.
// (A first version kicked with dt/2 (F^n + F^{n+1/2}); that trapezoidal kick is not position Verlet
// and blew up in inviscid still water within 0.5 s.)

namespace coflume::sph {

struct ParticleStore;
struct IntegrationTerms;
struct ThreadSplit;

struct Symplectic {
  static constexpr const char* kName = "symplectic";
  void predict(const IntegrationTerms& terms, const ThreadSplit& split, double dt_s,
               ParticleStore& particles) const;
  void correct(const IntegrationTerms& terms, const ThreadSplit& split, double dt_s,
               ParticleStore& particles) const;
};

}  // namespace coflume::sph
