// The cell-linked list against brute force N^2 on random particles: exactly the same pair sets.

#include "sph/core/cell_sort.hpp"
#include "sph/fluid.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>
#include <utility>

namespace coflume::sph {
namespace {

// Random fluid and boundary particles (some outside the domain: lost fluid, clamped boundaries).
ParticleStore random_store(std::size_t nf, std::size_t nb, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-0.05, 1.05), uz(-0.05, 0.55);
  ParticleStore ps;
  ps.size = nf + nb;
  ps.fluid_count = nf;
  const std::size_t n = ps.size + ParticleStore::kPadding;
  for (auto* v : {&ps.x, &ps.z, &ps.u, &ps.w, &ps.rho, &ps.mass}) v->assign(n, 0.0);
  ps.id.assign(n, 0);
  ps.role.assign(n, ParticleRole::wall);
  ps.structure.assign(n, 0);
  for (auto* v : {&ps.rest_x, &ps.rest_z, &ps.normal_x, &ps.normal_z}) v->assign(nb + 8, 0.0);
  for (std::size_t i = 0; i < ps.size; ++i) {
    ps.x[i] = ux(rng);
    ps.z[i] = uz(rng);
    ps.id[i] = static_cast<std::uint32_t>(i);
    ps.role[i] = i < nf ? ParticleRole::fluid : ParticleRole::wall;
  }
  return ps;
}

TEST(NeighbourSearch, CellListFindsExactlyTheBruteForcePairs) {
  const Domain domain{0.0, 1.0, 0.0, 0.5};
  const double support = 0.03;
  ParticleStore ps = random_store(3000, 600, 7);
  // Brute force on the original order, by id.
  std::set<std::pair<std::uint32_t, std::uint32_t>> brute, cells, banded;
  const auto inside = [&](std::size_t i) { return inside_domain(domain, ps.x[i], ps.z[i]); };
  for (std::size_t a = 0; a < ps.fluid_count; ++a) {
    if (!inside(a)) continue;   // lost fluid particles take no part
    for (std::size_t b = 0; b < ps.size; ++b) {
      if (b == a || (b < ps.fluid_count && !inside(b))) continue;
      const double dx = ps.x[a] - ps.x[b], dz = ps.z[a] - ps.z[b];
      if (dx * dx + dz * dz < support * support) brute.insert({ps.id[a], ps.id[b]});
    }
  }
  const CellGrid grid = CellGrid::covering(0.0, 1.0, 0.0, 0.5, support);
  CellStarts fluid, boundary;
  SortScratch scratch;
  sort_fluid_by_cell(grid, domain, ps, fluid, scratch);
  sort_boundary_by_cell(grid, ps, boundary, scratch);
  for (int col = 0; col < grid.columns; ++col) {
    for (int row = 0; row < grid.rows; ++row) {
      const int cell = col * grid.rows + row;
      for (std::uint32_t a = fluid.start[cell]; a < fluid.start[cell + 1]; ++a) {
        for (const CellStarts* list : {&fluid, &boundary}) {
          for_each_neighbour_range(grid, list->start.data(), col, row,
                                   [&](std::uint32_t b0, std::uint32_t e, int c) {
                                     for (std::uint32_t b = b0; b < e; ++b) {
                                       const double dx = ps.x[a] - ps.x[b], dz = ps.z[a] - ps.z[b];
                                       if (b != a && dx * dx + dz * dz < support * support)
                                         cells.insert({ps.id[a], ps.id[b]});
                                     }
                                     // the z band the pair loops use (ranges sorted by z)
                                     std::uint32_t nb = b0, ne = e;
                                     const double band =
                                         band_half_height(grid, col, c, ps.x[a], support);
                                     narrow_to_band(ps.z.data(), nb, ne, ps.z[a] - band,
                                                    ps.z[a] + band);
                                     for (std::uint32_t b = nb; b < ne; ++b) {
                                       const double dx = ps.x[a] - ps.x[b], dz = ps.z[a] - ps.z[b];
                                       if (b != a && dx * dx + dz * dz < support * support)
                                         banded.insert({ps.id[a], ps.id[b]});
                                     }
                                   });
        }
      }
    }
  }
  EXPECT_GT(brute.size(), 1000u);
  EXPECT_EQ(cells, brute);
  EXPECT_EQ(banded, brute);
  // Sorted: every fluid particle in the cell range it is listed in.
  for (int c = 0; c < grid.cell_count(); ++c)
    for (std::uint32_t i = fluid.start[c]; i < fluid.start[c + 1]; ++i)
      EXPECT_EQ(grid.cell_of(ps.x[i], ps.z[i]), c);
  EXPECT_EQ(ps.fluid_active, fluid.start[grid.cell_count()]);
}

// The counting sort splits the cells between the threads: the cell starts, the order and every
// field must come out the same as on one thread (runs are bit-identical across thread counts).
TEST(NeighbourSearch, SortIsTheSameOnEveryThreadCount) {
  const Domain domain{0.0, 1.0, 0.0, 0.5};
  const auto store = [] {
    ParticleStore ps = random_store(3000, 600, 11);
    for (std::size_t i = 0; i < ps.size; ++i) {   // every field distinct, so a mixed-up one shows
      ps.u[i] = 1.0 + 1e-3 * static_cast<double>(i);
      ps.w[i] = 2.0 - 1e-3 * static_cast<double>(i);
      ps.rho[i] = 1000.0 + static_cast<double>(i % 97);
      ps.mass[i] = 0.1 + 1e-6 * static_cast<double>(i);
      if (i >= ps.fluid_count) {
        const std::size_t b = i - ps.fluid_count;
        ps.structure[i] = static_cast<std::uint16_t>(b % 5);
        ps.rest_x[b] = static_cast<double>(b);
        ps.rest_z[b] = -static_cast<double>(b);
        ps.normal_x[b] = 0.5 + 1e-4 * static_cast<double>(b);
        ps.normal_z[b] = 0.25 - 1e-4 * static_cast<double>(b);
      }
    }
    return ps;
  };
  // the thread counts must really be used (an OMP_THREAD_LIMIT would make the comparison empty)
  int team = 0;
#pragma omp parallel num_threads(7)
#pragma omp single
  team = omp_get_num_threads();
  ASSERT_EQ(team, 7) << "the OpenMP runtime would not start 7 threads";
  // 0.03 m cells: 34 x 17; 0.6 m cells: 2 x 1, fewer cells than threads (empty ranges)
  for (const double cell_m : {0.03, 0.6}) {
    const CellGrid grid = CellGrid::covering(0.0, 1.0, 0.0, 0.5, cell_m);
    const auto sorted = [&](int threads) {
      ParticleStore ps = store();
      CellStarts fluid, boundary;
      SortScratch scratch;
      sort_fluid_by_cell(grid, domain, ps, fluid, scratch, threads);
      sort_boundary_by_cell(grid, ps, boundary, scratch, threads);
      return std::make_tuple(std::move(ps), fluid.start, boundary.start);
    };
    const auto [one, fluid_one, boundary_one] = sorted(1);
    for (const int threads : {2, 3, 7}) {
      const auto [ps, fluid, boundary] = sorted(threads);
      SCOPED_TRACE(std::to_string(threads) + " threads, cells of " + std::to_string(cell_m) + " m");
      EXPECT_EQ(fluid, fluid_one);
      EXPECT_EQ(boundary, boundary_one);
      EXPECT_EQ(ps.fluid_active, one.fluid_active);
      EXPECT_EQ(ps.id, one.id);
      EXPECT_EQ(ps.structure, one.structure);
      for (const auto field : {&ParticleStore::x, &ParticleStore::z, &ParticleStore::u, &ParticleStore::w,
                               &ParticleStore::rho, &ParticleStore::mass, &ParticleStore::rest_x,
                               &ParticleStore::rest_z, &ParticleStore::normal_x, &ParticleStore::normal_z}) {
        EXPECT_TRUE(ps.*field == one.*field);
      }
    }
    // and the one-thread fluid order is the stable order by cell, then z (checked independently);
    // lost particles (outside the domain) go last, in their old order (z 0 for all of them: ties)
    const ParticleStore original = store();
    std::vector<std::tuple<int, double, std::uint32_t>> expected;
    for (std::size_t i = 0; i < original.fluid_count; ++i) {
      const bool in = inside_domain(domain, original.x[i], original.z[i]);
      expected.emplace_back(in ? grid.cell_of(original.x[i], original.z[i]) : grid.cell_count(),
                            in ? original.z[i] : 0.0, original.id[i]);
    }
    std::stable_sort(expected.begin(), expected.end(), [](const auto& a, const auto& b) {
      if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) < std::get<0>(b);
      return std::get<1>(a) < std::get<1>(b);
    });
    ASSERT_LT(one.fluid_active, one.fluid_count);   // some are lost: that bucket is exercised too
    for (std::size_t i = 0; i < one.fluid_count; ++i) {
      ASSERT_EQ(one.id[i], std::get<2>(expected[i])) << i;
      ASSERT_EQ(one.u[i], original.u[one.id[i]]) << i;   // the fields moved with their particle
    }
  }
}

TEST(NeighbourSearch, NeighboursOfPointMatchBruteForce) {
  FluidSetup setup;
  setup.domain = {0.0, 1.0, 0.0, 0.5};
  setup.d0_m = 0.01;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(0.0, 1.0), uz(0.0, 0.5);
  for (int i = 0; i < 2000; ++i) {
    SeedParticle p;
    p.position = Vec2(ux(rng), uz(rng));
    if (i % 10 == 0) {
      p.role = ParticleRole::wall;
      p.normal = Vec2(0.0, 1.0);
    }
    setup.particles.push_back(p);
  }
  setup.physics.threads = 1;
  setup.physics.eos.depth_ref_m = 0.325;   // any valid speed of sound: the search does not use it
  const Fluid fluid(setup);
  const ParticleView v = fluid.particles();
  for (const double radius : {0.005, 0.026, 0.08}) {
    for (const Vec2& point : {Vec2(0.5, 0.25), Vec2(0.0, 0.0), Vec2(0.99, 0.3)}) {
      std::set<std::uint32_t> found, brute;
      fluid.neighbours_of_point(point, radius, [&](std::size_t j, double r) {
        found.insert(v.id[j]);
        EXPECT_NEAR(r, std::hypot(v.x[j] - point.x(), v.z[j] - point.y()), 1e-15);
      });
      for (std::size_t j = 0; j < v.size; ++j)
        if (std::hypot(v.x[j] - point.x(), v.z[j] - point.y()) <= radius) brute.insert(v.id[j]);
      EXPECT_EQ(found, brute) << radius;
    }
  }
}

}  // namespace
}  // namespace coflume::sph
