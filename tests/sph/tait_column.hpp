#pragma once
// The hydrostatic column of the Tait fluid at rest, p = B ((rho/rho0)^gamma - 1) with dp/dd = rho g
// (d the depth below the surface, p = 0 there): the oracles the density, setup and wall tests share.
// Two independent evaluations: a numerical integration (RK4) and the closed form of the same ODE.

#include <cmath>

namespace coflume::sph::test {

struct TaitColumn {
  double rho0_kg_m3 = 1000.0;
  double stiffness_pa = 0.0;   // B = c0^2 rho0 / gamma
  double gamma = 7.0;
  double gravity_m_s2 = 9.81;

  double density_kg_m3(double p_pa) const {
    return rho0_kg_m3 * std::pow(1.0 + p_pa / stiffness_pa, 1.0 / gamma);
  }

  // dp/dd = rho(p) g integrated from the surface in steps of at most step_m (RK4).
  double pressure_by_rk4_pa(double depth_m, double step_m = 1e-5) const {
    const int n = static_cast<int>(std::ceil(depth_m / step_m));
    if (n == 0) return 0.0;
    const double dd = depth_m / n;
    const auto slope = [&](double pp) { return gravity_m_s2 * density_kg_m3(pp); };
    double p = 0.0;
    for (int i = 0; i < n; ++i) {
      const double k1 = slope(p), k2 = slope(p + 0.5 * dd * k1);
      const double k3 = slope(p + 0.5 * dd * k2), k4 = slope(p + dd * k3);
      p += dd / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return p;
  }

  // The same ODE solved exactly (gamma > 1): p = B [(1 + (gamma-1)/gamma rho0 g d / B)^(gamma/(gamma-1)) - 1].
  double pressure_pa(double depth_m) const {
    const double s = 1.0 + (gamma - 1.0) / gamma * rho0_kg_m3 * gravity_m_s2 * depth_m / stiffness_pa;
    return stiffness_pa * (std::pow(s, gamma / (gamma - 1.0)) - 1.0);
  }
};

// The column of a tank whose c0 = c0_coef sqrt(g depth_ref) (the solver's default eos reference).
inline TaitColumn tait_column_for(double c0_m_s, double rho0_kg_m3 = 1000.0, double gamma = 7.0,
                                  double gravity_m_s2 = 9.81) {
  return TaitColumn{rho0_kg_m3, c0_m_s * c0_m_s * rho0_kg_m3 / gamma, gamma, gravity_m_s2};
}

}  // namespace coflume::sph::test
