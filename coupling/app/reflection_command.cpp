// `flume reflection RUN_DIR --period-s T`: incident and reflected first-harmonic amplitudes from a
// run's wave gauges (two gauges: Goda & Suzuki; three or more: least squares, Mansard & Funke),
// written to RUN_DIR/reflection.json and printed.
// `flume reflection RUN_DIR --spectral`: the same separation per frequency over segments of the
// records (wavemaker/analysis/spectral_separation.hpp), for irregular seas: RUN_DIR/
// reflection_spectrum.csv (f_hz, S_incident_m2_per_hz, S_reflected_m2_per_hz, R, singular), the bulk
// figures in reflection.json and reflection_spectrum.png (scripts/plot_reflection_spectrum.py).
// `flume reflection RUN_DIR --absorber`: the absorbing paddle's own R(f) from the run's exchange
// record (the paddle gauge and the paddle displacement) and the scene's generation signal
// (wavemaker/analysis/absorber_reflection.hpp), beside the design's analytic |R| with the coupling
// hold: RUN_DIR/absorber_reflection.csv and absorber_reflection.json.
#include "coupling/app/commands.hpp"
#include "coupling/io/time_series_reader.hpp"
#include "coupling/run/atomic_file.hpp"
#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_error.hpp"
#include "wavemaker/absorption_experiment.hpp"
#include "wavemaker/analysis/absorber_reflection.hpp"
#include "wavemaker/analysis/spectral_separation.hpp"
#include "wavemaker/generation_signal.hpp"
#include "wavemaker/analysis/wave_separation.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>

namespace coflume::app {

namespace {

struct ReflectionArgs {
  std::string run_dir;
  double period_s = 0.0;
  double depth_m = 0.0;
  std::vector<std::string> gauges;
  double from_s = 0.0, to_s = 0.0;
  bool spectral = false;
  bool absorber = false;
  double segment_s = 0.0;
  std::vector<double> band_hz;
  std::string plot_script;
};

// The run's gauges the analysis uses (--gauges, or every surface_elevation probe), with positions in
// the scene's x. A hybrid run's far-field probes (scene.hybrid.far_probes, x from the paddle) are
// found by name too; by default the near field's are used.
struct Gauges {
  std::vector<std::string> names;
  std::vector<double> x_m;
};

Gauges gauges_of(const scene::Scene& s, const std::vector<std::string>& asked) {
  Gauges g;
  g.names = asked;
  if (g.names.empty())
    for (const auto& p : s.probes)
      if (p.kind == "surface_elevation") g.names.push_back(p.name);
  if (g.names.size() < 2)
    throw std::invalid_argument("need at least two surface_elevation gauges (the scene has " +
                                std::to_string(g.names.size()) + "); name them with --gauges");
  for (const auto& n : g.names) {
    const auto named = [&](const auto& p) { return p.name == n && p.kind == "surface_elevation"; };
    const auto it = std::find_if(s.probes.begin(), s.probes.end(), named);
    const auto far = std::find_if(s.hybrid.far_probes.begin(), s.hybrid.far_probes.end(), named);
    if (it != s.probes.end())
      g.x_m.push_back(it->x_m);
    else if (far != s.hybrid.far_probes.end())
      g.x_m.push_back(far->x_m + s.hybrid.whole_geometry.paddle.rest_x_m);
    else
      throw std::invalid_argument("'" + n + "' is not a surface_elevation probe of the run's scene");
  }
  return g;
}

nlohmann::json analyse(const ReflectionArgs& a) {
  namespace fs = std::filesystem;
  const fs::path dir = a.run_dir;
  const scene::Scene s = scene::load_scene((dir / "scene.yaml").string());
  const io::TimeSeries series = io::read_csv_time_series(dir / "probes.csv");
  const double depth_m = a.depth_m > 0.0 ? a.depth_m : scene::still_water_depth_m(s);
  const double omega = 2.0 * std::numbers::pi / a.period_s;
  const double k = wavemaker::wave_number_per_m(omega, depth_m, s.physics.gravity_m_s2);

  const Gauges g = gauges_of(s, a.gauges);
  const std::vector<std::string>& names = g.names;
  const double to_s = a.to_s > 0.0 ? a.to_s : series.t_s.back();
  std::vector<double> xs;
  std::vector<wavemaker::Complex> zs;
  nlohmann::json gauges = nlohmann::json::array();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    const std::vector<double>& eta = series.column(n + "_m");
    const wavemaker::Complex z = wavemaker::harmonic_amplitude(series.t_s, eta, omega, a.from_s, to_s);
    xs.push_back(g.x_m[i]);
    zs.push_back(z);
    gauges.push_back({{"name", n}, {"x_m", g.x_m[i]}, {"first_harmonic_amplitude_m", std::abs(z)}});
  }
  const wavemaker::SeparatedWaves w =
      xs.size() == 2 ? wavemaker::goda_suzuki(xs[0], zs[0], xs[1], zs[1], k)
                     : wavemaker::separate_waves(xs, zs, k);
  return {{"method", xs.size() == 2 ? "goda_suzuki" : "least_squares_mansard_funke"},
          {"period_s", a.period_s},
          {"depth_m", depth_m},
          {"wave_number_per_m", k},
          {"window_s", {a.from_s, to_s}},
          {"gauges", gauges},
          {"incident_amplitude_m", w.incident_amplitude_m},
          {"reflected_amplitude_m", w.reflected_amplitude_m},
          {"incident_height_m", 2.0 * w.incident_amplitude_m},
          {"reflection_coefficient", w.reflection_coefficient},
          {"rms_residual_m", w.rms_residual_m}};
}

nlohmann::json waves_json(const wavemaker::SpectralWaves& w) {
  return {{"hm0_m", w.hm0_m}, {"tp_s", w.tp_s}, {"tm01_s", w.tm01_s}};
}

// The analysis window of a record (--from-s, --to-s within it) on a uniform grid: the median step of
// the samples inside it and the number of grid points. Throws when it holds fewer than 64 `what`.
struct UniformWindow {
  double from_s = 0.0, dt_s = 0.0;
  std::size_t count = 0;
};

UniformWindow uniform_window(const std::vector<double>& t, const ReflectionArgs& a, const char* what) {
  const double from_s = std::max(a.from_s, t.front());
  const double to_s = a.to_s > 0.0 ? std::min(a.to_s, t.back()) : t.back();
  std::vector<double> steps;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] > from_s && t[i] <= to_s) steps.push_back(t[i] - t[i - 1]);
  if (steps.size() < 64) throw std::invalid_argument(std::string("the window holds fewer than 64 ") + what);
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  const double dt = steps[steps.size() / 2];
  return {from_s, dt, static_cast<std::size_t>(std::floor((to_s - from_s) / dt + 1e-9)) + 1};
}

// What a Welch analysis on that window used (Hann taper, half overlap).
nlohmann::json welch_json(const UniformWindow& w, std::size_t segment_samples, std::size_t segments, double df_hz) {
  return {{"window_s", {w.from_s, w.from_s + static_cast<double>(w.count - 1) * w.dt_s}},
          {"resampled_step_s", w.dt_s},
          {"segment_samples", segment_samples},
          {"segment_s", static_cast<double>(segment_samples) * w.dt_s},
          {"segments", segments},
          {"overlap", 0.5},
          {"taper", "hann"},
          {"frequency_resolution_hz", df_hz}};
}

// --spectral: the records resampled onto the median step of the window's samples, separated per
// frequency; the spectrum goes to reflection_spectrum.csv, the bulk figures into the JSON.
nlohmann::json analyse_spectral(const ReflectionArgs& a) {
  namespace fs = std::filesystem;
  const fs::path dir = a.run_dir;
  const scene::Scene s = scene::load_scene((dir / "scene.yaml").string());
  const io::TimeSeries series = io::read_csv_time_series(dir / "probes.csv");
  const Gauges g = gauges_of(s, a.gauges);
  const std::vector<double>& t = series.t_s;
  const UniformWindow w = uniform_window(t, a, "samples");
  const double from_s = w.from_s, dt = w.dt_s;
  const std::size_t count = w.count;
  std::vector<std::vector<double>> eta;
  for (const auto& n : g.names) eta.push_back(wavemaker::resample_uniform(t, series.column(n + "_m"), from_s, dt, count));
  wavemaker::SpectralSeparationOptions o;
  o.depth_m = a.depth_m > 0.0 ? a.depth_m : scene::still_water_depth_m(s);
  o.gravity_m_s2 = s.physics.gravity_m_s2;
  o.segment_s = a.segment_s;
  if (a.band_hz.size() == 2) o.band_lo_hz = a.band_hz[0], o.band_hi_hz = a.band_hz[1];
  const wavemaker::SpectralSeparation r = wavemaker::separate_spectra(g.x_m, eta, dt, o);

  std::string csv = "f_hz,S_incident_m2_per_hz,S_reflected_m2_per_hz,R,singular\n";
  for (const auto& b : r.bins)
    csv += fmt::format("{},{},{},{},{}\n", b.f_hz, b.s_incident_m2_per_hz, b.s_reflected_m2_per_hz, b.reflection,
                       b.singular ? 1 : 0);
  run::write_file_atomically(dir / "reflection_spectrum.csv", csv);
  nlohmann::json gauges = nlohmann::json::array();
  for (std::size_t i = 0; i < g.names.size(); ++i) gauges.push_back({{"name", g.names[i]}, {"x_m", g.x_m[i]}});
  nlohmann::json result = welch_json(w, r.segment_samples, r.segments, r.df_hz);
  result.update({{"method", g.names.size() == 2 ? "goda_suzuki_per_frequency" : "least_squares_mansard_funke_per_frequency"},
          {"depth_m", o.depth_m},
          {"band_hz", {r.band_lo_hz, r.band_hi_hz}},
          {"singular_bins_in_band", r.singular_bins_in_band},
          {"gauges", gauges},
          {"incident", waves_json(r.incident)},
          {"reflected", waves_json(r.reflected)},
          {"bulk_reflection_coefficient", r.bulk_reflection},
          {"spectrum_csv", "reflection_spectrum.csv"}});
  return result;
}

// --absorber: the exchange record's gauge (the one fluid.* column) and paddle displacement resampled
// onto their median step, the target displacement from the scene's generation signal at the same
// times, R(f) per bin, and the design's analytic |R| (continuous and with the hold at that step).
nlohmann::json analyse_absorber(const ReflectionArgs& a) {
  namespace fs = std::filesystem;
  const fs::path dir = a.run_dir;
  const scene::Scene s = scene::load_scene((dir / "scene.yaml").string());
  if (!s.controller) throw std::invalid_argument("the run's scene has no built-in controller to analyse");
  const auto& c = *s.controller;
  if (c.absorption.filter == "none") throw std::invalid_argument("the run's controller does not absorb (filter none)");
  const io::TimeSeries series = io::read_csv_time_series(dir / "exchange.csv");
  std::string gauge;
  for (const auto& n : series.names)
    if (n.rfind("fluid.", 0) == 0) gauge = n;
  if (gauge.empty()) throw std::invalid_argument("exchange.csv has no fluid.* column (the paddle gauge)");
  const std::vector<double>& t = series.t_s;
  const UniformWindow w = uniform_window(t, a, "exchange rows");
  const double from_s = w.from_s, dt = w.dt_s;
  const std::size_t count = w.count;
  const std::vector<double> eta = wavemaker::resample_uniform(t, series.column(gauge), from_s, dt, count);
  const std::vector<double> x = wavemaker::resample_uniform(t, series.column("controller.paddle_x_m"), from_s, dt, count);
  const auto signal = wavemaker::make_generation_signal(c.generation, {c.depth_m, c.gauge_distance_m, c.gravity_m_per_s2});
  std::vector<double> x_target(count);
  for (std::size_t i = 0; i < count; ++i) x_target[i] = signal->at(from_s + static_cast<double>(i) * dt).position_m;

  wavemaker::AbsorberReflectionOptions o;
  o.depth_m = c.depth_m;
  o.gauge_distance_m = c.gauge_distance_m;
  o.gravity_m_s2 = c.gravity_m_per_s2;
  o.segment_s = a.segment_s;
  const bool regular = c.generation.signal == "regular" || c.generation.signal == "regular_second_order";
  const bool spectrum = c.generation.signal == "jonswap" || c.generation.signal == "pierson_moskowitz";
  if (a.band_hz.size() == 2) {
    o.band_lo_hz = a.band_hz[0];
    o.band_hi_hz = a.band_hz[1];
  } else if (spectrum) {  // the generated band, as the signal builds it (default 0.5-3 f_p)
    const double tp = c.generation.peak_period_s;
    o.band_lo_hz = std::isnan(c.generation.min_frequency_hz) ? 0.5 / tp : c.generation.min_frequency_hz;
    o.band_hi_hz = std::isnan(c.generation.max_frequency_hz) ? 3.0 / tp : c.generation.max_frequency_hz;
  }
  const wavemaker::AbsorberReflection r = wavemaker::absorber_reflection(eta, x, x_target, dt, o);

  const wavemaker::PistonController design(wavemaker::without_generation(c));
  std::string csv = "f_hz,kh,S_incoming_m2_per_hz,S_outgoing_m2_per_hz,R,R_analytic_with_hold,R_analytic_continuous,singular\n";
  double m_in = 0.0, m_analytic = 0.0, worst_difference = 0.0;
  for (const auto& b : r.bins) {
    const double omega = 2.0 * std::numbers::pi * b.f_hz;
    const double held = wavemaker::analytic_reflection(design, omega, dt);
    const double continuous = wavemaker::analytic_reflection(design, omega, 0.0);
    csv += fmt::format("{},{},{},{},{},{},{},{}\n", b.f_hz, b.kh, b.s_incoming_m2_per_hz, b.s_outgoing_m2_per_hz,
                       b.reflection, held, continuous, b.singular ? 1 : 0);
    if (!b.in_bulk) continue;
    m_in += b.s_incoming_m2_per_hz;
    m_analytic += b.s_incoming_m2_per_hz * held * held;
    worst_difference = std::max(worst_difference, std::abs(b.reflection - held));
  }
  run::write_file_atomically(dir / "absorber_reflection.csv", csv);
  // The paddle over the window: its largest one-period running mean (the drift; the period is the
  // wave's, or the spectrum's peak), its largest displacement, against the signal's nominal stroke.
  const double period_s = regular ? c.generation.period_s : c.generation.peak_period_s;
  // For a spectrum the one-period mean still passes most of its longest components (a 0.5 f_p one by
  // 64 %); the mean over ten peak periods passes at most 6 % of anything in the generated band.
  const auto largest_running_mean = [&](double window_s) {
    double largest = 0.0;
    if (!(std::isfinite(window_s) && window_s > 0.0)) return largest;
    const auto span = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(window_s / dt)));
    double sum = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      sum += x[i];
      if (i >= span) sum -= x[i - span];
      if (i + 1 >= span) largest = std::max(largest, std::abs(sum / static_cast<double>(span)));
    }
    return largest;
  };
  double largest_x = 0.0;
  for (double v : x) largest_x = std::max(largest_x, std::abs(v));
  nlohmann::json paddle{{"running_mean_period_s", period_s},
                        {"largest_running_mean_m", largest_running_mean(period_s)},
                        {"largest_mean_over_10_periods_m", largest_running_mean(10.0 * period_s)},
                        {"largest_displacement_m", largest_x},
                        {"nominal_stroke_m", signal->nominal_stroke_m()}};
  if (std::isfinite(c.limits.max_displacement_m)) paddle["stroke_limit_m"] = c.limits.max_displacement_m;
  nlohmann::json target{{"signal", c.generation.signal}, {"period_s", period_s}};
  if (regular) target["height_m"] = c.generation.height_m;
  else if (std::isfinite(c.generation.significant_height_m)) target["significant_height_m"] = c.generation.significant_height_m;
  nlohmann::json result = welch_json(w, r.segment_samples, r.segments, r.df_hz);
  result.update({
      {"target", target},
      {"paddle", paddle},
      {"method", "paddle gauge and paddle displacement against the generation signal, per frequency"},
      {"gauge", gauge},
      {"depth_m", c.depth_m},
      {"gauge_distance_m", c.gauge_distance_m},
      {"bulk_band_hz", {r.bulk_lo_hz, r.bulk_hi_hz}},
      {"bulk_threshold_of_peak", o.bulk_threshold},
      {"bulk_search_band_hz", {o.band_lo_hz, o.band_hi_hz}},
      {"bulk_reflection_coefficient", r.bulk_reflection},
      {"bulk_reflection_analytic_with_hold", m_in > 0.0 ? std::sqrt(m_analytic / m_in) : 0.0},
      {"largest_difference_from_analytic_in_band", worst_difference},
      {"spectrum_csv", "absorber_reflection.csv"}});
  run::write_file_atomically(dir / "absorber_reflection.json", result.dump(2) + "\n");
  return result;
}

}  // namespace

void register_reflection_command(CLI::App& app) {
  auto a = std::make_shared<ReflectionArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reflection", "Separate incident and reflected waves at a run's gauges (writes reflection.json)");
  cmd->add_option("run_dir", a->run_dir, "folder of a finished or running `flume run`")->required();
  cmd->add_option("--period-s", a->period_s, "wave period T [s] (regular waves; not with --spectral)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--spectral", a->spectral,
                "irregular waves: incident and reflected spectra per frequency (reflection_spectrum.csv/.png)");
  cmd->add_flag("--absorber", a->absorber,
                "the absorbing paddle's own R(f) from the exchange record and the generation signal, beside the "
                "design's analytic |R| (absorber_reflection.csv/.json)");
  cmd->add_option("--segment-s", a->segment_s,
                  "--spectral: segment length [s] (default: the largest power of two of samples within a quarter "
                  "of the window); Hann taper, half overlap")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--band-hz", a->band_hz,
                  "--spectral, --absorber: LO,HI band of the bulk figures [Hz] (default: f_p/2 to 3 f_p; --absorber "
                  "with a regular wave: every bin)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--plot-script", a->plot_script, "--spectral: path of plot_reflection_spectrum.py (default: found as flume controller finds its script)");
  cmd->add_option("--depth-m", a->depth_m, "still-water depth [m] (default: the scene's, linear.depth_m or physics.equation_of_state.depth_ref_m)");
  cmd->add_option("--gauges", a->gauges, "surface_elevation probes to use (default: all)")->delimiter(',');
  cmd->add_option("--from-s", a->from_s, "start of the analysis window [s]");
  cmd->add_option("--to-s", a->to_s, "end of the window [s] (default: end of the record)");
  cmd->callback([a] {
    try {
      if (a->absorber) {
        if (a->spectral || a->period_s > 0.0)
          throw std::invalid_argument("--absorber stands alone (not with --spectral or --period-s)");
        std::cout << analyse_absorber(*a).dump(2) << "\n";
        set_exit_code(0);
        return;
      }
      if (a->spectral == (a->period_s > 0.0))
        throw std::invalid_argument("expected either --period-s T (regular waves) or --spectral (irregular)");
      const nlohmann::json result = a->spectral ? analyse_spectral(*a) : analyse(*a);
      run::write_file_atomically(std::filesystem::path(a->run_dir) / "reflection.json",
                                 result.dump(2) + "\n");
      std::cout << result.dump(2) << "\n";
      set_exit_code(0);
      if (!a->spectral) return;
      const auto script = find_script("plot_reflection_spectrum.py", a->plot_script);
      if (script.empty()) {
        std::cerr << "flume reflection: scripts/plot_reflection_spectrum.py was not found (give --plot-script PATH); "
                     "no PNG\n";
        set_exit_code(3);
        return;
      }
      const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + a->run_dir + "'";
      if (std::system(cmd.c_str()) != 0) {
        std::cerr << "flume reflection: the plot script failed: " << cmd << "\n";
        set_exit_code(3);
      }
    } catch (const scene::SceneError& e) {
      std::cerr << "flume reflection: " << e.what() << "\n";
      set_exit_code(2);
    } catch (const std::exception& e) {
      std::cerr << "flume reflection: " << a->run_dir << ": " << e.what() << "\n";
      set_exit_code(1);
    }
  });
}

}  // namespace coflume::app
