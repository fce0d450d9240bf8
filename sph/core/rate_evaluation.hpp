#pragma once
// One evaluation of the rates (seed eqs. 8-9 with the chosen viscosity, walls and density terms) at
// the particles' current positions, on the cell lists built at the start of the step.

#include "sph/core/cell_grid.hpp"
#include "sph/core/pair_sums.hpp"
#include "sph/core/particle_store.hpp"
#include "sph/core/thread_split.hpp"
#include "sph/physics/delta_sph.hpp"
#include "sph/physics/adami_walls.hpp"
#include "sph/physics/dynamic_boundary.hpp"
#include "sph/physics/mdbc_walls.hpp"
#include "sph/physics/kernel.hpp"
#include "sph/physics/repulsive_walls.hpp"
#include "sph/physics/tait_equation_of_state.hpp"
#include "sph/physics/viscosity.hpp"
#include "sph/physics/xsph.hpp"

#include <optional>

namespace coflume::sph {

// SIMD width of the density and momentum block loops (sph/core/block_sums.hpp): four doubles (AVX2
// in the x86-64-v3 library, SSE2 pairs in the x86-64 one, sph/CMakeLists.txt), eight with AVX-512
// where the CPU has it. The width changes which gatherers share a block, hence (only through the
// z-band cut on a nearly sorted column, and the compiler's choice of fused multiply-adds) possibly
// the last bits; for a given width and library the result is the same for any thread count.
enum class LaneWidth { avx2, avx512 };

// AVX-512 where the CPU has it (F, DQ, VL, BW, CD), else four lanes; the environment variable
// COFLUME_SPH_LANES=avx2 forces four lanes.
LaneWidth fastest_lane_width();
// "AVX2", "SSE2" (four lanes in the x86-64 library) or "AVX-512": how the manifest and `flume check`
// name the lanes.
const char* lane_width_name(LaneWidth w);
// The instruction-set level this library was compiled for: "x86-64-v3" or "x86-64".
const char* instruction_set_level();

// What the rate passes need besides the particles: the chosen terms, built once from the setup.
struct RateModel {
  CellGrid grid;
  Kernel kernel;
  Viscosity viscosity;
  TaitEquationOfState eos;
  std::optional<RepulsiveWalls> repulsive_walls;     // exactly one of the three wall models
  std::optional<DynamicBoundary> dynamic_boundary;
  std::optional<AdamiWalls> adami_walls;            // also the layered walls of mdbc_walls
  std::optional<MdbcWalls> mdbc_walls;              // with adami_walls: the boundary state by mDBC
  std::optional<DeltaSph> delta_sph;
  std::optional<Xsph> xsph;
  bool gradient_correction = false;                  // sph/core/gradient_correction.hpp
  double h_m = 1.0;
  double eta2_m2 = 0.0;                              // 0.01 h^2, keeps 1/(r^2 + eta^2) finite
  double gravity_m_s2 = 9.81;
  int threads = 1;
  LaneWidth lanes = LaneWidth::avx2;
  // physics.pair_arithmetic float: the block loops' pair arithmetic in single precision, eight float
  // lanes (AVX2, also on an AVX-512 CPU); positions and r_ab stay double until the difference, sums
  // of a gatherer in float. Deterministic for any thread count like the double loops, but not
  // bit-identical to them (docs/performance_sph.md).
  bool float_pairs = false;

  // The boundary particles take part in the fluid's sums (dynamic boundaries, Adami walls); with
  // repulsive walls they act only through the wall force.
  bool boundary_in_sums() const { return dynamic_boundary.has_value() || adami_walls.has_value(); }
};

// The two limits of Monaghan & Kos (1999), eq. 4.12 there, over the fluid particles:
// force: min sqrt(h/|f_a|); viscous/sound: min h / (c_a + max_b |h u_ab.r_ab/(r^2+eta^2)|).
struct TimeStepLimits {
  double force_s = 0.0;
  double sound_s = 0.0;
};

struct NeighbourLists {
  const CellStarts* fluid = nullptr;     // fluid particles by cell (+ lost bucket)
  const CellStarts* boundary = nullptr;  // boundary particles by cell (indices from fluid_count)
  const ThreadSplit* split = nullptr;    // the columns and fluid particles of each thread
};

// Phases: equation of state (eq. 11), density pass (eq. 9 [+ SPS stress, delta-SPH]), momentum pass
// (eq. 8 [+ viscosity, walls, gravity]), XSPH if enabled. Writes p, p_over_rho2, drho, ax, az (and
// sps_*, xsph_*) and returns the time-step limits.
TimeStepLimits evaluate_rates(const RateModel& model, const NeighbourLists& lists,
                              ParticleStore& particles);

// Applies the equation of state to every particle (p and P/rho^2), each thread to its share of split.
void apply_equation_of_state(const RateModel& model, const ThreadSplit& split, ParticleStore& particles);

PairFields pair_fields(const ParticleStore& particles);

}  // namespace coflume::sph
