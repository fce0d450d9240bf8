#pragma once
// Registration of the `flume` subcommands. Each subcommand lives in its own file
// (coupling/app/<name>_command.cpp) and adds itself to the app in register_all_commands.
// A subcommand's callback runs the command and sets the process exit code (set_exit_code); it
// reports errors on stderr itself and never lets an exception escape.

#include "coupling/scene/scene_composition.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace CLI { class App; class Option; }

namespace coflume::app {

void register_all_commands(CLI::App& app);

// Individual registrations (one per file).
void register_run_command(CLI::App& app);
void register_check_command(CLI::App& app);
void register_scene_format_command(CLI::App& app);
void register_reflection_command(CLI::App& app);
void register_theory_command(CLI::App& app);
void register_controller_command(CLI::App& app);
void register_replay_command(CLI::App& app);

// `--max-memory SIZE` (e.g. 4GB, 512MiB; kB = 1000 B, KiB = 1024 B) into `bytes` (0 when not given:
// the machine's available memory), for the commands that check a scene's memory estimate.
void add_max_memory_option(CLI::App& cmd, double& bytes);
// --set KEY.PATH=VALUE (repeatable) for the commands that load a scene, and the settings it gives
// (SceneError "--set" for one without '=' or with an empty key part).
CLI::Option* add_set_option(CLI::App& cmd, std::vector<std::string>& settings);
std::vector<scene::SceneSetting> scene_settings(const std::vector<std::string>& settings);

// A script of scripts/ (e.g. plot_controller.py): `given` when not empty, else the first that exists
// of ./scripts, beside the executable, PREFIX/scripts, the installed PREFIX/share/coflume/scripts
// (seen from PREFIX/bin or from PREFIX/libexec/coflume, where the installed flume-<level> programs
// are) and the scripts of the source tree flume was built from; empty when none does.
std::filesystem::path find_script(const std::string& file_name, const std::string& given);

void set_exit_code(int code);
int exit_code();

}  // namespace coflume::app
