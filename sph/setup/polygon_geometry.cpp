#include "sph/setup/polygon_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace coflume::sph {

bool point_in_polygon(const Vec2& point, std::span<const Vec2> polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0, prev = n - 1; k < n; prev = k++) {
    const Vec2& a = polygon[prev];
    const Vec2& b = polygon[k];
    const bool a_above = a.y() > point.y();
    const bool b_above = b.y() > point.y();
    if (a_above == b_above) continue;  // the edge does not straddle the horizontal through point
    const double x_cross = a.x() + (point.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    if (point.x() < x_cross) inside = !inside;
  }
  return inside;
}

double signed_area(std::span<const Vec2> polygon) {
  double twice_area = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec2& a = polygon[k];
    const Vec2& b = polygon[(k + 1) % polygon.size()];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  return polygon.size() < 3 ? 0.0 : 0.5 * twice_area;
}

double distance_to_segment(const Vec2& point, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0) return (point - a).norm();
  const double t = std::clamp((point - a).dot(ab) / length2, 0.0, 1.0);
  return (point - (a + t * ab)).norm();
}

Vec2 left_unit_normal(const Vec2& a, const Vec2& b) {
  const Vec2 t = (b - a).normalized();
  return Vec2(-t.y(), t.x());
}

namespace {

// Sign of the turn a -> b -> c: +1 left, -1 right, 0 collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double cross = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  return (cross > 0.0) - (cross < 0.0);
}

// p on the segment [a, b], given that the three are collinear.
bool within_box(const Vec2& p, const Vec2& a, const Vec2& b) {
  return p.x() >= std::min(a.x(), b.x()) && p.x() <= std::max(a.x(), b.x()) && p.y() >= std::min(a.y(), b.y()) &&
         p.y() <= std::max(a.y(), b.y());
}

// Whether [a, b] and [c, d] share a point; `at` gets one of them.
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, Vec2& at) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4 && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) {
    const Vec2 r = b - a, q = d - c;
    const double t = ((c.x() - a.x()) * q.y() - (c.y() - a.y()) * q.x()) / (r.x() * q.y() - r.y() * q.x());
    at = a + t * r;
    return true;
  }
  if (o1 == 0 && within_box(c, a, b)) return at = c, true;
  if (o2 == 0 && within_box(d, a, b)) return at = d, true;
  if (o3 == 0 && within_box(a, c, d)) return at = a, true;
  if (o4 == 0 && within_box(b, c, d)) return at = b, true;
  return false;
}

}  // namespace

std::optional<EdgeCrossing> first_self_crossing(std::span<const Vec2> polygon, bool closed) {
  const std::size_t n = polygon.size();
  const std::size_t edges = closed ? n : (n > 0 ? n - 1 : 0);
  if (edges < 2) return std::nullopt;
  const auto end_of = [&](std::size_t e) -> const Vec2& { return polygon[(e + 1) % n]; };
  const auto neighbours = [&](std::size_t i, std::size_t j) {  // i < j
    return j == i + 1 || (closed && i == 0 && j == edges - 1);
  };
  // Neighbours meet at their shared vertex; they are wrong only when one folds back onto the other.
  const auto test = [&](std::size_t i, std::size_t j) -> std::optional<EdgeCrossing> {
    const Vec2 &a = polygon[i], &b = end_of(i), &c = polygon[j], &d = end_of(j);
    Vec2 at;
    if (neighbours(i, j)) {
      // The shared vertex and the two far ends: a fold is a collinear pair pointing back.
      const bool i_then_j = j == i + 1;
      const Vec2& shared = i_then_j ? b : a;
      const Vec2& far_i = i_then_j ? a : b;
      const Vec2& far_j = i_then_j ? d : c;
      if (orientation(far_i, shared, far_j) == 0 && (far_i - shared).dot(far_j - shared) > 0.0)
        return EdgeCrossing{i, j, shared};
      return std::nullopt;
    }
    if (segments_meet(a, b, c, d, at)) return EdgeCrossing{i, j, at};
    return std::nullopt;
  };
  if (edges <= 64) {
    for (std::size_t i = 0; i < edges; ++i)
      for (std::size_t j = i + 1; j < edges; ++j)
        if (auto c = test(i, j)) return c;
    return std::nullopt;
  }
  // A grid of about one cell per edge over the bounding box; each edge is entered in every cell its
  // bounding box covers, and pairs sharing a cell are tested (once per shared cell).
  Vec2 lo = polygon[0], hi = polygon[0];
  for (const Vec2& p : polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double span = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  if (!(span > 0.0)) return EdgeCrossing{0, 1, polygon[0]};  // every vertex on one point
  // Long edges cover many cells: coarsen the grid until the entries stay within a budget.
  const double entry_budget = 32.0 * static_cast<double>(edges);
  double side = std::max(span / std::sqrt(static_cast<double>(edges)), span * 1e-6);
  const auto cell_of = [&](double v, double origin) { return static_cast<std::int64_t>(std::floor((v - origin) / side)); };
  const auto cells_of_edge = [&](std::size_t e) {
    const Vec2 &a = polygon[e], &b = end_of(e);
    return static_cast<double>(cell_of(std::max(a.x(), b.x()), lo.x()) - cell_of(std::min(a.x(), b.x()), lo.x()) + 1) *
           static_cast<double>(cell_of(std::max(a.y(), b.y()), lo.y()) - cell_of(std::min(a.y(), b.y()), lo.y()) + 1);
  };
  for (;;) {
    double entries = 0.0;
    for (std::size_t e = 0; e < edges; ++e) entries += cells_of_edge(e);
    if (entries <= entry_budget) break;
    side *= 2.0;
  }
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  const std::int64_t columns = cell_of(hi.x(), lo.x()) + 1;
  for (std::size_t e = 0; e < edges; ++e) {
    const Vec2 &a = polygon[e], &b = end_of(e);
    for (std::int64_t cx = cell_of(std::min(a.x(), b.x()), lo.x()); cx <= cell_of(std::max(a.x(), b.x()), lo.x()); ++cx)
      for (std::int64_t cz = cell_of(std::min(a.y(), b.y()), lo.y()); cz <= cell_of(std::max(a.y(), b.y()), lo.y()); ++cz)
        cells[cz * columns + cx].push_back(e);
  }
  double pairs = 0.0;
  for (const auto& [cell, list] : cells) pairs += 0.5 * static_cast<double>(list.size()) * static_cast<double>(list.size() - 1);
  if (pairs > kMaxCrossingTests)
    throw std::invalid_argument("a polygon of " + std::to_string(edges) + " edges whose edges pile up in one place (" +
                                std::to_string(static_cast<long long>(pairs)) +
                                " edge pairs to test for crossings); expected fewer or shorter edges");
  std::optional<EdgeCrossing> best;
  for (const auto& [cell, list] : cells)
    for (std::size_t u = 0; u < list.size(); ++u)
      for (std::size_t v = u + 1; v < list.size(); ++v)
        if (auto c = test(std::min(list[u], list[v]), std::max(list[u], list[v])))
          if (!best || std::pair(c->first_edge, c->second_edge) < std::pair(best->first_edge, best->second_edge)) best = c;
  return best;
}

}  // namespace coflume::sph
