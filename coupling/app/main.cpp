// The `flume` command: one CLI11 app, each subcommand registered by its own file in coupling/app/.
#include "coupling/app/commands.hpp"
#include "coupling/version.hpp"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <unistd.h>

namespace {

// libgomp reads OMP_WAIT_POLICY once, when it is loaded, before main. Unless the user chose a policy,
// flume starts itself again with OMP_WAIT_POLICY=passive: a thread waiting at a barrier then sleeps
// instead of spinning. On an idle machine the two policies measure the same; when threads outnumber
// cores (a second run, a build) the spinning waiter takes the core from the thread it waits for, and
// a step slows many times over (docs/performance_sph.md, "Waiting threads"). The manifest records the
// policy (machine.omp_wait_policy). If the new start fails, flume goes on with libgomp's default.
void prefer_passive_waiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv("OMP_WAIT_POLICY");  // still this process: libgomp kept its default
}

}  // namespace

int main(int argc, char** argv) {
  prefer_passive_waiting(argv);
  CLI::App app{"flume: a co-simulated numerical wave flume (2D SPH fluid + piston wavemaker controller)"};
  app.set_version_flag("--version", std::string(coflume::version()));
  app.require_subcommand(1);
  coflume::app::register_all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return coflume::app::exit_code();
}
