#pragma once
// The rate passes of evaluate_rates (sph/core/rate_evaluation.hpp) as templates on the kernel, for
// the three translation units that instantiate them, one per kernel
// (rate_passes_{quadratic,cubic_spline,wendland_c2}.cpp): each instantiates every option's loops
// for four and eight double lanes and eight float lanes, and one unit holding them all was the
// longest step of the build (docs/performance_sph.md, "Build time"). Only those units and
// rate_evaluation.cpp include this header.

#include "sph/core/adami_wall_pass.hpp"
#include "sph/core/mdbc_wall_pass.hpp"
#include "sph/core/band_cursor.hpp"
#include "sph/core/block_sums.hpp"
#include "sph/core/gradient_correction.hpp"
#include "sph/core/repulsive_wall_terms.hpp"
#include "sph/core/rate_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

// The column functions take and return vectors only inside these units, and the AVX-512 ones are
// called only where the CPU has AVX-512: g++'s ABI note does not apply (-Wno-psabi, sph/CMakeLists.txt).

namespace coflume::sph {

// The rates with kernel K: density pass, wall pressures, momentum pass, XSPH (evaluate_rates, after
// the equation of state). Defined in the kernel's own unit.
TimeStepLimits evaluate_rates_with(const RateModel& model, const QuadraticKernel& kernel,
                                   const NeighbourLists& lists, ParticleStore& particles);
TimeStepLimits evaluate_rates_with(const RateModel& model, const CubicSplineKernel& kernel,
                                   const NeighbourLists& lists, ParticleStore& particles);
TimeStepLimits evaluate_rates_with(const RateModel& model, const WendlandC2Kernel& kernel,
                                   const NeighbourLists& lists, ParticleStore& particles);

namespace rate_passes {

inline Gatherer gatherer_of(const ParticleStore& ps, std::size_t i) {
  return Gatherer{ps.x[i], ps.z[i], ps.u[i], ps.w[i], ps.rho[i], ps.p_over_rho2[i]};
}

// Lowest and highest z of the first n gatherers from i0 (z is only nearly sorted between sorts).
[[gnu::always_inline]] inline void z_range(const double* z, std::uint32_t i0, std::uint32_t n, double& z_lo,
                    double& z_hi) {
  z_lo = z[i0];
  z_hi = z[i0];
  for (std::uint32_t k = 1; k < n; ++k) {
    z_lo = std::min(z_lo, z[i0 + k]);
    z_hi = std::max(z_hi, z[i0 + k]);
  }
}

// What one column of a pass needs (read-only; the results go to ps).
template <class K>
struct PassContext {
  const RateModel& m;
  const K& kernel;
  const PairFields f;
  ParticleStore& ps;
  const std::uint32_t* fs;   // fluid cell starts
  const std::uint32_t* bs;   // boundary cell starts
  double support, support2;
  bool boundary_in_sums;      // the boundary particles take part in the sums (RateModel::boundary_in_sums)
  bool boundary_continuity;   // and gather a continuity sum of their own (dynamic boundaries)
  bool boundary_in_delta;     // and take part in delta-SPH's diffusion (Adami walls, mDBC; walls.delta_sph_across_wall)
  bool continuity_at_wall_velocity;   // the continuity sum takes them at the wall's motion (walls.continuity_velocity)
  WallMotion wall_motion;             // which is this

  PassContext(const RateModel& model, const K& k, const NeighbourLists& lists, ParticleStore& p)
      : m(model), kernel(k), f(pair_fields(p)), ps(p), fs(lists.fluid->start.data()),
        bs(lists.boundary->start.data()), support(k.support_m()),
        support2(k.support_m() * k.support_m()), boundary_in_sums(model.boundary_in_sums()),
        boundary_continuity(model.dynamic_boundary.has_value()),
        boundary_in_delta(model.adami_walls && model.adami_walls->delta_sph_across_wall),
        continuity_at_wall_velocity(model.adami_walls && model.adami_walls->continuity_at_wall_velocity),
        wall_motion{p.role.data(), model.adami_walls ? &*model.adami_walls : nullptr} {}
};

// Density pass, one gatherer column: continuity for fluid (and dynamic boundary) particles; SPS
// stress from the velocity gradient; delta-SPH between fluid particles; with kCorrection the kernel
// gradient correction L_a of every fluid particle from the same pairs (M from the fluid neighbours
// and, with dynamic boundaries, the boundary particles, which take part in the sums;
// sph/core/gradient_correction.hpp). Blocks of V's lane count consecutive gatherers
// (sph/core/block_sums.hpp). Always inlined, so that the AVX-512 wrapper below compiles it with
// 512-bit instructions.
template <class V, class K, bool kSps, bool kDelta, bool kCorrection>
[[gnu::always_inline]] inline void density_column(const PassContext<K>& c, int col) {
  constexpr std::uint32_t kBlock = kLaneCount<V>;
  const CellGrid& grid = c.m.grid;
  const PairFields& f = c.f;
  ParticleStore& ps = c.ps;
  const double support = c.support, support2 = c.support2;
  const DeltaSph delta = c.m.delta_sph.value_or(DeltaSph{});
  const SpsViscosity* sps = std::get_if<SpsViscosity>(&c.m.viscosity);
  ColumnCursors fluid(grid, c.fs, col), boundary(grid, c.bs, col);
  const std::uint32_t begin = c.fs[col * grid.rows], end = c.fs[(col + 1) * grid.rows];
  for (std::uint32_t i0 = begin; i0 < end; i0 += kBlock) {
    const std::uint32_t n = std::min(kBlock, end - i0);
    const GathererBlock<V> a = gatherer_block<V>(f, i0, false);
    double z_lo, z_hi;
    z_range(f.z, i0, n, z_lo, z_hi);
    DensityBlockSums<V> sum;
    fluid.visit_band(f.z, z_lo - support, z_hi + support, [&](std::uint32_t b, std::uint32_t e) {
      add_density_range<K, kSps, kDelta, V, kCorrection>(c.kernel, f, a, b, e, support2, delta, sum);
    });
    if (c.boundary_in_sums) {
      // Adami walls carry the fluid's density extrapolated to them, so delta-SPH diffuses across the
      // wall as in the bulk (a wall-normal density gradient, the stagnation pressure of an impact,
      // is kept; fluid alone would diffuse it flat); dynamic boundaries' densities are their own.
      boundary.visit_band(f.z, z_lo - support, z_hi + support,
                          [&](std::uint32_t b, std::uint32_t e) {
                            const auto add = [&]<bool kDeltaHere, bool kWall>() {
                              add_density_range<K, kSps, kDeltaHere, V, kCorrection, kWall>(
                                  c.kernel, f, a, b, e, support2, delta, sum, c.wall_motion);
                            };
                            if (c.boundary_in_delta) {
                              if (c.continuity_at_wall_velocity) add.template operator()<kDelta, true>();
                              else add.template operator()<kDelta, false>();
                            } else {
                              if (c.continuity_at_wall_velocity) add.template operator()<false, true>();
                              else add.template operator()<false, false>();
                            }
                          });
    }
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t i = i0 + k;
      ps.drho[i] = static_cast<float>(sum.drho[k]);
      if constexpr (kSps) {
        const SpsStress st =
            sps->stress(sum.dudx[k], sum.dudz[k], sum.dwdx[k], sum.dwdz[k], ps.rho[i]);
        ps.sps_xx[i] = static_cast<float>(st.xx);
        ps.sps_xz[i] = static_cast<float>(st.xz);
        ps.sps_zz[i] = static_cast<float>(st.zz);
      }
      if constexpr (kCorrection) {
        const Symmetric2 l = blended_correction({sum.mxx[k], sum.mxz[k], sum.mzz[k]});
        ps.kgc_xx[i] = static_cast<float>(l.xx);
        ps.kgc_xz[i] = static_cast<float>(l.xz);
        ps.kgc_zz[i] = static_cast<float>(l.zz);
      }
    }
  }
  if (c.boundary_continuity) {
    // Dynamic boundary particles: continuity summed over fluid neighbours (Crespo et al. 2007).
    ColumnCursors fluid_of_boundary(grid, c.fs, col);
    const std::uint32_t bb = c.bs[col * grid.rows], be = c.bs[(col + 1) * grid.rows];
    for (std::uint32_t i0 = bb; i0 < be; i0 += kBlock) {
      const std::uint32_t n = std::min(kBlock, be - i0);
      const GathererBlock<V> a = gatherer_block<V>(f, i0, false);
      double z_lo, z_hi;
      z_range(f.z, i0, n, z_lo, z_hi);
      DensityBlockSums<V> sum;
      fluid_of_boundary.visit_band(f.z, z_lo - support, z_hi + support,
                                   [&](std::uint32_t b, std::uint32_t e) {
                                     add_density_range<K, false, false>(c.kernel, f, a, b, e,
                                                                        support2, delta, sum);
                                   });
      for (std::uint32_t k = 0; k < n; ++k) ps.drho[i0 + k] = static_cast<float>(sum.drho[k]);
    }
  }
}

// The time-step limits over some particles (min of each).
struct DtLimits {
  double force_s = std::numeric_limits<double>::infinity();
  double sound_s = std::numeric_limits<double>::infinity();
};

// Momentum pass, one gatherer column of fluid particles, with walls and gravity.
template <class V, class K, class Visc>
[[gnu::always_inline]] inline void momentum_column(const PassContext<K>& c, const Visc& visc,
                                                   int col, DtLimits& dt) {
  constexpr std::uint32_t kBlock = kLaneCount<V>;
  const CellGrid& grid = c.m.grid;
  const PairFields& f = c.f;
  ParticleStore& ps = c.ps;
  const double support = c.support, support2 = c.support2;
  const double h = c.m.h_m, eta2 = c.m.eta2_m2, g = c.m.gravity_m_s2;
  const bool sps = std::is_same_v<Visc, SpsViscosity>;
  const RepulsiveWalls* walls = c.m.repulsive_walls ? &*c.m.repulsive_walls : nullptr;
  const TaitEquationOfState& eos = c.m.eos;
  ColumnCursors fluid(grid, c.fs, col), boundary(grid, c.bs, col);
  const std::uint32_t begin = c.fs[col * grid.rows], end = c.fs[(col + 1) * grid.rows];
  int cell = col * grid.rows;   // the cell of gatherer i (walked along with i)
  for (std::uint32_t i0 = begin; i0 < end; i0 += kBlock) {
    const std::uint32_t n = std::min(kBlock, end - i0);
    const GathererBlock<V> a = gatherer_block<V>(f, i0, sps);
    double z_lo, z_hi;
    z_range(f.z, i0, n, z_lo, z_hi);
    MomentumBlockSums<V> sum;
    fluid.visit_band(f.z, z_lo - support, z_hi + support, [&](std::uint32_t b, std::uint32_t e) {
      add_momentum_range<K, Visc>(c.kernel, visc, f, a, b, e, support2, h, eta2, sum);
    });
    if (c.boundary_in_sums) {
      boundary.visit_band(f.z, z_lo - support, z_hi + support,
                          [&](std::uint32_t b, std::uint32_t e) {
                            add_momentum_range<K, Visc>(c.kernel, visc, f, a, b, e, support2, h,
                                                        eta2, sum);
                          });
    }
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t i = i0 + k;
      while (c.fs[cell + 1] <= i) ++cell;
      double ax = sum.ax[k], az = sum.az[k];
      if (c.m.gradient_correction) {
        const double lxx = ps.kgc_xx[i], lxz = ps.kgc_xz[i], lzz = ps.kgc_zz[i];
        const double cx = lxx * ax + lxz * az;
        az = lxz * ax + lzz * az;
        ax = cx;
      }
      const double c_a = eos.sound_speed_m_s(ps.rho[i]);
      if (walls != nullptr) {
        add_repulsive_wall_terms(*walls, c.kernel, grid, c.bs, col, cell - col * grid.rows, support2, g,
                                 eos, c_a, i, ps, ax, az);
      }
      if (c.m.adami_walls) {
        add_adami_guard(*c.m.adami_walls, grid, c.bs, col, cell - col * grid.rows, i, ps, ax, az);
      }
      az -= g;
      ps.ax[i] = static_cast<float>(ax);
      ps.az[i] = static_cast<float>(az);
      const double a_mag = std::sqrt(ax * ax + az * az);
      dt.force_s = std::min(dt.force_s, std::sqrt(h / std::max(a_mag, 1e-300)));
      dt.sound_s = std::min(dt.sound_s, h / (c_a + sum.mu_max[k]));
    }
  }
}

// The same columns with eight lanes, compiled for AVX-512 (called only where the CPU has it, see
// cpu_has_avx512). Only these two functions carry the target attribute; everything they call is
// inlined into them or is ordinary (AVX2) code, so no AVX-512 instruction leaks into the rest.
template <class K, bool kSps, bool kDelta, bool kCorrection>
[[gnu::target("avx512f,avx512dq,avx512vl,avx512bw,avx512cd"), gnu::noinline]] void
density_column_avx512(const PassContext<K>& c, int col) {
  density_column<Lanes8, K, kSps, kDelta, kCorrection>(c, col);
}
template <class K, class Visc>
[[gnu::target("avx512f,avx512dq,avx512vl,avx512bw,avx512cd"), gnu::noinline]] void
momentum_column_avx512(const PassContext<K>& c, const Visc& visc, int col, DtLimits& dt) {
  momentum_column<Lanes8, K, Visc>(c, visc, col, dt);
}

template <class K, bool kSps, bool kDelta, bool kCorrection>
void density_pass(const RateModel& m, const K& kernel, const NeighbourLists& lists,
                  ParticleStore& ps) {
  const PassContext<K> c(m, kernel, lists, ps);
  const bool wide = m.lanes == LaneWidth::avx512;
  const ThreadSplit& split = *lists.split;
  for_each_share(split, [&](int t) {
    for (int col = split.column_start[t]; col < split.column_start[t + 1]; ++col) {
      if (m.float_pairs) density_column<FloatLanes8, K, kSps, kDelta, kCorrection>(c, col);
      else if (wide) density_column_avx512<K, kSps, kDelta, kCorrection>(c, col);
      else density_column<Lanes, K, kSps, kDelta, kCorrection>(c, col);
    }
  });
}

// The density pass with its options as template arguments.
template <class K, bool kSps, bool kDelta>
void density_pass_for(const RateModel& m, const K& kernel, const NeighbourLists& lists,
                      ParticleStore& ps) {
  if (m.gradient_correction) density_pass<K, kSps, kDelta, true>(m, kernel, lists, ps);
  else density_pass<K, kSps, kDelta, false>(m, kernel, lists, ps);
}

template <class K, class Visc>
TimeStepLimits momentum_pass(const RateModel& m, const K& kernel, const Visc& visc,
                             const NeighbourLists& lists, ParticleStore& ps) {
  const PassContext<K> c(m, kernel, lists, ps);
  const bool wide = m.lanes == LaneWidth::avx512;
  const ThreadSplit& split = *lists.split;
  double dt_force = std::numeric_limits<double>::infinity();
  double dt_sound = std::numeric_limits<double>::infinity();
  for_each_share(split, [&](int t) {
    DtLimits dt;   // the share's minima (a minimum is the same in any order)
    for (int col = split.column_start[t]; col < split.column_start[t + 1]; ++col) {
      if (m.float_pairs) momentum_column<FloatLanes8, K, Visc>(c, visc, col, dt);
      else if (wide) momentum_column_avx512<K, Visc>(c, visc, col, dt);
      else momentum_column<Lanes, K, Visc>(c, visc, col, dt);
    }
#pragma omp critical(coflume_momentum_dt)
    {
      dt_force = std::min(dt_force, dt.force_s);
      dt_sound = std::min(dt_sound, dt.sound_s);
    }
  });
  return {dt_force, dt_sound};
}

template <class K>
void xsph_pass(const RateModel& m, const K& kernel, const NeighbourLists& lists,
               ParticleStore& ps) {
  const PairFields f = pair_fields(ps);
  const CellGrid& grid = m.grid;
  const std::uint32_t* fs = lists.fluid->start.data();
  const double support2 = kernel.support_m() * kernel.support_m();
  const Xsph xsph = *m.xsph;
  for_each_particle_by_cell(*lists.split, grid, fs, [&](int col, int row, std::uint32_t i) {
    const Gatherer a = gatherer_of(ps, i);
    XsphSums sum;
    for_each_neighbour_range(grid, fs, col, row, [&](std::uint32_t b, std::uint32_t e, int) {
      const XsphSums s = xsph_range<K>(kernel, xsph, f, a, b, e, support2);
      sum.du += s.du;
      sum.dw += s.dw;
    });
    ps.xsph_u[i] = static_cast<float>(sum.du);
    ps.xsph_w[i] = static_cast<float>(sum.dw);
  });
}


// The passes after the equation of state, for kernel K (what each kernel's unit instantiates).
template <class K>
TimeStepLimits evaluate_after_equation_of_state(const RateModel& model, const K& kernel,
                                                const NeighbourLists& lists, ParticleStore& ps) {
  const bool sps = std::holds_alternative<SpsViscosity>(model.viscosity);
  const bool delta = model.delta_sph.has_value();
  // The boundary's state first.
  if (model.mdbc_walls) mdbc_wall_pass(model, kernel, lists, ps);
  else if (model.adami_walls) adami_wall_pass(model, kernel, lists, ps);
  if (sps && delta) density_pass_for<K, true, true>(model, kernel, lists, ps);
  else if (sps) density_pass_for<K, true, false>(model, kernel, lists, ps);
  else if (delta) density_pass_for<K, false, true>(model, kernel, lists, ps);
  else density_pass_for<K, false, false>(model, kernel, lists, ps);
  if (model.repulsive_walls && model.repulsive_walls->pressure_term) wall_pressure_pass(model, kernel, lists, ps);
  const TimeStepLimits limits = std::visit(
      [&](const auto& visc) {
        using V = std::decay_t<decltype(visc)>;
        return momentum_pass<K, V>(model, kernel, visc, lists, ps);
      },
      model.viscosity);
  if (model.xsph) xsph_pass(model, kernel, lists, ps);
  return limits;
}

}  // namespace rate_passes
}  // namespace coflume::sph

