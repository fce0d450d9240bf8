#pragma once
// `flume run`: one scene from validated input to a complete output folder, and `flume run --resume`.
//
// Phases (run_scene):
//   1. prepare   everything that can fail on bad input (fluid setup, probes, output folder check);
//                nothing is written before this passes.
//   2. open      the output folder: scene copy, manifest (status running), series writers.
//   3. couple    the fluid (and the controller, when the scene has one) as co-simulation components
//                under the master, one communication step per fluid step.
//   4. advance   step the master; after each step sample probes and diagnostics at their intervals,
//                write snapshots, report progress, write a checkpoint when one is due.
//   5. close     flush the series, write the manifest (status completed, timings, throughput).
// resume_run replaces 1-3: it reads the folder's checkpoint, loads the scene copy, cuts every series
// back to the rows it held at the checkpoint and restores the master's state; 4 and 5 follow. The
// continued run is bit-identical to one that never stopped (tests/coupling/run_resume_test.cpp).
// Checkpoints (coupling/run/checkpoint.hpp) are written every `output.checkpoint_interval_s` of
// simulated time and every `output.checkpoint_wall_interval_s` of wall time, when
// `stop_after_steps` is reached, and on SIGINT or SIGTERM, after which the run ends cleanly.
// Output folder layout: docs/outputs.md.

#include "coupling/scene/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

namespace coflume::run {

struct RunOptions {
  std::filesystem::path out_dir;
  bool overwrite = false;
  int threads = 0;                     // 0: the scene's choice, else all cores (OpenMP default)
  bool quiet = false;                  // no progress output
  std::int64_t stop_after_steps = 0;   // > 0: stop with a checkpoint after this many steps of this
                                       // invocation (a run chopped to fit a batch job's time limit)
  double max_memory_bytes = 0.0;       // > 0: the memory the scene may take (`--max-memory`); 0: what
                                       // the machine has available (scene::check_scene_fits)
  // Resume only: physics.monitors keys set over the scene copy's (`--monitor KEY=VALUE`), for a run
  // stopped by a monitor to go on from its last checkpoint with a wider bound. They are recorded in
  // the manifest's `resumed` entry and kept by later resumes unless set again.
  std::vector<std::pair<std::string, std::string>> monitor_overrides{};
};

enum class RunStatus { completed, stopped, interrupted };

struct RunResult {
  RunStatus status = RunStatus::completed;
  int signal = 0;                     // interrupted: SIGINT or SIGTERM
  bool checkpoint_written = false;    // stopped / interrupted: whether it left a checkpoint
  std::int64_t steps = 0;             // all steps of the run (earlier invocations included)
  double simulated_s = 0.0;
  double wall_s = 0.0;                // all invocations together
  double mean_dt_s = 0.0;
  std::size_t particles = 0;
  double particle_steps_per_s = 0.0;
};

// Throws SceneError for bad scenes, OutputFolderError for a refused folder (both before writing),
// std::runtime_error when the simulation itself fails (the manifest then says so).
RunResult run_scene(const scene::Scene& scene, const RunOptions& options);

// Continues the run in options.out_dir from its checkpoint (options.overwrite is ignored). Throws
// CheckpointError for a folder without a usable checkpoint, a completed run or a changed scene copy,
// before anything in the folder is changed.
RunResult resume_run(const RunOptions& options);

}  // namespace coflume::run
