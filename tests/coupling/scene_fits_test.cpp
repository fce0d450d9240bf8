// The particle and memory estimate a scene is held to before anything is built
// (sph/setup/particle_estimate.hpp, coupling/scene/memory_limit.hpp): an upper bound of what the
// builder lays for every shipped scene, not far above it, a peak memory above what a run really
// takes, and refusals that name the file, d0_m's line, the estimate and the limit.
#include "coupling/scene/memory_limit.hpp"
#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_error.hpp"
#include "sph/physics/mdbc_walls.hpp"
#include "sph/setup/particle_estimate.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

namespace coflume::scene {
namespace {

namespace fs = std::filesystem;
const fs::path kCases = fs::path(COFLUME_SOURCE_DIR) / "cases";
const std::string kFlume = std::string(COFLUME_BINARY_DIR) + "/flume";
const std::string kStillWater = (kCases / "still_water" / "scene.yaml").string();

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Fluid: at least what the lattice holds and at most 1.6 times it (the perimeter term weighs most in
// the smallest scenes); boundary: exactly what the builder lays, less the layers it drops from thin
// walls with adami_walls and mdbc_walls (at most a fifth of them in the shipped scenes).
TEST(ParticleEstimate, BoundsWhatTheBuilderLaysForEveryShippedScene) {
  int scenes = 0;
  for (const auto& dir : fs::directory_iterator(kCases))
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() != ".yaml") continue;
      const Scene s = load_scene(f.path().string());
      if (s.fluid != "sph") continue;
      SCOPED_TRACE(f.path().string());
      ++scenes;
      const sph::ParticleEstimate e = sph::estimate_particles(s.geometry, s.d0_m, s.physics);
      const sph::FluidSetup setup = build_fluid_setup(s);
      double fluid = 0.0, boundary = 0.0;
      for (const auto& p : setup.particles) (p.role == sph::ParticleRole::fluid ? fluid : boundary) += 1.0;
      EXPECT_GE(e.fluid, fluid);
      EXPECT_LE(e.fluid, 1.6 * fluid);
      EXPECT_GE(e.boundary, boundary);
      if (sph::lays_wall_layers(s.physics.walls.name)) EXPECT_LE(e.boundary, 1.25 * boundary);
      else EXPECT_EQ(e.boundary, boundary);
    }
  EXPECT_GE(scenes, 30);
}

// The peak resident memory of a real run (the child's ru_maxrss: build, first steps, output) stays
// below the estimate the run was admitted with: 0.4 M particles, two steps.
TEST(ParticleEstimate, PeakMemoryOfARunStaysBelowTheEstimate) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine inflate the resident memory measured here";
#endif
  const fs::path dir = fs::temp_directory_path() / "coflume_scene_fits_peak";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << std::regex_replace(text_of(kStillWater), std::regex("\nd0_m: [0-9.e-]+"), "\nd0_m: 0.0007");
  const Scene s = load_scene(scene.string());
  const sph::ParticleEstimate e = sph::estimate_particles(s.geometry, s.d0_m, s.physics);
  ASSERT_GT(e.total(), 3.5e5);
  const std::string cmd = kFlume + " run " + scene.string() + " --out " + (dir / "run").string() +
                          " --quiet --threads 1 --stop-after-steps 2 > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  rusage usage{};
  ASSERT_EQ(getrusage(RUSAGE_CHILDREN, &usage), 0);
  const double peak_bytes = static_cast<double>(usage.ru_maxrss) * 1024.0;
  EXPECT_LT(peak_bytes, sph::estimated_peak_bytes(e));
  // ... and the estimate is not a wild guess: within three times the measured peak.
  EXPECT_GT(peak_bytes * 3.0, sph::estimated_peak_bytes(e));
}

TEST(SceneFits, RefusesAResolutionBeyondTheMemoryLimitNamingEstimateAndLimit) {
  const Scene s = load_scene(kStillWater);
  EXPECT_NO_THROW(check_scene_fits(s, {1e12, "a test's 1 TB"}));
  try {
    check_scene_fits(s, {1e6, "a test's 1 MB"});
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), kStillWater);
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.key(), "d0_m");
    const std::string what = e.what();
    EXPECT_NE(what.find("does not fit in memory"), std::string::npos) << what;
    EXPECT_NE(what.find("a test's 1 MB"), std::string::npos) << what;
    EXPECT_NE(what.find("particles"), std::string::npos) << what;
  }
}

// d0_m = 1e-7 m in the still-water tank: 2e13 particles, refused in an instant by the 32-bit index
// bound whatever the memory, by `flume check` and `flume run` alike, with nothing written.
TEST(SceneFits, AHostileResolutionIsRefusedBeforeAnythingIsBuilt) {
  const fs::path dir = fs::temp_directory_path() / "coflume_scene_fits_hostile";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << std::regex_replace(text_of(kStillWater), std::regex("\nd0_m: [0-9.e-]+"), "\nd0_m: 1.0e-7");
  try {
    check_scene_fits(load_scene(scene.string()), {1e18, "a test's exabyte"});
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "d0_m");
    EXPECT_NE(std::string(e.what()).find("32-bit indices"), std::string::npos) << e.what();
  }
  const fs::path out = dir / "run";
  EXPECT_EQ(WEXITSTATUS(std::system((kFlume + " check " + scene.string() + " 2> /dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((kFlume + " run " + scene.string() + " --out " + out.string() + " 2> /dev/null").c_str())), 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(SceneFits, TheMaxMemoryOptionSetsTheLimit) {
  const std::string cmd = kFlume + " check --no-timing --max-memory 1MB " + kStillWater + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe)) out += buf;
  const int rc = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(out.find("more than --max-memory (0.001 GB)"), std::string::npos) << out;
}

}  // namespace
}  // namespace coflume::scene
