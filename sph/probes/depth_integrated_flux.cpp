#include "sph/probes/depth_integrated_flux.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace coflume::sph {

namespace {

// sum_b V_b f_b w(x - x_b) over the fluid particles of the strip |x - x_b| < R, z_b in [z_bottom, z_top]:
// the strip is visited as circles of radius R sqrt(5)/2 centred every R along the line, each particle
// counted from the centre whose band [z_j - R/2, z_j + R/2) holds it.
template <class F>
double strip_sum(const ProbeContext& c, double x_m, double z_bottom_m, double z_top_m, const F& f) {
  validate_context(c, "depth-integrated flux");
  const ParticleView& p = c.particles;
  const double r = flux_smoothing_over_d0 * c.d0_m;
  const double reach = r * std::sqrt(1.25);
  double sum = 0.0;
  for (double zc = z_bottom_m + 0.5 * r; zc - 0.5 * r <= z_top_m; zc += r) {
    c.neighbours(Vec2(x_m, zc), reach, [&](std::size_t b, double) {
      if (p.role[b] != ParticleRole::fluid) return;
      const double zb = p.z[b];
      if (zb < zc - 0.5 * r || zb >= zc + 0.5 * r || zb < z_bottom_m || zb > z_top_m) return;
      const double s = x_m - p.x[b];
      if (std::abs(s) >= r) return;
      const double w = (1.0 + std::cos(std::numbers::pi * s / r)) / (2.0 * r);
      sum += p.mass[b] / p.rho[b] * f(b) * w;
    });
  }
  return sum;
}

}  // namespace

double depth_integrated_flux_m2_per_s(const ProbeContext& c, double x_m, double z_bottom_m, double z_top_m) {
  return strip_sum(c, x_m, z_bottom_m, z_top_m, [&](std::size_t b) { return c.particles.u[b]; });
}

double depth_integrated_volume_m(const ProbeContext& c, double x_m, double z_bottom_m, double z_top_m) {
  return strip_sum(c, x_m, z_bottom_m, z_top_m, [](std::size_t) { return 1.0; });
}

void validate(const DepthIntegratedFluxSpec& s) {
  if (!(s.z_top_m > s.z_bottom_m))
    throw std::invalid_argument("probe '" + s.name + "': depth_integrated_flux needs z_top_m > z_bottom_m");
}

double evaluate(const DepthIntegratedFluxSpec& s, const ProbeContext& c) {
  return depth_integrated_flux_m2_per_s(c, s.x_m, s.z_bottom_m, s.z_top_m);
}

}  // namespace coflume::sph
