#pragma once
// Delta-SPH density diffusion (Molteni & Colagrossi 2009, eq. 11 there), added to the continuity
// equation (seed eq. 9) for fluid-fluid pairs:
//   D_a = delta h c0 sum_b psi_ab . grad_a W_ab (m_b / rho_b),  psi_ab = 2 (rho_b - rho_a) r_ba / r^2,
// with r_ba = r_b - r_a, so psi_ab . grad_a W_ab = -2 (rho_b - rho_a) r^2 F / (r^2 + eta^2).
// Optional hydrostatic correction (Fourtakas et al. 2019, the linearised form): diffuse only the
// density that is not hydrostatic, rho_b - rho_a - (rho0 g / c0^2) (z_a - z_b). Without it the
// diffusion pulls the hydrostatic density gradient flat where the kernel is truncated (the surface
// and repulsive walls, whose particles take no part in the sum), a bias in still water.

namespace coflume::sph {

struct DeltaSph {
  static constexpr const char* kName = "delta_sph";
  double coefficient_m2_s = 0.0;   // delta h c0
  double eta2_m2 = 0.0;
  double hydrostatic_gradient_kg_m4 = 0.0;   // rho0 g / c0^2 with the correction, 0 without

  // rho_a: a number, or one lane per gatherer (the block loops, sph/core/block_sums.hpp);
  // dz = z_a - z_b.
  template <class A, class D, class T>
  T rate(A rho_a, T rho_b, D dz, T m_b, T r2, T grad_factor) const {
    return rate_with(rho_a, rho_b, dz, r2, grad_factor, m_b / (rho_b * (r2 + eta2_m2)));
  }
  // The same with w = m_b / (rho_b (r^2 + eta^2)) given: the block loops get it from the division
  // they make anyway (sph/core/block_sums.hpp), so the pair costs no division of its own.
  template <class A, class D, class T>
  T rate_with(A rho_a, T rho_b, D dz, T r2, T grad_factor, T w) const {
    return coefficient_m2_s * (-2.0) * (rho_b - rho_a - hydrostatic_gradient_kg_m4 * dz) * r2 * grad_factor * w;
  }
};

}  // namespace coflume::sph
