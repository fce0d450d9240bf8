// Scenes built to hurt, too big for the corpus folder, generated here: each is refused by what it
// is, before the work it asks for, with the file, line, key and what was expected.
#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_error.hpp"
#include "coupling/scene/section.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace coflume::scene {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("coflume_hostile_" + name);
  fs::remove_all(p);
  return p;
}

SceneError refusal_of(const std::string& path) {
  try {
    (void)load_scene(path);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << path << " was accepted";
  return SceneError(path, 0, "", "accepted");
}

// A tank whose walls, fills or probes the caller writes (YAML after `geometry:`'s walls key).
std::string tank_with(const std::string& walls_yaml, const std::string& probes_yaml = "probes: []\n") {
  return "name: hostile\nend_time_s: 0.01\nd0_m: 0.02\nstill_water_level_m: 0.2\n"
         "domain: {x_min_m: -0.05, x_max_m: 1.05, z_min_m: -0.05, z_max_m: 0.45}\n"
         "geometry:\n  walls:\n" + walls_yaml +
         "  fills:\n    - name: water\n      polygon_m: [[0.0, 0.0], [1.0, 0.0], [1.0, 0.4], [0.0, 0.4]]\n"
         "      level_m: 0.2\n" + probes_yaml;
}

TEST(HostileScene, AFolderADeviceAndAFifoAreRefusedByWhatTheyAre) {
  const fs::path dir = fresh("folder");
  fs::create_directories(dir);
  EXPECT_NE(refusal_of(dir.string()).expected().find("got a folder"), std::string::npos);
  EXPECT_NE(refusal_of("/dev/zero").expected().find("got a device, FIFO or socket"), std::string::npos);
  const fs::path fifo = fresh("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO for reading would block until a writer came: it must be refused unopened.
  EXPECT_NE(refusal_of(fifo.string()).expected().find("got a device, FIFO or socket"), std::string::npos);
}

// A 3.2-million-point wall written out: 9 MB, above the 8 MiB bound, refused before it is parsed.
TEST(HostileScene, AFileAboveTheSizeBoundIsRefusedUnparsed) {
  const fs::path p = fresh("big.yaml");
  {
    std::ofstream out(p);
    out << tank_with("    - name: long\n      points_m: [[0.0, 0.0]");
    std::string row;
    for (int k = 0; k < 1000; ++k) row += ", [0.5, 0.1]";
    while (out.tellp() <= static_cast<std::streamoff>(kMaxSceneFileBytes)) out << row;
    out << "]\n";
  }
  const SceneError e = refusal_of(p.string());
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(e.expected().find("at most 8388608 bytes (8 MiB)"), std::string::npos) << e.what();
}

// 358 kB that expand a 20,000-point polyline a thousand times through YAML aliases: refused at the
// first list past the vertex bound, after 100,000 vertices, not after 20 million.
TEST(HostileScene, AliasesThatMultiplyAWallAreStoppedAtTheVertexBound) {
  std::string points = "[[0.0, 0.0]";
  for (int k = 1; k < 20000; ++k) points += ", [" + std::to_string(1.0 * k / 20000) + ", 0.0]";
  points += "]";
  std::string walls = "    - name: w0\n      points_m: &pts " + points + "\n";
  for (int k = 1; k < 1000; ++k) walls += "    - {name: w" + std::to_string(k) + ", points_m: *pts}\n";
  const fs::path p = fresh("aliases.yaml");
  std::ofstream(p) << tank_with(walls);
  ASSERT_LT(fs::file_size(p), kMaxSceneFileBytes);
  const SceneError e = refusal_of(p.string());
  EXPECT_EQ(e.key(), "geometry.walls[5].points_m");
  EXPECT_NE(e.expected().find("at most 100000 polygon and polyline vertices"), std::string::npos) << e.what();
}

// A probe list of a million aliases of one probe: refused at the value bound.
TEST(HostileScene, AliasesThatMultiplyProbesAreStoppedAtTheValueBound) {
  std::string probes = "probes:\n  - &p {name: eta, kind: surface_elevation, x_m: 0.5}\n";
  for (int k = 0; k < 400000; ++k) probes += "  - *p\n";
  const fs::path p = fresh("probe_aliases.yaml");
  std::ofstream(p) << tank_with("    - {name: tank, points_m: [[0.0, 0.4], [0.0, 0.0], [1.0, 0.0], [1.0, 0.4]]}\n", probes);
  ASSERT_LT(fs::file_size(p), kMaxSceneFileBytes);
  const SceneError e = refusal_of(p.string());
  EXPECT_NE(e.expected().find("at most 1000000 values once YAML aliases are expanded"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace coflume::scene
