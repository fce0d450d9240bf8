// `flume replay RUN_DIR --out DIR [--controller-scene SCENE.yaml]`: a controller driven, open loop,
// by the gauge record of an earlier run (coupling/run/replay.hpp).
#include "coupling/app/commands.hpp"
#include "coupling/run/output_folder.hpp"
#include "coupling/run/replay.hpp"
#include "coupling/scene/scene_error.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace coflume::app {

void register_replay_command(CLI::App& app) {
  auto o = std::make_shared<run::ReplayOptions>();
  auto run_dir = std::make_shared<std::string>();
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Drive a controller with the gauge record of an earlier run (open loop) and record its paddle motion");
  cmd->add_option("run_dir", *run_dir, "folder of a `flume run` with a controller (its exchange recorded every step)")
      ->required();
  cmd->add_option("--out", *out, "output folder (exchange.csv/.h5, controller_scene.yaml, replay.json)")->required();
  cmd->add_option("--controller-scene", *scene,
                  "scene whose controller (or controller_fmu) block is replayed (default: the run's own scene copy)");
  cmd->add_flag("--overwrite", o->overwrite, "replace what is in a non-empty output folder");
  cmd->callback([o, run_dir, scene, out] {
    o->run_dir = *run_dir;
    o->controller_scene = *scene;
    o->out_dir = *out;
    try {
      const run::ReplayResult r = run::replay_controller(*o);
      std::cout << fmt::format(
          "flume replay: {} steps to t = {:.6g} s; paddle x differs from the record by at most {:.3g} m{}; wrote {}\n",
          r.steps, r.end_s, r.paddle_x_max_abs_difference_m, r.identical ? " (identical, bit for bit)" : "",
          (o->out_dir / "replay.json").string());
      set_exit_code(0);
    } catch (const scene::SceneError& e) {
      std::cerr << "flume replay: " << e.what() << "\n";
      set_exit_code(2);
    } catch (const run::OutputFolderError& e) {
      std::cerr << "flume replay: " << e.what() << "\n";
      set_exit_code(2);
    } catch (const std::exception& e) {
      std::cerr << "flume replay: " << e.what() << "\n";
      set_exit_code(1);
    }
  });
}

}  // namespace coflume::app
