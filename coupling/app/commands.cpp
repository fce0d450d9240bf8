#include "coupling/app/commands.hpp"

#include <CLI/CLI.hpp>

namespace coflume::app {

namespace {
int g_exit_code = 0;
}

void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }

void add_max_memory_option(CLI::App& cmd, double& bytes) {
  cmd.add_option("--max-memory", bytes,
                 "refuse a scene whose estimated peak memory exceeds this (e.g. 4GB, 512MiB; default: the "
                 "machine's available memory)")
      ->transform(CLI::AsSizeValue(true))
      ->check(CLI::PositiveNumber);
}

void register_all_commands(CLI::App& app) {
  register_run_command(app);
  register_check_command(app);
  register_scene_format_command(app);
  register_reflection_command(app);
  register_theory_command(app);
  register_controller_command(app);
  register_replay_command(app);
}

}  // namespace coflume::app
