#include "coupling/run/scene_summary.hpp"

#include "coupling/scene/hybrid_cut.hpp"
#include "sph/core/rate_evaluation.hpp"
#include "sph/fluid.hpp"
#include "sph/setup/particle_estimate.hpp"
#include "wavemaker/absorption_experiment.hpp"
#include "wavemaker/linear_far_field.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace coflume::run {

namespace {
// Whole-step throughput of the predictor-corrector on one core at the seed resolution, as measured
// by `./build/bench/sph_step_bench` (docs/performance_sph.md; measured 3.5-3.7 M per CPU-second
// with the AVX-512 lanes, 2.4 M with the AVX2 lanes). The estimate takes the figure of the lanes this
// CPU runs (sph::fastest_lane_width) and assumes perfect scaling over threads; small scenes and the
// optional passes (gradient correction) run slower.
constexpr double kAvx512ParticleStepsPerSecondPerCore = 3.5e6;
constexpr double kAvx2ParticleStepsPerSecondPerCore = 2.4e6;
}  // namespace

SceneSummary summarise_scene(const scene::Scene& scene, int threads, TimingBudget timing) {
  SceneSummary s;
  sph::FluidSetup setup = scene::build_fluid_setup(scene);
  for (const auto& p : setup.particles) {
    if (p.role == sph::ParticleRole::fluid) ++s.fluid_particles;
    if (p.role == sph::ParticleRole::wall) ++s.wall_particles;
    if (p.role == sph::ParticleRole::paddle) ++s.paddle_particles;
  }
  s.threads = threads > 0 ? threads : omp_get_max_threads();
  setup.physics.threads = s.threads;
  // The summary needs the built state only: a Fluid built with physics.settle_s would step that long
  // first (1 s of a 44k-particle scene took over 10 min on a loaded machine), so check builds it
  // unsettled and counts the settling in the estimate instead.
  const double settle_s = setup.physics.settle_s;
  setup.physics.settle_s = 0.0;
  sph::Fluid fluid(std::move(setup));
  s.active_physics = fluid.active_physics();
  s.smoothing_length_m = fluid.smoothing_length_m();
  s.initial_dt_s = fluid.stable_time_step();
  s.estimated_steps = (scene.end_time_s + settle_s) / s.initial_dt_s;
  s.memory_bytes = fluid.memory_bytes();
  const sph::LaneWidth lanes = sph::fastest_lane_width();
  const bool avx512 = lanes == sph::LaneWidth::avx512;
  s.lanes = sph::lane_width_name(lanes);
  s.assumed_particle_steps_per_s =
      (avx512 ? kAvx512ParticleStepsPerSecondPerCore : kAvx2ParticleStepsPerSecondPerCore) * s.threads;
  const double particles =
      static_cast<double>(s.fluid_particles + s.wall_particles + s.paddle_particles);
  if (timing.max_steps > 0) {
    // This scene's physics, particle count and thread count on this machine (the paddle at rest):
    // the benchmark figure is one physics on one machine, and these VMs differ by 2-3x.
    try {
      fluid.step(fluid.stable_time_step());   // first step: caches, lazy allocations
      const double start = omp_get_wtime();
      double elapsed = 0.0;
      while (s.timed_steps < 2 || (s.timed_steps < timing.max_steps && elapsed < timing.wall_s)) {
        fluid.step(fluid.stable_time_step());
        ++s.timed_steps;
        elapsed = omp_get_wtime() - start;
      }
      if (elapsed > 0.0 && particles > 0.0) s.assumed_particle_steps_per_s = particles * s.timed_steps / elapsed;
      else s.timed_steps = 0;   // nothing measurable: keep the benchmark figure
    } catch (const std::exception& e) {
      // A monitor that trips in the first steps is the run's business; the estimate falls back.
      s.timed_steps = 0;
      s.timing_note = e.what();
    }
  }
  s.estimated_wall_s = particles > 0.0 ? s.estimated_steps * particles / s.assumed_particle_steps_per_s : 0.0;
  if (scene.fluid == "hybrid") {
    const scene::Scene whole = scene::whole_flume_scene(scene);
    // Built (an exact count) when the estimate is modest; a whole flume too large to build is estimated.
    const double estimate = sph::estimate_particles(whole.geometry, whole.d0_m, whole.physics).total();
    s.whole_flume_estimated = estimate > kWholeFlumeBuildLimit;
    s.whole_flume_particles =
        s.whole_flume_estimated ? estimate : static_cast<double>(scene::build_fluid_setup(whole).particles.size());
    std::tie(s.far_field_modes, s.face_model_modes) =
        wavemaker::LinearFarField::mode_counts(scene::far_field_config(scene));
  }
  return s;
}

namespace {

// The shortest period the scene's controller generates: a regular wave's, a spectrum's highest component
// (default 3 f_p); NaN without a built-in controller or for a paddle file.
double shortest_generated_period_s(const scene::Scene& scene) {
  if (!scene.controller) return std::numeric_limits<double>::quiet_NaN();
  const auto& g = scene.controller->generation;
  if (g.signal == "regular") return g.period_s;
  if (g.signal == "regular_second_order") return 0.5 * g.period_s;  // its second harmonic
  if (g.signal == "jonswap" || g.signal == "pierson_moskowitz")
    return std::isfinite(g.max_frequency_hz) ? 1.0 / g.max_frequency_hz : g.peak_period_s / 3.0;
  return std::numeric_limits<double>::quiet_NaN();
}

// The communication step where the scene fixes it (coupling.step_s, or the modal flume's
// linear_flume.max_step_s, which it follows); NaN where the loop follows the SPH fluid's own step.
double fixed_loop_step_s(const scene::Scene& scene) {
  if (scene.coupling.communication_step == "fixed") return scene.coupling.step_s;
  if (scene.fluid == "linear") return scene.linear.max_step_s;
  return std::numeric_limits<double>::quiet_NaN();
}

// The shortest wave an SPH fluid is taken to carry, in particle spacings: an assumed limit, where a
// wave spans 4-8 smoothing lengths (h = 1.3-2.3 d0 in the shipped scenes) and a few particles carry
// each half of its orbit; not measured (the wave-decay study's waves are 200 d0 long).
constexpr double kShortestSphWavelengthD0 = 10.0;

// What check_amplification scans for the scene: the paddle's distance to the far end of the water
// (the modal flume's length; the fills' largest x less the real paddle's rest position for SPH and
// the hybrid), up to the shortest wave the fluid carries (the modal flume's top mode; 10 d0 for SPH; the
// lower of the far field's top mode and that for the hybrid), the loop sampled at its fixed step.
std::optional<wavemaker::FlumeExtent> flume_extent(const scene::Scene& scene) {
  wavemaker::FlumeExtent e;
  const double step = fixed_loop_step_s(scene);
  e.step_s = std::isfinite(step) ? step : 0.0;
  const double g = scene.controller->gravity_m_per_s2, d = scene.controller->depth_m;
  if (!(d > 0.0)) return std::nullopt;
  std::vector<double> k_max;
  if (scene.fluid == "linear") {
    e.length_m = scene.linear.length_m;
    k_max.push_back(scene.linear.mode_count * std::numbers::pi / scene.linear.length_m);
  } else {
    double x_end = -std::numeric_limits<double>::infinity();
    for (const auto& fill : scene.geometry.fills)
      for (const auto& v : fill.polygon) x_end = std::max(x_end, v.x());
    e.length_m = x_end - scene.geometry.paddle.rest_x_m;
    k_max.push_back(2.0 * std::numbers::pi / (kShortestSphWavelengthD0 * scene.d0_m));
    if (scene.fluid == "hybrid") {
      // The near field's paddle is the inlet, interface_x_m in front of the real one.
      e.length_m += scene.hybrid.interface_x_m;
      k_max.push_back(scene.hybrid.modes_per_depth / scene.hybrid.far_depth_m);
    }
  }
  const double k = *std::min_element(k_max.begin(), k_max.end());
  e.max_frequency_hz = wavemaker::angular_frequency_rad_per_s(k, d, g) / (2.0 * std::numbers::pi);
  if (!(e.length_m > 0.0) || !(e.max_frequency_hz > wavemaker::lowest_seiche_hz(d, e.length_m, g))) return std::nullopt;
  return e;
}

// A line when the absorber amplifies somewhere in that band (wavemaker::check_amplification), a
// warning when the run lasts longer than the e-fold time of the fastest-growing wave.
std::string amplification_lines(const scene::Scene& scene) {
  const auto extent = flume_extent(scene);
  if (!extent) return "";
  const auto a = wavemaker::check_amplification(*scene.controller, *extent);
  if (!a) return "";
  std::string out = fmt::format(
      "amplifies:      |R| > 1 at {:.3g}-{:.3g} Hz, up to {:.2f} at {:.3g} Hz (kh {:.3g}): with a reflecting "
      "structure {:.3g} m away a wave there grows e-fold every {:.0f} s unless the fluid damps it "
      "(analytic, scanned {:.3g}-{:.3g} Hz, docs/wavemaker.md)\n",
      a->f_lo_hz, a->f_hi_hz, a->reflection, a->f_hz, a->kh, extent->length_m, a->efold_time_s,
      wavemaker::lowest_seiche_hz(scene.controller->depth_m, extent->length_m, scene.controller->gravity_m_per_s2),
      extent->max_frequency_hz);
  if (scene.end_time_s > a->efold_time_s) {
    const double efolds = scene.end_time_s / a->efold_time_s;
    const std::string growth = efolds < 27.6 ? fmt::format("{:.2g} times", std::exp(efolds)) : "more than 1e12 times";
    out += fmt::format("WARNING:        the run ({:g} s) outlasts that e-fold time: in a flume that does not damp "
                       "{:.3g} Hz its amplitude there can grow {}\n",
                       scene.end_time_s, a->f_hz, growth);
  }
  return out;
}

// The controller line and, for an absorbing controller with a wave of known frequency, what its
// absorption gives at that wave (wavemaker::check_absorption) and a warning outside its band.
std::string controller_lines(const scene::Scene& scene) {
  if (!scene.controller) return "";
  const auto& c = *scene.controller;
  std::string out = fmt::format("controller:     generation {}, absorption {}, drift {}\n", c.generation.signal,
                                c.absorption.filter, c.drift.method);
  const auto check = wavemaker::check_absorption(c);
  if (!check) return out + amplification_lines(scene);
  const std::string kh = check->kh_lo == check->kh_hi ? fmt::format("kh {:.3g}", check->kh_lo)
                                                      : fmt::format("kh {:.3g}-{:.3g}", check->kh_lo, check->kh_hi);
  out += fmt::format("absorption:     |R| {} {:.1f} % at the wave's {}", check->kh_lo == check->kh_hi ? "=" : "<=",
                     100 * check->worst_reflection, kh);
  if (check->bulk_reflection >= 0.0) out += fmt::format(", spectrum-weighted K_r {:.1f} %", 100 * check->bulk_reflection);
  if (check->band) out += fmt::format("; |R| <= 5 % for kh {:.2f}-{:.2f}", check->band->lo, check->band->hi);
  out += " (analytic, continuous loop, docs/wavemaker.md)\n";
  if (!check->warning.empty()) out += "WARNING:        " + check->warning + "\n";
  return out + amplification_lines(scene);
}

// The sampled loop (the explicit coupling at a fixed communication step) measured by packet experiments
// in the modal flume (wavemaker::run_packet_absorption) at that step: at the generated wave's kh (both
// ends of a spectrum's band) and at kh 2, the top of the band the rational fits are made for. A packet
// is run where its period holds kMinMeasuredStepsPerPeriod to kMaxMeasuredStepsPerPeriod steps: at
// finer steps the loop is left as the continuous one (a packet would cost seconds); a step longer than
// T/4 is refused by the experiment and reported as too long.
constexpr double kMinMeasuredStepsPerPeriod = 4.0;
constexpr double kMaxMeasuredStepsPerPeriod = 2000.0;
constexpr double kSampledLoopTopKh = 2.0;

}  // namespace

std::string sampled_loop_lines(const scene::Scene& scene, bool measure) {
  if (!scene.controller || scene.controller->absorption.filter == "none") return "";
  const wavemaker::PistonControllerConfig& c = *scene.controller;
  const double step = fixed_loop_step_s(scene);
  if (!std::isfinite(step)) return "";   // the SPH fluid's own step: the continuous loop above
  const char* key = scene.coupling.communication_step == "fixed" ? "coupling.step_s" : "linear_flume.max_step_s";
  if (!measure) return fmt::format("sampled loop:   communication step {:g} s: not measured (--no-timing)\n", step);
  std::vector<double> khs;
  if (const auto check = wavemaker::check_absorption(c)) khs = {check->kh_lo, check->kh_hi};
  khs.push_back(kSampledLoopTopKh);
  std::sort(khs.begin(), khs.end());
  khs.erase(std::unique(khs.begin(), khs.end(), [](double a, double b) { return std::abs(a - b) < 1e-3; }),
            khs.end());
  std::vector<std::string> items;
  std::string warnings;
  int measured = 0;
  for (const double kh : khs) {
    const double omega = wavemaker::angular_frequency_rad_per_s(kh / c.depth_m, c.depth_m, c.gravity_m_per_s2);
    const double steps_per_period = 2.0 * std::numbers::pi / omega / step;
    const std::string at = fmt::format("kh {:.3g} (T/{:.0f})", kh, steps_per_period);
    if (steps_per_period > kMaxMeasuredStepsPerPeriod) {
      items.push_back(at + " not measured");
      continue;
    }
    if (steps_per_period < kMinMeasuredStepsPerPeriod) {
      items.push_back(at + " not measured");
      warnings += fmt::format("WARNING:        the communication step {:g} s is longer than T/{:g} at kh {:.3g}: the "
                              "sampled loop cannot follow that wave; shorten {}\n",
                              step, kMinMeasuredStepsPerPeriod, kh, key);
      continue;
    }
    wavemaker::PacketExperimentConfig e;
    e.kh = kh;
    e.steps_per_period = steps_per_period;
    try {
      const wavemaker::PacketExperimentResult r = wavemaker::run_packet_absorption(c, e);
      ++measured;
      if (r.diverged) {
        warnings += fmt::format("WARNING:        the sampled loop is unstable at the communication step {:g} s "
                                "(T/{:.0f} at kh {:.3g}): a packet's energy grew past {:.0e} times its own by t = "
                                "{:.1f} s in the modal flume; shorten {}\n",
                                step, steps_per_period, kh, wavemaker::kDivergedEnergyRatio, r.diverged_at_s, key);
        items.push_back(at + " unstable");
        continue;
      }
      if (r.measured > 1.0) {
        warnings += fmt::format("WARNING:        the sampled loop amplifies at the communication step {:g} s (T/{:.0f} "
                                "at kh {:.3g}): the packet came back with |R| = {:.2f}, more energy than it brought "
                                "(the continuous loop: {:.1f} %); shorten {}\n",
                                step, steps_per_period, kh, r.measured, 100 * r.continuous_carrier, key);
      }
      items.push_back(fmt::format("{} {:.1f} % ({:.1f} % predicted)", at, 100 * r.measured, 100 * r.predicted));
    } catch (const std::exception& ex) {
      items.push_back(at + " failed");
      warnings += fmt::format("WARNING:        the sampled loop's packet at kh {:.3g} failed: {}\n", kh, ex.what());
    }
  }
  if (measured == 0 && warnings.empty())
    return fmt::format("sampled loop:   communication step {:g} s: finer than T/{:.0f} at every kh checked, not "
                       "measured\n", step, kMaxMeasuredStepsPerPeriod);
  std::string list;
  for (const auto& item : items) list += (list.empty() ? "" : ", ") + item;
  return fmt::format("sampled loop:   |R| of packets in the modal flume (kappa_max d = {:g}) at the communication "
                     "step {:g} s: {}\n", wavemaker::PacketExperimentConfig{}.modes_per_depth, step, list) + warnings;
}

std::string format_linear_summary(const scene::Scene& scene, std::string_view sampled_loop) {
  const scene::LinearFlumeRequest& l = scene.linear;
  std::string out;
  out += fmt::format("scene:          {} ({})\n", scene.name, scene.source_file);
  out += fmt::format("fluid:          linear (modal flume surrogate): depth {:g} m, length {:g} m, {} modes, "
                     "end time {:g} s\n", l.depth_m, l.length_m, l.mode_count, scene.end_time_s);
  out += fmt::format("time step:      at most {:g} s -> at least {:.0f} communication steps\n", l.max_step_s,
                     std::ceil(scene.end_time_s / l.max_step_s));
  out += controller_lines(scene);
  out += sampled_loop;
  out += fmt::format("probes:         {}\n", scene.probes.size());
  for (const auto& p : scene.probes) out += fmt::format("  {} ({})\n", p.name, p.kind);
  return out;
}

std::string format_summary(const scene::Scene& scene, const SceneSummary& s, std::string_view sampled_loop) {
  std::string out;
  out += fmt::format("scene:          {} ({})\n", scene.name, scene.source_file);
  out += fmt::format("fluid:          {}, d0 = {:g} m, h = {:.5g} m, end time {:g} s\n", scene.fluid,
                     scene.d0_m, s.smoothing_length_m, scene.end_time_s);
  out += "active physics:";
  for (const auto& a : s.active_physics) out += " " + a;
  out += "\n";
  const std::size_t total = s.fluid_particles + s.wall_particles + s.paddle_particles;
  out += fmt::format("particles:      {} fluid, {} wall, {} paddle ({} in all)\n", s.fluid_particles,
                     s.wall_particles, s.paddle_particles, total);
  if (scene.fluid == "hybrid") {
    const auto& h = scene.hybrid;
    out += fmt::format("hybrid:         linear far field from the paddle to x_i = {:g} m (depth {:g} m, {} modes, face "
                       "model {} modes), SPH behind the inlet at x = {:g} m\n",
                       h.interface_x_m, h.far_depth_m, s.far_field_modes, s.face_model_modes,
                       scene.geometry.paddle.rest_x_m);
    out += fmt::format("                the whole flume in SPH: {}{:.0f} particles; the hybrid saves {:.0f} ({:.2f} times "
                       "fewer)\n", s.whole_flume_estimated ? "about " : "",
                       s.whole_flume_particles, s.whole_flume_particles - static_cast<double>(total),
                       total ? s.whole_flume_particles / static_cast<double>(total) : 0.0);
    if (h.inlet.absorber == "two_signal") {
      const wavemaker::TwoSignalInletConfig c = scene::two_signal_inlet_config(scene);
      out += fmt::format("inlet:          two_signal: elevation and flux {:g} m ({:.3g} d) in front of the inlet and behind "
                         "it in the far field, sampled every {:.3g} s, kernels {:.3g} s long, drift {}\n",
                         h.inlet_gauge_distance_m, h.inlet_gauge_distance_m / h.far_depth_m, c.absorber.sample_step_s,
                         c.absorber.kernel_duration_s, c.drift.method);
    } else {
      out += fmt::format("inlet:          filter ({}, gauge {:g} m in front of the inlet), drift {}\n",
                         h.inlet.absorption.filter, h.inlet_gauge_distance_m, h.inlet.drift.method);
    }
    if (const double t = shortest_generated_period_s(scene); h.inlet.absorber == "filter" && scene.coupling.communication_step == "fixed" &&
                                                             std::isfinite(t) && scene.coupling.step_s > t / 1000.0)
      out += fmt::format("WARNING:        coupling.step_s = {:g} s is longer than T/1000 of the shortest generated wave "
                         "(T = {:.3g} s): the hybrid inlet's explicit loop then adds to its |R| (5.5-7 % at T/100 "
                         "against 2.2-2.8 % at T/1000, docs/coupling.md)\n",
                         scene.coupling.step_s, t);
    out += fmt::format("far probes:     {}\n", h.far_probes.size());
    for (const auto& p : h.far_probes) out += fmt::format("  {} ({})\n", p.name, p.kind);
  }
  out += fmt::format("memory:         {:.1f} MB ({:.0f} bytes per particle)\n",
                     static_cast<double>(s.memory_bytes) / 1e6,
                     total ? static_cast<double>(s.memory_bytes) / static_cast<double>(total) : 0.0);
  out += fmt::format("time step:      {:.3g} s at the start -> about {:.0f} steps\n", s.initial_dt_s,
                     s.estimated_steps);
  if (s.timed_steps > 0) {
    out += fmt::format("run time:       about {:.0f} s on {} thread(s) ({:.2g} particle-steps/s measured "
                       "over {} steps of this scene here, {} lanes; the step shrinks once waves break, "
                       "so a run may take longer)\n",
                       s.estimated_wall_s, s.threads, s.assumed_particle_steps_per_s, s.timed_steps, s.lanes);
  } else {
    out += fmt::format("run time:       about {:.0f} s on {} thread(s) (assuming {:.2g} particle-steps/s "
                       "from bench/sph_step_bench: {:.2g} M per core with this CPU's {} lanes, perfect "
                       "scaling assumed; {})\n",
                       s.estimated_wall_s, s.threads, s.assumed_particle_steps_per_s,
                       s.assumed_particle_steps_per_s / s.threads / 1e6, s.lanes,
                       s.timing_note.empty() ? "not timed here" : "timing stopped: " + s.timing_note);
  }
  // Float pairs run in eight float lanes whatever the CPU; with AVX-512 the double loops take eight
  // doubles per register too, and the float ones measured 20-30 % slower (docs/performance_sph.md).
  if (scene.physics.pair_arithmetic == "float" && s.lanes == std::string("AVX-512"))
    out += "WARNING:        physics.pair_arithmetic: float is slower than double on this CPU (eight float lanes "
           "against the AVX-512 double columns: 0.73-0.81x measured, docs/performance_sph.md)\n";
  // The seed's surface floor e_s = 0.02 (sph/physics/repulsive_walls.hpp) lets a particle above the
  // still level through a wall under a load: measured in the LNEC case (docs/lnec_breakwater.md).
  const sph::WallModel& w = scene.physics.walls;
  if (w.name == "repulsive_walls" && w.strength == "seed" && !w.pressure_term)
    out += "WARNING:        walls.strength: seed holds particles above the still level by the seed's surface floor "
           "only; in the LNEC case they went through the paddle under a wave crest (H/d0 = 60, t = 1.24 s) and "
           "through the 2:3 face (H/d0 = 10, t = 9.33 s), where the in-walls monitor stopped the runs "
           "(docs/lnec_breakwater.md)\n";
  out += controller_lines(scene);
  out += sampled_loop;
  out += fmt::format("probes:         {}\n", scene.probes.size());
  for (const auto& p : scene.probes) out += fmt::format("  {} ({})\n", p.name, p.kind);
  return out;
}

}  // namespace coflume::run
