#pragma once
// Kernel gradient correction (Bonet & Lok 1999, Comput. Methods Appl. Mech. Engrg. 180, 97; the
// "renormalisation" of Oger et al. 2007 and Khayyer et al. 2008 in free-surface SPH). With
//   M_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab = sum_b V_b (-F_ab) r_ab r_ab^T,
// r_ab = x_a - x_b, grad_a W_ab = r_ab F_ab (F = W'(r)/r < 0), V_b = m_b/rho_b, the corrected gradient
// L_a grad_a W_ab with L_a = M_a^-1 differentiates every linear field exactly. M_a is symmetric and
// positive definite; M_a = I on a full lattice. Where the support is truncated (free surface, the
// repulsive walls, whose particles take no part in the sums) M_a loses an eigenvalue towards 1/2
// and its inverse would double the one-sided pressure term, so the correction is blended out:
//   L_a = I + beta (M_a^-1 - I),  beta = clamp((lambda_min(M_a) - 0.7) / 0.2, 0, 1),
// full inside the fluid (lambda_min >= 0.9), none at the surface row. M is summed in the density
// pass (add_density_range in block_sums.hpp, which visits the same pairs). Applied to the fluid's
// neighbour sum of the momentum equation (pressure and viscous terms; rate_passes.hpp), not to
// the wall forces or gravity. The correction gives up the exact pairwise antisymmetry, so linear
// momentum is conserved only to the discretisation error.

#include <algorithm>
#include <cmath>

namespace coflume::sph {

// The symmetric 2x2 matrix (xx, xz, zz).
struct Symmetric2 {
  double xx = 1.0, xz = 0.0, zz = 1.0;
};

inline constexpr double kCorrectionFullFrom = 0.9;   // lambda_min(M) at and above which beta = 1
inline constexpr double kCorrectionNoneBelow = 0.7;  // lambda_min(M) at and below which beta = 0

// L from M with the blending above.
inline Symmetric2 blended_correction(const Symmetric2& m) {
  const double mean = 0.5 * (m.xx + m.zz);
  const double half_diff = 0.5 * (m.xx - m.zz);
  const double lambda_min = mean - std::sqrt(half_diff * half_diff + m.xz * m.xz);
  const double beta =
      std::clamp((lambda_min - kCorrectionNoneBelow) / (kCorrectionFullFrom - kCorrectionNoneBelow), 0.0, 1.0);
  if (beta == 0.0) return {};
  const double det = m.xx * m.zz - m.xz * m.xz;   // > 0: lambda_min > 0.7
  const Symmetric2 inv{m.zz / det, -m.xz / det, m.xx / det};
  return {1.0 + beta * (inv.xx - 1.0), beta * inv.xz, 1.0 + beta * (inv.zz - 1.0)};
}

}  // namespace coflume::sph
