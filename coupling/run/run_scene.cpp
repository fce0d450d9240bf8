#include "coupling/run/run_scene.hpp"

#include "coupling/cosim/controller_component.hpp"
#include "coupling/cosim/master.hpp"
#include "coupling/fmu/fmu_component.hpp"
#include "coupling/io/time_series_writer.hpp"
#include "coupling/run/atomic_file.hpp"
#include "coupling/run/checkpoint.hpp"
#include "coupling/run/fluid_side.hpp"
#include "coupling/run/manifest.hpp"
#include "coupling/run/output_folder.hpp"
#include "coupling/run/progress.hpp"
#include "coupling/run/recorders.hpp"
#include "coupling/run/stop_signals.hpp"
#include "coupling/scene/memory_limit.hpp"
#include "coupling/version.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <type_traits>

namespace coflume::run {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kCheckpointFormat = 1;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("cannot read '{}'", path.string()));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string_view signal_name(int signal) { return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "signal"; }

cosim::MasterOptions master_options(const scene::Scene& scene) {
  cosim::MasterOptions o{.start = cosim::time_zero,
                         .stop = cosim::to_time_point(scene.end_time_s),
                         .step = cosim::FollowComponentStep{"fluid", std::nullopt},
                         .algorithm = cosim::coupling_algorithm_from_name(scene.coupling.algorithm)};
  if (scene.coupling.communication_step == "fixed")
    o.step = cosim::FixedStep{cosim::to_duration(scene.coupling.step_s)};
  return o;
}

// The coupled run, fresh or resumed: the fluid, the controller, the master, the recorders and the
// manifest, advanced to the end, to a stop request, or to a failure.
class CoupledRun {
 public:
  CoupledRun(const scene::Scene& scene, const RunOptions& options, std::unique_ptr<FluidSide> fluid,
             json manifest, const Checkpoint* resume)
      : scene_(scene), options_(options), dir_(options.out_dir), fluid_(std::move(fluid)),
        manifest_(std::move(manifest)), master_(master_options(scene)),
        checkpoint_clock_(scene.output.checkpoint_interval_s), resumed_(resume != nullptr) {
    threads_ = options.threads > 0                                  ? options.threads
               : scene::uses_sph(scene) && scene.physics.threads > 0 ? scene.physics.threads
                                                                    : omp_get_max_threads();
    manifest_["threads"] = threads_;
    write_manifest(dir_, manifest_);
    scene_crc32_ = crc32_hex(read_text(dir_ / "scene.yaml"));
    const json* meta = resume ? &resume->meta : nullptr;
    recorders_.emplace(*fluid_, scene.output, dir_, meta);
    couple(meta);
    if (resume) {
      master_.resume(resume->master_state);
      wall_before_s_ = meta->at("wall_s").get<double>();
      checkpoint_clock_.set_next_s(meta->at("samplers").at("checkpoints").get<double>());
    } else {
      master_.initialise();
      checkpoint_clock_.due(0.0);  // the first periodic checkpoint is one interval in
    }
  }

  RunResult advance() {
    ProgressReporter progress(stderr, scene_.end_time_s, fluid_->size(), scene_.output.progress_interval_s);
    const StopSignals signals;
    start_ = last_checkpoint_wall_ = Clock::now();
    const std::int64_t first_step = master_.steps_taken();
    profile_ = {.fluid_before = fluid_->step_wall_times(), .first_step = first_step};
    try {
      if (!resumed_) recorders_->sample(*fluid_, 0.0);
      while (timed(profile_.coupled_step_s, [&] { return master_.step(); })) {
        const double t_s = cosim::to_seconds(master_.time());
        recorders_->sample(*fluid_, t_s);
        if (!options_.quiet) progress.update(t_s, master_.steps_taken());
        const bool at_end = master_.time() >= master_.stop_time();
        if (const int signal = signals.received(); signal != 0 && !at_end)
          return stop(RunStatus::interrupted, signal);
        if (options_.stop_after_steps > 0 && !at_end &&
            master_.steps_taken() - first_step >= options_.stop_after_steps)
          return stop(RunStatus::stopped, 0);
        if (!at_end && checkpoint_due(t_s)) timed(profile_.checkpoints_s, [&] { write_checkpoint_now(); });
      }
    } catch (const std::exception& e) {
      fail(e);
    }
    if (!options_.quiet) progress.finish(cosim::to_seconds(master_.time()), master_.steps_taken());
    return complete();
  }

 private:
  // Controller first, then fluid (Gauss-Seidel), so the fluid steps knowing the paddle motion at both
  // ends of its step; by default the fluid's own stable step is the communication step.
  void couple(const json* meta) {
    if (scene_.controller) {
      auto c = std::make_unique<cosim::ControllerComponent>(*scene_.controller);
      controller_ = c.get();
      master_.add_component("controller", std::move(c));
    } else if (scene_.controller_fmu) {
      master_.add_component("controller", fmu::FmuComponent::load(scene_.controller_fmu->resolved_path));
    }
    // The hybrid fluid: controller, interface (far field and inlet), near field, in that order.
    std::unique_ptr<cosim::Component> interface = fluid_->take_interface();
    const bool hybrid = interface != nullptr;
    if (hybrid) master_.add_component("interface", std::move(interface));
    master_.add_component("fluid", fluid_->take_component());
    if (hybrid) {
      master_.connect("fluid." + fluid_->paddle_gauge_output(), "interface.eta_inlet_m");
      if (const std::string q = fluid_->paddle_gauge_flux_output(); !q.empty())
        master_.connect("fluid." + q, "interface.q_inlet_m2_per_s");
      master_.connect("interface.inlet_x_m", "fluid.paddle_x_m");
      master_.connect("interface.inlet_u_m_s", "fluid.paddle_u_m_s");
    }
    const bool controlled = scene_.controller || scene_.controller_fmu;
    if (controlled) {
      const std::string paddle = hybrid ? "interface" : "fluid";
      master_.connect(hybrid ? "interface.eta_paddle_gauge_m" : "fluid." + fluid_->paddle_gauge_output(),
                      "controller.eta_measured_m");
      master_.connect("controller.paddle_x_m", paddle + ".paddle_x_m");
      master_.connect("controller.paddle_u_m_s", paddle + ".paddle_u_m_s");
    }
    if (!controlled && !hybrid) return;
    auto exchange = open_series(dir_, "exchange", master_.exchanged_signals(), meta ? &meta->at("series") : nullptr);
    exchange_ = exchange.get();
    master_.add_recorder(std::move(exchange),
                         {.every_n_steps = static_cast<std::size_t>(scene_.coupling.record_every_n_steps)});
  }

  double wall_s() const {
    return wall_before_s_ + std::chrono::duration<double>(Clock::now() - start_).count();
  }

  bool checkpoint_due(double t_s) {
    if (!checkpoints_possible_) return false;
    const bool by_time = scene_.output.checkpoint_interval_s > 0.0 && checkpoint_clock_.due(t_s);
    const double wall_interval_s = scene_.output.checkpoint_wall_interval_s;
    const bool by_wall = wall_interval_s > 0.0 &&
                         std::chrono::duration<double>(Clock::now() - last_checkpoint_wall_).count() >= wall_interval_s;
    return by_time || by_wall;
  }

  // Flushes every series, then replaces the checkpoint atomically: the series on disk always hold
  // at least the rows the checkpoint records. Returns false when a component cannot save its state
  // (an FMU without state serialisation): checkpoints are then off for this run, with a warning.
  bool write_checkpoint_now() {
    if (!checkpoints_possible_) return false;
    recorders_->flush();
    if (exchange_) exchange_->flush();
    Checkpoint c;
    try {
      c.master_state = master_.save_state();
    } catch (const cosim::ComponentError& e) {
      checkpoints_possible_ = false;
      manifest_["checkpoints"] = std::string("unavailable: ") + e.what();
      write_manifest(dir_, manifest_);
      std::fprintf(stderr, "flume run: warning: no checkpoints for this run: %s\n", e.what());
      return false;
    }
    c.meta = {{"format", kCheckpointFormat},
              {"coflume_version", std::string(version())},
              {"coflume_commit", std::string(commit())},
              {"scene_crc32", scene_crc32_},
              {"scene_source_file", fs::absolute(scene_.source_file).string()},
              {"time_s", cosim::to_seconds(master_.time())},
              {"steps", master_.steps_taken()},
              {"wall_s", wall_s()},
              {"written_utc", utc_now()}};
    recorders_->describe_for_checkpoint(c.meta);
    c.meta["samplers"]["checkpoints"] = checkpoint_clock_.next_s();
    if (exchange_) c.meta["series"]["exchange"] = {{"rows", exchange_->rows()}};
    write_checkpoint(dir_, c);
    last_checkpoint_wall_ = Clock::now();
    manifest_["checkpoint"] = {{"time_s", c.meta["time_s"]}, {"steps", c.meta["steps"]}, {"utc", c.meta["written_utc"]}};
    write_manifest(dir_, manifest_);
    return true;
  }

  void record_timings(RunResult& r) {
    r.steps = master_.steps_taken();
    r.simulated_s = cosim::to_seconds(master_.time());
    r.wall_s = wall_s();
    r.mean_dt_s = r.steps ? r.simulated_s / static_cast<double>(r.steps) : 0.0;
    r.particles = fluid_->size();
    r.particle_steps_per_s =
        r.wall_s > 0.0 ? static_cast<double>(r.steps) * static_cast<double>(r.particles) / r.wall_s : 0.0;
    manifest_["steps"] = r.steps;
    manifest_["simulated_s"] = r.simulated_s;
    manifest_["wall_s"] = r.wall_s;
    manifest_["mean_dt_s"] = r.mean_dt_s;
    manifest_["particle_steps_per_s"] = r.particle_steps_per_s;
    manifest_["profile"] = profile_json();
  }

  // Where this invocation's wall time went (a resumed run profiles its own part only). The bare
  // solver step is the share a benchmark of the step alone measures; everything else is what the
  // run adds: monitors, the controller and the exchange (coupling), probes, diagnostics, snapshots,
  // checkpoints, and the loop itself (progress, signals).
  json profile_json() const {
    const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
    const FluidStepWallTimes fluid = fluid_->step_wall_times();
    const RecorderWallTimes& rec = recorders_->wall_times();
    const double solver = fluid.solver_step_s - profile_.fluid_before.solver_step_s;
    const double monitors = fluid.monitors_s - profile_.fluid_before.monitors_s;
    const double recorded = rec.probes_s + rec.diagnostics_s + rec.snapshots_s;
    const double timed_parts = profile_.coupled_step_s + recorded + profile_.checkpoints_s;
    const json phases{{"solver_step", solver},
                      {"monitors", monitors},
                      {"coupling", profile_.coupled_step_s - solver - monitors},
                      {"probes", rec.probes_s},
                      {"diagnostics", rec.diagnostics_s},
                      {"snapshots", rec.snapshots_s},
                      {"checkpoints", profile_.checkpoints_s},
                      {"loop", wall - timed_parts}};
    const double rates = fluid.rates_s - profile_.fluid_before.rates_s;
    const double lists = fluid.neighbour_lists_s - profile_.fluid_before.neighbour_lists_s;
    const json solver_parts{{"rates", rates}, {"neighbour_lists", lists}, {"integration_and_paddle", solver - rates - lists}};
    return {{"wall_s", wall},
            {"steps", master_.steps_taken() - profile_.first_step},
            {"phases_s", phases},
            {"solver_step_parts_s", solver_parts},
            {"run_over_bare_step", solver > 0.0 ? wall / solver : 0.0}};
  }

  // Runs `body`, adding its wall time to `seconds`; returns what it returns.
  template <class F>
  static std::invoke_result_t<F&> timed(double& seconds, F&& body) {
    const auto start = Clock::now();
    struct Add {
      double& seconds;
      Clock::time_point start;
      ~Add() { seconds += std::chrono::duration<double>(Clock::now() - start).count(); }
    } add{seconds, start};
    return body();
  }

  // A stop request (SIGINT/SIGTERM, or stop_after_steps): final checkpoint, then a clean end.
  RunResult stop(RunStatus status, int signal) {
    RunResult r;
    r.status = status;
    r.signal = signal;
    r.checkpoint_written = timed(profile_.checkpoints_s, [&] { return write_checkpoint_now(); });
    recorders_->flush();
    record_timings(r);
    manifest_["status"] = status == RunStatus::interrupted ? "interrupted" : "stopped";
    if (signal != 0) manifest_["signal"] = std::string(signal_name(signal));
    manifest_["stopped_at_s"] = r.simulated_s;
    write_manifest(dir_, manifest_);
    master_.terminate();
    return r;
  }

  // A failed step (a monitor trip, a collapsed time step, a dry paddle gauge): keep what was
  // written, save the fluid's last good state where it has one, and say what happened.
  [[noreturn]] void fail(const std::exception& e) {
    recorders_->flush();
    manifest_["last_good"] = fluid_->write_last_good(dir_ / "last_good");
    manifest_["status"] = "failed";
    manifest_["error"] = e.what();
    manifest_["failed_at_s"] = cosim::to_seconds(master_.time());
    write_manifest(dir_, manifest_);
    throw std::runtime_error(fmt::format("run failed at t = {:.6g} s after {} steps: {}",
                                         cosim::to_seconds(master_.time()), master_.steps_taken(), e.what()));
  }

  RunResult complete() {
    if (controller_) {
      manifest_["controller_warnings"] = json::array();
      for (const auto& w : controller_->controller().warnings())
        manifest_["controller_warnings"].push_back(w.message);
    }
    master_.terminate();
    recorders_->flush();
    RunResult r;
    record_timings(r);
    manifest_["status"] = "completed";
    manifest_["finished_utc"] = utc_now();
    write_manifest(dir_, manifest_);
    return r;
  }

  const scene::Scene& scene_;
  const RunOptions& options_;
  fs::path dir_;
  std::unique_ptr<FluidSide> fluid_;
  json manifest_;
  cosim::Master master_;
  const cosim::ControllerComponent* controller_ = nullptr;
  std::optional<Recorders> recorders_;
  CountingWriter* exchange_ = nullptr;  // owned by the master
  IntervalSampler checkpoint_clock_;
  bool resumed_;
  struct Profile {
    double coupled_step_s = 0.0, checkpoints_s = 0.0;
    FluidStepWallTimes fluid_before;  // what the fluid spent before the loop (settling is not profiled)
    std::int64_t first_step = 0;
  } profile_;
  bool checkpoints_possible_ = true;
  int threads_ = 1;
  std::string scene_crc32_;
  double wall_before_s_ = 0.0;
  Clock::time_point start_ = Clock::now(), last_checkpoint_wall_ = Clock::now();
};

}  // namespace

RunResult run_scene(const scene::Scene& scene, const RunOptions& options) {
  // 1. prepare: everything that can refuse the input, before anything is written.
  check_output_folder(options.out_dir, options.overwrite);
  scene::check_scene_fits(scene, scene::memory_limit(options.max_memory_bytes));
  std::unique_ptr<FluidSide> fluid = make_fluid_side(scene, options.threads);
  (void)master_options(scene);  // the run's clock can hold its times
  io::validate_signals(fluid->probe_signals());
  io::validate_signals(fluid->diagnostic_signals());

  // 2. open the output folder; until the run has started, a failure leaves it as it was.
  OutputFolder folder(options.out_dir, options.overwrite);
  write_file_atomically(options.out_dir / "scene.yaml", scene.source_text);  // the text that was checked
  json manifest{{"coflume_version", std::string(version())},
                {"coflume_commit", std::string(commit())},
                {"scene", {{"name", scene.name}, {"source_file", scene.source_file},
                           {"source_file_absolute", fs::absolute(scene.source_file).string()}}},
                {"fluid", scene.fluid},
                {"started_utc", utc_now()},
                {"machine", machine_description()},
                {"status", "running"}};
  manifest.update(fluid->describe());

  // 3. couple, 4. advance, 5. close.
  CoupledRun run(scene, options, std::move(fluid), std::move(manifest), nullptr);
  folder.commit();
  return run.advance();
}

RunResult resume_run(const RunOptions& options) {
  const fs::path& dir = options.out_dir;
  if (!fs::is_directory(dir))
    throw CheckpointError(fmt::format("'{}' is not a run folder (no such folder)", dir.string()));
  const FolderLock lock(dir);  // one writer: a second resume of the same folder is refused here
  const std::string manifest_before = read_text(dir / "manifest.json");
  json manifest;
  try {
    manifest = json::parse(manifest_before);
  } catch (const json::exception& e) {
    throw CheckpointError(fmt::format("'{}' is not a run's manifest: {}", (dir / "manifest.json").string(), e.what()));
  }
  if (manifest.value("status", "") == "completed")
    throw CheckpointError(fmt::format("the run in '{}' has completed; there is nothing to resume", dir.string()));
  Checkpoint checkpoint = read_checkpoint(dir);
  const json& meta = checkpoint.meta;
  if (meta.value("format", 0) != kCheckpointFormat)
    throw CheckpointError(fmt::format("checkpoint in '{}' has format {}, this flume reads format {}", dir.string(),
                                      meta.value("format", 0), kCheckpointFormat));
  const std::string text = read_text(dir / "scene.yaml");
  if (crc32_hex(text) != meta.at("scene_crc32").get<std::string>())
    throw CheckpointError(fmt::format("'{}' changed since the checkpoint was written; a resume needs the scene the "
                                      "run started with",
                                      (dir / "scene.yaml").string()));
  // The copy is the scene the run started with; relative paths in it (an FMU) resolve against the
  // folder of the original scene file, as they did then.
  // Monitor overrides of earlier resumes hold unless this one sets the key again.
  std::map<std::string, std::string> monitors;
  if (manifest.contains("resumed"))
    for (const json& r : manifest["resumed"])
      if (r.contains("monitors"))
        for (const auto& [k, v] : r["monitors"].items()) monitors[k] = v.get<std::string>();
  for (const auto& [k, v] : options.monitor_overrides) monitors[k] = v;
  const scene::Scene scene = scene::load_scene_text_with_monitors(
      text, meta.at("scene_source_file").get<std::string>(), {monitors.begin(), monitors.end()});
  scene::check_scene_fits(scene, scene::memory_limit(options.max_memory_bytes));
  FluidResume resume;
  if (manifest.contains("paddle_gauge_tare_m")) resume.paddle_gauge_tare_m = manifest["paddle_gauge_tare_m"].get<double>();
  std::unique_ptr<FluidSide> fluid = make_fluid_side(scene, options.threads, resume);

  manifest["status"] = "running";
  for (const char* stale : {"signal", "stopped_at_s", "error", "failed_at_s", "last_good"}) manifest.erase(stale);
  json entry{{"from_s", meta.at("time_s")}, {"steps", meta.at("steps")}, {"utc", utc_now()},
             {"coflume_version", std::string(version())}, {"coflume_commit", std::string(commit())},
             {"machine", machine_description()}};
  if (!monitors.empty()) entry["monitors"] = monitors;
  manifest["resumed"].push_back(entry);
  // A resume that fails to start leaves the manifest as it found it (the checkpoint is untouched).
  std::optional<CoupledRun> run;
  try {
    run.emplace(scene, options, std::move(fluid), std::move(manifest), &checkpoint);
  } catch (...) {
    write_file_atomically(dir / "manifest.json", manifest_before);
    throw;
  }
  return run->advance();
}

}  // namespace coflume::run
