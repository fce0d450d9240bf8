#include "coupling/run/replay.hpp"

#include "coupling/cosim/controller_component.hpp"
#include "coupling/cosim/master.hpp"
#include "coupling/cosim/playback_component.hpp"
#include "coupling/fmu/fmu_component.hpp"
#include "coupling/io/time_series_reader.hpp"
#include "coupling/run/atomic_file.hpp"
#include "coupling/run/manifest.hpp"
#include "coupling/run/output_folder.hpp"
#include "coupling/run/recorders.hpp"
#include "coupling/scene/scene.hpp"
#include "coupling/version.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace coflume::run {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read '{}'", path.string()));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The recorded run: its scene copy, its manifest and the exchanged signals, checked to be replayable.
struct RecordedRun {
  json manifest;
  scene::Scene scene;
  io::TimeSeries exchange;
  std::string gauge_column;  // "fluid.<paddle gauge output>" (hybrid: "interface.eta_paddle_gauge_m")
  std::string gauge_unit;
};

const scene::ProbeRequest& paddle_gauge(const scene::Scene& s) {
  return *scene::controller_gauge(s);  // a scene with a controller has one (the loader checks)
}

RecordedRun read_recorded_run(const fs::path& dir) {
  const fs::path copy = dir / "scene.yaml", manifest = dir / "manifest.json";
  if (!fs::exists(copy) || !fs::exists(manifest))
    throw std::runtime_error(fmt::format("'{}' is not a run folder: no scene.yaml or manifest.json", dir.string()));
  RecordedRun r;
  try {
    r.manifest = json::parse(read_text(manifest));
  } catch (const json::exception& e) {
    throw std::runtime_error(fmt::format("'{}' is not a run's manifest: {}", manifest.string(), e.what()));
  }
  // Relative paths in the copy (an FMU) resolve against the folder of the scene the run started from,
  // as they did then (the manifest keeps its absolute path; older manifests do not: then the copy's).
  const json& source = r.manifest["scene"]["source_file_absolute"];
  r.scene = scene::load_scene_text(read_text(copy), source.is_string() ? source.get<std::string>() : copy.string());
  if (!r.scene.controller && !r.scene.controller_fmu)
    throw std::runtime_error(fmt::format("the run in '{}' has no controller, so no gauge record to replay",
                                         dir.string()));
  if (r.scene.coupling.record_every_n_steps != 1)
    throw std::runtime_error(fmt::format(
        "the run in '{}' recorded its exchange every {} steps (coupling.record_every_n_steps); a replay needs "
        "every communication step",
        dir.string(), r.scene.coupling.record_every_n_steps));
  const fs::path h5 = dir / "exchange.h5";
  r.exchange = io::read_hdf5_time_series(h5);
  // The controller's gauge: the fluid's output, or for the hybrid fluid the far field's (the fluid's is
  // the near field's inlet gauge there).
  const std::string gauge_source = r.scene.fluid == "hybrid" ? "interface.eta_paddle_gauge_m" : "fluid.";
  for (std::size_t i = 0; i < r.exchange.names.size(); ++i)
    if (r.exchange.names[i].starts_with(gauge_source)) {
      r.gauge_column = r.exchange.names[i];
      r.gauge_unit = r.exchange.units[i];
    }
  if (r.gauge_column.empty() || r.exchange.t_s.size() < 2)
    throw std::runtime_error(fmt::format("'{}' holds no fluid signal with at least two rows", h5.string()));
  for (const char* c : {"controller.paddle_x_m", "controller.paddle_u_m_s"}) (void)r.exchange.column(c);
  return r;
}

std::unique_ptr<cosim::Component> make_controller(const scene::Scene& s) {
  if (s.controller) return std::make_unique<cosim::ControllerComponent>(*s.controller);
  return fmu::FmuComponent::load(s.controller_fmu->resolved_path);
}

// True when `inner` is `outer` or lies below it.
bool within(const fs::path& inner, const fs::path& outer) {
  const auto normal = [](const fs::path& p) {
    fs::path c = fs::weakly_canonical(fs::absolute(p));
    return c.has_filename() ? c : c.parent_path();  // "dir/" and "dir" alike
  };
  const fs::path a = normal(inner), b = normal(outer);
  auto [end_b, end_a] = std::mismatch(b.begin(), b.end(), a.begin(), a.end());
  return end_b == b.end();
}

}  // namespace

ReplayResult replay_controller(const ReplayOptions& options) {
  // Everything that can refuse the input, before anything is written.
  check_output_folder(options.out_dir, options.overwrite);
  const RecordedRun run = read_recorded_run(options.run_dir);
  const fs::path scene_path = options.controller_scene.empty() ? options.run_dir / "scene.yaml" : options.controller_scene;
  if (within(options.run_dir, options.out_dir) || within(scene_path, options.out_dir))
    throw OutputFolderError(fmt::format("the replay's folder '{}' holds the run or the controller scene it reads; "
                                        "choose another --out",
                                        options.out_dir.string()));
  const scene::Scene controller_scene =
      options.controller_scene.empty() ? run.scene : scene::load_scene(scene_path.string());
  if (!controller_scene.controller && !controller_scene.controller_fmu)
    throw std::runtime_error(fmt::format("'{}' has no controller or controller_fmu block to replay", scene_path.string()));
  const double recorded_at = paddle_gauge(run.scene).offset_m, wanted_at = paddle_gauge(controller_scene).offset_m;
  if (wanted_at != recorded_at)
    throw std::runtime_error(fmt::format(
        "'{}' puts the absorption gauge {} m in front of the paddle, the run measured at {} m; a record holds "
        "the elevation at one place only",
        scene_path.string(), wanted_at, recorded_at));

  std::vector<cosim::TimePoint> times;
  times.reserve(run.exchange.t_s.size());
  for (double t : run.exchange.t_s) times.push_back(cosim::to_time_point(t));
  const std::string gauge = run.gauge_column.substr(run.gauge_column.find('.') + 1);
  auto controller = make_controller(controller_scene);
  auto playback = std::make_unique<cosim::PlaybackComponent>(
      times, run.exchange.column(run.gauge_column), gauge, run.gauge_unit,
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

  OutputFolder folder(options.out_dir, options.overwrite);
  json summary{{"coflume_version", std::string(version())},
               {"coflume_commit", std::string(commit())},
               {"status", "running"},
               {"source_run", fs::absolute(options.run_dir).string()},
               {"source_run_status", run.manifest.value("status", "unknown")},
               {"source_end_time_s", run.scene.end_time_s},
               {"source_rows", run.exchange.t_s.size()},
               {"gauge_signal", run.gauge_column},
               {"controller_scene", fs::absolute(scene_path).string()},
               {"coupling_algorithm", run.scene.coupling.algorithm},
               {"note", "open loop: the controller answers the recorded gauge signal, not the waves it would make "
                        "itself"}};
  const fs::path summary_file = options.out_dir / "replay.json";
  write_file_atomically(summary_file, json_text(summary, 2) + "\n");
  ReplayResult result;
  try {
    fs::copy_file(scene_path, options.out_dir / "controller_scene.yaml");
    auto writer = open_series(options.out_dir, "exchange", master.exchanged_signals(), nullptr);
    CountingWriter* exchange = writer.get();
    master.add_recorder(std::move(writer));
    master.initialise();
    folder.commit();  // started: from here a failure is recorded in replay.json, not undone
    master.run();
    master.terminate();
    exchange->flush();

    // Compare with the record row by row (the replay steps on the record's grid, so rows pair up).
    const io::TimeSeries replayed = io::read_hdf5_time_series(options.out_dir / "exchange.h5");
    const auto& x0 = run.exchange.column("controller.paddle_x_m");
    const auto& u0 = run.exchange.column("controller.paddle_u_m_s");
    const auto& x1 = replayed.column("controller.paddle_x_m");
    const auto& u1 = replayed.column("controller.paddle_u_m_s");
    result.steps = static_cast<std::size_t>(master.steps_taken());
    result.end_s = cosim::to_seconds(end);
    result.identical = replayed.t_s.size() == run.exchange.t_s.size();
    for (std::size_t i = 0; i < std::min(x0.size(), x1.size()); ++i) {
      result.paddle_x_max_abs_difference_m = std::max(result.paddle_x_max_abs_difference_m, std::abs(x1[i] - x0[i]));
      result.paddle_u_max_abs_difference_m_s =
          std::max(result.paddle_u_max_abs_difference_m_s, std::abs(u1[i] - u0[i]));
      result.identical = result.identical && replayed.t_s[i] == run.exchange.t_s[i] && x1[i] == x0[i] && u1[i] == u0[i];
    }
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    summary["error"] = e.what();
    write_file_atomically(summary_file, json_text(summary, 2) + "\n");
    throw;
  }
  summary["status"] = "completed";
  summary["steps"] = result.steps;
  summary["end_s"] = result.end_s;
  summary["source_partial"] = result.end_s < run.scene.end_time_s;
  summary["paddle_x_max_abs_difference_m"] = result.paddle_x_max_abs_difference_m;
  summary["paddle_u_max_abs_difference_m_s"] = result.paddle_u_max_abs_difference_m_s;
  summary["identical_to_record"] = result.identical;
  write_file_atomically(summary_file, json_text(summary, 2) + "\n");
  return result;
}

}  // namespace coflume::run
