#pragma once
// Wave generation signals (by name, known_generation_signals()). Each gives the target paddle motion
// X_target(t), U_target(t) and the elevation eta_target(t) that this motion alone produces, in linear
// theory, at the absorption gauge x_g in front of the paddle (what active absorption compares against).
//   none                  still water: paddle at rest, eta_target = 0 (absorption only)
//   regular               X = r(t) (S/2) sin(omega t + phase), S = H / c0 (Biesel); raised-cosine ramp r
//   regular_second_order  regular plus Madsen's (1971) sin(2 omega t) term; eta_target adds the Stokes
//                         bound harmonic (docs/theory.md section 1)
//   jonswap               sum of components with amplitudes from a JONSWAP spectrum and phases from a
//                         fixed seed (reproducible on every platform)
//   pierson_moskowitz     the same with peak enhancement 1
//   from_file             paddle motion from a CSV file (columns t_s, x_m); eta_target from the linear
//                         transfer function applied in the frequency domain
// Linear target at the gauge for X = Re[Xh exp(i w t)]: eta = Re[Xh (i c0 exp(-i k x_g) + E(x_g)) exp(i w t)].

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

namespace coflume::wavemaker {

struct GenerationConfig {
  // Name from known_generation_signals(). Default "regular".
  std::string signal = "regular";
  // regular, regular_second_order: wave period [s] (required, > 0) and height [m] (required, >= 0).
  double period_s = std::numeric_limits<double>::quiet_NaN();
  double height_m = std::numeric_limits<double>::quiet_NaN();
  // regular*: phase of the paddle sine [rad]. Default 0.
  double phase_rad = 0.0;
  // All analytic signals: raised-cosine ramp-up duration [s]. Default 5 s; bounds >= 0 (0 = none).
  double ramp_duration_s = 5.0;
  // jonswap, pierson_moskowitz: significant height H_m0 [m] (required, > 0), peak period [s]
  // (required, > 0), peak enhancement gamma [-] (jonswap only; default 3.3, bounds [1, 10]).
  double significant_height_m = std::numeric_limits<double>::quiet_NaN();
  double peak_period_s = std::numeric_limits<double>::quiet_NaN();
  double peak_enhancement = 3.3;
  // Frequency band of the components [Hz]: defaults 0.5/T_p and 3/T_p when NaN; 0 < min < max.
  double min_frequency_hz = std::numeric_limits<double>::quiet_NaN();
  double max_frequency_hz = std::numeric_limits<double>::quiet_NaN();
  // Number of equally spaced components. Default 200; bounds [1, 100000]. The signal repeats after
  // 1 / frequency spacing.
  int component_count = 200;
  // Seed of the random phases (std::mt19937_64). Default 1.
  std::uint64_t seed = 1;
  // from_file: CSV path (header line, then rows "t_s,x_m" with increasing t_s). Required.
  std::string file_path;
};

// Site data a signal needs.
struct GenerationSite {
  double depth_m;
  double gauge_distance_m;
  double gravity_m_per_s2;
};

struct PaddleTarget {
  double position_m = 0.0;
  double velocity_m_per_s = 0.0;
  double elevation_at_gauge_m = 0.0;
};

class GenerationSignal {
 public:
  virtual ~GenerationSignal() = default;
  virtual PaddleTarget at(double t_s) const = 0;
  // A nominal full stroke [m] for reporting (regular: S; irregular: 4 x rms paddle displacement;
  // file: max - min).
  virtual double nominal_stroke_m() const = 0;
};

// Build the named signal; throws std::invalid_argument naming the field (or file and line).
std::unique_ptr<GenerationSignal> make_generation_signal(const GenerationConfig& config, const GenerationSite& site);

}  // namespace coflume::wavemaker
