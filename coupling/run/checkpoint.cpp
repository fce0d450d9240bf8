#include "coupling/run/checkpoint.hpp"

#include "coupling/cosim/state_bytes.hpp"
#include "coupling/run/manifest.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

namespace coflume::run {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'C', 'F', 'C', 'K', 'P', 'T', '0', '1'};

std::uint32_t crc32_of(const std::uint8_t* data, std::size_t size) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes uInt lengths: feed large buffers in pieces.
  constexpr std::size_t kPiece = 1u << 30;
  for (std::size_t at = 0; at < size; at += kPiece)
    crc = crc32(crc, data + at, static_cast<uInt>(std::min(kPiece, size - at)));
  return static_cast<std::uint32_t>(crc);
}

void write_all(int fd, const std::vector<std::uint8_t>& bytes, const fs::path& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw CheckpointError(fmt::format("cannot write checkpoint '{}': {}", path.string(), why));
    }
    done += static_cast<std::size_t>(n);
  }
}

void fsync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the rename itself is atomic
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string crc32_hex(std::string_view text) {
  return fmt::format("{:08x}", crc32_of(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

void write_checkpoint(const fs::path& run_dir, const Checkpoint& checkpoint) {
  const std::string meta = json_text(checkpoint.meta);
  std::vector<std::uint8_t> bytes(kMagic, kMagic + sizeof kMagic);
  bytes.reserve(64 + meta.size() + checkpoint.master_state.size());
  cosim::put_bytes<std::uint64_t>(bytes, meta.size());
  bytes.insert(bytes.end(), meta.begin(), meta.end());
  cosim::put_bytes<std::uint64_t>(bytes, checkpoint.master_state.size());
  bytes.insert(bytes.end(), checkpoint.master_state.begin(), checkpoint.master_state.end());
  cosim::put_bytes<std::uint32_t>(bytes, crc32_of(bytes.data(), bytes.size()));

  const fs::path path = run_dir / checkpoint_file_name;
  const fs::path tmp = run_dir / (std::string(checkpoint_file_name) + ".tmp");
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw CheckpointError(fmt::format("cannot create checkpoint '{}': {}", tmp.string(), std::strerror(errno)));
  write_all(fd, bytes, tmp);
  if (::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw CheckpointError(fmt::format("cannot flush checkpoint '{}': {}", tmp.string(), why));
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0)
    throw CheckpointError(fmt::format("cannot rename '{}' into place: {}", tmp.string(), std::strerror(errno)));
  fsync_directory(run_dir);
}

Checkpoint read_checkpoint(const fs::path& run_dir) {
  const fs::path path = run_dir / checkpoint_file_name;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw CheckpointError(fmt::format("no checkpoint '{}' (the run wrote none yet, or this is not a run "
                                      "folder)",
                                      path.string()));
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto bad = [&](std::string_view what) {
    return CheckpointError(fmt::format("checkpoint '{}' is unusable: {}", path.string(), what));
  };
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw bad("not a CoFlume checkpoint (format CFCKPT01)");
  if (bytes.size() < sizeof kMagic + 2 * sizeof(std::uint64_t) + sizeof(std::uint32_t))
    throw bad("it is truncated");
  std::uint32_t stored_crc;
  std::memcpy(&stored_crc, bytes.data() + bytes.size() - sizeof stored_crc, sizeof stored_crc);
  if (stored_crc != crc32_of(bytes.data(), bytes.size() - sizeof stored_crc))
    throw bad("its CRC-32 does not match (the file is damaged)");

  std::size_t at = sizeof kMagic;
  const std::size_t body_end = bytes.size() - sizeof stored_crc;
  const auto take_length = [&] {
    std::uint64_t n;
    if (at + sizeof n > body_end) throw bad("it is truncated");
    std::memcpy(&n, bytes.data() + at, sizeof n);
    at += sizeof n;
    if (n > body_end - at) throw bad("it is truncated");
    return static_cast<std::size_t>(n);
  };
  Checkpoint c;
  const std::size_t meta_size = take_length();
  try {
    c.meta = nlohmann::json::parse(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                                   bytes.begin() + static_cast<std::ptrdiff_t>(at + meta_size));
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("its metadata is not JSON: ") + e.what());
  }
  at += meta_size;
  const std::size_t state_size = take_length();
  c.master_state.assign(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                        bytes.begin() + static_cast<std::ptrdiff_t>(at + state_size));
  at += state_size;
  if (at != body_end) throw bad("it has trailing bytes");
  return c;
}

}  // namespace coflume::run
