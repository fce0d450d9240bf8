#pragma once
// A wavemaker::LinearFlume::State in a component's state blob (the linear surrogate's, the hybrid
// interface's two modal flumes): mean level, paddle position and time (f64), the mode count (u64), then
// eta and psi (f64 each), in this machine's byte order (state_bytes.hpp).

#include "coupling/cosim/state_bytes.hpp"
#include "wavemaker/linear_flume.hpp"

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace coflume::cosim {

inline void put_linear_flume_state(std::vector<std::uint8_t>& out, const wavemaker::LinearFlume::State& s) {
  for (double v : {s.mean_level_m, s.paddle_m, s.time_s}) put_bytes(out, v);
  put_bytes(out, static_cast<std::uint64_t>(s.eta.size()));
  for (const auto* modes : {&s.eta, &s.psi})
    for (double v : *modes) put_bytes(out, v);
}

// Takes one state off the front of `in`. Throws std::invalid_argument(truncated) when the header is cut
// short, and std::invalid_argument(mismatch(saved mode count)) when the saved mode count is not
// expected_modes or fewer bytes than its modes are left; `in` is then in an unspecified position.
template <class Mismatch>
wavemaker::LinearFlume::State take_linear_flume_state(std::span<const std::uint8_t>& in, int expected_modes,
                                                      const char* truncated, Mismatch&& mismatch) {
  wavemaker::LinearFlume::State s;
  s.mean_level_m = take_bytes<double>(in, truncated);
  s.paddle_m = take_bytes<double>(in, truncated);
  s.time_s = take_bytes<double>(in, truncated);
  const auto modes = take_bytes<std::uint64_t>(in, truncated);
  if (modes != static_cast<std::uint64_t>(expected_modes) || in.size() < 2 * modes * sizeof(double))
    throw std::invalid_argument(std::string(mismatch(modes)));
  for (auto* v : {&s.eta, &s.psi}) {
    v->resize(modes);
    for (double& x : *v) x = take_bytes<double>(in, truncated);
  }
  return s;
}

}  // namespace coflume::cosim
