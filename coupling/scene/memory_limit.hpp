#pragma once
// The memory a scene may take: its particle estimate (sph/setup/particle_estimate.hpp) against the
// machine's available memory, or a limit the user gives (`--max-memory`), checked before anything
// is built.

#include "coupling/scene/scene.hpp"

#include <string>

namespace coflume::scene {

struct MemoryLimit {
  double bytes = 0.0;
  std::string source;  // what the limit is, for the error: "--max-memory", "available memory ..."
};

// The machine's available memory now (MemAvailable of /proc/meminfo; the physical memory where that
// cannot be read).
MemoryLimit available_memory();
// The user's limit (bytes > 0), else available_memory().
MemoryLimit memory_limit(double max_memory_bytes);

// Throws SceneError at the scene's d0_m when its estimated particles exceed what the run's 32-bit
// indices hold or its estimated peak memory exceeds `limit`, naming the estimate and the limit. The
// geometry errors the builder would raise first (a wall that doubles back) are SceneErrors too. A
// linear-fluid scene has no particles and always fits.
void check_scene_fits(const Scene& scene, const MemoryLimit& limit);

}  // namespace coflume::scene
