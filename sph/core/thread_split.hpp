#pragma once
// How the passes of a step divide the fluid among the threads. Thread t owns a contiguous range of
// grid columns and, since the particles are sorted by cell in column-major order, the contiguous
// range of fluid particles in those columns. The passes over columns (density, momentum, wall
// pressure, XSPH, Shepard) and over the fluid particles (equation of state, the integrators) all use
// the same ranges, so a thread reads and writes the particles it handled in the pass before, whose
// cache lines are in its own core's caches. Schedules that dealt the columns out in turn, or split
// the particles by index apart from the columns, moved half of those lines between the cores at
// every pass (docs/performance_sph.md, "One split for every pass"). Not split this way: the sort by
// cell itself (ranges of cells, sph/core/cell_sort.cpp), the monitors' sums (chunks set by the
// particle count, so that the sums are the same on any thread count) and the integrators' few
// boundary particles (one thread).
//
// A split holds for the order of the sort it was made after: FluidState::update_neighbour_lists
// makes it after every sort. The ranges hold about equal work: equal numbers of fluid particles,
// plus the boundary particles where they gather sums of their own (dynamic boundaries). The results
// do not depend on the split: every sum belongs to one gatherer and is added in the same order on
// any thread, and the time-step limits are minima.

#include "sph/core/cell_grid.hpp"

#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace coflume::sph {

struct ThreadSplit {
  std::vector<int> column_start;            // thread t owns columns [column_start[t], column_start[t+1])
  std::vector<std::uint32_t> fluid_start;   // and fluid particles [fluid_start[t], fluid_start[t+1])
  int threads() const { return static_cast<int>(column_start.size()) - 1; }
};

// Splits the columns of grid among `threads` (>= 1) into ranges of about equal weight: the fluid
// particles of a column, plus its boundary particles when boundary_gathers. fluid and boundary are the
// cell starts of the two sorted groups; fluid_start[threads] is the first lost fluid particle.
// Reuses split's storage (no allocation once sized).
void split_among_threads(const CellGrid& grid, const CellStarts& fluid, const CellStarts& boundary,
                         bool boundary_gathers, int threads, ThreadSplit& split);

// Thread t's even share of [begin, end) out of n shares (for the few particles outside the split:
// boundary particles, lost fluid particles).
inline std::pair<std::size_t, std::size_t> even_share(std::size_t begin, std::size_t end, int t,
                                                      int n) {
  const std::size_t count = end - begin;
  return {begin + count * static_cast<std::size_t>(t) / static_cast<std::size_t>(n),
          begin + count * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(n)};
}

// Runs share(t) for every t in [0, split.threads()) inside one parallel region, share t on thread t.
// Should OpenMP give the region fewer threads, a thread runs several shares (none is left out).
template <class Share>
void for_each_share(const ThreadSplit& split, Share&& share) {
  const int shares = split.threads();
  if (shares < 1) throw std::logic_error("for_each_share: the split was never made (split_among_threads)");
#pragma omp parallel num_threads(shares)
  for (int t = omp_get_thread_num(); t < shares; t += omp_get_num_threads()) share(t);
}

// Runs visit(i) for every fluid particle in the split, each thread over its own particles.
template <class Visit>
void for_each_fluid_particle(const ThreadSplit& split, Visit&& visit) {
  for_each_share(split, [&](int t) {
    for (std::uint32_t i = split.fluid_start[t]; i < split.fluid_start[t + 1]; ++i) visit(i);
  });
}

// Runs visit(column, row, i) for every particle i of one sorted group (starts: the group's cell
// starts, fluid or boundary), cell by cell, each thread over its own columns: the loop of the
// per-particle passes (XSPH, Shepard, the wall pressures).
template <class Visit>
void for_each_particle_by_cell(const ThreadSplit& split, const CellGrid& grid,
                               const std::uint32_t* starts, Visit&& visit) {
  for_each_share(split, [&](int t) {
    for (int col = split.column_start[t]; col < split.column_start[t + 1]; ++col) {
      for (int row = 0; row < grid.rows; ++row) {
        const int cell = col * grid.rows + row;
        for (std::uint32_t i = starts[cell]; i < starts[cell + 1]; ++i) visit(col, row, i);
      }
    }
  });
}

}  // namespace coflume::sph
