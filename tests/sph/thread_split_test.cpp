// The split of the columns and fluid particles among the threads (sph/core/thread_split.hpp): every
// column and every fluid particle belongs to exactly one thread, the particle ranges are those of the
// columns, and the ranges hold equal weight to within one column.

#include "sph/core/cell_sort.hpp"
#include "sph/core/thread_split.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace coflume::sph {
namespace {

// nf fluid particles, nb boundary ones, denser towards x = 1 (uneven columns), one fluid particle in
// fifty above the domain (lost); sorted by cell.
struct SortedParticles {
  CellGrid grid;
  ParticleStore ps;
  CellStarts fluid, boundary;
};

SortedParticles sorted_particles(std::size_t nf, std::size_t nb, double cell_m, unsigned seed) {
  SortedParticles s;
  s.grid = CellGrid::covering(0.0, 1.0, 0.0, 0.5, cell_m);
  ParticleStore& ps = s.ps;
  ps.size = nf + nb;
  ps.fluid_count = nf;
  const std::size_t n = ps.size + ParticleStore::kPadding;
  for (auto* v : {&ps.x, &ps.z, &ps.u, &ps.w, &ps.rho, &ps.mass, &ps.x0}) v->assign(n, 0.0);
  ps.id.assign(n, 0);
  ps.role.assign(n, ParticleRole::wall);
  ps.structure.assign(n, 0);
  for (auto* v : {&ps.rest_x, &ps.rest_z, &ps.normal_x, &ps.normal_z}) v->assign(nb + 8, 0.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (std::size_t i = 0; i < ps.size; ++i) {
    ps.x[i] = std::sqrt(u01(rng));   // density 2x: the last columns hold the most particles
    ps.z[i] = i < nf && i % 50 == 7 ? 0.6 : 0.5 * u01(rng);
    ps.id[i] = static_cast<std::uint32_t>(i);
    ps.role[i] = i < nf ? ParticleRole::fluid : ParticleRole::wall;
  }
  SortScratch scratch;
  sort_fluid_by_cell(s.grid, Domain{0.0, 1.0, 0.0, 0.5}, ps, s.fluid, scratch);
  sort_boundary_by_cell(s.grid, ps, s.boundary, scratch);
  return s;
}

// The weight of columns [c0, c1): fluid particles, plus boundary ones when boundary_gathers.
std::uint64_t weight(const SortedParticles& s, int c0, int c1, bool boundary_gathers) {
  const int rows = s.grid.rows;
  std::uint64_t w = s.fluid.start[c1 * rows] - s.fluid.start[c0 * rows];
  if (boundary_gathers) w += s.boundary.start[c1 * rows] - s.boundary.start[c0 * rows];
  return w;
}

TEST(ThreadSplit, CoversEveryColumnAndFluidParticleOnceWithEqualWeightsToWithinOneColumn) {
  for (const bool boundary_gathers : {false, true}) {
    const SortedParticles s = sorted_particles(20000, 3000, 0.01, 3);
    int heaviest_column = 0;
    for (int c = 0; c < s.grid.columns; ++c)
      heaviest_column = std::max<int>(heaviest_column, static_cast<int>(weight(s, c, c + 1, boundary_gathers)));
    ASSERT_GT(weight(s, s.grid.columns - 10, s.grid.columns, false), 5 * weight(s, 0, 10, false))
        << "the columns are meant to be uneven";
    ASSERT_LT(s.ps.fluid_active, s.ps.fluid_count) << "some fluid particles are meant to be lost";
    const std::uint64_t total = weight(s, 0, s.grid.columns, boundary_gathers);
    for (const int threads : {1, 2, 3, 7}) {
      ThreadSplit split;
      split_among_threads(s.grid, s.fluid, s.boundary, boundary_gathers, threads, split);
      ASSERT_EQ(split.threads(), threads);
      EXPECT_EQ(split.column_start.front(), 0);
      EXPECT_EQ(split.column_start.back(), s.grid.columns);
      EXPECT_EQ(split.fluid_start.back(), s.ps.fluid_active);
      for (int t = 0; t < threads; ++t) {
        EXPECT_LE(split.column_start[t], split.column_start[t + 1]);
        EXPECT_EQ(split.fluid_start[t], s.fluid.start[split.column_start[t] * s.grid.rows]);
        const double share = static_cast<double>(weight(s, split.column_start[t], split.column_start[t + 1],
                                                        boundary_gathers));
        EXPECT_NEAR(share, static_cast<double>(total) / threads, heaviest_column)
            << threads << " threads, share " << t << (boundary_gathers ? ", with boundary" : "");
      }
    }
  }
}

TEST(ThreadSplit, MoreThreadsThanColumnsLeavesSomeSharesEmpty) {
  const SortedParticles s = sorted_particles(500, 50, 0.6, 5);   // 0.6 m cells: 4 columns with the margins
  ThreadSplit split;
  split_among_threads(s.grid, s.fluid, s.boundary, false, 9, split);
  ASSERT_EQ(split.threads(), 9);
  EXPECT_EQ(split.column_start.back(), s.grid.columns);
  EXPECT_EQ(split.fluid_start.back(), s.ps.fluid_active);
  for (int t = 0; t < 9; ++t) EXPECT_LE(split.column_start[t], split.column_start[t + 1]);
}

TEST(ThreadSplit, NoFluidGivesEmptyParticleRanges) {
  const SortedParticles s = sorted_particles(0, 200, 0.05, 2);
  ThreadSplit split;
  split_among_threads(s.grid, s.fluid, s.boundary, false, 3, split);
  EXPECT_EQ(split.column_start.back(), s.grid.columns);
  for (int t = 0; t <= 3; ++t) EXPECT_EQ(split.fluid_start[t], 0u);
  int visits = 0;
  for_each_fluid_particle(split, [&](std::uint32_t) { ++visits; });
  EXPECT_EQ(visits, 0);
}

// Four shares on a team of four, and on the team of one that a region nested in an active one
// gets (max-active-levels 1): every particle is visited exactly once either way.
TEST(ThreadSplit, EveryFluidParticleIsVisitedOnceWhateverTeamOpenMpGives) {
  const SortedParticles s = sorted_particles(5000, 100, 0.02, 9);
  ThreadSplit split;
  split_among_threads(s.grid, s.fluid, s.boundary, false, 4, split);
  std::vector<std::atomic<int>> visits(s.ps.fluid_active);
  std::atomic<int> largest_team{0};
  const auto visit_all = [&] {
    for (auto& v : visits) v = 0;
    largest_team = 0;
    for_each_fluid_particle(split, [&](std::uint32_t i) {
      ++visits[i];
      const int team = omp_get_num_threads();
      int seen = largest_team;
      while (team > seen && !largest_team.compare_exchange_weak(seen, team)) {}
    });
    for (std::size_t i = 0; i < visits.size(); ++i) ASSERT_EQ(visits[i], 1) << "particle " << i;
  };
  visit_all();
  if (omp_get_thread_limit() >= 4 && !omp_get_dynamic()) {
    EXPECT_EQ(largest_team, 4);
  }
  const int levels = omp_get_max_active_levels();
  omp_set_max_active_levels(1);
  int outer_team = 0;
#pragma omp parallel num_threads(2)
#pragma omp single
  {
    outer_team = omp_get_num_threads();
    if (outer_team == 2) visit_all();
  }
  omp_set_max_active_levels(levels);
  if (outer_team < 2) GTEST_SKIP() << "the OpenMP runtime would not start 2 threads (a thread limit?)";
  EXPECT_EQ(largest_team, 1) << "the nested region was meant to get one thread";
}

TEST(ThreadSplit, RefusesZeroThreads) {
  const SortedParticles s = sorted_particles(100, 10, 0.1, 1);
  ThreadSplit split;
  EXPECT_THROW(split_among_threads(s.grid, s.fluid, s.boundary, false, 0, split), std::invalid_argument);
}

}  // namespace
}  // namespace coflume::sph
