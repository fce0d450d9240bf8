// What the machine's cores share, measured: the same fixed work on 1 thread and on N threads (each
// thread its own copy of the work), for three kinds of loop. Prints each loop's throughput on N
// threads over 1 thread; N independent cores give N for the first two, and a ratio well below N
// says what the threads share:
//   fma     ten independent chains of four-lane fused multiply-adds: bound by the FP pipes. On two
//           hyperthreads of one physical core (which a VM's vCPUs may be) the ratio stays near 1.
//   chain   one dependent chain of scalar multiplies: bound by latency, uses one pipe a fraction of
//           the time; near N even on hyperthreads. A low ratio here means the vCPUs get less than
//           a whole core each (the host's other guests, or CPU time shared with another vCPU).
//   stream  sums over an array far larger than the caches: bound by memory bandwidth.
// docs/performance_sph.md ("Two threads") reads the SPH step's 2-thread speed-up against these.
// Usage: core_sharing_probe [--threads N] [--repeats R]

#include <CLI/CLI.hpp>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

namespace {

using Lanes = double __attribute__((vector_size(32)));

[[gnu::target("avx2,fma"), gnu::noinline]] double fma_loop(long iterations) {
  // Ten chains in registers: more than latency (4 cycles) times pipes (2) on current x86 cores.
  Lanes a0 = Lanes{} + 1.0, a1 = a0 + 0.1, a2 = a0 + 0.2, a3 = a0 + 0.3, a4 = a0 + 0.4;
  Lanes a5 = a0 + 0.5, a6 = a0 + 0.6, a7 = a0 + 0.7, a8 = a0 + 0.8, a9 = a0 + 0.9;
  const Lanes m = Lanes{} + 0.999999, c = Lanes{} + 1e-7;
  for (long i = 0; i < iterations; ++i) {
    a0 = a0 * m + c; a1 = a1 * m + c; a2 = a2 * m + c; a3 = a3 * m + c; a4 = a4 * m + c;
    a5 = a5 * m + c; a6 = a6 * m + c; a7 = a7 * m + c; a8 = a8 * m + c; a9 = a9 * m + c;
  }
  const Lanes s = ((a0 + a1) + (a2 + a3)) + ((a4 + a5) + (a6 + a7)) + (a8 + a9);
  return s[0] + s[1] + s[2] + s[3];
}

[[gnu::noinline]] double chain_loop(long iterations) {
  double x = 1.0;
  for (long i = 0; i < iterations; ++i) {
    x = x * 0.9999999 + 1e-9;
    asm volatile("" : "+x"(x));
  }
  return x;
}

[[gnu::noinline]] double stream_loop(const std::vector<double>& data, int passes) {
  double s = 0.0;
  for (int p = 0; p < passes; ++p) {
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
    for (std::size_t i = 0; i + 3 < data.size(); i += 4) {
      a0 += data[i];
      a1 += data[i + 1];
      a2 += data[i + 2];
      a3 += data[i + 3];
    }
    s += (a0 + a1) + (a2 + a3);
  }
  return s;
}

// Wall seconds for every thread of `threads` to run work(thread) once (all start together); team
// gets how many threads the runtime started.
template <class Work>
double timed(int threads, Work&& work, int& team) {
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(threads) reduction(+ : sink)
  {
    sink += work(omp_get_thread_num());
#pragma omp single nowait
    team = omp_get_num_threads();
  }
  const auto t1 = std::chrono::steady_clock::now();
  if (sink == 12345.678) std::printf("%g\n", sink);   // keep the work
  return std::chrono::duration<double>(t1 - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Throughput of FP-bound, latency-bound and memory-bound loops on 1 and N threads"};
  int threads = 2, repeats = 5;
  app.add_option("--threads", threads, "threads N to compare with 1 (each touches 256 MiB)")->check(CLI::Range(2, 64));
  app.add_option("--repeats", repeats, "repeats (the best of each is taken)")->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);

  const long fma_iterations = 100'000'000, chain_iterations = 200'000'000;
  std::vector<std::vector<double>> arrays(threads, std::vector<double>(32u << 20, 1.0));   // 256 MiB each
  const int passes = 4;
  struct Loop {
    const char* name;
    double work_per_thread;   // what one thread does, in the unit printed
    const char* unit;
    std::function<double(int)> run;
  };
  const std::vector<Loop> loops = {
      {"fma", 10.0 * 4 * 2 * fma_iterations * 1e-9, "GFLOP/s", [&](int) { return fma_loop(fma_iterations); }},
      {"chain", chain_iterations * 1e-9, "G steps/s", [&](int) { return chain_loop(chain_iterations); }},
      {"stream", passes * 8.0 * arrays[0].size() * 1e-9, "GB/s",
       [&](int t) { return stream_loop(arrays[t], passes); }},
  };
  std::printf("%-7s %10s %10s %6s  unit (best of %d repeats; %d threads against 1)\n", "loop", "1 thread",
              "N threads", "ratio", repeats, threads);
  for (const Loop& loop : loops) {
    double best1 = 1e300, bestn = 1e300;
    int team1 = 0, team = 0;
    for (int r = 0; r < repeats; ++r) {
      best1 = std::min(best1, timed(1, loop.run, team1));
      bestn = std::min(bestn, timed(threads, loop.run, team));
    }
    if (team != threads) {
      std::fprintf(stderr, "core_sharing_probe: asked for %d threads, the OpenMP runtime started %d\n",
                   threads, team);
      return 1;
    }
    const double rate1 = loop.work_per_thread / best1, raten = threads * loop.work_per_thread / bestn;
    std::printf("%-7s %10.2f %10.2f %6.2f  %s\n", loop.name, rate1, raten, raten / rate1, loop.unit);
  }
  return 0;
}
