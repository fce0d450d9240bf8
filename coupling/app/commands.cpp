#include "coupling/app/commands.hpp"

#include <CLI/CLI.hpp>

#include <vector>

namespace coflume::app {

namespace {
int g_exit_code = 0;
}

void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }

std::filesystem::path find_script(const std::string& file_name, const std::string& given) {
  namespace fs = std::filesystem;
  if (!given.empty()) return given;
  std::vector<fs::path> candidates{fs::current_path() / "scripts" / file_name};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / "scripts" / file_name);
    candidates.push_back(exe.parent_path().parent_path() / "scripts" / file_name);
    candidates.push_back(exe.parent_path().parent_path() / "share" / "coflume" / "scripts" / file_name);
    // Installed, this program is PREFIX/libexec/coflume/flume-<level> (coupling/launcher).
    candidates.push_back(exe.parent_path().parent_path().parent_path() / "share" / "coflume" / "scripts" / file_name);
  }
  candidates.push_back(fs::path(COFLUME_SOURCE_SCRIPTS_DIR) / file_name);
  for (const auto& c : candidates)
    if (fs::exists(c)) return c;
  return {};
}

void add_max_memory_option(CLI::App& cmd, double& bytes) {
  cmd.add_option("--max-memory", bytes,
                 "refuse a scene whose estimated peak memory exceeds this (e.g. 4GB, 512MiB; default: the "
                 "machine's available memory)")
      ->transform(CLI::AsSizeValue(true))
      ->check(CLI::PositiveNumber);
}

CLI::Option* add_set_option(CLI::App& cmd, std::vector<std::string>& settings) {
  return cmd.add_option("--set", settings,
                        "set a scene key over the file's, KEY.PATH=VALUE with VALUE read as YAML, e.g. "
                        "physics.kernel.name=wendland_c2 or d0_m=0.005 (repeatable, applied in order; "
                        "checked like the file)");
}

std::vector<scene::SceneSetting> scene_settings(const std::vector<std::string>& settings) {
  std::vector<scene::SceneSetting> out;
  for (const std::string& s : settings) out.push_back(scene::parse_setting(s));
  return out;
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
