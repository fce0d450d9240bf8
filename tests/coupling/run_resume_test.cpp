// Long runs survive stops and faults (issue 6): a run stopped (by --stop-after-steps, SIGTERM or
// SIGKILL) and resumed from its checkpoint writes exactly, bit for bit, what an uninterrupted run
// writes: every probe, diagnostic and exchanged-signal row (CSV bytes and HDF5 values) and every
// field of every particle snapshot; with 1 thread straight and 2 threads resumed. After a SIGKILL
// during writes, the last checkpoint and every output file are readable and complete. A bad
// checkpoint, a completed run or a changed scene copy is refused before anything is touched.
// A run a monitor stopped resumes with a wider bound (--monitor) and matches the straight run.
#include "coupling/io/time_series_reader.hpp"
#include "coupling/run/checkpoint.hpp"
#include "coupling/run/replay.hpp"
#include "coupling/run/run_scene.hpp"
#include "coupling/scene/scene.hpp"

#include <H5Cpp.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <thread>
#include <vector>

namespace coflume::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kScenes = fs::path(COFLUME_SOURCE_DIR) / "tests/coupling/scenes";
const std::string kFlume = std::string(COFLUME_BINARY_DIR) + "/flume";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("coflume_resume_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The tiny paddle flume with another end time and checkpoint period, written beside the outputs.
fs::path paddle_flume_scene(const fs::path& dir, double end_time_s, double checkpoint_interval_s,
                            double snapshot_interval_s = 0.05) {
  std::string text = read_bytes(kScenes / "tiny_paddle_flume.yaml");
  text = std::regex_replace(text, std::regex("end_time_s: [0-9.]+"), "end_time_s: " + std::to_string(end_time_s));
  text = std::regex_replace(text, std::regex("checkpoint_interval_s: [0-9.]+"),
                            "checkpoint_interval_s: " + std::to_string(checkpoint_interval_s));
  text = std::regex_replace(text, std::regex("snapshot_interval_s: [0-9.]+"),
                            "snapshot_interval_s: " + std::to_string(snapshot_interval_s));
  const fs::path p = dir / "scene.yaml";
  std::ofstream(p) << text;
  return p;
}

std::vector<double> dataset_values(const H5::H5File& file, const std::string& name) {
  const H5::DataSet set = file.openDataSet(name);
  hsize_t dims[2] = {0, 0};
  const int rank = set.getSpace().getSimpleExtentDims(dims);
  std::vector<double> v(rank == 2 ? dims[0] * dims[1] : dims[0]);
  if (!v.empty()) set.read(v.data(), H5::PredType::NATIVE_DOUBLE);
  return v;
}

// Every series (CSV bytes and HDF5 columns) and every snapshot field equal, bit for bit.
void expect_identical_outputs(const fs::path& a, const fs::path& b) {
  for (const char* stem : {"probes", "diagnostics", "exchange"}) {
    const fs::path csv = fs::path(stem).replace_extension(".csv");
    if (!fs::exists(a / csv)) continue;
    EXPECT_EQ(read_bytes(a / csv), read_bytes(b / csv)) << csv;
    const io::TimeSeries ha = io::read_hdf5_time_series(a / fs::path(stem).replace_extension(".h5"));
    const io::TimeSeries hb = io::read_hdf5_time_series(b / fs::path(stem).replace_extension(".h5"));
    EXPECT_EQ(ha.t_s, hb.t_s) << stem;
    EXPECT_EQ(ha.columns, hb.columns) << stem;
  }
  if (!fs::exists(a / "snapshots")) return;
  EXPECT_EQ(read_bytes(a / "snapshots/particles.xdmf"), read_bytes(b / "snapshots/particles.xdmf"));
  std::size_t snapshots = 0;
  for (const auto& entry : fs::directory_iterator(a / "snapshots")) {
    if (entry.path().extension() != ".h5") continue;
    ++snapshots;
    const H5::H5File fa(entry.path().string(), H5F_ACC_RDONLY);
    const H5::H5File fb((b / "snapshots" / entry.path().filename()).string(), H5F_ACC_RDONLY);
    for (const char* field : {"geometry", "velocity", "density", "pressure", "mass"})
      EXPECT_EQ(dataset_values(fa, field), dataset_values(fb, field)) << entry.path().filename() << " " << field;
  }
  EXPECT_GT(snapshots, 2u);
  std::size_t in_b = 0;
  for (const auto& entry : fs::directory_iterator(b / "snapshots")) in_b += entry.path().extension() == ".h5";
  EXPECT_EQ(in_b, snapshots);
}

json manifest_of(const fs::path& dir) { return json::parse(read_bytes(dir / "manifest.json")); }

TEST(RunResume, StoppedTwiceAndResumedOnTwoThreadsIsBitIdenticalToAStraightRun) {
  const fs::path root = fresh_dir("stop_resume");
  const scene::Scene scene = scene::load_scene(paddle_flume_scene(root, 0.3, 0.04).string());
  const RunResult straight = run_scene(scene, {.out_dir = root / "straight", .threads = 1, .quiet = true});
  ASSERT_EQ(straight.status, RunStatus::completed);
  ASSERT_GT(straight.steps, 600);

  const fs::path out = root / "chopped";
  const RunResult first = run_scene(scene, {.out_dir = out, .threads = 2, .quiet = true, .stop_after_steps = 250});
  EXPECT_EQ(first.status, RunStatus::stopped);
  EXPECT_TRUE(first.checkpoint_written);
  EXPECT_EQ(first.steps, 250);
  EXPECT_EQ(manifest_of(out)["status"], "stopped");
  const RunResult second = resume_run({.out_dir = out, .threads = 2, .quiet = true, .stop_after_steps = 200});
  EXPECT_EQ(second.status, RunStatus::stopped);
  EXPECT_EQ(second.steps, 450);
  const RunResult last = resume_run({.out_dir = out, .threads = 2, .quiet = true});
  EXPECT_EQ(last.status, RunStatus::completed);
  EXPECT_EQ(last.steps, straight.steps);
  EXPECT_EQ(last.simulated_s, straight.simulated_s);
  const json m = manifest_of(out);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["resumed"].size(), 2u);
  expect_identical_outputs(root / "straight", out);
}

// The hybrid fluid (the tiny flume cut at 0.5 m) stopped after 300 steps and resumed: the interface's
// far field, face model and inlet are in the checkpoint, and the resumed run writes the straight run's
// every byte. Returns the resumed run's folder.
fs::path hybrid_stopped_and_resumed(const std::string& name, const std::string& hybrid_yaml) {
  const fs::path root = fresh_dir(name);
  std::string text = read_bytes(paddle_flume_scene(root, 0.3, 0.04));
  text = std::regex_replace(text, std::regex("\nd0_m:"), "\nfluid: hybrid\nhybrid: " + hybrid_yaml + "\nd0_m:");
  text = std::regex_replace(text, std::regex("  - \\{name: p_bottom.*\n"), "");
  std::ofstream(root / "scene.yaml") << text;
  const scene::Scene scene = scene::load_scene((root / "scene.yaml").string());
  EXPECT_EQ(scene.fluid, "hybrid");
  const RunResult straight = run_scene(scene, {.out_dir = root / "straight", .threads = 1, .quiet = true});
  EXPECT_EQ(straight.status, RunStatus::completed);
  const fs::path out = root / "chopped";
  const RunResult first = run_scene(scene, {.out_dir = out, .threads = 2, .quiet = true, .stop_after_steps = 300});
  EXPECT_EQ(first.status, RunStatus::stopped);
  const RunResult last = resume_run({.out_dir = out, .threads = 2, .quiet = true});
  EXPECT_EQ(last.status, RunStatus::completed);
  EXPECT_EQ(last.steps, straight.steps);
  expect_identical_outputs(root / "straight", out);
  return out;
}

TEST(RunResume, HybridRunStoppedAndResumedIsBitIdenticalToAStraightRun) {
  const fs::path out = hybrid_stopped_and_resumed("hybrid", "{interface_x_m: 0.5}");
  // The far field's probe and the interface's signals are in the series.
  const std::string probes = read_bytes(out / "probes.csv");
  EXPECT_EQ(probes.substr(0, probes.find('\n')), "t_s,eta_paddle_m,inlet_gauge_m,G1_m");  // far field, then near
  const std::string exchange = read_bytes(out / "exchange.csv");
  EXPECT_NE(exchange.find("interface.inlet_x_m"), std::string::npos);
  // A replay plays the far field's paddle gauge (not the near field's inlet gauge) back into the
  // controller and gives the recorded paddle motion, bit for bit.
  const ReplayResult replay = replay_controller({.run_dir = out, .out_dir = out.parent_path() / "replay"});
  EXPECT_TRUE(replay.identical) << replay.paddle_x_max_abs_difference_m;
}

// The same with the two-signal inlet (its sections 0.1 m either side of the interface, the most the
// 0.5 m of far field allows): the kernels' sample history, its ramp and the held flux resume too, and
// the near field's flux at the inlet gauge reaches the interface.
TEST(RunResume, HybridTwoSignalRunStoppedAndResumedIsBitIdenticalToAStraightRun) {
  const fs::path out = hybrid_stopped_and_resumed(
      "hybrid_two_signal", "{interface_x_m: 0.5, inlet_gauge_distance_m: 0.1, inlet: {absorber: two_signal}}");
  const std::string exchange = read_bytes(out / "exchange.csv");
  EXPECT_NE(exchange.find("fluid.q_paddle_m2_per_s"), std::string::npos);
  EXPECT_EQ(manifest_of(out)["hybrid"]["inlet_absorber"], "two_signal");
}

// A scene with physics.settle_s: the resume restores the settled state from the checkpoint and takes
// the paddle gauge's tare from the manifest instead of settling again (the Fluid constructor would
// step the whole settle once more), and still matches the straight run bit for bit.
TEST(RunResume, SettledSceneResumesWithoutSettlingAgainAndMatchesAStraightRun) {
  const fs::path root = fresh_dir("settle_resume");
  std::string text = read_bytes(paddle_flume_scene(root, 0.2, 0.04));
  text = std::regex_replace(text, std::regex("physics:\n"), "physics:\n  settle_s: 0.1\n");
  ASSERT_NE(text.find("settle_s: 0.1"), std::string::npos);
  std::ofstream(root / "settled.yaml") << text;
  const scene::Scene scene = scene::load_scene((root / "settled.yaml").string());
  const RunResult straight = run_scene(scene, {.out_dir = root / "straight", .threads = 1, .quiet = true});
  ASSERT_EQ(straight.status, RunStatus::completed);
  const fs::path out = root / "chopped";
  const RunResult first = run_scene(scene, {.out_dir = out, .threads = 1, .quiet = true, .stop_after_steps = 150});
  ASSERT_EQ(first.status, RunStatus::stopped);
  const double tare = manifest_of(out)["paddle_gauge_tare_m"].get<double>();
  EXPECT_NE(tare, 0.0);   // the tare was measured on the settled state
  // The resume really takes the manifest's tare (rather than settling and measuring again): a copy
  // whose manifest says 1 mm more records a paddle gauge 1 mm lower after the resume.
  const fs::path altered = root / "altered";
  fs::copy(out, altered, fs::copy_options::recursive);
  json m = manifest_of(altered);
  m["paddle_gauge_tare_m"] = tare + 0.001;
  std::ofstream(altered / "manifest.json") << m.dump(2);
  ASSERT_EQ(resume_run({.out_dir = altered, .threads = 1, .quiet = true}).status, RunStatus::completed);
  EXPECT_NE(read_bytes(altered / "exchange.csv"), read_bytes(root / "straight" / "exchange.csv"));
  const RunResult last = resume_run({.out_dir = out, .threads = 1, .quiet = true});
  EXPECT_EQ(last.status, RunStatus::completed);
  EXPECT_EQ(last.steps, straight.steps);
  EXPECT_EQ(manifest_of(out)["paddle_gauge_tare_m"].get<double>(), tare);
  expect_identical_outputs(root / "straight", out);
}

TEST(RunResume, LinearSurrogateRunResumesBitIdentically) {
  const fs::path root = fresh_dir("linear");
  std::string text = read_bytes(fs::path(COFLUME_SOURCE_DIR) / "cases/semi_infinite_flume/linear.yaml");
  text = std::regex_replace(text, std::regex("end_time_s: [0-9.]+"), "end_time_s: 13.0");
  text = std::regex_replace(text, std::regex("mode_count: [0-9]+"), "mode_count: 120");
  std::ofstream(root / "scene.yaml") << text;
  const scene::Scene scene = scene::load_scene((root / "scene.yaml").string());
  ASSERT_EQ(run_scene(scene, {.out_dir = root / "straight", .quiet = true}).status, RunStatus::completed);
  const RunResult stopped = run_scene(scene, {.out_dir = root / "chopped", .quiet = true, .stop_after_steps = 333});
  ASSERT_EQ(stopped.status, RunStatus::stopped);
  ASSERT_EQ(resume_run({.out_dir = root / "chopped", .quiet = true}).status, RunStatus::completed);
  expect_identical_outputs(root / "straight", root / "chopped");
}

// What is in a folder, file by file (name -> bytes), to show a refused resume touched nothing.
std::vector<std::pair<std::string, std::string>> folder_contents(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.emplace_back(fs::relative(e.path(), dir).string(), read_bytes(e.path()));
  std::sort(files.begin(), files.end());
  return files;
}

void expect_refused(const fs::path& dir, const std::string& message_part) {
  const auto before = folder_contents(dir);
  try {
    resume_run({.out_dir = dir, .quiet = true});
    ADD_FAILURE() << "resume of " << dir << " was not refused";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
  }
  EXPECT_EQ(folder_contents(dir), before) << "a refused resume changed the folder";
}

TEST(RunResume, RefusesDamagedCheckpointChangedSceneAndCompletedRunWithoutTouchingTheFolder) {
  const fs::path root = fresh_dir("refuse");
  const scene::Scene scene = scene::load_scene(paddle_flume_scene(root, 0.1, 0.0).string());
  const fs::path out = root / "out";
  ASSERT_EQ(run_scene(scene, {.out_dir = out, .quiet = true, .stop_after_steps = 50}).status, RunStatus::stopped);
  const std::string good = read_bytes(out / checkpoint_file_name);

  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x01;
  std::ofstream(out / checkpoint_file_name, std::ios::binary) << flipped;
  expect_refused(out, "CRC-32 does not match");
  std::ofstream(out / checkpoint_file_name, std::ios::binary) << good.substr(0, good.size() / 3);
  expect_refused(out, "CRC-32");  // a truncated file fails its checksum (or its lengths)
  std::ofstream(out / checkpoint_file_name, std::ios::binary) << "not a checkpoint at all";
  expect_refused(out, "not a CoFlume checkpoint");
  fs::remove(out / checkpoint_file_name);
  expect_refused(out, "no checkpoint");

  std::ofstream(out / checkpoint_file_name, std::ios::binary) << good;
  const std::string scene_copy = read_bytes(out / "scene.yaml");
  std::ofstream(out / "scene.yaml") << scene_copy << "# edited\n";
  expect_refused(out, "changed since the checkpoint");
  std::ofstream(out / "scene.yaml") << scene_copy;

  ASSERT_EQ(resume_run({.out_dir = out, .quiet = true}).status, RunStatus::completed);
  expect_refused(out, "has completed");
}

// --- the flume binary under signals ------------------------------------------------------------

pid_t start_flume(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(kFlume.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execv(kFlume.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// Waits until the run has written a checkpoint, then `extra` more; false if it ended first.
bool wait_for_checkpoint(pid_t pid, const fs::path& dir, std::chrono::milliseconds extra) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(dir / checkpoint_file_name)) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid || std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(extra);
  return true;
}

TEST(RunResume, SigtermEndsTheRunWithACheckpointAndTheResumeMatchesAStraightRun) {
  const fs::path root = fresh_dir("sigterm");
  const fs::path scene_file = paddle_flume_scene(root, 1.2, 0.05, 0.25);
  ASSERT_EQ(run_scene(scene::load_scene(scene_file.string()), {.out_dir = root / "straight", .threads = 1, .quiet = true}).status,
            RunStatus::completed);
  const fs::path out = root / "run";
  const pid_t pid = start_flume({"run", scene_file.string(), "--out", out.string(), "--threads", "1", "--quiet"},
                                root / "run.log");
  ASSERT_TRUE(wait_for_checkpoint(pid, out, std::chrono::milliseconds(200))) << read_bytes(root / "run.log");
  ::kill(pid, SIGTERM);
  const int status = wait_for(pid);
  ASSERT_TRUE(WIFEXITED(status)) << "flume did not exit cleanly on SIGTERM";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << read_bytes(root / "run.log");
  const json m = manifest_of(out);
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_EQ(m["signal"], "SIGTERM");
  // The final checkpoint is at the step where the run stopped.
  EXPECT_EQ(read_checkpoint(out).meta["time_s"], m["stopped_at_s"]);
  EXPECT_NE(read_bytes(root / "run.log").find("flume run --resume"), std::string::npos);

  const pid_t resumed = start_flume({"run", "--resume", out.string(), "--threads", "1", "--quiet"}, root / "resume.log");
  const int resumed_status = wait_for(resumed);
  ASSERT_TRUE(WIFEXITED(resumed_status));
  ASSERT_EQ(WEXITSTATUS(resumed_status), 0) << read_bytes(root / "resume.log");
  expect_identical_outputs(root / "straight", out);
}

// After a SIGKILL: the checkpoint loads, the manifest parses, every series is readable (CSV whole
// lines, HDF5 through SWMR read) and holds at least the rows the checkpoint records, and every
// snapshot the XDMF lists opens.
void expect_readable_after_kill(const fs::path& out) {
  const Checkpoint c = read_checkpoint(out);
  (void)manifest_of(out);
  for (const auto& [name, record] : c.meta["series"].items()) {
    const auto rows = record["rows"].get<std::size_t>();
    const io::TimeSeries csv = io::read_csv_time_series(out / (name + ".csv"));
    const io::TimeSeries h5 = io::read_hdf5_time_series(out / (name + ".h5"));
    EXPECT_GE(csv.t_s.size(), rows) << name;
    EXPECT_GE(h5.t_s.size(), rows) << name;
    const std::size_t common = std::min(csv.t_s.size(), h5.t_s.size());
    EXPECT_TRUE(std::equal(csv.t_s.begin(), csv.t_s.begin() + static_cast<std::ptrdiff_t>(common), h5.t_s.begin()))
        << name << ": CSV and HDF5 disagree";
  }
  const std::string xdmf = read_bytes(out / "snapshots/particles.xdmf");
  const std::regex file_ref(R"((particles_[0-9]+\.h5):/geometry)");
  std::size_t listed = 0;
  for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), file_ref); it != std::sregex_iterator(); ++it) {
    const H5::H5File f((out / "snapshots" / (*it)[1].str()).string(), H5F_ACC_RDONLY);
    EXPECT_FALSE(dataset_values(f, "density").empty());
    ++listed;
  }
  EXPECT_GE(listed, c.meta["snapshots"].size());
}

TEST(RunResume, SigkillDuringWritesLeavesReadableOutputsAndTheResumeMatchesAStraightRun) {
  const fs::path root = fresh_dir("sigkill");
  // Checkpoints and snapshots every few steps, so the kills land while files are being written.
  const fs::path scene_file = paddle_flume_scene(root, 1.5, 0.01, 0.02);
  ASSERT_EQ(run_scene(scene::load_scene(scene_file.string()), {.out_dir = root / "straight", .threads = 1, .quiet = true}).status,
            RunStatus::completed);
  const fs::path out = root / "run";
  pid_t pid = start_flume({"run", scene_file.string(), "--out", out.string(), "--threads", "1", "--quiet"}, root / "run.log");
  int kills = 0;
  for (const int delay_ms : {150, 90, 230}) {
    if (!wait_for_checkpoint(pid, out, std::chrono::milliseconds(delay_ms))) break;  // it finished first
    ::kill(pid, SIGKILL);
    const int status = wait_for(pid);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    ++kills;
    expect_readable_after_kill(out);
    EXPECT_EQ(manifest_of(out)["status"], "running");  // what a killed run leaves
    pid = start_flume({"run", "--resume", out.string(), "--threads", "1", "--quiet"}, root / "resume.log");
  }
  const int status = wait_for(pid);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << read_bytes(root / "resume.log");
  EXPECT_GE(kills, 2) << "the run ended before it could be killed twice; make it longer";
  expect_identical_outputs(root / "straight", out);
}


// A run a monitor stopped goes on from its last checkpoint with a wider bound (`--monitor
// KEY=VALUE`): the monitors only check, so the result is the straight run's, bit for bit. A bad
// override (not a monitor key, out of bounds, not KEY=VALUE) is refused with the folder untouched.
int flume_exit_code(const std::vector<std::string>& args, const fs::path& log) {
  const int status = wait_for(start_flume(args, log));
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RunResume, RunStoppedByAMonitorResumesWithAWiderBoundAndMatchesAStraightRun) {
  const fs::path root = fresh_dir("monitor");
  // Diagnostics every step, so the straight run's peak density is the one the monitor checks.
  const fs::path scene_file = paddle_flume_scene(root, 0.3, 0.04);
  std::string every_step = std::regex_replace(read_bytes(scene_file), std::regex("probe_interval_s: [0-9.]+"),
                                              "probe_interval_s: 0");
  std::ofstream(scene_file) << every_step;
  const scene::Scene scene = scene::load_scene(scene_file.string());
  ASSERT_EQ(run_scene(scene, {.out_dir = root / "straight", .threads = 1, .quiet = true}).status, RunStatus::completed);
  // A density bound the straight run crosses only after its first checkpoint (t = 0.04 s).
  const io::TimeSeries d = io::read_csv_time_series(root / "straight/diagnostics.csv");
  const std::vector<double>& rho_max = d.column("rho_max_kg_m3");
  double early = 0.0, peak = 0.0;
  for (std::size_t i = 0; i < d.t_s.size(); ++i) {
    const double r = rho_max[i];
    peak = std::max(peak, r);
    if (d.t_s[i] <= 0.05) early = std::max(early, r);
  }
  ASSERT_GT(peak - early, 0.2) << "the tiny flume's peak density no longer rises after its first checkpoint";
  const double bound = 0.5 * (early + peak) / scene.physics.eos.rho0_kg_m3;
  std::string text = read_bytes(scene_file);
  text = std::regex_replace(text, std::regex("\nphysics:\n"),
                            fmt::format("\nphysics:\n  monitors: {{density_ratio_max: {:.6f}}}\n", bound));
  std::ofstream(root / "tight.yaml") << text;

  const fs::path out = root / "tight";
  EXPECT_EQ(flume_exit_code({"run", (root / "tight.yaml").string(), "--out", out.string(), "--threads", "1", "--quiet"},
                            root / "tight.log"), 1);
  ASSERT_EQ(manifest_of(out)["status"], "failed") << read_bytes(root / "tight.log");
  EXPECT_NE(read_bytes(root / "tight.log").find("monitor 'density' tripped"), std::string::npos);

  const std::string manifest_before = read_bytes(out / "manifest.json");
  const std::string probes_before = read_bytes(out / "probes.csv");
  for (const auto& [bad, message] : std::vector<std::pair<std::string, std::string>>{
           {"no_such_monitor=1", "physics.monitors.no_such_monitor"},
           {"density_ratio_max=0.5", "physics.monitors.density_ratio_max"},
           {"density_ratio_max", "expected KEY=VALUE"}}) {
    EXPECT_EQ(flume_exit_code({"run", "--resume", out.string(), "--monitor", bad, "--quiet"}, root / "bad.log"), 2) << bad;
    EXPECT_NE(read_bytes(root / "bad.log").find(message), std::string::npos) << bad << ": " << read_bytes(root / "bad.log");
    EXPECT_EQ(read_bytes(out / "manifest.json"), manifest_before) << bad;
    EXPECT_EQ(read_bytes(out / "probes.csv"), probes_before) << bad;
  }

  // Resumed with the wider bound and stopped again before the step that tripped (165); the second
  // resume, without --monitor, keeps the bound and passes that step.
  EXPECT_EQ(flume_exit_code({"run", "--resume", out.string(), "--monitor", "density_ratio_max=1.25", "--threads", "1",
                             "--stop-after-steps", "40", "--quiet"}, root / "resume.log"), 0) << read_bytes(root / "resume.log");
  ASSERT_EQ(manifest_of(out)["status"], "stopped");
  EXPECT_LT(manifest_of(out)["steps"].get<int>(), 165);
  EXPECT_EQ(flume_exit_code({"run", "--resume", out.string(), "--threads", "1", "--quiet"}, root / "resume.log"), 0)
      << read_bytes(root / "resume.log");
  const json m = manifest_of(out);
  EXPECT_EQ(m["status"], "completed");
  ASSERT_EQ(m["resumed"].size(), 2u);
  for (const json& r : m["resumed"]) EXPECT_EQ(r["monitors"]["density_ratio_max"], "1.25");
  expect_identical_outputs(root / "straight", out);
}

}  // namespace
}  // namespace coflume::run
