#pragma once
// The pair loops of the rate passes in block form: a block of consecutive gatherers a (one per SIMD
// lane, consecutive in a cell column) sums over one contiguous range [b, e) of neighbour candidates,
// one candidate j per iteration, broadcast to every lane. Each lane is one particle's sum and adds its
// pairs in the order of j (ranges in column order), so a particle's sum is the same whatever block
// or thread it lands in (gather form: nothing is written to a neighbour). Against the earlier form
// (one particle, four neighbours per lane block, sph/core/pair_sums.hpp), the loop has no masked
// tail per range and no horizontal sum per range, and the z band is cut once per block of gatherers
// (sph/core/band_cursor.hpp) instead of twice per particle and column by bisection.
// V is the lane type: four or eight doubles, or eight floats (FloatLanes8, pair_arithmetic float),
// for which r_ab is formed from the double positions and rounded (narrow_to, sph/core/lanes.hpp).
// Each term's evaluator is a template parameter and inlines into the loop: no indirect call per pair.
// The loops are always inlined: the AVX-512 column functions (sph/core/rate_passes.hpp) must get
// them as 512-bit code, not call an out-of-line copy built for AVX2.

#include "sph/core/lanes.hpp"
#include "sph/core/pair_sums.hpp"
#include "sph/physics/adami_walls.hpp"
#include "sph/physics/artificial_viscosity.hpp"
#include "sph/physics/delta_sph.hpp"
#include "sph/physics/laminar_viscosity.hpp"
#include "sph/physics/sps_viscosity.hpp"

#include <cstdint>
#include <type_traits>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace coflume::sph {

// The gatherers a = i0 .. i0 + lanes - 1 (lanes past the end of the column hold whatever follows in
// the arrays, which carry padding; their sums are never stored).
template <class V>
struct GathererBlock {
  PositionLanes<V> x, z;   // double whatever V is (sph/core/lanes.hpp)
  V u, w, rho, p_over_rho2, p;
  V sps_xx{}, sps_xz{}, sps_zz{};
};

template <class V>
[[gnu::always_inline]] inline GathererBlock<V> gatherer_block(const PairFields& f, std::uint32_t i0, bool sps) {
  GathererBlock<V> a{lanes_from<PositionLanes<V>>(f.x + i0), lanes_from<PositionLanes<V>>(f.z + i0),
                     lanes_from<V>(f.u + i0),   lanes_from<V>(f.w + i0),
                     lanes_from<V>(f.rho + i0), lanes_from<V>(f.p_over_rho2 + i0),
                     lanes_from<V>(f.p + i0)};
  if (sps) {
    a.sps_xx = lanes_from<V>(f.sps_xx + i0);
    a.sps_xz = lanes_from<V>(f.sps_xz + i0);
    a.sps_zz = lanes_from<V>(f.sps_zz + i0);
  }
  return a;
}

template <class V>
struct DensityBlockSums {
  V drho{};                                   // seed eq. 9 (+ delta-SPH)
  V dudx{}, dudz{}, dwdx{}, dwdz{};           // velocity gradient (SPS)
  V mxx{}, mxz{}, mzz{};                      // the gradient correction's M (gradient_correction.hpp)
};

// What the continuity sum of a boundary range takes for the neighbour's velocity with kWallVelocity
// (walls.continuity_velocity: wall): the wall's own motion, AdamiWalls::wall_velocity_x of the
// particle's role (sph/physics/adami_walls.hpp), instead of the state the wall pass imposed.
struct WallMotion {
  const ParticleRole* role = nullptr;
  const AdamiWalls* walls = nullptr;
};

// Continuity (seed eq. 9): drho_a/dt = sum_b m_b (u_a - u_b) . grad_a W_ab; optional velocity
// gradient for SPS, delta-SPH diffusion and the kernel gradient correction's matrix
// M_a = sum_b V_b (-F) r_ab r_ab^T (kCorrection). Adds the pairs (a, j), j in [b, e), to s.
template <class K, bool kGradient, bool kDelta, class V, bool kCorrection = false, bool kWallVelocity = false>
[[gnu::always_inline]] inline void add_density_range(const K& kernel, const PairFields& f, const GathererBlock<V>& a,
                              std::uint32_t b, std::uint32_t e, double support2,
                              const DeltaSph& delta, DensityBlockSums<V>& s,
                              const WallMotion& wall = {}) {
  const V min_r = splat_of<V>(kernel.min_r_m());
  for (std::uint32_t j = b; j < e; ++j) {
    const V dx = narrow_to<V>(a.x - f.x[j]), dz = narrow_to<V>(a.z - f.z[j]);
    const V r2 = dx * dx + dz * dz;
    const auto in = r2 < support2;
    // A candidate outside every lane's support adds exact zeros (F = 0 below, every term carries F):
    // skip its work. The sums are bit-identical for finite data; only a NaN or inf at an out-of-support
    // neighbour no longer reaches them (0 * inf), in a state that has blown up already.
    if (!any_lane(in)) continue;
    const double rho_b = f.rho[j], m = f.mass[j];
    // One division for 1/r and 1/rho_b: inv = 1/(r rho_b); with delta-SPH also for 1/(r^2 + eta^2):
    // inv_s = 1/(r rho_b (r^2 + eta^2)).
    const V r = max_of(sqrt_of(r2), min_r);
    V inv, inv_s{};
    if constexpr (kDelta) {
      const V s2 = r2 + delta.eta2_m2;
      inv_s = reciprocal_of(r * rho_b * s2);
      inv = inv_s * s2;
    } else {
      inv = reciprocal_of(r * rho_b);
    }
    const V F = select(in, kernel.grad_factor_at(r, inv * rho_b), V{});
    const V dux = a.u - f.u[j], duz = a.w - f.w[j];
    const V mF = m * F;
    if constexpr (kWallVelocity) {
      s.drho += mF * ((a.u - wall.walls->wall_velocity_x(wall.role[j])) * dx + a.w * dz);
    } else {
      s.drho += mF * (dux * dx + duz * dz);
    }
    if constexpr (kDelta) s.drho += delta.rate_with(a.rho, splat_of<V>(rho_b), a.p, splat_of<V>(f.p[j]), dz, r2, F,
                                                     m * (inv_s * r));
    if constexpr (kGradient || kCorrection) {
      // d_j u_i = sum_b V_b (u_b - u_a)_i (r_ab)_j F
      const V vF = -mF * (inv * r);
      if constexpr (kGradient) {
        s.dudx += vF * dux * dx;
        s.dudz += vF * dux * dz;
        s.dwdx += vF * duz * dx;
        s.dwdz += vF * duz * dz;
      }
      if constexpr (kCorrection) {
        s.mxx += vF * dx * dx;
        s.mxz += vF * dx * dz;
        s.mzz += vF * dz * dz;
      }
    }
  }
}

template <class V>
struct MomentumBlockSums {
  V ax{}, az{};
  V mu_max{};   // max_b |h u_ab . r_ab / (r^2 + eta^2)| (Monaghan & Kos 1999 time step)
};

// Momentum (seed eq. 8): du_a/dt = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab) grad_a W_ab
// + viscous terms (+ walls and g, added by the caller). Adds the pairs (a, j), j in [b, e), to s.
template <class K, class Visc, class V>
[[gnu::always_inline]] inline void add_momentum_range(const K& kernel, const Visc& visc, const PairFields& f,
                               const GathererBlock<V>& a, std::uint32_t b, std::uint32_t e,
                               double support2, double h, double eta2, MomentumBlockSums<V>& s) {
  const V min_r = splat_of<V>(kernel.min_r_m());
  for (std::uint32_t j = b; j < e; ++j) {
    const V dx = narrow_to<V>(a.x - f.x[j]), dz = narrow_to<V>(a.z - f.z[j]);
    const V r2 = dx * dx + dz * dz;
    const auto in = r2 < support2;
    if (!any_lane(in)) continue;   // no lane reaches j: every term below would add exact zeros
    const double m = f.mass[j];
    // One division for 1/r, 1/(r^2 + eta^2) and 1/(rho_a + rho_b): inv = 1/(r s t).
    const V r = max_of(sqrt_of(r2), min_r);
    const V s2 = r2 + eta2, t = a.rho + f.rho[j];
    const V inv = reciprocal_of(r * s2 * t);
    const V inv_s = inv * r * t;
    const V F = select(in, kernel.grad_factor_at(r, inv * s2 * t), V{});
    const V dux = a.u - f.u[j], duz = a.w - f.w[j];
    const V vr = dux * dx + duz * dz;
    V pres = a.p_over_rho2 + f.p_over_rho2[j];
    if constexpr (std::is_same_v<Visc, ArtificialViscosity>) {
      pres += visc.pi_term(vr, inv_s, inv * r * s2);
    }
    const V coef = -m * pres * F;
    s.ax += coef * dx;
    s.az += coef * dz;
    if constexpr (std::is_same_v<Visc, LaminarViscosity>) {
      const V lam = visc.velocity_factor(splat_of<V>(m), r2, F, inv * r);
      s.ax += lam * dux;
      s.az += lam * duz;
    }
    if constexpr (std::is_same_v<Visc, SpsViscosity>) {
      const V lam = visc.laminar.velocity_factor(splat_of<V>(m), r2, F, inv * r);
      const V sxx = a.sps_xx + double(f.sps_xx[j]);
      const V sxz = a.sps_xz + double(f.sps_xz[j]);
      const V szz = a.sps_zz + double(f.sps_zz[j]);
      const V mF = m * F;
      s.ax += lam * dux + mF * (sxx * dx + sxz * dz);
      s.az += lam * duz + mF * (sxz * dx + szz * dz);
    }
    const V mu = select(in, abs_of(h * vr * inv_s), V{});
    s.mu_max = max_of(s.mu_max, mu);
  }
}

}  // namespace coflume::sph

#pragma GCC diagnostic pop
