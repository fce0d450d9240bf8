#pragma once
// Boundary particles along a wall polyline and along the paddle (see docs/geometry_and_probes.md).

#include "sph/setup/fluid_lattice.hpp"
#include "sph/setup/geometry.hpp"

#include <cstdint>
#include <vector>

namespace coflume::sph {

// Throws std::invalid_argument naming the wall when it has fewer than 2 points, a zero-length segment,
// or a vertex where it doubles back on itself (the averaged normal vanishes).
void validate_wall(const WallPolyline& wall);

// Samples the polyline `wall` into `out` (appended): layer k (0 <= k < layers) on the parallel
// polyline offset by first_offset_m + k * d0 behind the wall (first_offset_m 0: layer 0 on the
// polyline; adami_walls: d0/2) (away from the fluid, mitred at vertices).
// Each segment of a layer gets n = max(1, round(length / spacing)) equal intervals, so every vertex
// carries a particle. Normals: the segment's left unit normal, the normalised average of the two
// adjacent segment normals at interior vertices (and at the closing vertex of a closed polyline, one
// whose last point equals its first; that point is not repeated). Order: layer by layer, along the
// polyline. Role wall, density rho0, structure = `structure`.
// depths_m, when given, gets each appended particle's distance behind the wall line
// (first_offset_m + k d0).
void append_wall_particles(const WallPolyline& wall, double spacing_m, int layers, double d0_m,
                           double first_offset_m, double rho0_kg_m3, std::uint16_t structure,
                           std::vector<SeedParticle>& out, std::vector<double>* depths_m = nullptr);

// Samples the paddle line x = rest_x from z_bottom to z_top (n = max(1, round(height / spacing))
// intervals, both ends included), normal +x; layer k at x = rest_x - first_offset_m - k d0. Order:
// layer by layer, bottom to top. Role paddle.
void append_paddle_particles(const PaddleSpec& paddle, double spacing_m, int layers, double d0_m,
                             double first_offset_m, double rho0_kg_m3, std::uint16_t structure,
                             std::vector<SeedParticle>& out, std::vector<double>* depths_m = nullptr);

// Removes from particles[first, end) (depths_m[k - first]: each one's intended depth behind its wall
// line) those that lie closer to some segment of `solids` than their depth less d0/2: layers that
// poke out of a wall thinner than the layers (a crest wall, a thin plate) into the fluid on its other
// side, where they would act as a wall with the wrong normal. Used with adami_walls, whose layers
// reach a kernel support deep; a wall at least that thick loses nothing.
void drop_layers_poking_out(const std::vector<ClearanceSegment>& solids, std::size_t first,
                            const std::vector<double>& depths_m, double d0_m,
                            std::vector<SeedParticle>& particles);

// The wall as the builder lays it (after validate_wall): interior vertices closer than spacing_m to
// the last vertex kept are merged into it (an end point stays, and takes the place of a kept interior
// vertex within spacing_m of it), and interior vertices where the polyline runs straight on (the
// turn below 1e-9 rad) are dropped. A wall drawn with many points then lays the particles of the
// same wall drawn with few: exactly so for a straight one, within one spacing of the drawn line for
// a curve, instead of a particle at every vertex however close.
WallPolyline resampled_wall(const WallPolyline& wall, double spacing_m);

// How many particles append_wall_particles and append_paddle_particles lay, counted without laying
// them (in double: a hostile spacing must not overflow a count); validate_wall's errors included.
double count_wall_particles(const WallPolyline& wall, double spacing_m, int layers, double d0_m,
                            double first_offset_m);
double count_paddle_particles(const PaddleSpec& paddle, double spacing_m, int layers);

// The layers the builder lays for these physics: walls.layers, and with adami_walls at least as
// many as fill the kernel support of the first fluid row (AdamiWalls::layers_to_fill_support).
int boundary_layers(const PhysicsConfig& physics, double d0_m);
// How far behind the wall line the first layer lies: d0/2 with adami_walls, else 0 (on the line).
double first_layer_offset_m(const PhysicsConfig& physics, double d0_m);

}  // namespace coflume::sph
