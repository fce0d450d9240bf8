#pragma once
// Modified dynamic boundary condition, mDBC (English, Dominguez, Vacondio, Crespo, Stansby, Lind,
// Chiapponi & Gomez-Gesteira 2022, Comp. Part. Mech. 9, 1-15): the layered boundary particles of
// adami_walls (their geometry, slip and guard: sph/physics/adami_walls.hpp) take their density from
// the fluid at a ghost node, the boundary particle's mirror image across the wall line,
//   r_g = r_b + 2 d_b n_b        (d_b: depth behind the line, SeedParticle::wall_depth_m),
// where a first-order consistent interpolation over the fluid particles f (Liu & Liu 2006) gives the
// density and its gradient, the 3 x 3 system A [rho_g, d rho/dx, d rho/dz]^T = s with
//   A = sum_f V_f [ W      x_gf W      z_gf W    ]        s = sum_f m_f [ W    ]
//                 [ W_x    x_gf W_x    z_gf W_x  ]                      [ W_x  ]
//                 [ W_z    x_gf W_z    z_gf W_z  ]                      [ W_z  ]
// V_f = m_f / rho_f, (x_gf, z_gf) = r_f - r_g, W = W(|r_f - r_g|), (W_x, W_z) its gradient in r_f.
// (The rows are the Taylor expansion rho_f = rho_g + (r_f - r_g) . grad rho_g weighted by V_f W and
// V_f grad W, so a density linear in space is reproduced exactly.) The boundary particle takes the
// density extrapolated linearly from its ghost node,
//   rho_b = rho_g + (r_b - r_g) . grad rho_g,
// and its pressure from the equation of state. Where A is near-singular, |det A| < 1e-3 (det A is
// dimensionless, about -1 for a full support: the fluid on one side of the ghost only, a thin sheet),
// the zeroth-order value rho_b = sum m_f W / sum V_f W stands; with no fluid in the support, rho0.
// rho_b is kept >= rho0 (p_b >= 0, the wall pushes, never pulls, as adami_walls), and its pressure
// at most the largest fluid pressure in the ghost's support plus the head of gravity and wall
// acceleration from there to the particle,
//   p_b <= max(max_f p_f, 0) + rho_max [ max(0, (g - a_w) . (r_b - r_g)) + |g - a_w| 2h ]
// (pressure_cap), the hydrostatic bound the linear extrapolation meets wherever the fluid's pressure
// is smooth: the 2h term covers the fluid particle holding the largest pressure being anywhere in the
// support. The cap acts where the support is a splash, a few scattered particles whose fitted gradient
// extrapolated over 2 d_b (up to 5 d0 at the deepest layer, and through the corner at a convex
// vertex) gave boundary pressures of MPa and shot fluid off the LNEC crest corner. The velocity is the
// fluid's Shepard average at the ghost node, mirrored as adami_walls mirrors it (free or no slip).
// Unlike adami_walls no hydrostatic or wall-acceleration term enters: the density gradient at the
// ghost node carries the fluid's pressure gradient, whatever drives it (gravity, the paddle).
// The pass: mdbc_wall_pass (sph/core/mdbc_wall_pass.hpp).

#include "sph/fluid_setup.hpp"
#include "sph/physics/adami_walls.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <string>
#include <vector>

namespace coflume::sph {

struct MdbcWalls {
  static constexpr const char* kName = "mdbc_walls";
  static constexpr double kDeterminantLimit = 1.0e-3;

  // The ghost node's offset from its boundary particle, 2 d_b n_b, by particle id (0 for fluid):
  // fixed by the geometry, so it moves with the paddle and needs no place in a checkpoint.
  std::vector<double> ghost_dx_by_id, ghost_dz_by_id;

  static MdbcWalls from_setup(const FluidSetup& setup) {
    MdbcWalls m;
    m.ghost_dx_by_id.assign(setup.particles.size(), 0.0);
    m.ghost_dz_by_id.assign(setup.particles.size(), 0.0);
    for (std::size_t k = 0; k < setup.particles.size(); ++k) {
      const SeedParticle& sp = setup.particles[k];
      if (sp.role == ParticleRole::fluid) continue;
      const Vec2 n = sp.normal.normalized();
      m.ghost_dx_by_id[k] = 2.0 * sp.wall_depth_m * n.x();
      m.ghost_dz_by_id[k] = 2.0 * sp.wall_depth_m * n.y();
    }
    return m;
  }

  // The sums over the fluid at one ghost node.
  struct Sums {
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    double u = 0.0, w = 0.0;   // sum V_f u_f W, sum V_f w_f W
    double p_max = 0.0;        // max(max_f p_f, 0)
    double rho_max = 0.0;      // max_f rho_f

    // Fluid particle of mass m, density rho and velocity (u, w) at r_f - r_g = (dx, dz), with kernel
    // value wk and gradient (gx, gz) in r_f.
    void add(double m, double rho, double p, double u_f, double w_f, double dx, double dz, double wk, double gx,
             double gz) {
      const double v = m / rho;
      p_max = p > p_max ? p : p_max;
      rho_max = rho > rho_max ? rho : rho_max;
      const double vw = v * wk, vgx = v * gx, vgz = v * gz;
      a(0, 0) += vw;  a(0, 1) += dx * vw;  a(0, 2) += dz * vw;
      a(1, 0) += vgx; a(1, 1) += dx * vgx; a(1, 2) += dz * vgx;
      a(2, 0) += vgz; a(2, 1) += dx * vgz; a(2, 2) += dz * vgz;
      s(0) += m * wk;
      s(1) += m * gx;
      s(2) += m * gz;
      u += u_f * vw;
      w += w_f * vw;
    }
  };

  // rho_b from the sums at its ghost node, (bx, bz) = r_b - r_g, before the pressure cap.
  static double boundary_density(const Sums& sums, double bx, double bz, double rho0) {
    if (!(sums.a(0, 0) > 0.0)) return rho0;
    double rho = sums.s(0) / sums.a(0, 0);
    const double det = sums.a.determinant();
    if (std::abs(det) >= kDeterminantLimit) {
      const Eigen::Vector3d g = sums.a.inverse() * sums.s;
      rho = g(0) + bx * g(1) + bz * g(2);
    }
    return std::isfinite(rho) && rho > rho0 ? rho : rho0;
  }

  // The largest pressure p_b may take (see the header): (bx, bz) = r_b - r_g, (gx, gz) = g - a_w
  // ((-a_x, -g) for a paddle particle), support_m = 2h.
  static double pressure_cap(const Sums& sums, double bx, double bz, double gx, double gz, double support_m) {
    const double head = gx * bx + gz * bz;
    return sums.p_max + sums.rho_max * ((head > 0.0 ? head : 0.0) + std::hypot(gx, gz) * support_m);
  }

  // The boundary particle's density and pressure: boundary_density under the pressure cap, for the
  // equation of state eos (p from rho) and its inverse walls.density_of.
  struct State {
    double rho_kg_m3, p_pa;
  };
  template <class Eos>
  static State boundary_state(const Sums& sums, double bx, double bz, double gx, double gz, double support_m,
                              const Eos& eos, const AdamiWalls& walls) {
    const double rho = boundary_density(sums, bx, bz, walls.rho0_kg_m3), p = eos.pressure_pa(rho);
    const double cap = pressure_cap(sums, bx, bz, gx, gz, support_m);
    return p > cap ? State{walls.density_of(cap), cap} : State{rho, p};
  }
};

// The wall models that lay boundary layers behind the wall line and fill them with the fluid's
// state at every evaluation: adami_walls and mdbc_walls (sph/setup/boundary_particles.cpp).
inline bool lays_wall_layers(const std::string& walls_name) {
  return walls_name == AdamiWalls::kName || walls_name == MdbcWalls::kName;
}

}  // namespace coflume::sph
