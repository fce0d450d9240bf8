#include "sph/setup/boundary_particles.hpp"

#include "sph/physics/mdbc_walls.hpp"
#include "sph/setup/polygon_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace coflume::sph {
namespace {

// Below this norm the sum of two adjacent unit normals is taken as zero: the polyline turns back.
constexpr double doubled_back_tolerance = 1.0e-9;

bool is_closed(const WallPolyline& wall) { return wall.points.size() > 2 && wall.points.front() == wall.points.back(); }

// The intervals of a segment: its length over the spacing, rounded half away from zero, at least one.
// In double for the estimates (no int to overflow); the builder takes it as an int once the estimate
// has bounded the particle count.
double intervals_counted(double length_m, double spacing_m) { return std::max(1.0, std::round(length_m / spacing_m)); }
int intervals_for(double length_m, double spacing_m) { return static_cast<int>(intervals_counted(length_m, spacing_m)); }

// Unit normal at every vertex of the polyline (averaged at interior vertices and at the join of a
// closed polyline) and the mitre factor 1 / (n_vertex . n_segment) that keeps offset layers parallel.
struct VertexNormals {
  std::vector<Vec2> normal;
  std::vector<double> mitre;
};

VertexNormals vertex_normals(const WallPolyline& wall) {
  const auto& p = wall.points;
  const std::size_t segments = p.size() - 1;
  std::vector<Vec2> segment_normal(segments);
  for (std::size_t s = 0; s < segments; ++s) segment_normal[s] = left_unit_normal(p[s], p[s + 1]);
  const bool closed = is_closed(wall);
  VertexNormals v{std::vector<Vec2>(p.size()), std::vector<double>(p.size(), 1.0)};
  for (std::size_t k = 0; k < p.size(); ++k) {
    const bool has_before = k > 0 || closed;
    const bool has_after = k < segments || closed;
    const Vec2 before = has_before ? segment_normal[k > 0 ? k - 1 : segments - 1] : Vec2::Zero();
    const Vec2 after = has_after ? segment_normal[k < segments ? k : 0] : Vec2::Zero();
    if (has_before && has_after) {
      const Vec2 sum = before + after;
      if (sum.norm() < doubled_back_tolerance) {
        throw std::invalid_argument("wall '" + wall.name + "': the polyline doubles back on itself at point " +
                                    std::to_string(k) + " (the averaged normal is zero)");
      }
      v.normal[k] = sum.normalized();
      v.mitre[k] = 1.0 / v.normal[k].dot(after);
    } else {
      v.normal[k] = has_before ? before : after;
    }
  }
  return v;
}

}  // namespace

void validate_wall(const WallPolyline& wall) {
  if (wall.points.size() < 2) {
    throw std::invalid_argument("wall '" + wall.name + "': needs at least 2 points, got " +
                                std::to_string(wall.points.size()));
  }
  for (std::size_t k = 0; k + 1 < wall.points.size(); ++k) {
    if (wall.points[k] == wall.points[k + 1]) {
      throw std::invalid_argument("wall '" + wall.name + "': zero-length segment between points " + std::to_string(k) +
                                  " and " + std::to_string(k + 1));
    }
  }
  (void)vertex_normals(wall);  // throws on a polyline that doubles back
}

int boundary_layers(const PhysicsConfig& physics, double d0_m) {
  if (!lays_wall_layers(physics.walls.name)) return physics.walls.layers;
  const double support_m = 2.0 * physics.kernel.h_coef * std::sqrt(2.0) * d0_m;   // 2h, every kernel
  return std::max(physics.walls.layers, AdamiWalls::layers_to_fill_support(support_m, d0_m));
}

double first_layer_offset_m(const PhysicsConfig& physics, double d0_m) {
  return lays_wall_layers(physics.walls.name) ? AdamiWalls::kFirstLayerOffsetInD0 * d0_m : 0.0;
}

WallPolyline resampled_wall(const WallPolyline& wall, double spacing_m) {
  const auto& p = wall.points;
  WallPolyline out{wall.name, {p.front()}};
  auto& q = out.points;
  const auto straight_on = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    const Vec2 u = b - a, v = c - b;
    const double cross = u.x() * v.y() - u.y() * v.x();
    return u.dot(v) > 0.0 && std::abs(cross) <= 1e-9 * u.norm() * v.norm();
  };
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    if ((p[k] - q.back()).norm() < spacing_m) continue;
    if (straight_on(q.back(), p[k], p[k + 1])) continue;
    q.push_back(p[k]);
  }
  if (q.size() > 1 && (p.back() - q.back()).norm() < spacing_m) q.pop_back();
  q.push_back(p.back());
  // A closed wall whose ring collapsed to fewer than three distinct points keeps its drawing.
  if (is_closed(wall) && q.size() < 4) return wall;
  return out;
}

namespace {
// The wall's layer polyline `offset_m` behind it, mitred at the vertices (append_wall_particles).
std::vector<Vec2> offset_polyline(const WallPolyline& wall, const VertexNormals& vn, double offset_m) {
  std::vector<Vec2> q(wall.points.size());
  for (std::size_t k = 0; k < q.size(); ++k) q[k] = wall.points[k] - offset_m * vn.mitre[k] * vn.normal[k];
  return q;
}
}  // namespace

double count_wall_particles(const WallPolyline& wall, double spacing_m, int layers, double d0_m,
                            double first_offset_m) {
  validate_wall(wall);
  const VertexNormals vn = vertex_normals(wall);
  const auto& p = wall.points;
  double count = 0.0;
  for (int layer = 0; layer < layers; ++layer) {
    const std::vector<Vec2> q = offset_polyline(wall, vn, first_offset_m + layer * d0_m);
    for (std::size_t s = 0; s + 1 < p.size(); ++s)
      if ((q[s + 1] - q[s]).dot(p[s + 1] - p[s]) > 0.0) count += intervals_counted((q[s + 1] - q[s]).norm(), spacing_m);
    if (!is_closed(wall)) count += 1.0;
  }
  return count;
}

double count_paddle_particles(const PaddleSpec& paddle, double spacing_m, int layers) {
  return layers * (intervals_counted(paddle.z_top_m - paddle.z_bottom_m, spacing_m) + 1.0);
}

void append_wall_particles(const WallPolyline& wall, double spacing_m, int layers, double d0_m,
                           double first_offset_m, double rho0_kg_m3, std::uint16_t structure,
                           std::vector<SeedParticle>& out, std::vector<double>* depths_m) {
  validate_wall(wall);
  const VertexNormals vn = vertex_normals(wall);
  const auto& p = wall.points;
  const std::size_t segments = p.size() - 1;
  const bool closed = is_closed(wall);
  for (int layer = 0; layer < layers; ++layer) {
    const double offset_m = first_offset_m + layer * d0_m;
    const std::size_t layer_begin = out.size();
    const std::vector<Vec2> q = offset_polyline(wall, vn, offset_m);
    // The interval between particles on each segment and the wall-line vector (length along the
    // unit normal) of half an interval: a particle stands for half of each interval it joins.
    std::vector<double> interval(segments);
    std::vector<Vec2> half_interval(segments);
    for (std::size_t s = 0; s < segments; ++s) {
      interval[s] = (q[s + 1] - q[s]).norm() / intervals_for((q[s + 1] - q[s]).norm(), spacing_m);
      half_interval[s] = 0.5 * interval[s] * left_unit_normal(p[s], p[s + 1]);
    }
    for (std::size_t s = 0; s < segments; ++s) {
      const Vec2 a = q[s];
      const Vec2 b = q[s + 1];
      // An inner corner can make a short offset segment vanish or turn round; it gets no particles.
      if ((b - a).dot(p[s + 1] - p[s]) <= 0.0) continue;
      const Vec2 segment_normal = left_unit_normal(p[s], p[s + 1]);
      const int n = intervals_for((b - a).norm(), spacing_m);
      for (int j = 0; j < n; ++j) {
        SeedParticle particle;
        particle.position = a + (static_cast<double>(j) / n) * (b - a);
        particle.role = ParticleRole::wall;
        particle.normal = j == 0 ? vn.normal[s] : segment_normal;
        particle.density_kg_m3 = rho0_kg_m3;
        particle.structure = structure;
        particle.wall_depth_m = j == 0 ? offset_m * vn.mitre[s] : offset_m;
        if (j == 0) {
          const bool has_before = s > 0 || closed;
          const Vec2 before = has_before ? half_interval[s > 0 ? s - 1 : segments - 1] : Vec2::Zero();
          particle.wall_length_m = (before + half_interval[s]).norm();
        } else {
          particle.wall_length_m = interval[s];
        }
        out.push_back(particle);
      }
    }
    if (!closed) {
      SeedParticle last;
      last.position = q.back();
      last.role = ParticleRole::wall;
      last.normal = vn.normal.back();
      last.density_kg_m3 = rho0_kg_m3;
      last.structure = structure;
      last.wall_depth_m = offset_m * vn.mitre.back();
      last.wall_length_m = 0.5 * interval.back();
      out.push_back(last);
    }
    if (depths_m != nullptr) depths_m->resize(depths_m->size() + (out.size() - layer_begin), offset_m);
  }
}

void drop_layers_poking_out(const std::vector<ClearanceSegment>& solids, std::size_t first,
                            const std::vector<double>& depths_m, double d0_m,
                            std::vector<SeedParticle>& particles) {
  std::size_t kept = first;
  for (std::size_t k = first; k < particles.size(); ++k) {
    const double limit_m = depths_m[k - first] - 0.5 * d0_m;
    const Vec2& at = particles[k].position;
    const bool pokes_out = std::any_of(solids.begin(), solids.end(), [&](const ClearanceSegment& s) {
      return distance_to_segment(at, s.a, s.b) < limit_m;
    });
    if (!pokes_out) particles[kept++] = particles[k];
  }
  particles.resize(kept);
}

void append_paddle_particles(const PaddleSpec& paddle, double spacing_m, int layers, double d0_m,
                             double first_offset_m, double rho0_kg_m3, std::uint16_t structure,
                             std::vector<SeedParticle>& out, std::vector<double>* depths_m) {
  const double height_m = paddle.z_top_m - paddle.z_bottom_m;
  if (!(height_m > 0.0)) {
    throw std::invalid_argument("paddle: z_top_m (" + std::to_string(paddle.z_top_m) + ") must exceed z_bottom_m (" +
                                std::to_string(paddle.z_bottom_m) + ")");
  }
  const int n = intervals_for(height_m, spacing_m);
  for (int layer = 0; layer < layers; ++layer) {
    const double x_m = paddle.rest_x_m - first_offset_m - layer * d0_m;
    for (int j = 0; j <= n; ++j) {
      SeedParticle particle;
      particle.position = Vec2(x_m, paddle.z_bottom_m + height_m * (static_cast<double>(j) / n));
      particle.role = ParticleRole::paddle;
      particle.normal = Vec2(1.0, 0.0);
      particle.density_kg_m3 = rho0_kg_m3;
      particle.structure = structure;
      particle.wall_length_m = (j == 0 || j == n ? 0.5 : 1.0) * height_m / n;
      particle.wall_depth_m = first_offset_m + layer * d0_m;
      out.push_back(particle);
      if (depths_m != nullptr) depths_m->push_back(first_offset_m + layer * d0_m);
    }
  }
}

}  // namespace coflume::sph
