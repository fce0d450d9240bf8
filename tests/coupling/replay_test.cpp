// `flume replay` (coupling/run/replay.hpp): the gauge record of a run, played back into a controller.
// The oracle for the plumbing is the run itself: replayed through the run's own controller, the
// paddle motion must come back bit for bit. Through another controller, the replay must equal that
// controller driven directly, step by step, with the recorded elevations (no master, no playback).
// Runs that cannot be replayed are refused before anything is written.
#include "coupling/cosim/playback_component.hpp"
#include "coupling/io/time_series_reader.hpp"
#include "coupling/run/output_folder.hpp"
#include "coupling/run/replay.hpp"
#include "coupling/run/run_scene.hpp"
#include "coupling/scene/scene.hpp"
#include "wavemaker/piston_controller.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>
#include <string>
#include <system_error>

namespace coflume::run {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(COFLUME_SOURCE_DIR) / "tests/coupling/scenes";

// ctest runs each test in its own process, several at once: every process records its own run in
// folders of its own, so that no test clears a folder another process is writing. They are removed
// when the process ends.
struct ScratchFolders {
  std::vector<fs::path> made;
  ~ScratchFolders() {
    std::error_code ignored;
    for (const fs::path& d : made) fs::remove_all(d, ignored);
  }
};

fs::path fresh_dir(const std::string& name) {
  static ScratchFolders scratch;
  const fs::path d =
      fs::temp_directory_path() / ("coflume_replay_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  scratch.made.push_back(d);
  return d;
}

// The tiny paddle flume (0.3 s, variable SPH step) with each {from, to} edit applied to its text
// (every occurrence; each must occur).
fs::path scene_variant(const fs::path& dir, const std::string& name,
                       const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(kScenes / "tiny_paddle_flume.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : edits) {
    std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the scene";
    for (; at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  }
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// One short coupled SPH run shared by the tests (it takes a few seconds).
const fs::path& recorded_run() {
  static const fs::path dir = [] {
    const fs::path root = fresh_dir("recorded");
    run_scene(scene::load_scene((kScenes / "tiny_paddle_flume.yaml").string()),
              {.out_dir = root / "run", .threads = 1, .quiet = true});
    return root / "run";
  }();
  return dir;
}

TEST(Replay, TheRunsOwnControllerReproducesTheRecordedPaddleBitForBit) {
  const fs::path out = fresh_dir("own") / "replay";
  const ReplayResult r = replay_controller({.run_dir = recorded_run(), .out_dir = out});
  EXPECT_TRUE(r.identical);
  EXPECT_EQ(r.paddle_x_max_abs_difference_m, 0.0);

  const io::TimeSeries record = io::read_hdf5_time_series(recorded_run() / "exchange.h5");
  const io::TimeSeries replay = io::read_hdf5_time_series(out / "exchange.h5");
  ASSERT_GT(record.t_s.size(), 100u);  // the SPH run's variable steps, one row each
  ASSERT_EQ(replay.t_s.size(), record.t_s.size());
  EXPECT_EQ(r.steps + 1, record.t_s.size());
  for (std::size_t i = 0; i < record.t_s.size(); ++i) {
    ASSERT_EQ(replay.t_s[i], record.t_s[i]) << "row " << i;
    ASSERT_EQ(replay.column("recorded_fluid.eta_paddle_m")[i], record.column("fluid.eta_paddle_m")[i]) << "row " << i;
    ASSERT_EQ(replay.column("controller.paddle_x_m")[i], record.column("controller.paddle_x_m")[i]) << "row " << i;
    ASSERT_EQ(replay.column("controller.paddle_u_m_s")[i], record.column("controller.paddle_u_m_s")[i]) << "row " << i;
  }
  const auto summary = nlohmann::json::parse(std::ifstream(out / "replay.json"));
  EXPECT_TRUE(summary.at("identical_to_record").get<bool>());
  EXPECT_TRUE(fs::exists(out / "exchange.csv"));
  EXPECT_TRUE(fs::exists(out / "controller_scene.yaml"));
}

TEST(Replay, AnotherControllerAnswersTheRecordedGaugeAsItWouldDrivenDirectly) {
  const fs::path root = fresh_dir("other");
  const fs::path variant = scene_variant(root, "fast_drift.yaml", {{"corner_period_s: 20.0", "corner_period_s: 2.0"}});
  const ReplayResult r = replay_controller({.run_dir = recorded_run(), .controller_scene = variant,
                                            .out_dir = root / "replay"});
  EXPECT_FALSE(r.identical);
  EXPECT_GT(r.paddle_x_max_abs_difference_m, 0.0);

  // The same controller, stepped by hand on the record's grid with the recorded elevations.
  const scene::Scene s = scene::load_scene(variant.string());
  wavemaker::PistonController direct(*s.controller);
  const io::TimeSeries record = io::read_hdf5_time_series(recorded_run() / "exchange.h5");
  const io::TimeSeries replay = io::read_hdf5_time_series(root / "replay" / "exchange.h5");
  const auto& eta = record.column("fluid.eta_paddle_m");
  const auto& x = replay.column("controller.paddle_x_m");
  const auto& u = replay.column("controller.paddle_u_m_s");
  ASSERT_EQ(x.size(), eta.size());
  for (std::size_t i = 0; i + 1 < eta.size(); ++i) {
    const cosim::TimePoint t0 = cosim::to_time_point(record.t_s[i]), t1 = cosim::to_time_point(record.t_s[i + 1]);
    direct.set_measured_elevation_m(eta[i]);
    direct.do_step(cosim::to_seconds(t0), cosim::to_seconds(t1 - t0));
    ASSERT_EQ(x[i + 1], direct.paddle_position_m()) << "row " << i + 1;
    ASSERT_EQ(u[i + 1], direct.paddle_velocity_m_per_s()) << "row " << i + 1;
  }
}

TEST(Replay, RefusesADecimatedExchangeBeforeWritingAnything) {
  const fs::path root = fresh_dir("decimated");
  const fs::path decimated = scene_variant(root, "decimated.yaml", {{"\noutput:", "\ncoupling: {record_every_n_steps: 2}\noutput:"}});
  run_scene(scene::load_scene(decimated.string()), {.out_dir = root / "run", .threads = 1, .quiet = true});
  try {
    replay_controller({.run_dir = root / "run", .out_dir = root / "replay"});
    FAIL() << "a decimated exchange was replayed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("record_every_n_steps"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root / "replay"));
}

TEST(Replay, RefusesAControllerWhoseGaugeIsElsewhere) {
  const fs::path root = fresh_dir("gauge");
  // The controller's gauge and the scene's paddle probe move together (the loader ties them).
  const fs::path moved = scene_variant(root, "moved.yaml", {{"gauge_distance_m: 0.05", "gauge_distance_m: 0.1"},
                                                                     {"offset_m: 0.05", "offset_m: 0.1"}});
  ASSERT_NO_THROW(scene::load_scene(moved.string()));
  try {
    replay_controller({.run_dir = recorded_run(), .controller_scene = moved, .out_dir = root / "replay"});
    FAIL() << "a controller with another gauge distance was replayed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the run measured at 0.05 m"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root / "replay"));
}

TEST(Replay, NeverOverwritesTheRunItReads) {
  const fs::path root = fresh_dir("overwrite_run");
  const fs::path run = root / "run";
  run_scene(scene::load_scene((kScenes / "tiny_paddle_flume.yaml").string()),
            {.out_dir = run, .threads = 1, .quiet = true, .stop_after_steps = 20});
  for (const fs::path& out : {run, root, run / "."}) {
    EXPECT_THROW(replay_controller({.run_dir = run, .out_dir = out, .overwrite = true}), OutputFolderError) << out;
    EXPECT_TRUE(fs::exists(run / "exchange.h5")) << out;
  }
  // A folder inside the run is fine: the run is only read.
  EXPECT_NO_THROW(replay_controller({.run_dir = run, .out_dir = run / "replay"}));
  const auto summary = nlohmann::json::parse(std::ifstream(run / "replay" / "replay.json"));
  EXPECT_TRUE(summary.at("source_partial").get<bool>());  // the run stopped after 20 steps
  EXPECT_EQ(summary.at("source_run_status"), "stopped");
}

// An FMU controller given by a path relative to the scene file: the replay finds it as the run did
// (against the folder of the scene the run started from, not the run folder) and reproduces the
// paddle of the FMU-driven run (linear fluid, fixed steps) bit for bit.
TEST(Replay, AnFmuControllerWithARelativePathReplaysBitForBit) {
  const fs::path root = fresh_dir("fmu");
  fs::create_directories(root / "scenes");
  fs::copy_file(fs::path(COFLUME_BINARY_DIR) / "coflume_piston_controller.fmu", root / "scenes" / "controller.fmu");
  const fs::path scene_file = root / "scenes" / "fmu.yaml";
  std::ofstream(scene_file) << R"(name: replay_fmu
end_time_s: 4.0
fluid: linear
linear_flume: {depth_m: 0.5, length_m: 8.0, mode_count: 400, max_step_s: 0.016}
controller_fmu: {path: controller.fmu}
probes:
  - {name: eta_paddle, kind: paddle_surface_elevation, offset_m: 0.0}
output: {probe_interval_s: 0.016}
)";
  run_scene(scene::load_scene(scene_file.string()), {.out_dir = root / "run", .quiet = true});
  const ReplayResult r = replay_controller({.run_dir = root / "run", .out_dir = root / "replay"});
  EXPECT_TRUE(r.identical);
  EXPECT_GT(r.steps, 200u);
  const auto summary = nlohmann::json::parse(std::ifstream(root / "replay" / "replay.json"));
  EXPECT_EQ(summary.at("status"), "completed");
  EXPECT_FALSE(summary.at("source_partial").get<bool>());
}

TEST(Replay, RefusesAFolderThatIsNotEmpty) {
  const fs::path root = fresh_dir("busy");
  fs::create_directories(root / "replay");
  std::ofstream(root / "replay" / "keep.txt") << "earlier results\n";
  EXPECT_THROW(replay_controller({.run_dir = recorded_run(), .out_dir = root / "replay"}), OutputFolderError);
  EXPECT_TRUE(fs::exists(root / "replay" / "keep.txt"));
}

TEST(PlaybackComponent, AStepOffTheRecordedGridIsAnError) {
  using namespace cosim;
  PlaybackComponent p({to_time_point(0.0), to_time_point(0.1), to_time_point(0.3)}, {1.0, 2.0, 3.0}, "eta_m", "m", {});
  p.setup_experiment(time_zero, to_time_point(0.3));
  p.enter_initialisation();
  p.exit_initialisation();
  EXPECT_EQ(p.next_stable_step(), to_duration(0.1));
  p.do_step(time_zero, to_duration(0.1));
  EXPECT_EQ(p.get_real(1), 2.0);
  EXPECT_EQ(p.next_stable_step(), to_duration(0.2));
  const std::vector<std::uint8_t> saved = p.get_state();
  p.do_step(to_time_point(0.1), to_duration(0.2));
  EXPECT_EQ(p.get_real(1), 3.0);
  p.set_state(saved);
  EXPECT_EQ(p.get_real(1), 2.0);
  // A state cut short is refused and leaves the component as it was.
  const std::vector<std::uint8_t> cut(saved.begin(), saved.begin() + 4);
  EXPECT_THROW(p.set_state(cut), std::exception);
  EXPECT_EQ(p.get_real(1), 2.0);
  EXPECT_THROW(p.do_step(to_time_point(0.1), to_duration(0.15)), ComponentError);
}

}  // namespace
}  // namespace coflume::run
