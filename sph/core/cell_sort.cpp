#include "sph/core/cell_sort.hpp"

#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <tuple>

namespace coflume::sph {

namespace {

// Applies perm (destination k <- source perm[k], both relative to the field pointers) to every
// field, following each cycle once. The top bit of perm marks visited entries (left set: the next sort rewrites every entry).
template <class... T>
void permute_in_place(std::vector<std::uint32_t>& perm, T*... fields) {
  constexpr std::uint32_t kVisited = 1u << 31;
  const std::size_t n = perm.size();
  for (std::size_t s = 0; s < n; ++s) {
    if (perm[s] & kVisited) continue;
    if (perm[s] == s) {
      perm[s] |= kVisited;
      continue;
    }
    const std::tuple<T...> saved{fields[s]...};
    std::size_t k = s;
    for (;;) {
      const std::size_t src = perm[k];
      perm[k] |= kVisited;
      if (src == s) {
        std::apply([&](const T&... v) { ((fields[k] = v), ...); }, saved);
        break;
      }
      ((fields[k] = fields[src]), ...);
      k = src;
    }
  }
}

// Applies perm (destination k <- source perm[k]) to the fluid's double fields and its ids by
// gathering each into scratch and copying it back, in parallel (the in-place cycle walk above is
// serial). An id goes through the double scratch exactly (a 32-bit integer is exact in a double).
// The arrays keep their storage, so views into them stay valid.
void permute_by_gather(const std::vector<std::uint32_t>& perm, std::initializer_list<double*> fields,
                       std::uint32_t* ids, double* scratch, int threads) {
  const auto n = static_cast<std::ptrdiff_t>(perm.size());
  const std::uint32_t* src = perm.data();
#pragma omp parallel num_threads(threads)
  {
    for (double* field : fields) {
#pragma omp for schedule(static)
      for (std::ptrdiff_t k = 0; k < n; ++k) scratch[k] = field[src[k]];
#pragma omp for schedule(static)
      for (std::ptrdiff_t k = 0; k < n; ++k) field[k] = scratch[k];
    }
#pragma omp for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) scratch[k] = ids[src[k]];
#pragma omp for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) ids[k] = static_cast<std::uint32_t>(scratch[k]);
  }
}

// Stable counting sort of keys key(0..n-1) into buckets 0..buckets-1. starts gets offset + prefix.
// Each of the threads owns a contiguous range of buckets: it scans every key and counts, prefixes
// and fills only its own buckets, so no two threads write the same entry and every bucket is filled
// in the order of i, whatever the thread count (the result is the same as on one thread). Every
// thread reads all n keys; what is split is the writing and the buckets' prefix sum, which on one
// thread was the serial part of a step that limited two threads (docs/performance_sph.md).
template <class Key>
void counting_sort(std::size_t n, int buckets, std::uint32_t offset, Key&& key, CellStarts& starts,
                   SortScratch& scratch, int threads) {
  starts.start.resize(static_cast<std::size_t>(buckets) + 1);
  scratch.cursor.resize(static_cast<std::size_t>(buckets));
  scratch.permutation.resize(n);
  scratch.range_totals.resize(static_cast<std::size_t>(threads));
  std::uint32_t* start = starts.start.data();
  std::uint32_t* cursor = scratch.cursor.data();
  std::uint32_t* perm = scratch.permutation.data();
  std::uint32_t* totals = scratch.range_totals.data();
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const auto b0 = static_cast<int>(static_cast<std::int64_t>(buckets) * t / nt);
    const auto b1 = static_cast<int>(static_cast<std::int64_t>(buckets) * (t + 1) / nt);
    for (int b = b0; b < b1; ++b) start[b + 1] = 0;   // start[b + 1] counts bucket b
    for (std::size_t i = 0; i < n; ++i) {
      const int k = key(i);
      if (k >= b0 && k < b1) ++start[k + 1];
    }
    std::uint32_t running = 0;
    for (int b = b0; b < b1; ++b) {
      running += start[b + 1];
      start[b + 1] = running;
    }
    totals[t] = running;
#pragma omp barrier
    std::uint32_t base = offset;
    for (int s = 0; s < t; ++s) base += totals[s];
    for (int b = b0; b < b1; ++b) start[b + 1] += base;
    if (t == 0) start[0] = offset;
#pragma omp barrier
    for (int b = b0; b < b1; ++b) cursor[b] = start[b];
    for (std::size_t i = 0; i < n; ++i) {
      const int k = key(i);
      if (k >= b0 && k < b1) perm[cursor[k]++ - offset] = static_cast<std::uint32_t>(i);
    }
  }
}

// Within each bucket, orders the permutation by z of the source particle (stable insertion sort:
// buckets hold a few particles and stay nearly sorted from step to step).
void sort_buckets_by_z(const CellStarts& starts, std::uint32_t offset, int buckets,
                       const double* z, std::vector<std::uint32_t>& perm, int threads) {
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int c = 0; c < buckets; ++c) {
    const std::uint32_t b = starts.start[c] - offset, e = starts.start[c + 1] - offset;
    for (std::uint32_t k = b + 1; k < e; ++k) {
      const std::uint32_t v = perm[k];
      const double zv = z[v];
      std::uint32_t m = k;
      while (m > b && z[perm[m - 1]] > zv) {
        perm[m] = perm[m - 1];
        --m;
      }
      perm[m] = v;
    }
  }
}

}  // namespace

void sort_fluid_by_cell(const CellGrid& grid, const Domain& domain, ParticleStore& ps,
                        CellStarts& starts, SortScratch& scratch, int threads) {
  const int cells = grid.cell_count();
  // The start-of-step copy x0 is free between steps (the integrators fill it at a step's start):
  // it holds first the cell of every particle (computed in parallel, exact as a double), then the
  // scratch of the permutation.
  if (ps.x0.size() < ps.fluid_count) ps.x0.resize(ps.fluid_count);
  double* cell_of = ps.x0.data();
  const auto nf = static_cast<std::ptrdiff_t>(ps.fluid_count);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::ptrdiff_t i = 0; i < nf; ++i) {
    cell_of[i] = inside_domain(domain, ps.x[i], ps.z[i]) ? grid.cell_of(ps.x[i], ps.z[i]) : cells;
  }
  const auto key = [&](std::size_t i) { return static_cast<int>(cell_of[i]); };
  counting_sort(ps.fluid_count, cells + 1, 0, key, starts, scratch, threads);
  sort_buckets_by_z(starts, 0, cells, ps.z.data(), scratch.permutation, threads);
  permute_by_gather(scratch.permutation,
                    {ps.x.data(), ps.z.data(), ps.u.data(), ps.w.data(), ps.rho.data(),
                     ps.mass.data()},
                    ps.id.data(), ps.x0.data(), threads);
  ps.fluid_active = starts.start[cells];
}

void sort_boundary_by_cell(const CellGrid& grid, ParticleStore& ps, CellStarts& starts,
                           SortScratch& scratch, int threads) {
  const std::size_t nf = ps.fluid_count;
  const auto key = [&](std::size_t k) { return grid.cell_of(ps.x[nf + k], ps.z[nf + k]); };
  counting_sort(ps.boundary_count(), grid.cell_count(), static_cast<std::uint32_t>(nf), key,
                starts, scratch, threads);
  sort_buckets_by_z(starts, static_cast<std::uint32_t>(nf), grid.cell_count(), ps.z.data() + nf,
                    scratch.permutation, 1);
  permute_in_place(scratch.permutation, ps.x.data() + nf, ps.z.data() + nf, ps.u.data() + nf,
                   ps.w.data() + nf, ps.rho.data() + nf, ps.mass.data() + nf, ps.id.data() + nf,
                   ps.role.data() + nf, ps.structure.data() + nf, ps.rest_x.data(),
                   ps.rest_z.data(), ps.normal_x.data(), ps.normal_z.data());
}

}  // namespace coflume::sph
