#include "sph/core/thread_split.hpp"

#include <algorithm>
#include <stdexcept>

namespace coflume::sph {

void split_among_threads(const CellGrid& grid, const CellStarts& fluid, const CellStarts& boundary,
                         bool boundary_gathers, int threads, ThreadSplit& split) {
  if (threads < 1) throw std::invalid_argument("split_among_threads: threads expected >= 1");
  const std::uint32_t* fs = fluid.start.data();
  const std::uint32_t* bs = boundary.start.data();
  const int rows = grid.rows, columns = grid.columns;
  // Weight of the columns before column c (monotone in c): fluid particles, plus boundary ones.
  const auto weight_before = [&](int c) {
    const std::uint64_t w = fs[c * rows] - fs[0];
    return boundary_gathers ? w + (bs[c * rows] - bs[0]) : w;
  };
  const std::uint64_t total = weight_before(columns);
  split.column_start.resize(static_cast<std::size_t>(threads) + 1);
  split.fluid_start.resize(static_cast<std::size_t>(threads) + 1);
  split.column_start[0] = 0;
  split.column_start[static_cast<std::size_t>(threads)] = columns;
  for (int t = 1; t < threads; ++t) {
    // The first column whose preceding weight reaches t/threads of the total.
    const std::uint64_t target = total * static_cast<std::uint64_t>(t) / static_cast<std::uint64_t>(threads);
    int lo = split.column_start[static_cast<std::size_t>(t) - 1], hi = columns;
    while (lo < hi) {
      const int mid = lo + (hi - lo) / 2;
      if (weight_before(mid) < target) lo = mid + 1; else hi = mid;
    }
    split.column_start[static_cast<std::size_t>(t)] = lo;
  }
  for (int t = 0; t <= threads; ++t) {
    split.fluid_start[static_cast<std::size_t>(t)] = fs[split.column_start[static_cast<std::size_t>(t)] * rows];
  }
}

}  // namespace coflume::sph
