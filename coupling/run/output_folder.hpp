#pragma once
// The output folder of a run: it must be empty (or absent) unless the user says --overwrite, and it
// must be writable; both are checked before anything is computed, so a refused run writes nothing.
// A run that fails while it starts (before its first step) leaves the folder as it found it.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace coflume::run {

class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The lock file every writer of a run folder holds (flock, exclusive): one process writes a folder
// at a time. The kernel releases the lock when the process ends however it ends, so a killed run
// leaves the file but no lock; the file is not part of the run's output (an otherwise empty folder
// holding it counts as empty).
inline constexpr const char* kLockFileName = ".coflume.lock";

// Holds the lock of `dir` (which must exist) for its lifetime, with this process's pid in the file.
// Throws OutputFolderError naming the folder and the holder's pid when another process holds it.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Checks without creating anything (for `flume check` and the start of `flume run`).
void check_output_folder(const std::filesystem::path& dir, bool overwrite);

// The output folder opened for a new run, after check_output_folder passed: created (with its
// parents) when absent and locked (FolderLock) before anything in it is touched; with `overwrite`,
// what an earlier run left there is moved aside into
// DIR/.coflume_replaced until commit() deletes it. Destroyed without commit() (the run failed to
// start), it takes back everything it did: a folder it created is removed, one that existed gets its
// earlier entries back and loses every new one.
class OutputFolder {
 public:
  OutputFolder(const std::filesystem::path& dir, bool overwrite);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  // The run has started: the earlier run's entries are deleted, and a later failure keeps the folder.
  void commit();

  static constexpr const char* replaced_name = ".coflume_replaced";

 private:
  void roll_back() noexcept;

  std::filesystem::path dir_;
  std::filesystem::path created_;  // the topmost folder this object created, empty when none
  std::optional<FolderLock> lock_;
  bool lock_created_ = false;  // the lock file is this object's: a roll-back removes it
  bool moved_aside_ = false;
  bool committed_ = false;
};

}  // namespace coflume::run
