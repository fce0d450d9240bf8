// Throughput of the SPH step (walls, viscosity, integration, dt control included) at the seed
// resolution: d0 = 2.321 mm, still water of depth 0.325 m in a tank (the seed flume cut after the
// structure), a paddle at x = 0 moving sinusoidally. Prints particle-steps per second, ns per
// directed neighbour pair per core, and bytes per particle, for 1 and 2 threads.
//
//   sph_step_bench [--steps N] [--rounds R] [--length-m L] [--threads-list 1,2] [--walls NAME] [--time NAME]
//                  [--viscosity NAME] [--kernel NAME] [--density NAME] [--monitors on|off] [--full-check-every N]
//                  [--gradient-correction] [--hydrostatic-correction] [--wall-pressure-term]
//                  [--pair-arithmetic double|float]
//   default: 40 steps, L = 4.0 m (about 247k particles); --small: L = 0.5 m (about 31k).
//   --rounds R: R rounds of N steps, each round running every thread count in turn on its own fluid;
//   prints the median rate per thread count and the median of the per-round speed-ups.

#include "sph_bench_common.hpp"
#include "sph/fluid.hpp"

#include <omp.h>

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

using namespace coflume::sph;
using coflume::bench::parse_thread_list;
using coflume::bench::seed_paddle_motion;
using coflume::bench::seed_tank;

namespace {

long long directed_pairs(const Fluid& fluid) {
  // Directed neighbour pairs (a, b), a fluid, b any particle in the sums, r < 2h, a != b.
  const ParticleView v = fluid.particles();
  const double support = 2.0 * fluid.smoothing_length_m();
  const std::string& walls = fluid.setup().physics.walls.name;
  const bool dynamic = walls == "dynamic_boundary" || walls == "adami_walls" || walls == "mdbc_walls";   // boundary in the sums
  long long pairs = 0;
  for (std::size_t i = 0; i < v.size; ++i) {
    if (v.role[i] != ParticleRole::fluid) continue;
    fluid.neighbours_of_point(Vec2(v.x[i], v.z[i]), support, [&](std::size_t j, double r) {
      if (j != i && r < support && (dynamic || v.role[j] == ParticleRole::fluid)) ++pairs;
    });
  }
  return pairs;
}

// CPU time of the whole process (all threads) [s]: on a shared machine the wall clock includes time
// the benchmark was not scheduled; CPU time does not (cache sharing still slows it).
double process_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec + usage.ru_stime.tv_sec +
         1e-6 * usage.ru_stime.tv_usec;
}

// Smallest, median and largest of the samples (the median of an even count is the mean of the middle two).
std::array<double, 3> spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  const double median = v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  return {v.front(), median, v.back()};
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 40;
  int rounds = 1;
  double length_m = 4.0;
  std::vector<int> threads_list{1, 2};
  PhysicsConfig physics;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    const auto next = [&]() -> std::string {
      if (a + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", arg.c_str()); std::exit(2); }
      return argv[++a];
    };
    if (arg == "--steps") steps = std::stoi(next());
    else if (arg == "--length-m") length_m = std::stod(next());
    else if (arg == "--small") length_m = 0.5;
    else if (arg == "--rounds") rounds = std::stoi(next());
    else if (arg == "--threads-list") threads_list = parse_thread_list(next());
    else if (arg == "--walls") physics.walls.name = next();
    else if (arg == "--time") physics.time.name = next();
    else if (arg == "--viscosity") physics.viscosity.name = next();
    else if (arg == "--kernel") physics.kernel.name = next();
    else if (arg == "--density") physics.density.name = next();
    else if (arg == "--monitors") physics.monitors.enabled = next() == "on";
    else if (arg == "--full-check-every") physics.monitors.full_check_every_n_steps = std::stoi(next());
    else if (arg == "--gradient-correction") physics.kernel.gradient_correction = true;
    else if (arg == "--hydrostatic-correction") physics.density.hydrostatic_correction = true;
    else if (arg == "--wall-pressure-term") physics.walls.pressure_term = true;
    else if (arg == "--pair-arithmetic") physics.pair_arithmetic = next();
    else if (arg == "--help" || arg == "-h") {
      std::printf("sph_step_bench [--steps N] [--rounds R] [--length-m L | --small] [--threads-list 1,2] [--walls NAME]\n"
                  "  [--time NAME] [--viscosity NAME] [--kernel NAME] [--density NAME] [--monitors on|off]\n"
                  "  [--full-check-every N] [--gradient-correction] [--hydrostatic-correction]\n"
                  "  [--wall-pressure-term] [--pair-arithmetic double|float]\n");
      return 0;
    }
    else { std::fprintf(stderr, "unknown argument %s (--help lists them)\n", arg.c_str()); return 2; }
  }
  if (physics.walls.name == "dynamic_boundary") physics.walls.layers = 3;
  if (rounds < 1 || steps < 1 || threads_list.empty()) {
    std::fprintf(stderr, "--steps and --rounds must be at least 1 and --threads-list non-empty\n");
    return 2;
  }
  // One fluid per thread count, built up front, so that the rounds can alternate between them and
  // each round's ratio compares timings taken seconds apart (the machines are shared and noisy).
  std::vector<std::unique_ptr<Fluid>> fluids;
  std::vector<long long> pairs;
  for (int threads : threads_list) {
    physics.threads = threads;
    fluids.push_back(std::make_unique<Fluid>(seed_tank(length_m, physics)));
    pairs.push_back(directed_pairs(*fluids.back()));
    fluids.back()->step(fluids.back()->stable_time_step());   // warm-up (first touch of the arrays)
  }
  std::vector<std::vector<double>> rates(threads_list.size()), speedups(threads_list.size());
  for (int round = 0; round < rounds; ++round) {
    double single_rate = 0.0;
    for (std::size_t c = 0; c < threads_list.size(); ++c) {
      const int threads = threads_list[c];
      Fluid& fluid = *fluids[c];
      const std::size_t n = fluid.particles().size;
      const auto t0 = std::chrono::steady_clock::now();
      const double cpu0 = process_cpu_s();
      for (int s = 0; s < steps; ++s) {
        const double dt = fluid.stable_time_step();
        fluid.set_paddle_motion(seed_paddle_motion(fluid.time_s()), seed_paddle_motion(fluid.time_s() + dt));
        fluid.step(dt);
      }
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu_s = process_cpu_s() - cpu0;
      const double rate = static_cast<double>(n) * steps / wall_s;
      if (threads == 1) single_rate = rate;
      rates[c].push_back(rate);
      if (threads > 1 && single_rate > 0.0) speedups[c].push_back(rate / single_rate);
      // Two rate evaluations per step (both integrators); each pair is visited by the density and
      // the momentum pass.
      const double ns_per_pair_core =
          wall_s * 1e9 * threads / (static_cast<double>(pairs[c]) * steps * 2);
      std::printf("%sthreads %d: %zu particles (%lld directed pairs), %d steps in %.3f s: %.3f M "
                  "particle-steps/s (%.3f M/s per core), %.2f ns per directed pair per core per "
                  "evaluation%s\n",
                  rounds > 1 ? ("round " + std::to_string(round + 1) + ", ").c_str() : "",
                  threads, n, pairs[c], steps, wall_s, rate * 1e-6, rate * 1e-6 / threads,
                  ns_per_pair_core,
                  (threads > 1 && single_rate > 0.0)
                      ? (", speed-up " + std::to_string(rate / single_rate)).c_str()
                      : "");
      std::printf("          CPU time %.3f s (all threads): %.3f M particle-steps per CPU-second, "
                  "%.2f ns per directed pair per CPU per evaluation\n",
                  cpu_s, static_cast<double>(n) * steps / cpu_s * 1e-6,
                  cpu_s * 1e9 / (static_cast<double>(pairs[c]) * steps * 2));
    }
  }
  if (rounds > 1) {
    for (std::size_t c = 0; c < threads_list.size(); ++c) {
      const auto [lo, med, hi] = spread(rates[c]);
      std::printf("summary, threads %d over %d rounds: median %.3f M particle-steps/s (%.3f M/s per "
                  "core), range %.3f-%.3f",
                  threads_list[c], rounds, med * 1e-6, med * 1e-6 / threads_list[c], lo * 1e-6,
                  hi * 1e-6);
      if (!speedups[c].empty()) {
        const auto [slo, smed, shi] = spread(speedups[c]);
        std::printf("; speed-up over 1 thread in the same round: median %.3f, range %.3f-%.3f", smed,
                    slo, shi);
      }
      std::printf("\n");
    }
  }
  const Fluid fluid(seed_tank(length_m, physics));
  std::printf("bytes per particle (particle arrays, cell lists, sort scratch): %.1f; physics: %s "
              "%s %s %s, %s pair arithmetic; monitors %s\n",
              static_cast<double>(fluid.memory_bytes()) / fluid.particles().size,
              physics.kernel.name.c_str(),
              physics.viscosity.name.c_str(), physics.time.name.c_str(),
              physics.walls.name.c_str(), physics.pair_arithmetic.c_str(), physics.monitors.enabled ? "on" : "off");
  return 0;
}
