// The `flume` command: one CLI11 app, each subcommand registered by its own file in coupling/app/.
#include "coupling/app/commands.hpp"
#include "coupling/version.hpp"
#include "sph/core/rate_evaluation.hpp"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>

namespace {

// libgomp reads OMP_WAIT_POLICY and GOMP_SPINCOUNT once, when it is loaded, before main (and glibc
// resets the environment after a preinit function could have set them). Unless the user set one of
// them, flume starts itself again with OMP_WAIT_POLICY=passive: a thread waiting at a barrier then
// sleeps at once instead of spinning for libgomp's default 300,000 rounds first. When threads
// outnumber cores (a second run, a build, tests side by side) the spinning waiter holds the core the
// thread it waits for needs, and a step slows many times over; on an idle machine the two measure
// within the host's noise (docs/performance_sph.md, "Waiting threads"). The manifest records the
// setting (machine.omp_wait_policy). GOMP_SPINCOUNT=300000 keeps libgomp's default; so does starting
// flume through the dynamic loader (`ld-linux... flume`), where /proc/self/exe is the loader. If the
// new start fails, flume goes on as it is.
void prefer_passive_waiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  std::error_code error;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", error).filename().string();
  if (error || self.rfind("ld-", 0) == 0) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv("OMP_WAIT_POLICY");  // still this process, with libgomp's default
}

}  // namespace

int main(int argc, char** argv) {
  prefer_passive_waiting(argv);
  CLI::App app{"flume: a co-simulated numerical wave flume (2D SPH fluid + piston wavemaker controller)"};
  app.set_version_flag("--version", "flume " + std::string(coflume::version()) + " (commit " +
                                        std::string(coflume::commit()) + ", built for " +
                                        coflume::sph::instruction_set_level() + ")");
  app.require_subcommand(1);
  coflume::app::register_all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return coflume::app::exit_code();
}
