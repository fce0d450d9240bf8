#include "coupling/run/manifest.hpp"

#include "coupling/run/atomic_file.hpp"
#include "sph/core/rate_evaluation.hpp"

#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace coflume::run {

void write_manifest(const std::filesystem::path& dir, const nlohmann::json& manifest) {
  write_file_atomically(dir / "manifest.json", json_text(manifest, 2) + "\n");
}

std::string json_text(const nlohmann::json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

nlohmann::json machine_description() {
  std::string cpu = "unknown";
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) cpu = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  }
  const char* wait_policy = std::getenv("OMP_WAIT_POLICY");
  const char* spin_count = std::getenv("GOMP_SPINCOUNT");
  nlohmann::json machine{{"cpu", cpu}, {"simd_lanes", sph::lane_width_name(sph::fastest_lane_width())},
                         {"instruction_set", sph::instruction_set_level()},
                         {"logical_cores", std::thread::hardware_concurrency()},
                         {"omp_wait_policy", wait_policy ? std::string(wait_policy) : std::string("libgomp default")}};
  if (spin_count) machine["gomp_spincount"] = std::string(spin_count);
  return machine;
}

}  // namespace coflume::run
