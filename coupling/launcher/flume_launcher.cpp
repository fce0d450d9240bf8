// The `flume` command: starts the flume program built for the best instruction-set level this CPU
// runs (sph/CMakeLists.txt builds the fluid once per level, coupling/CMakeLists.txt a flume-<level>
// on each). It is compiled for the x86-64 baseline and uses nothing but the C++ and POSIX libraries,
// so it runs on any x86-64 CPU, and it replaces itself with the chosen program (same arguments, same
// process). COFLUME_ISA=<level> chooses the level instead (a slower level is always allowed: it
// computes on this CPU what an older one would). docs/architecture.md, "Instruction sets".
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Level {
  std::string_view name;
  std::string_view needs;   // for the messages
  bool (*cpu_has)();
};

// Best first. libgcc's check includes the operating system's support for the AVX registers (XCR0).
const Level kLevels[] = {
    {"x86-64-v3", "AVX2, FMA, BMI2 (x86-64-v3)", [] { return __builtin_cpu_supports("x86-64-v3") != 0; }},
    {"x86-64", "any x86-64", [] { return true; }},
};

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "flume: " << message << "\n";
  std::exit(2);
}

// Where the programs are: beside this one (the build folder), or in PREFIX/libexec/coflume when
// this one is PREFIX/bin/flume (installed, the Debian package).
std::vector<fs::path> program_folders() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) fail("cannot read /proc/self/exe to find the flume programs: " + ec.message());
  return {self.parent_path(), self.parent_path().parent_path() / "libexec" / "coflume"};
}

fs::path program_for(const Level& level, const std::vector<fs::path>& folders) {
  for (const fs::path& folder : folders) {
    const fs::path p = folder / ("flume-" + std::string(level.name));
    if (access(p.c_str(), X_OK) == 0) return p;
  }
  return {};
}

std::string level_names() {
  std::string names;
  for (const Level& l : kLevels) names += (names.empty() ? "" : ", ") + std::string(l.name);
  return names;
}

}  // namespace

int main(int, char** argv) {
  __builtin_cpu_init();
  const std::vector<fs::path> folders = program_folders();
  const char* forced = std::getenv("COFLUME_ISA");
  fs::path program;
  if (forced != nullptr && *forced != '\0') {
    const Level* chosen = nullptr;
    for (const Level& l : kLevels)
      if (l.name == forced) chosen = &l;
    if (chosen == nullptr)
      fail("COFLUME_ISA='" + std::string(forced) + "' is not a level; expected one of " + level_names());
    if (!chosen->cpu_has())
      fail("COFLUME_ISA=" + std::string(forced) + " needs " + std::string(chosen->needs) +
           ", which this CPU does not have");
    program = program_for(*chosen, folders);
    if (program.empty())
      fail("no flume-" + std::string(forced) + " in " + folders[0].string() + " or " + folders[1].string());
  } else {
    for (const Level& l : kLevels) {
      if (!l.cpu_has()) continue;
      program = program_for(l, folders);
      if (!program.empty()) break;
    }
    if (program.empty())
      fail("no flume program this CPU runs in " + folders[0].string() + " or " + folders[1].string() +
           " (looked for flume-<level>, level one of " + level_names() + ")");
  }
  // The program would start itself again with passive waiting (coupling/app/main.cpp,
  // prefer_passive_waiting) unless the user chose a policy; setting it here, under the same rule,
  // saves that second start.
  if (std::getenv("OMP_WAIT_POLICY") == nullptr && std::getenv("GOMP_SPINCOUNT") == nullptr)
    setenv("OMP_WAIT_POLICY", "passive", 1);
  execv(program.c_str(), argv);
  fail("cannot start " + program.string() + ": " + std::strerror(errno));
}
