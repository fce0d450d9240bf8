// flume run's contract on a tiny tank: a run writes the documented files with a complete
// manifest; a refused run (bad scene, non-empty folder) writes nothing and exits non-zero.
#include "coupling/io/time_series_reader.hpp"
#include "coupling/run/output_folder.hpp"
#include "coupling/run/run_scene.hpp"
#include "coupling/run/scene_summary.hpp"
#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_error.hpp"
#include "sph/core/rate_evaluation.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

namespace coflume::run {
namespace {

namespace fs = std::filesystem;
const std::string kTiny = std::string(COFLUME_SOURCE_DIR) + "/tests/coupling/scenes/tiny_tank.yaml";
const std::string kFlume = std::string(COFLUME_BINARY_DIR) + "/flume";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("coflume_run_test_" + name);
  fs::remove_all(d);
  return d;
}

std::size_t entries(const fs::path& d) {
  return fs::exists(d) ? static_cast<std::size_t>(std::distance(fs::directory_iterator(d), {})) : 0;
}

TEST(RunScene, WritesSceneCopyManifestSeriesAndSnapshots) {
  const fs::path out = fresh_dir("complete");
  const RunResult r = run_scene(scene::load_scene(kTiny), {.out_dir = out, .quiet = true});
  EXPECT_GT(r.steps, 0);
  EXPECT_DOUBLE_EQ(r.simulated_s, 0.02);  // the master lands exactly on the end time
  for (const char* f : {"scene.yaml", "manifest.json", "probes.csv", "probes.h5", "diagnostics.csv",
                        "diagnostics.h5", "snapshots/particles.xdmf"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  nlohmann::json m;
  std::ifstream(out / "manifest.json") >> m;
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["steps"], r.steps);
  EXPECT_EQ(m["scene"]["name"], "tiny_tank");
  EXPECT_FALSE(m["active_physics"].empty());
  // Where it ran: a wall time means little without the machine (the lanes as the solver picks them).
  ASSERT_TRUE(m.contains("machine"));
  EXPECT_FALSE(m["machine"]["cpu"].get<std::string>().empty());
  EXPECT_EQ(m["machine"]["simd_lanes"],
            sph::fastest_lane_width() == sph::LaneWidth::avx512 ? "AVX-512" : "AVX2");
  EXPECT_GT(m["machine"]["logical_cores"].get<int>(), 0);
  // The profile: every phase non-negative, the parts adding up to the wall time, the bare step a
  // part of it (a phase timed twice or not at all would break one of these).
  const auto& profile = m.at("profile");
  EXPECT_EQ(profile["steps"], r.steps);
  double sum = 0.0;
  for (const auto& [name, seconds] : profile["phases_s"].items()) {
    EXPECT_GE(seconds.get<double>(), 0.0) << name;
    sum += seconds.get<double>();
  }
  EXPECT_NEAR(sum, profile["wall_s"].get<double>(), 1e-9);
  EXPECT_GT(profile["phases_s"]["solver_step"].get<double>(), 0.0);
  EXPECT_GT(profile["phases_s"]["probes"].get<double>(), 0.0);
  EXPECT_GE(profile["run_over_bare_step"].get<double>(), 1.0);
  const io::TimeSeries probes = io::read_csv_time_series(out / "probes.csv");
  ASSERT_EQ(probes.names.size(), 2u);
  EXPECT_EQ(probes.names[0], "eta_mid_m");
  EXPECT_EQ(probes.names[1], "p_bottom_Pa");
  // Rows at the first step at or after each 5 ms sample time: 0, 5, 10, 15, 20 ms.
  EXPECT_EQ(probes.t_s.size(), 5u);
  // The first row is the initial hydrostatic state: a sensor in the bulk (5 d0 from floor and
  // surface) reads rho g (H - z) = 981 Pa to the probe's interpolation error (< 0.1 % in the bulk,
  // docs/geometry_and_probes.md); 1 % checks that the pipeline keeps sign, scale and units. (Later
  // rows carry the start-up acoustic transient of a 20 ms old run; tests/sph checks the solver.)
  EXPECT_NEAR(probes.column("p_bottom_Pa").front(), 981.0, 0.01 * 981.0);
  EXPECT_DOUBLE_EQ(probes.t_s.front(), 0.0);
}

TEST(RunScene, RefusesANonEmptyFolderWithoutTouchingIt) {
  const fs::path out = fresh_dir("nonempty");
  fs::create_directories(out);
  std::ofstream(out / "precious.txt") << "earlier results";
  EXPECT_THROW(run_scene(scene::load_scene(kTiny), {.out_dir = out, .quiet = true}),
               OutputFolderError);
  EXPECT_EQ(entries(out), 1u);
  std::ifstream in(out / "precious.txt");
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "earlier results");
}

TEST(RunScene, OverwriteReplacesAnEarlierRun) {
  const fs::path out = fresh_dir("overwrite");
  fs::create_directories(out);
  std::ofstream(out / "old.txt") << "x";
  run_scene(scene::load_scene(kTiny), {.out_dir = out, .overwrite = true, .quiet = true});
  EXPECT_FALSE(fs::exists(out / "old.txt"));
  EXPECT_TRUE(fs::exists(out / "manifest.json"));
}

TEST(FlumeCommand, BadSceneExitsNonZeroNamingFileAndLineAndWritesNothing) {
  const fs::path out = fresh_dir("bad");
  const std::string bad = std::string(COFLUME_SOURCE_DIR) + "/tests/coupling/bad_scenes/negative_d0.yaml";
  const fs::path err = fresh_dir("bad_stderr.txt");
  const int rc = std::system((kFlume + " run " + bad + " --out " + out.string() + " 2> " + err.string()).c_str());
  EXPECT_NE(rc, 0);
  EXPECT_FALSE(fs::exists(out));
  std::ifstream in(err);
  std::string message((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(message.find(bad + ":11: key 'd0_m'"), std::string::npos) << message;
}

// flume starts itself again with OMP_WAIT_POLICY=passive unless the user set it or GOMP_SPINCOUNT
// (coupling/app/main.cpp). libgomp itself says what it runs with (OMP_DISPLAY_ENV=verbose: the spin
// count it derived; the last report is the process that ran), and the manifest records the setting.
TEST(FlumeCommand, WaitsPassivelyUnlessTheUserChoseAnOpenMpWaitPolicy) {
  struct Case {
    std::string env, manifest_policy, spin_count;
  };
  for (const Case& c : {Case{"env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT", "passive", "'0'"},
                        Case{"env -u GOMP_SPINCOUNT OMP_WAIT_POLICY=active", "active", "'30000000000'"},
                        Case{"env -u OMP_WAIT_POLICY GOMP_SPINCOUNT=300000", "libgomp default", "'300000'"}}) {
    const fs::path err = fresh_dir("wait_policy_display.txt");
    ASSERT_EQ(std::system((c.env + " OMP_DISPLAY_ENV=verbose " + kFlume + " --version > /dev/null 2> " + err.string()).c_str()), 0);
    std::ifstream in(err);
    const std::string display((std::istreambuf_iterator<char>(in)), {});
    const std::size_t last = display.rfind("GOMP_SPINCOUNT = ");
    ASSERT_NE(last, std::string::npos) << c.env << "\n" << display;
    EXPECT_EQ(display.substr(last, display.find('\n', last) - last), "GOMP_SPINCOUNT = " + c.spin_count) << c.env;

    const fs::path out = fresh_dir("wait_policy_run");
    ASSERT_EQ(std::system((c.env + " " + kFlume + " run " + kTiny + " --out " + out.string() + " 2>/dev/null").c_str()), 0);
    nlohmann::json m;
    std::ifstream(out / "manifest.json") >> m;
    EXPECT_EQ(m["machine"]["omp_wait_policy"], c.manifest_policy) << c.env;
  }
}

TEST(FlumeCommand, UnwritableOutputFolderIsRefusedBeforeRunning) {
  const int rc = std::system((kFlume + " run " + kTiny + " --out /proc/coflume_cannot_write 2>/dev/null").c_str());
  EXPECT_NE(rc, 0);
}

TEST(FlumeCommand, CheckPrintsParticleCountsAndExitsZero) {
  const fs::path out = fresh_dir("check.txt");
  const int rc = std::system((kFlume + " check " + kTiny + " > " + out.string()).c_str());
  EXPECT_EQ(rc, 0);
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("particles:"), std::string::npos) << text;
  EXPECT_NE(text.find("active physics:"), std::string::npos) << text;
}

// `flume check` of an absorbing controller says what |R| the wave gets and warns when the wave leaves
// the filter's band: the shipped JONSWAP flume (rational_fit order 1 with a fast folded drift loop)
// spans kh 0.68-2.5, beyond the band where |R| <= 5 %.
TEST(FlumeCommand, CheckReportsTheAbsorptionAtTheWaveAndWarnsOutsideTheFiltersBand) {
  const fs::path out = fresh_dir("check_absorption.txt");
  const std::string scene = std::string(COFLUME_SOURCE_DIR) + "/cases/semi_infinite_flume/linear_jonswap.yaml";
  ASSERT_EQ(std::system((kFlume + " check " + scene + " > " + out.string() + " 2>&1").c_str()), 0);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("absorption:     |R| <= "), std::string::npos) << text;
  EXPECT_NE(text.find("spectrum-weighted K_r"), std::string::npos) << text;
  EXPECT_NE(text.find("WARNING:        the wave's kh 0.678-2.52 leaves the band"), std::string::npos) << text;
}

// `flume check` says where the absorber reflects more than it receives (wavemaker::check_amplification,
// whose growth the modal flume shows in AbsorberAmplification) and warns when the run outlasts the
// e-fold time there: the JONSWAP surrogate (gauge on the paddle, T/100) amplifies from 4.7 Hz up to its
// top mode and runs 1300 s against an e-fold time of 356 s; the SPH JONSWAP scene (gauge 0.06 m ahead,
// continuous loop, waves down to 10 d0 = 3.95 Hz) amplifies only slightly at 2.6 Hz (e-fold 954 s) and
// runs 270 s, so it is told without a warning; the hybrid measures from its real paddle.
TEST(FlumeCommand, CheckSaysWhereTheAbsorberAmplifiesAndWarnsWhenTheRunOutlastsItsGrowth) {
  const auto check = [&](const std::string& name) {
    const fs::path out = fresh_dir("check_" + name + ".txt");
    const std::string scene = std::string(COFLUME_SOURCE_DIR) + "/cases/semi_infinite_flume/" + name + ".yaml";
    EXPECT_EQ(std::system((kFlume + " check " + scene + " --no-timing > " + out.string() + " 2>&1").c_str()), 0);
    std::ifstream in(out);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string linear = check("linear_jonswap");
  EXPECT_NE(linear.find("amplifies:      |R| > 1 at 4.71-7.9 Hz, up to 1.33"), std::string::npos) << linear;
  EXPECT_NE(linear.find("WARNING:        the run (1300 s) outlasts that e-fold time"), std::string::npos) << linear;
  const std::string sph = check("sph_jonswap_adami");
  EXPECT_NE(sph.find("amplifies:      |R| > 1 at 2.55-2.64 Hz, up to 1.04"), std::string::npos) << sph;
  EXPECT_NE(sph.find("scanned 0.152-3.95 Hz"), std::string::npos) << sph;
  EXPECT_EQ(sph.find("outlasts that e-fold time"), std::string::npos) << sph;
  // The hybrid's controller is the real paddle's: the wall stands 5.865 m from it, not from the inlet.
  const std::string hybrid = check("sph_hybrid");
  EXPECT_NE(hybrid.find("structure 5.87 m away"), std::string::npos) << hybrid;
}

// `flume check` of a scene whose loop runs at a fixed communication step measures that sampled loop
// with packets in the modal flume and warns where it diverges; the oracle is the scene's own run. The
// semi-infinite linear flume (G1 at T/100) is stable and says so with its |R|; the absorber study's
// sixth-order fit with a 5.6 s wave at T/100 (dt = 0.056 s) is reported unstable, and running that
// scene for 600 s takes the paddle's elevation from centimetres to metres; a step longer than T/4 is
// reported as such; --no-timing measures nothing.
TEST(FlumeCommand, CheckMeasuresTheSampledLoopAtAFixedStepAndWarnsWhereItDiverges) {
  const std::string scene = std::string(COFLUME_SOURCE_DIR) + "/cases/semi_infinite_flume/linear.yaml";
  const auto check = [&](const std::string& args, const std::string& name) {
    const fs::path out = fresh_dir(name);
    EXPECT_EQ(std::system((kFlume + " check " + scene + " " + args + " > " + out.string() + " 2>&1").c_str()), 0) << args;
    std::ifstream in(out);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string stable = check("", "check_loop_stable.txt");
  EXPECT_NE(stable.find("sampled loop:   |R| of packets in the modal flume"), std::string::npos) << stable;
  EXPECT_NE(stable.find("kh 1.01 (T/100) "), std::string::npos) << stable;
  EXPECT_EQ(stable.find("sampled loop is unstable"), std::string::npos) << stable;

  const std::string sixth =
      "--set 'controller.absorption={filter: user_rational, user_numerator: [1, 2.8871888967894996, "
      "4.195145354529611, 3.560933098706246, 2.1760494060122664, 0.7688844764680748, 0.2888226770247949], "
      "user_denominator: [1, 3.049186692877119, 4.293487616139402, 3.7822588986430885, 1.9010346769572233, "
      "0.6980573769205394, 0.08870060743089453]}' --set controller.drift.method=none "
      "--set controller.generation.period_s=5.6 --set controller.generation.height_m=0.02 "
      "--set linear_flume.max_step_s=0.056";
  const std::string unstable = check(sixth, "check_loop_unstable.txt");
  EXPECT_NE(unstable.find("WARNING:        the sampled loop is unstable at the communication step 0.056 s (T/100 at "
                          "kh 0.206)"), std::string::npos) << unstable;
  EXPECT_NE(unstable.find("shorten linear_flume.max_step_s"), std::string::npos) << unstable;
  EXPECT_NE(check("--no-timing", "check_loop_untimed.txt").find("not measured (--no-timing)"), std::string::npos);
  const std::string coarse = check("--set linear_flume.max_step_s=0.4", "check_loop_coarse.txt");
  EXPECT_NE(coarse.find("WARNING:        the communication step 0.4 s is longer than T/4 at kh 1.01"), std::string::npos)
      << coarse;

  const fs::path run = fresh_dir("loop_unstable_run");
  ASSERT_EQ(std::system((kFlume + " run " + scene + " " + sixth + " --set end_time_s=600 --quiet --out " +
                         run.string() + " > /dev/null 2>&1").c_str()), 0);
  const io::TimeSeries probes = io::read_csv_time_series(run / "probes.csv");
  const std::vector<double>& eta = probes.column("eta_paddle_m");
  double early = 0.0, late = 0.0;   // the paddle gauge's largest |eta| over 20-100 s and 590-600 s
  for (std::size_t i = 0; i < eta.size(); ++i) {
    if (probes.t_s[i] >= 20.0 && probes.t_s[i] < 100.0) early = std::max(early, std::abs(eta[i]));
    if (probes.t_s[i] >= 590.0) late = std::max(late, std::abs(eta[i]));
  }
  EXPECT_LT(early, 0.05);
  EXPECT_GT(late, 1.0);
}

// A depth_integrated_flux probe records Q [m^2/s] through its vertical line under its own column name:
// zero in the tank at rest at t = 0, and small in the start-up that follows (the tiny tank's water
// moves by millimetres per second; sph/probes/depth_integrated_flux.hpp is checked against exact
// currents in tests/sph/probe_flux_test.cpp).
TEST(FlumeCommand, AFluxProbeRecordsTheDepthIntegratedFlux) {
  const fs::path out = fresh_dir("flux_probe_run");
  ASSERT_EQ(std::system((kFlume + " run " + kTiny + " --quiet --out " + out.string() +
                         " --set 'probes=[{name: eta_mid, kind: surface_elevation, x_m: 0.2}, "
                         "{name: q_mid, kind: depth_integrated_flux, x_m: 0.2}]' > /dev/null 2>&1").c_str()), 0);
  const io::TimeSeries probes = io::read_csv_time_series(out / "probes.csv");
  const std::vector<double>& q = probes.column("q_mid_m2_per_s");
  ASSERT_EQ(q.size(), 5u);
  EXPECT_EQ(q.front(), 0.0);
  for (double v : q) EXPECT_LT(std::abs(v), 0.2 * 0.01) << "more than 1 cm/s over the 0.2 m depth";
}

// `flume check` warns about the seed's repulsive wall strength, which let particles through the LNEC
// paddle and face, and not about the study's corrected walls (hardened, with the pressure term).
TEST(FlumeCommand, CheckWarnsAboutTheSeedWallStrength) {
  const std::string dir = std::string(COFLUME_SOURCE_DIR) + "/cases/lnec_breakwater/";
  const auto check = [&](const std::string& scene, const std::string& name) {
    const fs::path out = fresh_dir(name);
    EXPECT_EQ(std::system((kFlume + " check --no-timing " + dir + scene + " --set d0_m=0.014 > " + out.string() +
                           " 2>&1").c_str()), 0) << scene;
    std::ifstream in(out);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string warning = "WARNING:        walls.strength: seed holds particles above the still level";
  EXPECT_NE(check("scene.yaml", "check_seed_walls.txt").find(warning), std::string::npos);
  EXPECT_EQ(check("cubic_corrected_h15.yaml", "check_corrected_walls.txt").find(warning), std::string::npos);
}

// flume --version names the commit the build came from (the checkout's own HEAD when built from one),
// and the manifest records the same version and commit.
TEST(FlumeCommand, VersionAndManifestNameTheCommit) {
  const fs::path txt = fresh_dir("version.txt");
  ASSERT_EQ(std::system((kFlume + " --version > " + txt.string()).c_str()), 0);
  std::ifstream in(txt);
  std::string line;
  std::getline(in, line);
  std::smatch m;
  ASSERT_TRUE(std::regex_match(
      line, m, std::regex(R"(flume (\d+\.\d+\.\d+) \(commit ([0-9a-f]{12}(-dirty)?|unknown), built for (x86-64(-v3)?)\))")))
      << line;
  const std::string commit = m[2];
  const fs::path head = fresh_dir("head.txt");
  if (std::system(("git -C " + std::string(COFLUME_SOURCE_DIR) + " rev-parse --short=12 HEAD > " + head.string() +
                   " 2> /dev/null").c_str()) == 0) {
    std::ifstream h(head);
    std::string want;
    std::getline(h, want);
    EXPECT_EQ(commit.substr(0, 12), want);
  }
  const fs::path out = fresh_dir("version_run");
  run_scene(scene::load_scene(kTiny), {.out_dir = out, .quiet = true});
  std::ifstream mf(out / "manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(mf);
  EXPECT_EQ(manifest.at("coflume_version").get<std::string>(), std::string(m[1]));
  EXPECT_EQ(manifest.at("coflume_commit").get<std::string>(), commit);
  // The flume the command started and this test's fluid library: both the best level this CPU has.
  EXPECT_EQ(std::string(m[4]), sph::instruction_set_level());
  EXPECT_EQ(manifest.at("machine").at("instruction_set").get<std::string>(), sph::instruction_set_level());
}

// `flume` starts the flume of the best instruction-set level this CPU runs, or the one COFLUME_ISA
// names (coupling/launcher/flume_launcher.cpp); an unknown level is refused with the levels listed.
// (The x86-64 flume on a CPU without AVX: tests/portable_cpu_test.sh.)
TEST(FlumeCommand, StartsTheFlumeOfTheBestOrTheChosenInstructionSetLevel) {
  const auto version_line = [](const std::string& env, int& rc) {
    const fs::path txt = fresh_dir("isa_version.txt");
    rc = std::system((env + " " + kFlume + " --version > " + txt.string() + " 2>&1").c_str());
    std::ifstream in(txt);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  int rc = 0;
  const std::string best = __builtin_cpu_supports("x86-64-v3") ? "x86-64-v3" : "x86-64";
  EXPECT_NE(version_line("env -u COFLUME_ISA", rc).find("built for " + best + ")"), std::string::npos);
  EXPECT_EQ(rc, 0);
  if (fs::exists(std::string(COFLUME_BINARY_DIR) + "/flume-x86-64")) {   // COFLUME_PORTABLE
    EXPECT_NE(version_line("COFLUME_ISA=x86-64", rc).find("built for x86-64)"), std::string::npos);
    EXPECT_EQ(rc, 0);
    const fs::path out = fresh_dir("isa_run");
    ASSERT_EQ(std::system(("COFLUME_ISA=x86-64 " + kFlume + " run " + kTiny + " --out " + out.string() +
                           " --quiet 2>/dev/null").c_str()), 0);
    nlohmann::json manifest;
    std::ifstream(out / "manifest.json") >> manifest;
    EXPECT_EQ(manifest["machine"]["instruction_set"], "x86-64");
    EXPECT_EQ(manifest["machine"]["simd_lanes"], "SSE2");
  }
  const std::string refused = version_line("COFLUME_ISA=pentium", rc);
  EXPECT_NE(rc, 0);
  EXPECT_NE(refused.find("COFLUME_ISA='pentium' is not a level; expected one of x86-64-v3, x86-64"),
            std::string::npos) << refused;
}

// flume check times a few steps of the scene itself (the benchmark's figure is one physics on one
// machine; VMs here differ 2-3x): at least 2 timed steps after an untimed one, at most the budget's,
// and the estimate is the step count at that measured rate. With no budget it falls back to the
// benchmark figure of this CPU's lanes and steps nothing.
TEST(SceneSummary, RunTimeEstimateComesFromTimedStepsOfTheSceneItself) {
  const scene::Scene tiny = scene::load_scene(kTiny);
  const SceneSummary timed = summarise_scene(tiny, 1, TimingBudget{.wall_s = 0.05, .max_steps = 8});
  EXPECT_GE(timed.timed_steps, 2);
  EXPECT_LE(timed.timed_steps, 8);
  ASSERT_TRUE(std::isfinite(timed.assumed_particle_steps_per_s));
  EXPECT_GT(timed.assumed_particle_steps_per_s, 0.0);
  const double particles =
      static_cast<double>(timed.fluid_particles + timed.wall_particles + timed.paddle_particles);
  EXPECT_NEAR(timed.estimated_wall_s, timed.estimated_steps * particles / timed.assumed_particle_steps_per_s,
              1e-9 * timed.estimated_wall_s);
  EXPECT_NE(format_summary(tiny, timed).find("measured over"), std::string::npos);

  const SceneSummary untimed = summarise_scene(tiny, 1, TimingBudget{.wall_s = 0.0, .max_steps = 0});
  EXPECT_EQ(untimed.timed_steps, 0);
  EXPECT_TRUE(untimed.assumed_particle_steps_per_s == 2.4e6 || untimed.assumed_particle_steps_per_s == 3.5e6)
      << untimed.assumed_particle_steps_per_s;
  EXPECT_NE(format_summary(tiny, untimed).find("not timed here"), std::string::npos);
}

// Float pairs are slower than the AVX-512 double columns (docs/performance_sph.md): check warns there,
// and only there and only for float.
TEST(SceneSummary, WarnsThatFloatPairsAreSlowerOnACpuWithAvx512Lanes) {
  scene::Scene tiny = scene::load_scene(kTiny);
  SceneSummary s = summarise_scene(tiny, 1, TimingBudget{.wall_s = 0.0, .max_steps = 0});
  const auto warns = [&](const std::string& arithmetic, const std::string& lanes) {
    tiny.physics.pair_arithmetic = arithmetic;
    s.lanes = lanes;
    return format_summary(tiny, s).find("pair_arithmetic: float is slower") != std::string::npos;
  };
  EXPECT_TRUE(warns("float", "AVX-512"));
  EXPECT_FALSE(warns("float", "AVX2"));
  EXPECT_FALSE(warns("float", "SSE2"));
  EXPECT_FALSE(warns("double", "AVX-512"));
}

// A hybrid scene with a fixed communication step longer than T/1000 gets a warning (the inlet's explicit
// loop; docs/coupling.md, Hybrid fluid); following the SPH step or a short fixed step does not.
TEST(SceneSummary, WarnsWhenAHybridSceneCouplesInLongFixedSteps) {
  scene::Scene hybrid = scene::load_scene(std::string(COFLUME_SOURCE_DIR) + "/cases/semi_infinite_flume/sph_hybrid.yaml");
  SceneSummary s;
  const auto warns = [&](const std::string& step, double step_s) {
    hybrid.coupling.communication_step = step;
    hybrid.coupling.step_s = step_s;
    return format_summary(hybrid, s).find("longer than T/1000") != std::string::npos;
  };
  EXPECT_TRUE(warns("fixed", 0.013));    // T/100 of the 1.3 s wave
  EXPECT_FALSE(warns("fixed", 0.001));   // T/1300
  EXPECT_FALSE(warns("fluid_step", 0.013));
}

// physics.settle_s is stepped by the Fluid's constructor; check must not run it (a 1 s settle of a
// 44k-particle scene took over 10 min). Here 60 s of settling (the bound's largest) would be about
// 250,000 steps of the tiny scene, beyond the test's time limit: the summary builds the fluid
// unsettled, and its step estimate counts the settle: (settle + end time) / dt.
TEST(SceneSummary, CheckDoesNotRunTheSettlingAndCountsItInTheEstimate) {
  const scene::Scene tiny = scene::load_scene(kTiny);
  scene::Scene settled = tiny;
  settled.physics.settle_s = 60.0;
  const SceneSummary plain = summarise_scene(tiny, 1, TimingBudget{.wall_s = 0.0, .max_steps = 0});
  const SceneSummary s = summarise_scene(settled, 1, TimingBudget{.wall_s = 0.0, .max_steps = 0});
  EXPECT_EQ(s.initial_dt_s, plain.initial_dt_s);   // the same built, unsettled state
  EXPECT_NEAR(s.estimated_steps, (60.0 + tiny.end_time_s) / s.initial_dt_s, 1e-9 * s.estimated_steps);
}

}  // namespace
}  // namespace coflume::run
