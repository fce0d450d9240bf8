#include "coupling/run/replay.hpp"

#include "coupling/cosim/controller_component.hpp"
#include "coupling/cosim/master.hpp"
#include "coupling/cosim/playback_component.hpp"
#include "coupling/fmu/fmu_component.hpp"
#include "coupling/io/time_series_reader.hpp"
#include "coupling/run/atomic_file.hpp"
#include "coupling/run/output_folder.hpp"
#include "coupling/run/recorders.hpp"
#include "coupling/scene/scene.hpp"
#include "coupling/version.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace coflume::run {

namespace fs = std::filesystem;

namespace {

// The recorded run: its scene copy and the exchanged signals, checked to be replayable.
struct RecordedRun {
  scene::Scene scene;
  io::TimeSeries exchange;
  std::string gauge_column;  // "fluid.<paddle gauge output>"
};

RecordedRun read_recorded_run(const fs::path& dir) {
  const fs::path scene_copy = dir / "scene.yaml";
  if (!fs::exists(scene_copy))
    throw std::runtime_error(fmt::format("'{}' is not a run folder: no scene.yaml", dir.string()));
  RecordedRun r{scene::load_scene(scene_copy.string()), {}, {}};
  if (!r.scene.controller && !r.scene.controller_fmu)
    throw std::runtime_error(fmt::format("the run in '{}' has no controller, so no gauge record to replay",
                                         dir.string()));
  if (r.scene.coupling.record_every_n_steps != 1)
    throw std::runtime_error(fmt::format(
        "the run in '{}' recorded its exchange every {} steps (coupling.record_every_n_steps); a replay needs "
        "every communication step",
        dir.string(), r.scene.coupling.record_every_n_steps));
  r.exchange = io::read_hdf5_time_series(dir / "exchange.h5");
  for (const auto& name : r.exchange.names)
    if (name.starts_with("fluid.")) r.gauge_column = name;
  if (r.gauge_column.empty() || r.exchange.t_s.size() < 2)
    throw std::runtime_error(fmt::format("'{}' holds no fluid signal with at least two rows",
                                         (dir / "exchange.h5").string()));
  return r;
}

std::unique_ptr<cosim::Component> make_controller(const scene::Scene& s) {
  if (s.controller) return std::make_unique<cosim::ControllerComponent>(*s.controller);
  return fmu::FmuComponent::load(s.controller_fmu->resolved_path);
}

}  // namespace

ReplayResult replay_controller(const ReplayOptions& options) {
  // Everything that can refuse the input, before anything is written.
  check_output_folder(options.out_dir, options.overwrite);
  const RecordedRun run = read_recorded_run(options.run_dir);
  const fs::path scene_path = options.controller_scene.empty() ? options.run_dir / "scene.yaml" : options.controller_scene;
  const scene::Scene controller_scene = scene::load_scene(scene_path.string());
  if (!controller_scene.controller && !controller_scene.controller_fmu)
    throw std::runtime_error(fmt::format("'{}' has no controller block to replay", scene_path.string()));
  if (controller_scene.controller && run.scene.controller &&
      controller_scene.controller->gauge_distance_m != run.scene.controller->gauge_distance_m)
    throw std::runtime_error(fmt::format(
        "'{}' puts the absorption gauge {} m in front of the paddle, the run measured at {} m; a record holds "
        "the elevation at one place only",
        scene_path.string(), controller_scene.controller->gauge_distance_m, run.scene.controller->gauge_distance_m));

  std::vector<cosim::TimePoint> times;
  times.reserve(run.exchange.t_s.size());
  for (double t : run.exchange.t_s) times.push_back(cosim::to_time_point(t));
  const std::string gauge = run.gauge_column.substr(std::string("fluid.").size());
  auto controller = make_controller(controller_scene);
  auto playback = std::make_unique<cosim::PlaybackComponent>(
      times, run.exchange.column(run.gauge_column), gauge, "m",
      std::vector<cosim::PlaybackInput>{{"paddle_x_m", "m"}, {"paddle_u_m_s", "m/s"}});
  const cosim::TimePoint end = playback->last_time();

  cosim::Master master({.start = times.front(),
                        .stop = end,
                        .step = cosim::FollowComponentStep{"recorded_fluid", std::nullopt},
                        .algorithm = cosim::coupling_algorithm_from_name(run.scene.coupling.algorithm)});
  master.add_component("controller", std::move(controller));
  master.add_component("recorded_fluid", std::move(playback));
  master.connect("recorded_fluid." + gauge, "controller.eta_measured_m");
  master.connect("controller.paddle_x_m", "recorded_fluid.paddle_x_m");
  master.connect("controller.paddle_u_m_s", "recorded_fluid.paddle_u_m_s");

  prepare_output_folder(options.out_dir, options.overwrite);
  fs::copy_file(scene_path, options.out_dir / "controller_scene.yaml");
  auto writer = open_series(options.out_dir, "exchange", master.exchanged_signals(), nullptr);
  CountingWriter* exchange = writer.get();
  master.add_recorder(std::move(writer));
  master.initialise();
  master.run();
  master.terminate();
  exchange->flush();

  // Compare with the record row by row (the replay steps on the record's grid, so rows pair up).
  const io::TimeSeries replayed = io::read_hdf5_time_series(options.out_dir / "exchange.h5");
  const auto& x0 = run.exchange.column("controller.paddle_x_m");
  const auto& u0 = run.exchange.column("controller.paddle_u_m_s");
  const auto& x1 = replayed.column("controller.paddle_x_m");
  const auto& u1 = replayed.column("controller.paddle_u_m_s");
  ReplayResult result;
  result.steps = static_cast<std::size_t>(master.steps_taken());
  result.end_s = cosim::to_seconds(end);
  result.identical = x1.size() == x0.size();
  for (std::size_t i = 0; i < std::min(x0.size(), x1.size()); ++i) {
    result.paddle_x_max_abs_difference_m = std::max(result.paddle_x_max_abs_difference_m, std::abs(x1[i] - x0[i]));
    result.paddle_u_max_abs_difference_m_s = std::max(result.paddle_u_max_abs_difference_m_s, std::abs(u1[i] - u0[i]));
    result.identical = result.identical && x1[i] == x0[i] && u1[i] == u0[i];
  }
  const nlohmann::json summary{
      {"coflume_version", std::string(version())},
      {"source_run", fs::absolute(options.run_dir).string()},
      {"gauge_signal", run.gauge_column},
      {"controller_scene", fs::absolute(scene_path).string()},
      {"coupling_algorithm", run.scene.coupling.algorithm},
      {"steps", result.steps},
      {"end_s", result.end_s},
      {"paddle_x_max_abs_difference_m", result.paddle_x_max_abs_difference_m},
      {"paddle_u_max_abs_difference_m_s", result.paddle_u_max_abs_difference_m_s},
      {"identical_to_record", result.identical},
      {"note", "open loop: the controller answers the recorded gauge signal, not the waves it would make itself"}};
  write_file_atomically(options.out_dir / "replay.json", summary.dump(2) + "\n");
  return result;
}

}  // namespace coflume::run
