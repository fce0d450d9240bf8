#include "coupling/scene/memory_limit.hpp"

#include "coupling/scene/scene_error.hpp"
#include "sph/setup/particle_estimate.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace coflume::scene {

MemoryLimit available_memory() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string key;
    double kib = 0.0;
    if (fields >> key >> kib && key == "MemAvailable:")
      return {kib * 1024.0, "the available memory (MemAvailable in /proc/meminfo)"};
  }
  const double pages = static_cast<double>(::sysconf(_SC_PHYS_PAGES));
  const double page = static_cast<double>(::sysconf(_SC_PAGESIZE));
  return {pages * page, "the physical memory"};
}

MemoryLimit memory_limit(double max_memory_bytes) {
  if (max_memory_bytes > 0.0) return {max_memory_bytes, "--max-memory"};
  return available_memory();
}

void check_scene_fits(const Scene& scene, const MemoryLimit& limit) {
  if (!uses_sph(scene)) return;
  sph::ParticleEstimate e;
  try {
    e = sph::estimate_particles(scene.geometry, scene.d0_m, scene.physics);
  } catch (const std::invalid_argument& err) {
    throw SceneError(scene.source_file, 0, "geometry", err.what());
  }
  const double bytes = sph::estimated_peak_bytes(e);
  const std::string counted =
      fmt::format("about {:.3g} particles ({:.3g} fluid at most, {:.3g} wall and paddle)", e.total(), e.fluid, e.boundary);
  if (!(e.total() <= sph::kMaxParticles))
    throw SceneError(scene.source_file, scene.d0_line, "d0_m",
                     fmt::format("expected a scene of at most {:.0f} particles (32-bit indices); d0_m = {:g} m "
                                 "gives {}",
                                 sph::kMaxParticles, scene.d0_m, counted));
  if (!(bytes <= limit.bytes))
    throw SceneError(scene.source_file, scene.d0_line, "d0_m",
                     fmt::format("the scene does not fit in memory: d0_m = {:g} m gives {}, about {:.3g} GB at "
                                 "the peak ({:g} bytes per particle), more than {} ({:.3g} GB); choose a larger "
                                 "d0_m or a smaller scene",
                                 scene.d0_m, counted, bytes / 1e9, sph::kPeakBytesPerParticle, limit.source,
                                 limit.bytes / 1e9));
}

}  // namespace coflume::scene
