#include "coupling/run/output_folder.hpp"

#include <fmt/format.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace coflume::run {

namespace fs = std::filesystem;

namespace {
// The nearest existing ancestor decides whether the folder can be created.
fs::path nearest_existing(fs::path p) {
  p = fs::absolute(p);
  while (!p.empty() && !fs::exists(p) && p != p.parent_path()) p = p.parent_path();
  return p;
}

// The topmost missing folder on the way from the nearest existing ancestor down to dir.
fs::path topmost_missing(const fs::path& dir) {
  const fs::path target = fs::absolute(dir);
  const fs::path base = nearest_existing(target);
  if (base == target) return {};
  fs::path p = target;
  while (p.parent_path() != base) p = p.parent_path();
  return p;
}
// A folder with nothing in it but a lock file left by an earlier writer.
bool holds_nothing(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != kLockFileName) return false;
  return true;
}
}  // namespace

FolderLock::FolderLock(const fs::path& dir) {
  const fs::path path = dir / kLockFileName;
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw OutputFolderError(fmt::format("cannot lock the run folder '{}': {}", dir.string(), std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw OutputFolderError(fmt::format("the run folder '{}' is in use by another flume process (pid {}); wait "
                                          "for it to end or choose another folder",
                                          dir.string(), n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "unknown"));
    throw OutputFolderError(fmt::format("cannot lock the run folder '{}': {}", dir.string(), std::strerror(err)));
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
    std::fprintf(stderr, "flume: warning: could not record the pid in '%s'\n", path.c_str());
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

void check_output_folder(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw OutputFolderError("output '" + dir.string() + "' exists and is not a folder");
    if (!overwrite && !holds_nothing(dir))
      throw OutputFolderError("output folder '" + dir.string() +
                              "' is not empty; choose another folder or pass --overwrite");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
      throw OutputFolderError("output folder '" + dir.string() + "' is not writable");
    return;
  }
  const fs::path base = nearest_existing(dir);
  if (!fs::is_directory(base, ec) || ::access(base.c_str(), W_OK | X_OK) != 0)
    throw OutputFolderError("cannot create output folder '" + dir.string() + "': '" +
                            base.string() + "' is not a writable folder");
}

OutputFolder::OutputFolder(const fs::path& dir, bool overwrite) : dir_(dir) {
  check_output_folder(dir, overwrite);
  if (!fs::exists(dir)) {
    created_ = topmost_missing(dir);
    fs::create_directories(dir);
  }
  lock_created_ = !fs::exists(dir / kLockFileName);
  try {
    lock_.emplace(dir);
    check_output_folder(dir, overwrite);  // again, now that no other writer can change it
  } catch (...) {
    lock_.reset();
    if (!created_.empty()) fs::remove_all(created_);
    throw;
  }
  if (!overwrite || holds_nothing(dir)) return;
  const fs::path aside = dir / replaced_name;
  if (fs::exists(aside))  // an earlier overwrite that was interrupted: its replaced entries are done with
    fs::remove_all(aside);
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != kLockFileName) entries.push_back(e.path());
  fs::create_directory(aside);
  moved_aside_ = true;
  for (const auto& e : entries) fs::rename(e, aside / e.filename());
}

void OutputFolder::commit() {
  committed_ = true;
  if (moved_aside_) fs::remove_all(dir_ / replaced_name);
  moved_aside_ = false;
}

OutputFolder::~OutputFolder() {
  if (!committed_) roll_back();
}

void OutputFolder::roll_back() noexcept {
  std::error_code ec;
  if (!created_.empty()) {
    lock_.reset();
    fs::remove_all(created_, ec);
  } else {
    const fs::path aside = dir_ / replaced_name;
    for (const auto& e : fs::directory_iterator(dir_, ec))
      if (e.path().filename() != replaced_name && e.path().filename() != kLockFileName) fs::remove_all(e.path(), ec);
    if (moved_aside_) {
      for (const auto& e : fs::directory_iterator(aside, ec)) fs::rename(e.path(), dir_ / e.path().filename(), ec);
      fs::remove(aside, ec);
    }
    if (lock_created_) fs::remove(dir_ / kLockFileName, ec);  // still held: no other writer is inside
    lock_.reset();
  }
  if (ec)
    std::fprintf(stderr, "flume: could not restore the output folder '%s' after the failed start: %s\n",
                 dir_.c_str(), ec.message().c_str());
}

}  // namespace coflume::run
