#pragma once
// Writing and reading trivially copyable values in a state blob (Component::get_state payloads, the
// master's and the run's checkpoints), in this machine's byte order.

#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace coflume::cosim {

template <class T>
void put_bytes(std::vector<std::uint8_t>& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  // resize + memcpy rather than insert: GCC 12 reports insert's range copy as an overflow
  // (-Wstringop-overflow, a false positive) once these calls are inlined.
  const std::size_t at = out.size();
  out.resize(at + sizeof value);
  std::memcpy(out.data() + at, &value, sizeof value);
}

// Takes sizeof(T) bytes off the front of `in`; throws std::invalid_argument(truncated_message) when
// fewer are left (`in` unchanged).
template <class T>
T take_bytes(std::span<const std::uint8_t>& in, const char* truncated_message) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (in.size() < sizeof(T)) throw std::invalid_argument(truncated_message);
  T value;
  std::memcpy(&value, in.data(), sizeof value);
  in = in.subspan(sizeof value);
  return value;
}

}  // namespace coflume::cosim
