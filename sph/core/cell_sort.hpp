#pragma once
// Sorting the particles by cell (stable counting sort), which builds the cell-linked list: after it
// the particles of cell c are the index range [start[c], start[c+1]), ordered by z within the cell. Fluid and boundary particles
// are sorted as two groups; fluid particles outside the domain go to one extra bucket after the
// cells (lost: frozen and left out of every sum). The boundary permutation is applied in place,
// cycle by cycle, to all fields at once, so sorting needs no second copy of the arrays (only the
// permutation); the fluid's double fields and ids go instead through the start-of-step array x0,
// which is free between steps, in parallel (gather, copy back: the arrays keep their storage).

#include "sph/core/cell_grid.hpp"
#include "sph/core/particle_store.hpp"
#include "sph/fluid_setup.hpp"

#include <cstdint>
#include <vector>

namespace coflume::sph {

struct SortScratch {
  std::vector<std::uint32_t> permutation;   // destination k <- source permutation[k]
  std::vector<std::uint32_t> cursor;        // per-bucket fill position
  std::vector<std::uint32_t> range_totals;  // particles in each thread's range of buckets
};

// threads: for the counting sort, the z order within cells and the permutation of the fluid's
// fields, which goes through particles.x0 (free between steps; resized if smaller than the fluid).
// The order is the same whatever the thread count.
void sort_fluid_by_cell(const CellGrid& grid, const Domain& domain, ParticleStore& particles,
                        CellStarts& starts, SortScratch& scratch, int threads = 1);
void sort_boundary_by_cell(const CellGrid& grid, ParticleStore& particles, CellStarts& starts,
                           SortScratch& scratch, int threads = 1);

inline bool inside_domain(const Domain& d, double x_m, double z_m) {
  return x_m >= d.x_min_m && x_m <= d.x_max_m && z_m >= d.z_min_m && z_m <= d.z_max_m;
}

}  // namespace coflume::sph
