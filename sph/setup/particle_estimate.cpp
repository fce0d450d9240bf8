#include "sph/setup/particle_estimate.hpp"

#include "sph/setup/boundary_particles.hpp"
#include "sph/setup/polygon_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace coflume::sph {
namespace {

// The part of a polygon with z <= level (Sutherland-Hodgman against one half-plane).
std::vector<Vec2> clip_below(const std::vector<Vec2>& polygon, double level_m) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec2& a = polygon[k];
    const Vec2& b = polygon[(k + 1) % polygon.size()];
    const bool a_in = a.y() <= level_m, b_in = b.y() <= level_m;
    if (a_in) out.push_back(a);
    if (a_in != b_in) out.push_back(a + (level_m - a.y()) / (b.y() - a.y()) * (b - a));
  }
  return out;
}

double fill_bound(const FillRegion& fill, double d0_m) {
  const std::vector<Vec2> p = clip_below(fill.polygon, fill.fill_level_m);
  if (p.size() < 3) return 0.0;
  double perimeter = 0.0;
  Vec2 lo = p[0], hi = p[0];
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2& a = p[k];
    const Vec2& b = p[(k + 1) % p.size()];
    perimeter += (b - a).norm();
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(a);
  }
  const double by_area = std::abs(signed_area(p)) / (d0_m * d0_m) + perimeter / d0_m + 1.0;
  const double by_box = (std::floor((hi.x() - lo.x()) / d0_m) + 1.0) * (std::floor((hi.y() - lo.y()) / d0_m) + 1.0);
  return std::min(by_area, by_box);
}

}  // namespace

ParticleEstimate estimate_particles(const Geometry& geometry, double d0_m, const PhysicsConfig& physics) {
  ParticleEstimate e;
  for (const FillRegion& fill : geometry.fills) e.fluid += fill_bound(fill, d0_m);
  const double spacing_m = physics.walls.spacing_coef * d0_m;
  const int layers = boundary_layers(physics, d0_m);
  const double first_offset_m = first_layer_offset_m(physics, d0_m);
  for (const WallPolyline& wall : geometry.walls) {
    validate_wall(wall);
    e.boundary += count_wall_particles(resampled_wall(wall, spacing_m), spacing_m, layers, d0_m, first_offset_m);
  }
  if (geometry.paddle.present) e.boundary += count_paddle_particles(geometry.paddle, spacing_m, layers);
  return e;
}

}  // namespace coflume::sph
