#pragma once
// Packing a component's state into bytes and back (PistonController, TwoSignalInlet): values appended
// in native layout, read back in the same order; a short buffer is std::invalid_argument with the
// caller's message.

#include <cstddef>
#include <cstring>
#include <span>
#include <stdexcept>
#include <vector>

namespace coflume::wavemaker {

template <class T>
void put_state(std::vector<std::byte>& out, const T& v) {
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &v, sizeof(T));
}

template <class T>
void get_state(std::span<const std::byte>& in, T& v, const char* truncated_message) {
  if (in.size() < sizeof(T)) throw std::invalid_argument(truncated_message);
  std::memcpy(&v, in.data(), sizeof(T));
  in = in.subspan(sizeof(T));
}

}  // namespace coflume::wavemaker
