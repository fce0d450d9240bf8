#pragma once
// Exact coupling time. Every time point and step size in the co-simulation is an integer number of
// ticks, so that sums of steps are exact: a million steps of 1 us from 0 land on 1 s with no drift,
// whatever the floating-point rounding of 1e-6 would have done.
//
// Tick choice: 1 tick = 1 ns, stored in a signed 64-bit integer (std::chrono::nanoseconds).
//   - Range: +-9.22e9 s (+-292 years), far beyond any flume run (hundreds of wave periods of seconds).
//   - Resolution: 1 ns. The SPH stable step is ~1e-5..1e-4 s, so rounding it down to whole nanoseconds
//     changes it by at most 1e-4 relatively, always towards a smaller (still stable) step.
// Conversions from seconds (double) are explicit and say how they round:
//   to_duration(s)        rounds to the nearest tick (ties away from zero), e.g. scene step sizes;
//   to_duration_floor(s)  rounds towards -inf, for upper bounds such as a stability limit;
//   to_time_point(s)      rounds to the nearest tick.
// A value that is not finite or outside the range throws std::out_of_range naming the value.
// Conversions to seconds are exact for |t| < 2^53 ns (about 104 days); beyond that they round to the
// nearest double, as any double would.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace coflume::cosim {

// The duration of one tick and the step/time types built on it.
using Duration = std::chrono::duration<std::int64_t, std::nano>;

// The clock of simulated time; epoch = simulated time 0 s. It is never read (no now()): only its
// time_point type is used, so that a time point and a duration cannot be confused.
struct SimulationClock {
  using rep = Duration::rep;
  using period = Duration::period;
  using duration = Duration;
  using time_point = std::chrono::time_point<SimulationClock, Duration>;
  static constexpr bool is_steady = true;
};
using TimePoint = SimulationClock::time_point;

inline constexpr double seconds_per_tick = 1e-9;
// The longest simulated time a scene may ask for: well inside the tick range, so that every sum of a
// run's steps stays representable (scene keys end_time_s and the communication steps are bounded by it).
inline constexpr double max_scene_time_s = 1e9;
inline constexpr std::int64_t ticks_per_second = 1'000'000'000;

inline constexpr double to_seconds(Duration d) {
  // Split into whole seconds and the remainder so both parts convert exactly for |d| < 2^53 ns and
  // the sum rounds once.
  const std::int64_t whole_s = d.count() / ticks_per_second;
  const std::int64_t rest_ns = d.count() % ticks_per_second;
  return static_cast<double>(whole_s) + static_cast<double>(rest_ns) * seconds_per_tick;
}
inline constexpr double to_seconds(TimePoint t) { return to_seconds(t.time_since_epoch()); }

namespace detail {
inline std::int64_t checked_ticks(double ticks, double seconds, const char* what) {
  // 2^63 is exactly representable; anything at or beyond it does not fit in int64.
  constexpr double limit = 9223372036854775808.0;
  if (!std::isfinite(ticks) || ticks >= limit || ticks < -limit) {
    throw std::out_of_range(std::string(what) + ": " + std::to_string(seconds) +
                            " s is not a finite time within +-9.22e9 s (1 ns ticks in int64)");
  }
  return static_cast<std::int64_t>(ticks);
}
}  // namespace detail

// Nearest tick (ties away from zero).
inline Duration to_duration(double seconds) {
  return Duration(detail::checked_ticks(std::round(seconds * ticks_per_second), seconds, "to_duration"));
}
// Largest tick count not above `seconds` (for a step that must not exceed a stability bound).
inline Duration to_duration_floor(double seconds) {
  return Duration(
      detail::checked_ticks(std::floor(seconds * ticks_per_second), seconds, "to_duration_floor"));
}
inline TimePoint to_time_point(double seconds) { return TimePoint(to_duration(seconds)); }

inline constexpr TimePoint time_zero{};

}  // namespace coflume::cosim
