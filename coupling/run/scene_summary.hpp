#pragma once
// What a scene will cost before it runs: built once by `flume check` and printed at the start of
// `flume run`.

#include "coupling/scene/scene.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace coflume::run {

// The largest whole flume `flume check` builds to count what a hybrid scene saves (about 1 GB at peak);
// a larger one is estimated.
inline constexpr double kWholeFlumeBuildLimit = 2e6;

struct SceneSummary {
  std::size_t fluid_particles = 0, wall_particles = 0, paddle_particles = 0;
  std::vector<std::string> active_physics;
  double smoothing_length_m = 0.0;
  double initial_dt_s = 0.0;          // Monaghan & Kos step of the initial state
  double estimated_steps = 0.0;       // (physics.settle_s + end_time) / initial dt
  std::size_t memory_bytes = 0;       // the solver's own count, after construction
  int threads = 1;
  double estimated_wall_s = 0.0;      // estimated_steps at the throughput below
  double assumed_particle_steps_per_s = 0.0;
  std::string lanes;                  // the CPU's SIMD lanes the assumed throughput is for
  int timed_steps = 0;                // steps of this scene timed here (0: the benchmark figure used)
  std::string timing_note;            // why the timing stopped, where it did
  // The hybrid fluid: the particles the same scene builds as the whole flume in SPH, and the far
  // field's mode counts.
  double whole_flume_particles = 0.0;
  bool whole_flume_estimated = false;  // above kWholeFlumeBuildLimit: sph::estimate_particles, not built
  int far_field_modes = 0, face_model_modes = 0;
};

// How long summarise_scene may step the scene's own fluid to measure its throughput on this machine:
// one untimed step, then timed steps until `wall_s` has passed or `max_steps` were taken, but at
// least 2 (so a large scene takes 3 steps whatever wall_s says). With max_steps 0 nothing is stepped
// and the benchmark figure of this CPU's lanes is assumed.
struct TimingBudget {
  double wall_s = 0.5;
  int max_steps = 50;
};

SceneSummary summarise_scene(const scene::Scene& scene, int threads, TimingBudget timing = {});
// sampled_loop: sampled_loop_lines' text, printed after the controller's lines.
std::string format_summary(const scene::Scene& scene, const SceneSummary& summary,
                           std::string_view sampled_loop = {});
// `flume check` for a scene whose fluid is the modal linear flume (no particles to build).
std::string format_linear_summary(const scene::Scene& scene, std::string_view sampled_loop = {});

// `flume check` on an absorbing controller whose loop runs at a fixed communication step (coupling.step_s,
// or the modal flume's linear_flume.max_step_s): the |R| of packet experiments in the modal flume at
// that step (wavemaker::run_packet_absorption) at the wave's kh and at kh 2, and a warning where the
// sampled loop diverges, comes back amplified or the step is longer than T/4. Empty without absorption
// or where the loop follows the SPH fluid's own step; with measure false, one line saying it was not
// measured. Takes about a second per packet at T/1000.
std::string sampled_loop_lines(const scene::Scene& scene, bool measure);

}  // namespace coflume::run
