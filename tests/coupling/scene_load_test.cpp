// The scene loader against the schema: a good scene lands in the config structs with the declared
// defaults, and each bad scene of the corpus (tests/coupling/bad_scenes) fails with the file, line,
// key and expectation written in its header.
#include "coupling/scene/hybrid_cut.hpp"
#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

namespace coflume::scene {
namespace {

const std::string kCases = std::string(COFLUME_SOURCE_DIR) + "/cases";
const std::string kBad = std::string(COFLUME_SOURCE_DIR) + "/tests/coupling/bad_scenes";

TEST(SceneLoad, StillWaterSceneLoadsWithSeedDefaults) {
  const Scene s = load_scene(kCases + "/still_water/scene.yaml");
  EXPECT_EQ(s.name, "still_water");
  EXPECT_DOUBLE_EQ(s.end_time_s, 2.0);
  EXPECT_DOUBLE_EQ(s.d0_m, 0.01);
  ASSERT_EQ(s.geometry.walls.size(), 1u);
  EXPECT_EQ(s.geometry.walls[0].points.size(), 4u);
  EXPECT_FALSE(s.geometry.paddle.present);
  // Seed choices where the scene says nothing.
  EXPECT_EQ(s.physics.kernel.name, "quadratic");
  EXPECT_DOUBLE_EQ(s.physics.kernel.h_coef, 0.92);
  EXPECT_EQ(s.physics.time.name, "predictor_corrector");
  EXPECT_EQ(s.physics.walls.name, "repulsive_walls");
  EXPECT_EQ(s.physics.density.name, "continuity");
  EXPECT_FALSE(s.physics.xsph.enabled);
  // What the scene does say.
  EXPECT_EQ(s.physics.viscosity.name, "artificial_viscosity");
  EXPECT_DOUBLE_EQ(s.physics.viscosity.alpha, 0.02);
  // depth_ref_m left at 0: the still-water depth above the lowest fill vertex.
  EXPECT_DOUBLE_EQ(s.physics.eos.depth_ref_m, 0.2);
  ASSERT_EQ(s.probes.size(), 2u);
  EXPECT_EQ(s.probes[1].kind, "point_pressure");
  EXPECT_DOUBLE_EQ(s.probes[1].z_m, 0.05);
}

// The defaults are declared in the schema (coupling/scene/scene_schema.cpp) and, so that a solver
// test can build a setup in a few lines, in sph/fluid_setup.hpp: a scene that says nothing of its
// physics gets exactly the structs' defaults, section by section (eos.depth_ref_m is 0 in both, and
// the loader then derives it from the geometry: here the 0.2 m of water above the floor).
TEST(SceneLoad, SchemaDefaultsAreTheFluidSetupDefaults) {
  std::ifstream in(std::string(COFLUME_SOURCE_DIR) + "/tests/coupling/scenes/tiny_tank.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string physics = "physics:\n  viscosity: {name: artificial_viscosity, alpha: 0.02}\n";
  ASSERT_NE(text.find(physics), std::string::npos);
  text.erase(text.find(physics), physics.size());
  Scene s = load_scene_text(text, "tiny_tank.yaml");
  EXPECT_DOUBLE_EQ(s.physics.eos.depth_ref_m, 0.2);
  s.physics.eos.depth_ref_m = 0.0;
  const sph::PhysicsConfig want;
  EXPECT_TRUE(s.physics.kernel == want.kernel);
  EXPECT_TRUE(s.physics.eos == want.eos);
  EXPECT_TRUE(s.physics.viscosity == want.viscosity);
  EXPECT_TRUE(s.physics.density == want.density);
  EXPECT_TRUE(s.physics.time == want.time);
  EXPECT_TRUE(s.physics.walls == want.walls);
  EXPECT_TRUE(s.physics.xsph == want.xsph);
  EXPECT_TRUE(s.physics.monitors == want.monitors);
  EXPECT_TRUE(s.physics == want);   // and the keys of the physics section itself
}

// The same for the controller (wavemaker/piston_controller.hpp and its parts): a controller section
// that gives only the required keys gets the structs' defaults. The NaN defaults (required keys, or
// "derived from another key") are compared as NaN on both sides.
TEST(SceneLoad, SchemaControllerDefaultsAreThePistonControllerConfigDefaults) {
  std::ifstream in(std::string(COFLUME_SOURCE_DIR) + "/tests/coupling/scenes/tiny_paddle_flume.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto from = text.find("controller:"), to = text.find("probes:");
  ASSERT_NE(from, std::string::npos);
  text.replace(from, to - from,
               "controller:\n  gauge_distance_m: 0.05\n"
               "  generation: {signal: regular, period_s: 0.8, height_m: 0.03}\n");
  const Scene s = load_scene_text(text, "tiny_paddle_flume.yaml");
  ASSERT_TRUE(s.controller);
  wavemaker::PistonControllerConfig got = *s.controller, want;
  EXPECT_DOUBLE_EQ(got.depth_m, 0.2);   // derived: the scene's still-water depth
  EXPECT_TRUE(std::isnan(want.depth_m));
  const auto nan_as_zero = [](wavemaker::PistonControllerConfig& c) {
    for (double* v : {&c.absorption.mean_level_time_constant_s, &c.drift.corner_frequency_rad_per_s,
                      &c.generation.significant_height_m, &c.generation.peak_period_s,
                      &c.generation.min_frequency_hz, &c.generation.max_frequency_hz})
      if (std::isnan(*v)) *v = 0.0;
  };
  nan_as_zero(got);
  nan_as_zero(want);
  EXPECT_DOUBLE_EQ(got.gravity_m_per_s2, want.gravity_m_per_s2);
  EXPECT_TRUE(got.absorption == want.absorption);
  EXPECT_TRUE(got.drift == want.drift);
  EXPECT_TRUE(got.limits == want.limits);
  EXPECT_TRUE(got.solver == want.solver);
  const wavemaker::GenerationConfig& g = got.generation;
  const wavemaker::GenerationConfig& w = want.generation;
  EXPECT_EQ(g.phase_rad, w.phase_rad);
  EXPECT_EQ(g.ramp_duration_s, w.ramp_duration_s);
  EXPECT_EQ(g.significant_height_m, w.significant_height_m);
  EXPECT_EQ(g.peak_period_s, w.peak_period_s);
  EXPECT_EQ(g.peak_enhancement, w.peak_enhancement);
  EXPECT_EQ(g.min_frequency_hz, w.min_frequency_hz);
  EXPECT_EQ(g.max_frequency_hz, w.max_frequency_hz);
  EXPECT_EQ(g.component_count, w.component_count);
  EXPECT_EQ(g.seed, w.seed);
  EXPECT_EQ(g.file_path, w.file_path);
}

// fluid: hybrid cuts the whole flume at the interface (coupling/scene/hybrid_cut.hpp): the paddle moves
// there, the water and walls keep what lies behind it, the lattice stays the whole flume's, and the
// gauges in front of it become the far field's (x from the paddle).
TEST(SceneLoad, HybridSceneIsTheWholeFlumeCutAtTheInterface) {
  const Scene s = load_scene(kCases + "/semi_infinite_flume/sph_hybrid.yaml", {{"hybrid.interface_x_m", "1.8042"}});
  ASSERT_EQ(s.fluid, "hybrid");
  EXPECT_DOUBLE_EQ(s.hybrid.interface_x_m, 1.8);  // whole d0 (0.01 m)
  EXPECT_DOUBLE_EQ(s.hybrid.far_depth_m, 0.325);
  EXPECT_DOUBLE_EQ(s.geometry.paddle.rest_x_m, 1.8);
  EXPECT_DOUBLE_EQ(s.hybrid.whole_geometry.paddle.rest_x_m, 0.0);
  ASSERT_TRUE(s.geometry.lattice_origin_m);
  EXPECT_EQ(*s.geometry.lattice_origin_m, sph::Vec2(0.0, 0.0));
  EXPECT_DOUBLE_EQ(s.geometry.domain.x_min_m, -0.3 + 1.8);
  ASSERT_EQ(s.geometry.walls.size(), 1u);
  EXPECT_DOUBLE_EQ(s.geometry.walls[0].points.front().x(), 1.8 - 0.25);  // as far behind as the whole flume
  EXPECT_DOUBLE_EQ(s.geometry.walls[0].points.back().x(), 5.865);
  ASSERT_EQ(s.geometry.fills.size(), 1u);
  for (const auto& p : s.geometry.fills[0].polygon) EXPECT_GE(p.x(), 1.8);
  ASSERT_EQ(s.hybrid.far_probes.size(), 4u);
  EXPECT_EQ(s.hybrid.far_probes[0].name, "eta_paddle");
  EXPECT_EQ(s.hybrid.far_probes[2].name, "F2");
  EXPECT_DOUBLE_EQ(s.hybrid.far_probes[2].x_m, 1.0);
  ASSERT_EQ(s.probes.size(), 4u);
  EXPECT_EQ(s.probes[0].name, "inlet_gauge");
  EXPECT_EQ(s.probes[0].kind, "paddle_surface_elevation");
  EXPECT_DOUBLE_EQ(s.probes[0].offset_m, 0.06);  // the paddle gauge's offset, the default
  EXPECT_EQ(s.probes[1].name, "G1");
  ASSERT_TRUE(s.controller);
  EXPECT_DOUBLE_EQ(s.controller->depth_m, 0.325);
}

// The two-signal inlet (hybrid.inlet.absorber two_signal): its sections default to 5 d either side, the
// inlet gauge sits there, and the inlet's configuration takes the far depth, the scene's gravity and the
// depth-scaled sample step and kernel length; no drift loop by default.
TEST(SceneLoad, HybridTwoSignalInletTakesItsSectionsFiveDepthsOutByDefault) {
  const Scene s = load_scene(kCases + "/semi_infinite_flume/sph_hybrid_two_signal.yaml");
  ASSERT_EQ(s.hybrid.inlet.absorber, "two_signal");
  EXPECT_DOUBLE_EQ(s.hybrid.inlet_gauge_distance_m, 5.0 * 0.325);
  EXPECT_EQ(s.probes[0].name, "inlet_gauge");
  EXPECT_DOUBLE_EQ(s.probes[0].offset_m, 5.0 * 0.325);
  const wavemaker::TwoSignalInletConfig c = two_signal_inlet_config(s);
  EXPECT_DOUBLE_EQ(c.absorber.depth_m, 0.325);
  EXPECT_DOUBLE_EQ(c.absorber.section_distance_m, 1.625);
  EXPECT_DOUBLE_EQ(c.absorber.sample_step_s, 0.0275 * std::sqrt(0.325 / s.physics.gravity_m_s2));
  EXPECT_DOUBLE_EQ(c.absorber.kernel_duration_s, 44.0 * std::sqrt(0.325 / s.physics.gravity_m_s2));
  EXPECT_EQ(c.drift.method, "none");
}

// A fill that ends on the interface leaves only a sliver on the cut line behind it (no lattice point
// inside): the cut drops it and keeps the water behind the interface.
TEST(SceneLoad, HybridCutDropsAFillThatEndsOnTheInterface) {
  const Scene s = load_scene(kCases + "/semi_infinite_flume/sph_hybrid.yaml",
                             {{"geometry.fills", "[{name: water, polygon_m: [[1.8, 0], [5.865, 0], [5.865, 0.75], "
                                                 "[1.8, 0.75]], level_m: 0.325}, {name: front, polygon_m: [[0, 0], "
                                                 "[1.8, 0], [1.8, 0.75], [0, 0.75]], level_m: 0.325}]"}});
  ASSERT_EQ(s.hybrid.whole_geometry.fills.size(), 2u);
  ASSERT_EQ(s.geometry.fills.size(), 1u);
  EXPECT_EQ(s.geometry.fills[0].name, "water");
}

// A corpus file states what it must produce in its first comment lines:
//   # expect-line: 7
//   # expect-key: d0_m
//   # expect-text: expected a number in m, > 0
struct Expectation {
  int line = -1;
  std::string key, text;
};

Expectation read_expectation(const std::string& path) {
  std::ifstream in(path);
  Expectation e;
  std::string l;
  const std::regex re(R"(^# expect-(line|key|text): (.*)$)");
  std::smatch m;
  while (std::getline(in, l)) {
    if (!std::regex_match(l, m, re)) continue;
    if (m[1] == "line") e.line = std::stoi(m[2]);
    if (m[1] == "key") e.key = m[2];
    if (m[1] == "text") e.text = m[2];
  }
  return e;
}

TEST(SceneLoad, EveryBadSceneIsRefusedWithFileLineKeyAndExpectation) {
  int count = 0;
  for (const auto& f : std::filesystem::directory_iterator(kBad)) {
    if (f.path().extension() != ".yaml") continue;
    ++count;
    const std::string path = f.path().string();
    SCOPED_TRACE(path);
    const Expectation want = read_expectation(path);
    ASSERT_GE(want.line, 0) << "corpus file without # expect-line";
    ASSERT_FALSE(want.text.empty()) << "corpus file without # expect-text";
    try {
      (void)load_scene(path);
      ADD_FAILURE() << "accepted a bad scene";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), want.line) << e.what();
      EXPECT_EQ(e.key(), want.key) << e.what();
      EXPECT_NE(std::string(e.what()).find(want.text), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path + ":" + std::to_string(want.line)),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_GE(count, 30) << "the bad-scene corpus should hold at least 30 cases";
}

TEST(SceneLoad, MissingFileIsAnErrorNamingIt) {
  try {
    (void)load_scene("/nonexistent/scene.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/scene.yaml");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(SceneFormat, DocsFileMatchesTheGeneratedReference) {
  // docs/scene_format.md is generated from the schema; regenerate with
  //   ./build/flume scene-format > docs/scene_format.md
  // or by running this test with COFLUME_REGENERATE=1.
  const std::string path = std::string(COFLUME_SOURCE_DIR) + "/docs/scene_format.md";
  if (std::getenv("COFLUME_REGENERATE")) std::ofstream(path) << scene_format_markdown();
  std::ifstream in(path);
  ASSERT_TRUE(in) << "docs/scene_format.md missing";
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), scene_format_markdown());
}

}  // namespace
}  // namespace coflume::scene

namespace coflume::scene {
namespace {

// The controller's SUNDIALS settings reach its configuration from the scene (defaults otherwise).
TEST(SceneLoad, ControllerSolverSettingsReachTheConfiguration) {
  std::ifstream in(std::string(COFLUME_SOURCE_DIR) + "/cases/wave_flume/scene.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Scene defaults = load_scene_text(text, "wave_flume.yaml");
  ASSERT_TRUE(defaults.controller);
  EXPECT_EQ(defaults.controller->solver.initial_step_fraction, -1.0);
  EXPECT_EQ(defaults.controller->solver.cvode_max_order, 0);
  const std::string limits = "  limits: {max_displacement_m: 0.2}\n";
  const auto at = text.find(limits);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + limits.size(), "  solver: {initial_step_fraction: 0.001, cvode_max_order: 5}\n");
  const Scene s = load_scene_text(text, "wave_flume.yaml");
  EXPECT_EQ(s.controller->solver.initial_step_fraction, 0.001);
  EXPECT_EQ(s.controller->solver.cvode_max_order, 5);
  text.replace(text.find("cvode_max_order: 5"), 18, "cvode_max_order: 13");
  EXPECT_THROW(load_scene_text(text, "wave_flume.yaml"), SceneError);
}

}  // namespace
}  // namespace coflume::scene
