#pragma once
// Planar geometry used by the initial-state builder and the probes: point-in-polygon and distance to
// a segment. Coordinates are (x, z) [m].

#include "sph/fluid_setup.hpp"

#include <optional>
#include <span>

namespace coflume::sph {

// Even-odd (crossing-number) test with the half-open edge rule: an edge counts when exactly one of
// its end points lies strictly above the horizontal through `point`, and the crossing lies strictly
// to the right of it. The polygon is closed implicitly (last vertex joins the first); orientation does
// not matter. A point exactly on an edge is inside for some edges and outside for others, but the
// answer is deterministic.
bool point_in_polygon(const Vec2& point, std::span<const Vec2> polygon);

// Signed area [m^2] of the polygon, closed implicitly (the shoelace formula): positive when its vertices
// run counter-clockwise; 0 for fewer than three.
double signed_area(std::span<const Vec2> polygon);

// Euclidean distance from `point` to the closed segment [a, b] (a == b allowed: distance to a).
double distance_to_segment(const Vec2& point, const Vec2& a, const Vec2& b);

// Left unit normal of the direction a -> b: (-t_z, t_x) with t = (b - a)/|b - a|. Requires a != b.
Vec2 left_unit_normal(const Vec2& a, const Vec2& b);

// Two edges of a polygon that meet where they should not: edge k joins vertex k to k + 1 (the last
// edge of a closed ring joins the last vertex to the first).
struct EdgeCrossing {
  std::size_t first_edge = 0, second_edge = 0;  // first_edge < second_edge
  Vec2 at_m = Vec2::Zero();                     // a point both edges share
};

// The first pair of edges of the ring `polygon` (closed implicitly when `closed`, else an open
// polyline) that cross or touch, other than two neighbours meeting at their shared vertex; a
// neighbour that folds back along the other (collinear overlap) counts. std::nullopt: the polygon is
// simple. Exact for the orientation signs of doubles (no tolerance): a vertex exactly on another edge
// is a touch. Edges are bucketed on a grid of about one edge per cell, so a simple polygon of n
// vertices costs about O(n) unless its edges pile up in a few cells; where that would mean more than
// kMaxCrossingTests edge pairs (a second or so), throws std::invalid_argument instead.
inline constexpr double kMaxCrossingTests = 2e8;
std::optional<EdgeCrossing> first_self_crossing(std::span<const Vec2> polygon, bool closed);

}  // namespace coflume::sph
