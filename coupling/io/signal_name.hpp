#pragma once
// What a time series signal name may hold (the CSV header's column names and the HDF5 dataset
// names, coupling/io/time_series_writer.hpp): printable ASCII or UTF-8 above it, no whitespace,
// control characters, ',', '"' or '/'. The scene loader holds probe names to it, so a name a run
// could not write is refused when the scene is read.

#include <algorithm>
#include <string_view>

namespace coflume::io {

inline constexpr std::string_view signal_name_rule =
    "non-empty and free of whitespace, control characters, ',', '\"' and '/'";

inline bool is_signal_name(std::string_view name) {
  return !name.empty() && std::none_of(name.begin(), name.end(), [](unsigned char c) {
    return c <= ' ' || c == ',' || c == '"' || c == '/' || c == 0x7f;
  });
}

}  // namespace coflume::io
