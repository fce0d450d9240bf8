// `flume check SCENE`: validates a scene and says what a run would do (active physics, particle
// counts, memory, time step, estimated run time) without running it.
#include "coupling/app/commands.hpp"
#include "coupling/run/scene_summary.hpp"
#include "coupling/scene/memory_limit.hpp"
#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_error.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace coflume::app {

void register_check_command(CLI::App& app) {
  auto scene_path = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);
  CLI::App* cmd = app.add_subcommand(
      "check", "Validate a scene and print the active physics, particle counts, memory estimate and "
               "estimated run time, without running it");
  cmd->add_option("scene", *scene_path, "scene file (YAML)")->required();
  auto no_timing = std::make_shared<bool>(false);
  cmd->add_option("--threads", *threads, "threads the estimate assumes (0: all cores)");
  auto max_memory = std::make_shared<double>(0.0);
  add_max_memory_option(*cmd, *max_memory);
  cmd->add_flag("--no-timing", *no_timing,
                "do not step the scene to time it (half a second, or 3 steps where a step takes longer); "
                "estimate from the benchmark's throughput for this CPU's lanes instead, and do not measure "
                "the sampled absorption loop of a fixed communication step");
  auto settings = std::make_shared<std::vector<std::string>>();
  add_set_option(*cmd, *settings);
  auto resolved = std::make_shared<bool>(false);
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--resolved", *resolved,
                "print the complete scene as loaded instead of the summary: its bases and --set applied, "
                "every default filled in, only the keys of the chosen options (a scene file itself)");
  cmd->add_flag("--json", *json, "with --resolved: as JSON (for scripts)")->needs("--resolved");
  cmd->callback([scene_path, threads, no_timing, max_memory, settings, resolved, json] {
    try {
      if (*resolved) {
        const scene::ResolvedValue r = scene::resolved_scene(*scene_path, scene_settings(*settings));
        std::cout << (*json ? r.dump(2) + "\n" : scene::resolved_scene_yaml(r));
        set_exit_code(0);
        return;
      }
      const scene::Scene s = scene::load_scene(*scene_path, scene_settings(*settings));
      if (s.fluid == "linear") {   // the modal surrogate: no particles to build or time (its loop is measured)
        std::cout << run::format_linear_summary(s, run::sampled_loop_lines(s, !*no_timing));
        set_exit_code(0);
        return;
      }
      scene::check_scene_fits(s, scene::memory_limit(*max_memory));
      run::TimingBudget timing;
      if (*no_timing) timing.max_steps = 0;
      const run::SceneSummary summary = run::summarise_scene(s, *threads, timing);
      std::cout << run::format_summary(s, summary, run::sampled_loop_lines(s, !*no_timing));
      set_exit_code(0);
    } catch (const scene::SceneError& e) {
      std::cerr << "flume check: " << e.what() << "\n";
      set_exit_code(2);
    } catch (const std::exception& e) {
      std::cerr << "flume check: " << *scene_path << ": " << e.what() << "\n";
      set_exit_code(1);
    }
  });
}

}  // namespace coflume::app
