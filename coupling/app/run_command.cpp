// `flume run SCENE --out DIR`: runs a scene and writes its outputs (docs/outputs.md);
// `flume run --resume DIR`: continues a stopped, interrupted or killed run from its checkpoint.
#include "coupling/app/commands.hpp"
#include "coupling/run/checkpoint.hpp"
#include "coupling/run/output_folder.hpp"
#include "coupling/run/run_scene.hpp"
#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_error.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace coflume::app {

namespace {

// Exit codes: 0 completed or stopped as asked, 1 the simulation failed, 2 refused input,
// 128 + signal when SIGINT / SIGTERM ended the run (the shell convention).
int report(const run::RunResult& r, const std::string& name, const std::string& out) {
  if (r.status == run::RunStatus::completed) {
    std::cout << fmt::format(
        "flume run: {} completed: {:.4g} s simulated in {} steps (mean dt {:.3g} s), wall {:.1f} s, "
        "{:.3g} M particle-steps/s\nresults in {}/ (probes.csv, probes.h5, diagnostics.csv, "
        "manifest.json); plots: scripts/plot_probes.py {}\n",
        name, r.simulated_s, r.steps, r.mean_dt_s, r.wall_s, r.particle_steps_per_s * 1e-6, out, out);
    return 0;
  }
  const std::string why = r.status == run::RunStatus::interrupted ? "interrupted by a signal" : "stopped as asked";
  std::cout << fmt::format("flume run: {} {} at t = {:.6g} s after {} steps; ", name, why, r.simulated_s, r.steps)
            << (r.checkpoint_written ? fmt::format("checkpoint written; continue with: flume run --resume {}\n", out)
                                     : std::string("no checkpoint (a component cannot save its state)\n"));
  return r.status == run::RunStatus::interrupted ? 128 + r.signal : 0;
}

}  // namespace

void register_run_command(CLI::App& app) {
  struct Args {
    std::string scene;
    std::string out;
    std::string resume;
    std::vector<std::string> monitors;  // --monitor KEY=VALUE
    std::vector<std::string> settings;  // --set KEY.PATH=VALUE
    run::RunOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a scene and write its results into an output folder, or resume a stopped run");
  CLI::Option* scene = cmd->add_option("scene", args->scene, "scene file (YAML)");
  CLI::Option* out = cmd->add_option("--out", args->out, "output folder (must be empty or absent)");
  CLI::Option* resume = cmd->add_option(
      "--resume", args->resume,
      "continue the run in this output folder from its checkpoint (written periodically, on "
      "SIGINT/SIGTERM and at --stop-after-steps); the result is bit-identical to an uninterrupted run");
  resume->excludes(scene)->excludes(out);
  cmd->add_flag("--overwrite", args->options.overwrite,
                "replace what an earlier run left in the output folder");
  cmd->add_option("--threads", args->options.threads, "OpenMP threads (0: the scene's choice)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--stop-after-steps", args->options.stop_after_steps,
                  "stop with a checkpoint after this many steps (0: run to the end)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", args->options.quiet, "no progress output");
  add_max_memory_option(*cmd, args->options.max_memory_bytes);
  CLI::Option* monitor = cmd->add_option(
      "--monitor", args->monitors,
      "with --resume: set a physics.monitors key over the scene copy's, e.g. density_ratio_max=1.5 "
      "(repeatable; for a run a monitor stopped; later resumes keep it)");
  monitor->needs(resume);
  add_set_option(*cmd, args->settings)->excludes(resume);
  cmd->callback([args] {
    const bool resuming = !args->resume.empty();
    if (!resuming && (args->scene.empty() || args->out.empty())) {
      std::cerr << "flume run: expected SCENE --out DIR, or --resume DIR\n";
      set_exit_code(2);
      return;
    }
    args->options.out_dir = resuming ? args->resume : args->out;
    args->options.monitor_overrides.clear();
    for (const std::string& m : args->monitors) {
      const std::size_t eq = m.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == m.size()) {
        std::cerr << "flume run: --monitor '" << m << "': expected KEY=VALUE, e.g. density_ratio_max=1.5\n";
        set_exit_code(2);
        return;
      }
      args->options.monitor_overrides.emplace_back(m.substr(0, eq), m.substr(eq + 1));
    }
    const std::string label = resuming ? args->resume : args->scene;
    try {
      if (resuming) {
        const run::RunResult r = run::resume_run(args->options);
        set_exit_code(report(r, "resumed run", args->resume));
      } else {
        const scene::Scene s = scene::load_scene(args->scene, scene_settings(args->settings));
        set_exit_code(report(run::run_scene(s, args->options), s.name, args->out));
      }
    } catch (const scene::SceneError& e) {
      std::cerr << "flume run: " << e.what() << "\n";
      set_exit_code(2);
    } catch (const run::OutputFolderError& e) {
      std::cerr << "flume run: " << e.what() << "\n";
      set_exit_code(2);
    } catch (const run::CheckpointError& e) {
      std::cerr << "flume run: " << e.what() << "\n";
      set_exit_code(2);
    } catch (const std::exception& e) {
      std::cerr << "flume run: " << label << ": " << e.what() << "\n";
      set_exit_code(1);
    }
  });
}

}  // namespace coflume::app
