#include "coupling/run/output_folder.hpp"

#include <cstdio>
#include <unistd.h>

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
}  // namespace

void check_output_folder(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw OutputFolderError("output '" + dir.string() + "' exists and is not a folder");
    if (!overwrite && !fs::is_empty(dir, ec))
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
    return;
  }
  if (!overwrite || fs::is_empty(dir)) return;
  const fs::path aside = dir / replaced_name;
  if (fs::exists(aside))  // an earlier overwrite that was interrupted: its replaced entries are done with
    fs::remove_all(aside);
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path());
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
    fs::remove_all(created_, ec);
  } else {
    const fs::path aside = dir_ / replaced_name;
    for (const auto& e : fs::directory_iterator(dir_, ec))
      if (e.path().filename() != replaced_name) fs::remove_all(e.path(), ec);
    if (moved_aside_) {
      for (const auto& e : fs::directory_iterator(aside, ec)) fs::rename(e.path(), dir_ / e.path().filename(), ec);
      fs::remove(aside, ec);
    }
  }
  if (ec)
    std::fprintf(stderr, "flume: could not restore the output folder '%s' after the failed start: %s\n",
                 dir_.c_str(), ec.message().c_str());
}

}  // namespace coflume::run
