// Scenes composed from a base and --set values (coupling/scene/scene_composition.hpp): the base's
// keys with the file's merged over them key by key, the settings over both, every error naming the
// file (or the --set) and the line where the offending value was written, cycles and missing bases
// refused, and the composed scene written out whole so that a run's copy loads without its bases.
#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_composition.hpp"
#include "coupling/scene/scene_error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace coflume::scene {
namespace {

namespace fs = std::filesystem;

const char* kBase = R"(name: base_scene
end_time_s: 0.5
d0_m: 0.02
still_water_level_m: 0.3
domain: {x_min_m: -0.1, x_max_m: 1.1, z_min_m: -0.1, z_max_m: 0.8}
geometry:
  walls:
    - name: tank
      points_m: [[0.0, 0.7], [0.0, 0.0], [1.0, 0.0], [1.0, 0.7]]
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [0.4, 0.0], [0.4, 0.6], [0.0, 0.6]]
      level_m: 0.3
physics:
  kernel: {name: quadratic, h_coef: 0.92}
  viscosity: {name: artificial_viscosity, alpha: 0.02}
probes:
  - {name: p, kind: point_pressure, x_m: 0.2, z_m: 0.0}
)";

class SceneComposition : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("coflume_composition_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "bases");
    write("bases/base.yaml", kBase);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

SceneError load_error(const std::string& path, const std::vector<SceneSetting>& settings = {}) {
  try {
    (void)load_scene(path, settings);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << path << " loaded";
  return SceneError("", 0, "", "");
}

TEST_F(SceneComposition, FileKeysMergeOverTheBaseKeyByKeyAndListsReplaceWhole) {
  const std::string variant = write("variant.yaml", R"(base: bases/base.yaml
name: variant
physics:
  kernel: {h_coef: 1.3}
probes:
  - {name: q, kind: point_pressure, x_m: 0.3, z_m: 0.0}
)");
  const Scene s = load_scene(variant);
  EXPECT_EQ(s.name, "variant");
  EXPECT_EQ(s.physics.kernel.name, "quadratic");      // the base's, beside the overridden key
  EXPECT_DOUBLE_EQ(s.physics.kernel.h_coef, 1.3);
  EXPECT_DOUBLE_EQ(s.physics.viscosity.alpha, 0.02);
  EXPECT_DOUBLE_EQ(s.d0_m, 0.02);
  ASSERT_EQ(s.probes.size(), 1u);                     // the list is the file's, not appended
  EXPECT_EQ(s.probes[0].name, "q");
}

// Another option in a section replaces the base's section: alpha belongs to artificial_viscosity.
TEST_F(SceneComposition, ASectionChoosingAnotherOptionReplacesTheBasesSection) {
  const std::string variant = write("laminar.yaml", "base: bases/base.yaml\nphysics:\n  viscosity: {name: laminar_viscosity}\n");
  const Scene s = load_scene(variant);
  EXPECT_EQ(s.physics.viscosity.name, "laminar_viscosity");
  EXPECT_EQ(s.physics.kernel.name, "quadratic");   // the other sections still merge
  const std::string same = write("alpha.yaml", "base: bases/base.yaml\nphysics:\n  viscosity: {name: artificial_viscosity, alpha: 0.05}\n");
  EXPECT_DOUBLE_EQ(load_scene(same).physics.viscosity.alpha, 0.05);
}

TEST_F(SceneComposition, SetValuesApplyInOrderOverTheFilesAndCreateMissingMaps) {
  const std::string variant = write("variant.yaml", "base: bases/base.yaml\n");
  const Scene s = load_scene(variant, {parse_setting("physics.kernel.name=wendland_c2"),
                                       parse_setting("physics.kernel.h_coef=1.1"),
                                       parse_setting("physics.kernel.h_coef=1.2"),
                                       parse_setting("physics.density.name=delta_sph"),
                                       parse_setting("d0_m=0.025")});
  EXPECT_EQ(s.physics.kernel.name, "wendland_c2");
  EXPECT_DOUBLE_EQ(s.physics.kernel.h_coef, 1.2);
  EXPECT_EQ(s.physics.density.name, "delta_sph");
  EXPECT_DOUBLE_EQ(s.d0_m, 0.025);
}

// --set of a section's option key to another option drops the old option's keys, as a variant file
// choosing another option does; set to the same option, the section's other keys stay.
TEST_F(SceneComposition, SetChoosingAnotherOptionReplacesTheSection) {
  const std::string variant = write("variant.yaml", "base: bases/base.yaml\n");
  // alpha belongs to artificial_viscosity: kept, laminar_viscosity would refuse it.
  const Scene s = load_scene(variant, {parse_setting("physics.viscosity.name=laminar_viscosity"),
                                       parse_setting("physics.viscosity.nu_m2_s=2e-6")});
  EXPECT_EQ(s.physics.viscosity.name, "laminar_viscosity");
  EXPECT_DOUBLE_EQ(s.physics.viscosity.nu_m2_s, 2e-6);
  EXPECT_EQ(s.physics.kernel.name, "quadratic");   // the other sections as they were
  const Scene same = load_scene(variant, {parse_setting("physics.viscosity.name=artificial_viscosity")});
  EXPECT_DOUBLE_EQ(same.physics.viscosity.alpha, 0.02);   // the file's, not the default 0.01
  // The top level's `name` is the scene's, not an option: the rest of the scene stays.
  const Scene renamed = load_scene(variant, {parse_setting("name=renamed")});
  EXPECT_EQ(renamed.name, "renamed");
  EXPECT_DOUBLE_EQ(renamed.d0_m, 0.02);
}

TEST_F(SceneComposition, AnErrorNamesTheFileAndLineWhereTheValueWasWritten) {
  // In the file that names the base: its own line.
  const std::string top = write("top.yaml", "base: bases/base.yaml\nphysics:\n  kernel:\n    h_coef: -1\n");
  SceneError e = load_error(top);
  EXPECT_EQ(e.file(), top);
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "physics.kernel.h_coef");
  // In the base: the base's file and line, though another file was given.
  std::string broken = kBase;
  broken.replace(broken.find("alpha: 0.02"), 11, "alpha: 9.0");
  const std::string base2 = write("bases/broken.yaml", broken);
  const std::string over = write("over.yaml", "base: bases/broken.yaml\nname: over\n");
  e = load_error(over);
  EXPECT_EQ(fs::path(e.file()), fs::path(base2).lexically_normal());
  EXPECT_EQ(e.line(), 16);
  EXPECT_EQ(e.key(), "physics.viscosity.alpha");
  // An unknown key written by the top file names the top file.
  const std::string typo = write("typo.yaml", "base: bases/base.yaml\nphysics:\n  kernal: {name: quadratic}\n");
  e = load_error(typo);
  EXPECT_EQ(e.file(), typo);
  EXPECT_EQ(e.line(), 3);
  // A --set value: named by the --set, no line.
  e = load_error(top, {parse_setting("physics.kernel.h_coef=1.3"), parse_setting("physics.viscosity.alpha=7")});
  EXPECT_EQ(e.file(), "--set physics.viscosity.alpha");
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.key(), "physics.viscosity.alpha");
}

// A list used as a mapping key (YAML's `? [a, b]`) is a SceneError with its line, in a scene with
// or without a base (found by the scene fuzzer: yaml-cpp's conversion threw its own exception).
TEST_F(SceneComposition, AListUsedAsAKeyIsASceneErrorAtItsLine) {
  SceneError e = load_error(write("plain_key.yaml", "name: x\n? [a, b]\n: 1\n"));
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.expected().find("used as a key"), std::string::npos) << e.expected();
  e = load_error(write("based_key.yaml", "base: bases/base.yaml\nphysics:\n  ? {a: 1}\n  : 2\n"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "physics");
}

TEST_F(SceneComposition, MissingBasesCyclesAndBadSettingsAreRefused) {
  SceneError e = load_error(write("missing.yaml", "name: x\nbase: bases/none.yaml\n"));
  EXPECT_EQ(e.key(), "base");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.expected().find("no such file"), std::string::npos) << e.expected();
  write("a.yaml", "base: b.yaml\n");
  write("b.yaml", "base: a.yaml\n");
  e = load_error((dir_ / "a.yaml").string());
  EXPECT_NE(e.expected().find("cycle"), std::string::npos) << e.expected();
  e = load_error(write("list_base.yaml", "base: [a, b]\n"));
  EXPECT_EQ(e.key(), "base");
  EXPECT_THROW(parse_setting("physics.kernel.name"), SceneError);    // no '='
  EXPECT_THROW(parse_setting("=3"), SceneError);                     // no key
  EXPECT_THROW(parse_setting("physics..name=3"), SceneError);        // an empty part
  const std::string variant = write("variant.yaml", "base: bases/base.yaml\n");
  e = load_error(variant, {parse_setting("d0_m.x=3")});              // through a value
  EXPECT_EQ(e.file(), "--set d0_m.x");
  e = load_error(variant, {parse_setting("physics.kernel.name=[unclosed")});
  EXPECT_EQ(e.file(), "--set physics.kernel.name");
}

// The composed text (a run's scene.yaml) loads alone, from another folder, to the same scene.
TEST_F(SceneComposition, ComposedTextLoadsWithoutItsBasesToTheSameScene) {
  const std::string variant = write("variant.yaml", "base: bases/base.yaml\nphysics:\n  kernel: {h_coef: 1.3}\n");
  const Scene s = load_scene(variant, {parse_setting("physics.viscosity.alpha=0.05")});
  EXPECT_NE(s.source_text.find("composed by flume"), std::string::npos);
  EXPECT_EQ(s.source_text.find("base:"), std::string::npos);
  const Scene copy = load_scene_text(s.source_text, "/nowhere/scene.yaml");
  EXPECT_EQ(copy.name, s.name);
  EXPECT_DOUBLE_EQ(copy.physics.kernel.h_coef, 1.3);
  EXPECT_DOUBLE_EQ(copy.physics.viscosity.alpha, 0.05);
  EXPECT_EQ(copy.geometry.walls.size(), s.geometry.walls.size());
  EXPECT_EQ(copy.probes.size(), s.probes.size());
  // A scene without a base or --set keeps its own text, comments and all.
  const Scene plain = load_scene((dir_ / "bases/base.yaml").string());
  EXPECT_EQ(plain.source_text, kBase);
}

}  // namespace
}  // namespace coflume::scene

namespace coflume::scene {
namespace {

// `flume check --resolved`: every default filled in, only the chosen options' keys, and the YAML it
// prints is a scene that resolves to the same values again, for every shipped scene.
TEST(ResolvedScene, FillsEveryDefaultAndReloadsToTheSameValuesForEveryShippedScene) {
  const std::string cases = std::string(COFLUME_SOURCE_DIR) + "/cases";
  const fs::path tmp = fs::temp_directory_path() / ("coflume_resolved_" + std::to_string(::getpid()) + ".yaml");
  int scenes = 0;
  for (const auto& dir : fs::directory_iterator(cases))
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() != ".yaml") continue;
      SCOPED_TRACE(f.path().string());
      const ResolvedValue r = resolved_scene(f.path().string());
      std::ofstream(tmp) << resolved_scene_yaml(r);
      EXPECT_EQ(resolved_scene(tmp.string()).dump(), r.dump());   // dump: NaN (unset) compares as null
      ++scenes;
    }
  fs::remove(tmp);
  EXPECT_GE(scenes, 30);
  const ResolvedValue still = resolved_scene(cases + "/still_water/scene.yaml");
  EXPECT_EQ(still["physics"]["kernel"]["name"], "quadratic");           // not in the file: the default
  EXPECT_DOUBLE_EQ(still["physics"]["kernel"]["h_coef"].get<double>(), 0.92);
  EXPECT_TRUE(still["physics"]["monitors"].contains("density_ratio_max"));
  EXPECT_FALSE(still["physics"]["walls"].contains("slip"));             // applies to adami/mdbc only
  EXPECT_EQ(still["physics"]["viscosity"]["alpha"], 0.02);              // what the file says
}

}  // namespace
}  // namespace coflume::scene
