#pragma once
// A scene: everything `flume run` needs, loaded from YAML and validated against the schema in
// scene_schema.cpp. The physics and geometry land directly in the SPH contract structs, so the
// loader is the only place that knows both YAML and the solver's config.

#include "coupling/scene/scene_composition.hpp"
#include "coupling/scene/section.hpp"
#include "sph/fluid_setup.hpp"
#include "sph/probes/probe.hpp"
#include "sph/setup/geometry.hpp"
#include "wavemaker/piston_controller.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace coflume::scene {

// One probe as the scene asks for it; which fields are used depends on `kind`.
struct ProbeRequest {
  std::string name;
  std::string kind;            // registered names in scene_schema.cpp (= sph/probes file names)
  double x_m = 0.0;            // surface_elevation, pressure
  double z_m = 0.0;            // pressure
  double offset_m = 0.0;       // paddle_surface_elevation: distance in front of the moving paddle
  std::vector<sph::Vec2> region_m;  // overtopping: polygon of the tank
  sph::Vec2 from_m = sph::Vec2::Zero(), to_m = sph::Vec2::Zero();  // run_up: the slope segment
  double band_m = 0.0;         // run_up, front_position: thickness of the band searched
  double floor_z_m = 0.0;      // front_position: z of the floor the front runs on
};

struct OutputRequest {
  double probe_interval_s = 0.0;      // 0: every step
  double snapshot_interval_s = 0.0;   // 0: no snapshots
  double progress_interval_s = 10.0;  // log line period when not on a terminal [wall-clock s]
  double checkpoint_interval_s = 0.0;          // simulated-time period of checkpoints (0: none)
  double checkpoint_wall_interval_s = 600.0;   // wall-clock period of checkpoints (0: none)
};

// How the master couples the components (coupling/cosim/master.hpp).
struct CouplingRequest {
  std::string communication_step;   // fluid_step (one per fluid step) | fixed
  double step_s = 0.0;              // fixed only
  std::string algorithm;            // gauss_seidel | jacobi
  int record_every_n_steps = 1;     // decimation of the exchanged-signal record
  bool tare_paddle_gauge = true;    // zero the paddle gauge at t = 0 (SphFluidComponent)
};

// The modal linear flume surrogate as the fluid (docs/theory.md section 4; wavemaker/linear_flume.hpp).
struct LinearFlumeRequest {
  double depth_m = 0.0;
  double length_m = 0.0;
  int mode_count = 0;
  double max_step_s = 0.0;        // communication step when following the fluid
  bool paddle_gauge_moves = true; // the absorption gauge rides with the paddle
};

// The hybrid fluid (docs/coupling.md, Hybrid fluid; coupling/cosim/interface_component.hpp): the modal
// linear far field from the paddle to the interface, SPH from there on behind a virtual piston, the
// inlet, whose absorber the scene configures here.
// The inlet's default absorber: rational_fit order 4 (the smallest |R| in kh 0.05-2) with the gauge
// distance compensated (the inlet's gauge sits in front of it in the SPH).
inline wavemaker::AbsorptionConfig inlet_absorption_default() {
  wavemaker::AbsorptionConfig c;
  c.filter = "rational_fit";
  c.rational_fit_order = 4;
  c.compensate_gauge_distance = true;
  return c;
}

// The two-signal inlet (wavemaker/two_signal_inlet.hpp): 0 for the sample step and kernel length
// takes the depth-scaled defaults; no drift loop by default (in linear theory the inlet is transparent
// and its position bounded without one, and a loop's high-pass costs about 2 zeta T / T_c of a wave of
// period T).
inline wavemaker::DriftConfig two_signal_drift_default() {
  wavemaker::DriftConfig c;
  c.method = "none";
  return c;
}

struct TwoSignalInletRequest {
  double sample_step_s = 0.0;
  double kernel_duration_s = 0.0;
  double full_response_kh = 4.0;
  double taper_ratio = 1.5;
  wavemaker::DriftConfig drift = two_signal_drift_default();
};

struct HybridInletRequest {
  std::string absorber = "filter";   // filter | two_signal
  wavemaker::AbsorptionConfig absorption = inlet_absorption_default();
  wavemaker::DriftConfig drift;
  wavemaker::OdeSolverConfig solver;
  TwoSignalInletRequest two_signal;
};

struct HybridRequest {
  double interface_x_m = 0.0;            // from the paddle's rest position; the loader rounds it to whole d0
  double modes_per_depth = 80.0;         // kappa_max d of the far field
  double inlet_gauge_distance_m = 0.0;   // 0: the paddle's absorption gauge offset, or 5 d for the two-signal
                                         // inlet (the loader fills it in)
  HybridInletRequest inlet;
  // Filled in by the loader (the cut, coupling/scene/hybrid_cut.cpp):
  double far_depth_m = 0.0;              // still water over the flat bed from the paddle to the interface
  std::vector<ProbeRequest> far_probes;  // the far field's elevation probes (the paddle's gauge first)
  sph::Geometry whole_geometry;          // the flume as the scene draws it (flume check's comparison)
};

// A controller from an FMI 2.0 co-simulation FMU instead of the built-in one. The FMU must have the
// built-in controller's variables: input eta_measured_m, outputs paddle_x_m and paddle_u_m_s [m, m/s].
struct ControllerFmuRequest {
  std::string path;  // as written; relative paths are relative to the scene file's folder
  std::string resolved_path;
};

struct Scene {
  std::string source_file;     // as given on the command line
  std::string name;
  std::string description;
  double end_time_s = 0.0;
  std::string fluid;           // sph | linear | hybrid
  LinearFlumeRequest linear;   // fluid == linear only
  HybridRequest hybrid;        // fluid == hybrid only; geometry and probes are then the near field's
  double d0_m = 0.0;
  int d0_line = 0;             // where d0_m stands in the file (errors about the particle count)
  std::string source_text;     // the scene's text as loaded (the run's copy, scene.yaml, is this)
  double still_water_level_m = 0.0;
  sph::Geometry geometry;
  sph::PhysicsConfig physics;
  std::vector<ProbeRequest> probes;
  OutputRequest output;
  // The piston controller driving the paddle (absent: the paddle stays at rest).
  std::optional<wavemaker::PistonControllerConfig> controller;
  std::optional<ControllerFmuRequest> controller_fmu;
  CouplingRequest coupling;
};

// The largest scene file read: a regular file (not a folder, device, FIFO or socket) of at most
// this many bytes. The biggest shipped scene is a few kB; a wall of kMaxSceneVertices vertices
// written out takes about 3 MB.
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t{8} << 20;

// Loads and validates a scene, with its bases and the --set values over it
// (coupling/scene/scene_composition.hpp); throws SceneError (file, line, key, expectation) on any
// problem, naming the file (a base, or the --set) where the offending value was written.
Scene load_scene(const std::string& path, const std::vector<SceneSetting>& settings = {});
// The text of a scene file within the bounds above; SceneError (line 0) otherwise.
std::string read_scene_file(const std::string& path);
Scene load_scene_text(const std::string& yaml_text, const std::string& file_label,
                      const std::vector<SceneSetting>& settings = {});

// The scene as the schema read it (bases and --set applied, every default filled in, only the keys
// that apply to the chosen options), for `flume check --resolved [--json]`; the scene is validated
// first as load_scene does (SceneError). Derived values keep their schema value (depth_ref_m 0:
// derived from the geometry).
ResolvedValue resolved_scene(const std::string& path, const std::vector<SceneSetting>& settings = {});
// That scene as YAML (a scene file the loader accepts as it is; a key whose value is non-finite, a
// default meaning "unset" such as no limit, is left out, so that it takes that default again; JSON
// shows it as null).
std::string resolved_scene_yaml(const ResolvedValue& resolved);

// The scene loaded from yaml_text with physics.monitors.KEY = VALUE for each override, applied as the
// scene setting physics.monitors.KEY=VALUE of `--set` (VALUE read as YAML: 1.5, 10, false), for
// `flume run --resume DIR --monitor KEY=VALUE`. The text itself
// is loaded and validated first; an override that is not a monitor key or is out of its bounds is a
// SceneError with file "--monitor" naming the key and what was expected. The monitors only check
// the state, so the run's results do not depend on them (until one trips).
Scene load_scene_text_with_monitors(const std::string& yaml_text, const std::string& file_label,
                                    const std::vector<std::pair<std::string, std::string>>& overrides);

// Whether the scene runs SPH (fluid sph, or hybrid's near field).
inline bool uses_sph(const Scene& scene) { return scene.fluid == "sph" || scene.fluid == "hybrid"; }

// The scene's still-water depth at the paddle: linear.depth_m for the linear fluid, hybrid.far_depth_m
// for the hybrid fluid, the depth of the
// speed of sound (physics.equation_of_state.depth_ref_m, by default the still-water depth above the
// lowest fill vertex) for SPH. The controller's default depth and `flume reflection`'s.
double still_water_depth_m(const Scene& scene);

// Builds the SPH initial state for the scene; geometry problems become SceneErrors that name the
// offending wall or fill.
sph::FluidSetup build_fluid_setup(const Scene& scene);

// A scene's absorption gauge, the probe a controller measures at: the first
// paddle_surface_elevation probe (the linear fluid admits only one; an SPH scene records any others
// as plain probes). nullptr when the scene has none; the loader requires one for a controller.
const ProbeRequest* find_absorption_gauge(const std::vector<ProbeRequest>& probes);

// The gauge the scene's controller measures at: find_absorption_gauge of the probes, or of the far
// field's probes for the hybrid fluid (its near field's first paddle gauge is the inlet's).
const ProbeRequest* controller_gauge(const Scene& scene);

// The scene's probes as the SPH probe library's specs (sph/probes/probe.hpp), in scene order; the
// surface searches span the domain's z range.
std::vector<sph::ProbeSpec> probe_specs(const Scene& scene);

// The generated scene reference (docs/scene_format.md is this text).
std::string scene_format_markdown();

}  // namespace coflume::scene
