#pragma once
// What a scene's initial state will cost, from its geometry alone (areas and lengths, nothing laid
// out): `flume check` and `flume run` hold it against the machine's memory before building, so that a
// d0 of 1e-7 m is refused in microseconds instead of filling the lattice until the kernel kills it.

#include "sph/fluid_setup.hpp"
#include "sph/setup/geometry.hpp"

#include <cstddef>

namespace coflume::sph {

struct ParticleEstimate {
  double fluid = 0.0;     // an upper bound of the fluid particles the fills can hold
  double boundary = 0.0;  // wall and paddle particles as the builder lays them (an exact count)
  double total() const { return fluid + boundary; }
};

// Fluid: for each fill, the lattice points of its polygon below its level are at most
// A / d0^2 + P / d0 + 1 (A and P: area and perimeter of the part below the level) and at most those
// of its bounding box; overlapping fills are counted in full. Boundary: the builder's own count
// (count_wall_particles, count_paddle_particles) before layers poking out of thin walls are dropped.
// Throws std::invalid_argument naming a wall the builder would refuse.
ParticleEstimate estimate_particles(const Geometry& geometry, double d0_m, const PhysicsConfig& physics);

// Peak resident memory of a run per particle, with margin: the built state, the seed particles it is
// built from and the lattice's index set live together for a moment, then the fluid's arrays, cell
// lists and pair buffers (measured: 380 bytes per particle at the peak of `flume run` with 0.8 M
// particles, 320 for `flume check`; tests/sph/particle_estimate_test.cpp holds Fluid::memory_bytes
// below it), plus what the program needs with no particle at all (libraries, HDF5, buffers).
inline constexpr double kPeakBytesPerParticle = 512.0;
inline constexpr double kBaseBytes = 64.0 * 1024 * 1024;
// Particle indices are 32-bit in the neighbour search and the pair loops.
inline constexpr double kMaxParticles = 2147483647.0;

inline double estimated_peak_bytes(const ParticleEstimate& e) { return kBaseBytes + kPeakBytesPerParticle * e.total(); }

}  // namespace coflume::sph
