// The output folder of a run: opened, it takes back everything it did unless the run started
// (commit); every bad scene of the corpus is refused by `flume check` and `flume run` alike, and the
// refused run leaves the folder it was given exactly as it was.
#include "coupling/run/output_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

namespace coflume::run {
namespace {

namespace fs = std::filesystem;
const std::string kFlume = std::string(COFLUME_BINARY_DIR) + "/flume";
const fs::path kBad = fs::path(COFLUME_SOURCE_DIR) / "tests/coupling/bad_scenes";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("coflume_output_folder_test_" + name);
  fs::remove_all(d);
  return d;
}

// Every file under d (relative path -> content); folders appear as "path/" with no content.
std::map<std::string, std::string> tree_of(const fs::path& d) {
  std::map<std::string, std::string> out;
  if (!fs::exists(d)) return out;
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    const std::string rel = fs::relative(e.path(), d).string();
    if (e.is_directory()) {
      out[rel + "/"] = "";
    } else {
      std::ifstream in(e.path(), std::ios::binary);
      out[rel] = std::string(std::istreambuf_iterator<char>(in), {});
    }
  }
  return out;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(OutputFolder, AFolderItCreatedIsRemovedWhenTheRunDoesNotStart) {
  const fs::path root = fresh_dir("created");
  fs::create_directories(root);
  const fs::path out = root / "a" / "b";
  {
    OutputFolder folder(out, false);
    write(out / "manifest.json", "{}");
    EXPECT_TRUE(fs::exists(out / "manifest.json"));
  }
  EXPECT_FALSE(fs::exists(root / "a"));  // the parents it made go too
  EXPECT_TRUE(fs::exists(root));
}

TEST(OutputFolder, OverwriteGivesTheEarlierRunBackWhenTheRunDoesNotStart) {
  const fs::path out = fresh_dir("overwrite_back");
  write(out / "manifest.json", "earlier");
  write(out / "snapshots" / "s0.h5", "earlier snapshot");
  const auto before = tree_of(out);
  {
    OutputFolder folder(out, true);
    EXPECT_FALSE(fs::exists(out / "manifest.json"));  // moved aside while the new run starts
    write(out / "manifest.json", "new");
    write(out / "scene.yaml", "new");
  }
  EXPECT_EQ(tree_of(out), before);
}

TEST(OutputFolder, CommitKeepsTheNewRunAndDeletesTheEarlierOne) {
  const fs::path out = fresh_dir("commit");
  write(out / "old.txt", "earlier");
  {
    OutputFolder folder(out, true);
    write(out / "manifest.json", "new");
    folder.commit();
    write(out / "probes.csv", "written after the start");
  }
  auto tree = tree_of(out);
  EXPECT_EQ(tree[kLockFileName], std::to_string(::getpid()));  // the last writer's pid stays in the lock file
  tree.erase(kLockFileName);
  EXPECT_EQ(tree, (std::map<std::string, std::string>{{"manifest.json", "new"}, {"probes.csv", "written after the start"}}));
}

TEST(OutputFolder, AnEmptyFolderThatExistedStaysAndIsEmptiedAgain) {
  const fs::path out = fresh_dir("empty");
  fs::create_directories(out);
  {
    OutputFolder folder(out, false);
    write(out / "manifest.json", "new");
  }
  EXPECT_TRUE(fs::is_directory(out));
  EXPECT_TRUE(fs::is_empty(out));
}

// One writer per folder: while this process holds a folder's lock, a fresh run with --overwrite, a
// resume and a replay into it are refused at once (exit 2) naming the folder and this pid, and the
// folder is left as it was; once the lock is released (as when a writer is killed) a run goes ahead.
TEST(FolderLock, ASecondWriterIsRefusedNamingTheHolderAndTouchesNothing) {
  const fs::path out = fresh_dir("locked");
  const std::string tiny = std::string(COFLUME_SOURCE_DIR) + "/tests/coupling/scenes/tiny_tank.yaml";
  ASSERT_EQ(std::system((kFlume + " run " + tiny + " --out " + out.string() + " --quiet > /dev/null 2>&1").c_str()), 0);
  // A run with a controller, for the replay.
  const fs::path source = fresh_dir("locked_source");
  const std::string paddle = std::string(COFLUME_SOURCE_DIR) + "/tests/coupling/scenes/tiny_paddle_flume.yaml";
  ASSERT_EQ(std::system((kFlume + " run " + paddle + " --out " + source.string() + " --quiet > /dev/null 2>&1").c_str()), 0);
  const fs::path log = fresh_dir("locked_stderr.txt");
  {
    const FolderLock held(out);
    const auto before = tree_of(out);
    for (const std::string& cmd :
         {kFlume + " run " + tiny + " --out " + out.string() + " --overwrite --quiet",
          kFlume + " run --resume " + out.string() + " --quiet",
          kFlume + " replay " + source.string() + " --out " + out.string() + " --overwrite"}) {
      SCOPED_TRACE(cmd);
      const int rc = std::system((cmd + " > /dev/null 2> " + log.string()).c_str());
      std::ifstream in(log);
      const std::string err((std::istreambuf_iterator<char>(in)), {});
      EXPECT_EQ(WEXITSTATUS(rc), 2) << err;
      EXPECT_NE(err.find("is in use by another flume process (pid " + std::to_string(::getpid()) + ")"),
                std::string::npos) << err;
      EXPECT_EQ(tree_of(out), before);
    }
  }
  // Released: the same overwrite runs.
  EXPECT_EQ(std::system((kFlume + " run " + tiny + " --out " + out.string() + " --overwrite --quiet > /dev/null 2>&1").c_str()), 0);
}

// `flume check` and `flume run` give every bad scene the same verdict (exit 2: refused input), and
// the run, told to --overwrite a folder holding an earlier run, leaves it byte for byte as it was.
TEST(BadSceneCorpus, CheckAndRunRefuseEveryBadSceneAndTheRunWritesNothing) {
  const fs::path out = fresh_dir("corpus_out");
  const fs::path log = fresh_dir("corpus_stderr.txt");
  write(out / "manifest.json", "{\"status\": \"completed\"}");
  write(out / "probes.csv", "t_s,eta_m\n0,0\n");
  const auto before = tree_of(out);
  int count = 0;
  for (const auto& f : fs::directory_iterator(kBad)) {
    if (f.path().extension() != ".yaml") continue;
    ++count;
    SCOPED_TRACE(f.path().string());
    const std::string scene = "'" + f.path().string() + "'";
    const int check = std::system((kFlume + " check --no-timing " + scene + " > /dev/null 2> " + log.string()).c_str());
    const int run = std::system((kFlume + " run " + scene + " --out " + out.string() +
                                 " --overwrite --quiet --stop-after-steps 1 > /dev/null 2>> " + log.string()).c_str());
    ASSERT_TRUE(WIFEXITED(check) && WIFEXITED(run));
    EXPECT_EQ(WEXITSTATUS(check), 2);
    EXPECT_EQ(WEXITSTATUS(run), 2);
    EXPECT_EQ(tree_of(out), before);
  }
  EXPECT_GE(count, 70);
}

}  // namespace
}  // namespace coflume::run
