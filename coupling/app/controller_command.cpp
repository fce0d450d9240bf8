// `flume controller --depth-m h [controller options] --out DIR`: the absorption design tool. For one
// controller configuration it writes
//   DIR/controller_analytic.csv  kh grid 0.05..3: |R| (continuous loop and with the coupling hold at the
//                                chosen communication step), G/K and the ideal gain's magnitude/phase
//   DIR/controller_measured.csv  |R| measured with a packet in the modal flume surrogate vs predicted
//   DIR/controller.png           |R| vs kh, and gain magnitude and phase against the ideal
//   DIR/controller_spectral.json with --jonswap-tp-s: the spectrum-weighted K_r for that sea
//   DIR/controller_drift.json    the paddle's largest mean excursion under a constant 1 mm gauge
//                                bias (run_held_bias_drift: the controller alone, the worst case)
// (wavemaker/absorption_experiment.hpp; plotted by scripts/plot_controller.py with /usr/bin/python3).
#include "coupling/app/commands.hpp"
#include "wavemaker/absorption_experiment.hpp"
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/reflection_coefficient.hpp"
#include "wavemaker/wave_spectrum.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <unistd.h>

namespace coflume::app {

namespace {

// Dense analytic grid.
constexpr double kAnalyticKhMin = 0.05, kAnalyticKhMax = 3.0;
constexpr int kAnalyticPoints = 120;

struct ControllerOptions {
  wavemaker::PistonControllerConfig config;
  std::string numerator, denominator;
  double steps_per_period = 100.0;
  double kh_min = 0.3, kh_max = 2.0;
  int kh_count = 8;
  double modes_per_depth = wavemaker::PacketExperimentConfig{}.modes_per_depth;
  bool skip_surrogate = false;
  std::string out_dir;
  std::string plot_script;
  double jonswap_tp_s = 0.0;      // > 0: report the spectrum-weighted reflection for this sea
  double jonswap_gamma = 3.3;
};

std::vector<double> parse_list(const std::string& text, const char* option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (item.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw std::invalid_argument(std::string(option) + ": '" + item + "' is not a number (expected comma-separated coefficients)");
    }
  }
  return v;
}

void run_controller(ControllerOptions o) {
  try {
    auto& cfg = o.config;
    if (!o.numerator.empty()) cfg.absorption.user_numerator = parse_list(o.numerator, "--numerator");
    if (!o.denominator.empty()) cfg.absorption.user_denominator = parse_list(o.denominator, "--denominator");
    if (!(o.kh_min > 0.0 && o.kh_max > o.kh_min)) throw std::invalid_argument("--kh-min must be > 0 and below --kh-max");
    if (o.kh_count < 1) throw std::invalid_argument("--kh-count must be >= 1");
    if (!(o.steps_per_period >= 4.0)) throw std::invalid_argument("--steps-per-period must be >= 4");
    cfg.generation = wavemaker::GenerationConfig{};
    cfg.generation.signal = "none";
    const wavemaker::PistonController ctrl(cfg);  // validates the whole configuration
    std::filesystem::create_directories(o.out_dir);
    const double d = cfg.depth_m, g = cfg.gravity_m_per_s2, k_gain = std::sqrt(g / d);

    const auto analytic_path = std::filesystem::path(o.out_dir) / "controller_analytic.csv";
    std::ofstream an(analytic_path);
    if (!an) throw std::runtime_error("cannot write " + analytic_path.string());
    an << "kh,omega_rad_per_s,period_s,R_continuous,R_with_hold,gain_magnitude_over_K,gain_phase_deg,"
          "ideal_magnitude_over_K,ideal_phase_deg\n";
    for (int j = 0; j < kAnalyticPoints; ++j) {
      const double kh = kAnalyticKhMin + (kAnalyticKhMax - kAnalyticKhMin) * j / (kAnalyticPoints - 1);
      const double w = wavemaker::angular_frequency_rad_per_s(kh / d, d, g);
      const double period = 2.0 * std::numbers::pi / w;
      const auto site = wavemaker::paddle_gauge_site(w, d, cfg.gauge_distance_m, 400, g);
      const std::complex<double> gain = ctrl.loop_gain(w);
      const std::complex<double> ideal = wavemaker::ideal_absorption_gain(site);
      an << fmt::format("{:.6f},{:.10g},{:.10g},{:.8f},{:.8f},{:.8f},{:.6f},{:.8f},{:.6f}\n", kh, w, period,
                        wavemaker::analytic_reflection(ctrl, w, 0.0),
                        wavemaker::analytic_reflection(ctrl, w, period / o.steps_per_period),
                        std::abs(gain) / k_gain, std::arg(gain) * 180.0 / std::numbers::pi,
                        std::abs(ideal) / k_gain, std::arg(ideal) * 180.0 / std::numbers::pi);
    }
    an.close();

    if (o.jonswap_tp_s > 0.0) {
      // The design's bulk K_r for a JONSWAP sea (wavemaker::spectrum_weighted_reflection).
      const wavemaker::SpectralBand band;
      const double step_s = o.jonswap_tp_s / o.steps_per_period;
      const auto kr = [&](double step) {
        return wavemaker::spectrum_weighted_reflection(
            [&](double f) { return wavemaker::analytic_reflection(ctrl, 2.0 * std::numbers::pi * f, step); },
            o.jonswap_tp_s, o.jonswap_gamma, band);
      };
      const double continuous = kr(0.0), held = kr(step_s);
      const auto path = std::filesystem::path(o.out_dir) / "controller_spectral.json";
      std::ofstream js(path);
      if (!js) throw std::runtime_error("cannot write " + path.string());
      js << fmt::format("{{\n  \"jonswap_peak_period_s\": {},\n  \"jonswap_gamma\": {},\n  \"band_hz\": [{}, {}],\n"
                        "  \"step_s\": {},\n  \"K_r_continuous\": {:.8f},\n  \"K_r_with_hold\": {:.8f}\n}}\n",
                        o.jonswap_tp_s, o.jonswap_gamma, band.lo_over_fp / o.jonswap_tp_s,
                        band.hi_over_fp / o.jonswap_tp_s, step_s, continuous, held);
      std::cout << fmt::format("JONSWAP T_p = {} s, gamma = {}: spectrum-weighted K_r {:.5f} (continuous), {:.5f} "
                               "(with the coupling hold at T_p/{})\n",
                               o.jonswap_tp_s, o.jonswap_gamma, continuous, held, o.steps_per_period);
    }

    {
      // The drift a gauge bias causes (wavemaker::run_held_bias_drift), per mm of bias.
      constexpr double bias_m = 1e-3;
      const auto drift = wavemaker::run_held_bias_drift(cfg, bias_m, 0.05);
      const auto path = std::filesystem::path(o.out_dir) / "controller_drift.json";
      std::ofstream js(path);
      if (!js) throw std::runtime_error("cannot write " + path.string());
      js << fmt::format("{{\n  \"drift_method\": \"{}\",\n  \"bias_m\": {},\n  \"step_s\": {},\n  \"duration_s\": {},\n"
                        "  \"peak_excursion_m\": {:.8f},\n  \"peak_time_s\": {:.3f},\n  \"end_position_m\": {:.8f}\n}}\n",
                        cfg.drift.method, bias_m, drift.step_s, drift.duration_s, drift.peak_m, drift.peak_time_s,
                        drift.end_m);
      if (cfg.drift.method == "none") {
        std::cout << fmt::format("a 1 mm gauge bias moves the paddle's mean without bound ({:.1f} mm after {:.0f} s; "
                                 "no drift correction)\n",
                                 drift.end_m * 1e3, drift.duration_s);
      } else {
        std::cout << fmt::format("a 1 mm gauge bias moves the paddle's mean up to {:.1f} mm (at {:.1f} s; {:.1f} mm "
                                 "after {:.0f} s; the controller alone, the worst case)\n",
                                 drift.peak_m * 1e3, drift.peak_time_s, drift.end_m * 1e3, drift.duration_s);
      }
    }

    const auto measured_path = std::filesystem::path(o.out_dir) / "controller_measured.csv";
    std::ofstream me(measured_path);
    if (!me) throw std::runtime_error("cannot write " + measured_path.string());
    me << "kh,period_s,step_s,R_measured,R_predicted,R_carrier_with_hold,R_carrier_continuous,flume_length_m,modes,"
          "diverged_at_s\n";
    int diverged = 0;
    if (!o.skip_surrogate) {
      for (int j = 0; j < o.kh_count; ++j) {
        const double kh = (o.kh_count == 1) ? o.kh_min : o.kh_min + (o.kh_max - o.kh_min) * j / (o.kh_count - 1);
        wavemaker::PacketExperimentConfig ex;
        ex.kh = kh;
        ex.steps_per_period = o.steps_per_period;
        ex.modes_per_depth = o.modes_per_depth;
        const auto r = wavemaker::run_packet_absorption(cfg, ex);
        me << fmt::format("{:.6f},{:.8g},{:.8g},{:.8f},{:.8f},{:.8f},{:.8f},{:.4f},{},{}\n", r.kh, r.period_s, r.step_s,
                          r.measured, r.predicted, r.predicted_carrier, r.continuous_carrier, r.flume_length_m, r.mode_count,
                          r.diverged ? fmt::format("{:.4f}", r.diverged_at_s) : std::string());
        if (r.diverged) {
          ++diverged;
          std::cout << fmt::format("kh {:.3f}: UNSTABLE: the sampled loop diverges at this step (the packet's energy "
                                   "grew past {:g} times its own by t = {:.2f} s; predicted |R| {:.5f})\n",
                                   r.kh, wavemaker::kDivergedEnergyRatio, r.diverged_at_s, r.predicted);
        } else {
          std::cout << fmt::format("kh {:.3f}: |R| measured {:.5f}, predicted {:.5f}\n", r.kh, r.measured, r.predicted);
        }
      }
    }
    me.close();
    if (diverged > 0) {
      std::cout << fmt::format("{} of {} packets diverged: this design is unstable with a communication step of "
                               "T/{:g}; the analytic |R| does not hold for it there\n",
                               diverged, o.kh_count, o.steps_per_period);
    }

    const auto script = find_script("plot_controller.py", o.plot_script);
    if (script.empty()) {
      std::cerr << "flume controller: CSVs written to " << o.out_dir
                << " but scripts/plot_controller.py was not found (give --plot-script PATH); no PNG\n";
      set_exit_code(3);
      return;
    }
    const std::string title = fmt::format("{} (order {}), drift {}, h = {} m, x_g = {} m, dt = T/{}", cfg.absorption.filter,
                                          cfg.absorption.rational_fit_order, cfg.drift.method, d, cfg.gauge_distance_m,
                                          o.steps_per_period);
    const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + o.out_dir + "' '" + title + "'";
    if (std::system(cmd.c_str()) != 0) {
      std::cerr << "flume controller: CSVs written to " << o.out_dir << " but the plot command failed: " << cmd << "\n";
      set_exit_code(3);
      return;
    }
    std::cout << "wrote " << analytic_path.string() << ", " << measured_path.string() << ", "
              << (std::filesystem::path(o.out_dir) / "controller.png").string() << "\n";
    set_exit_code(0);
  } catch (const std::exception& e) {
    std::cerr << "flume controller: " << e.what() << "\n";
    set_exit_code(2);
  }
}

}  // namespace

void register_controller_command(CLI::App& app) {
  auto o = std::make_shared<ControllerOptions>();
  auto& c = o->config;
  CLI::App* sub = app.add_subcommand("controller", "Absorption design tool: |R| vs kh analytically and in the modal flume, CSV + PNG");
  sub->add_option("--depth-m", c.depth_m, "still-water depth at the paddle [m]")->required();
  sub->add_option("--out", o->out_dir, "output folder")->required();
  sub->add_option("--gravity-m-per-s2", c.gravity_m_per_s2, "gravity [m/s^2] (default 9.81)");
  sub->add_option("--gauge-distance-m", c.gauge_distance_m, "absorption gauge distance in front of the paddle [m] (default 0)");
  sub->add_option("--filter", c.absorption.filter, "none | shallow_water_gain | rational_fit | user_rational (default rational_fit)");
  sub->add_option("--rational-fit-order", c.absorption.rational_fit_order, "rational_fit order 1, 2 or 4 (default 1)");
  sub->add_option("--numerator", o->numerator, "user_rational N(s~) coefficients, ascending, comma-separated");
  sub->add_option("--denominator", o->denominator, "user_rational D(s~) coefficients, ascending, comma-separated");
  sub->add_flag("--compensate-gauge-distance", c.absorption.compensate_gauge_distance, "append the Pade gauge-delay compensation");
  sub->add_option("--drift", c.drift.method, "pi_position_loop | leaky_integrator | event_return | none (default pi_position_loop)");
  sub->add_option("--corner-period-s", c.drift.corner_period_s, "PI corner period [s] (default 50)");
  sub->add_option("--corner-frequency-rad-per-s", c.drift.corner_frequency_rad_per_s, "PI corner frequency [rad/s] (overrides the period)");
  sub->add_option("--damping-ratio", c.drift.damping_ratio, "PI damping ratio (default 0.7071)");
  sub->add_option("--time-constant-s", c.drift.time_constant_s, "leaky integrator tau_d [s] (default 30)");
  sub->add_option("--fold-period-s", c.drift.fold_period_s,
                  "fold the drift loop into the absorption filter at this period [s] (default 0 = off)");
  sub->add_option("--solver", c.solver.method, "cvode | arkode_explicit (default cvode)");
  sub->add_option("--steps-per-period", o->steps_per_period, "communication step T / N (default 100)");
  sub->add_option("--kh-min", o->kh_min, "smallest kh measured in the surrogate (default 0.3)");
  sub->add_option("--kh-max", o->kh_max, "largest kh measured (default 2)");
  sub->add_option("--kh-count", o->kh_count, "kh values measured (default 8)");
  sub->add_option("--modes-per-depth", o->modes_per_depth, "surrogate kappa_max d (default 200; at 100 a folded order-4 design's packets diverge at any step, docs/wavemaker.md section 8)");
  sub->add_flag("--skip-surrogate", o->skip_surrogate, "analytic curves only");
  sub->add_option("--jonswap-tp-s", o->jonswap_tp_s,
                  "also report the design's spectrum-weighted K_r = sqrt(int |R|^2 S df / int S df) for a "
                  "JONSWAP sea of this peak period over 0.5-3 f_p (DIR/controller_spectral.json)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--jonswap-gamma", o->jonswap_gamma, "JONSWAP peak enhancement (default 3.3)")
      ->check(CLI::Range(1.0, 10.0));
  sub->add_option("--plot-script", o->plot_script, "path of plot_controller.py (default: ./scripts, beside the executable, the installed share/coflume/scripts, then the source tree's scripts)");
  sub->callback([o]() { run_controller(*o); });
}

}  // namespace coflume::app
