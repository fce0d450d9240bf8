#pragma once
// `flume replay`: a controller driven by the gauge record of an earlier run instead of a fluid.
//
// The run's exchange record (exchange.h5, every communication step) holds the elevation the fluid
// handed the controller at each step's start. A replay plays that series back as a component
// (cosim::PlaybackComponent) on the same time grid, under the same master and coupling order, into a
// controller from another scene (or the run's own), and records what the controller answers. With
// the run's own controller the replay reproduces the recorded paddle motion bit for bit (tested);
// with another it shows, open loop, what that controller would have done with the same gauge signal:
// the paddle's answer to the recorded gauge, not to the waves it would itself have made. It is
// meant for a slow part of the signal (a gauge's mean-level bias and the drift loop's answer to
// it), which the paddle's own motion changes little; docs/coupling.md, "Replaying a gauge record".
//
// Output folder: exchange.csv/.h5 (the replayed signals, as in a run), controller_scene.yaml (a copy
// of the scene the controller came from), replay.json (status running/completed/failed with the
// error, the source run's status and row count, whether the record ends before the run's end time,
// and the comparison below). A record of a run still going is replayed as far as it is written.
// The coupling order (Gauss-Seidel or Jacobi) is the run's; only the controller (or controller_fmu)
// block and the paddle probe of the controller scene are used, the rest of that scene is ignored.

#include <cstddef>
#include <filesystem>
#include <string>

namespace coflume::run {

struct ReplayOptions {
  std::filesystem::path run_dir{};         // a `flume run` folder with a controller and its exchange
  std::filesystem::path controller_scene{};  // empty: the run's own scene copy
  std::filesystem::path out_dir{};
  bool overwrite = false;
};

struct ReplayResult {
  std::size_t steps = 0;
  double end_s = 0.0;
  double paddle_x_max_abs_difference_m = 0.0;  // replayed against recorded, over every row
  double paddle_u_max_abs_difference_m_s = 0.0;
  bool identical = false;                      // every replayed x and u equal to the record's, bit for bit
};

// Refusals, all before anything is written: scene::SceneError for a bad controller scene;
// OutputFolderError for a non-empty folder without `overwrite`, or one that holds the run or the
// controller scene; std::runtime_error for a run that cannot be replayed (no controller, an exchange
// recorded every n > 1 steps, an absorption gauge elsewhere than the run's, a missing or short
// exchange.h5). Errors of the controller while replaying (std::exception) leave replay.json with
// status "failed" and the error.
ReplayResult replay_controller(const ReplayOptions& options);

}  // namespace coflume::run
