#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_composition.hpp"
#include "coupling/fmu/fmu_component.hpp"
#include "sph/probes/probe.hpp"
#include "coupling/scene/scene_schema.hpp"
#include "coupling/scene/hybrid_cut.hpp"
#include "sph/setup/particle_estimate.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

namespace coflume::scene {

namespace {

// An error at `node` for `key`, named by the file (or --set) that wrote the key.
[[noreturn]] void fail_at(const LoadContext& ctx, const YAML::Node& node, const std::string& key,
                          const std::string& expected) {
  throw SceneError(ctx.file_of(key), ctx.line_in_source(node, key), key, expected);
}

// The depth for the speed of sound, when the scene leaves it to us: the still-water depth above
// the lowest fill vertex (the deepest water at rest).
double default_depth_ref(const SceneInput& in) {
  double z_low = std::numeric_limits<double>::infinity();
  for (const auto& f : in.geometry.fills)
    for (const auto& p : f.polygon) z_low = std::min(z_low, p.y());
  return in.still_water_level_m - z_low;
}

// The probe a controller (built in or FMU) measures at, find_absorption_gauge's, which it must
// have. `key` names the controller section in the error.
const ProbeRequest& absorption_gauge(const Scene& s, const LoadContext& ctx, const YAML::Node& node,
                                     const std::string& key) {
  const ProbeRequest* gauge = controller_gauge(s);  // the far field's for the hybrid fluid
  if (!gauge) fail_at(ctx, node, key, "a controller needs a paddle_surface_elevation probe (its absorption gauge)");
  return *gauge;
}

// The controller against the scene: it needs a paddle, its depth defaults to the scene's, its own
// validation (the PistonController constructor) must pass, and the generated wave must fit the stroke.
void check_controller(wavemaker::PistonControllerConfig& c, const Scene& s, const LoadContext& ctx,
                      const YAML::Node& node) {
  if (uses_sph(s) && !s.geometry.paddle.present)
    fail_at(ctx, node, "controller", "a controller needs a geometry.paddle to drive");
  // The gauge sits at the distance in front of the paddle the controller assumes for its target.
  const ProbeRequest* gauge = &absorption_gauge(s, ctx, node, "controller");
  if (std::abs(gauge->offset_m - c.gauge_distance_m) > 1e-12)
    fail_at(ctx, node["gauge_distance_m"], "controller.gauge_distance_m",
                     fmt::format("expected the offset of the paddle_surface_elevation probe '{}' "
                                 "({:g} m), got {:g} m",
                                 gauge->name, gauge->offset_m, c.gauge_distance_m));
  if (c.depth_m == 0.0) c.depth_m = still_water_depth_m(s);
  c.gravity_m_per_s2 = s.physics.gravity_m_s2;
  try {
    const wavemaker::PistonController probe(c);
  } catch (const std::invalid_argument& e) {
    fail_at(ctx, node, "controller", e.what());
  }
  const auto& g = c.generation;
  if ((g.signal == "regular" || g.signal == "regular_second_order") && g.height_m > 0.0) {
    const double omega = 2.0 * std::numbers::pi / g.period_s;
    const double kh = wavemaker::wave_number_per_m(omega, c.depth_m, c.gravity_m_per_s2) * c.depth_m;
    const double amplitude_m = 0.5 * g.height_m / wavemaker::piston_height_to_stroke(kh);
    if (amplitude_m > c.limits.max_displacement_m)
      fail_at(ctx, node["generation"]["height_m"], "controller.generation.height_m",
                       fmt::format("the wave needs a paddle amplitude of {:.4g} m (Biesel, kh = {:.3f}), "
                                   "beyond controller.limits.max_displacement_m = {:.4g} m",
                                   amplitude_m, kh, c.limits.max_displacement_m));
  }
}

// The FMU must exist, load (archive, model description, binary, every fmi2 function) and have the
// variables the coupling connects; the scene needs the absorption gauge probe that feeds it.
void check_controller_fmu(ControllerFmuRequest& r, const Scene& s, const LoadContext& ctx,
                          const YAML::Node& node) {
  namespace fs = std::filesystem;
  const fs::path p(r.path);
  // A relative path is relative to the scene file given to the command (also for a base's path).
  r.resolved_path = p.is_absolute() ? p.string() : (fs::path(ctx.file).parent_path() / p).string();
  if (!fs::is_regular_file(r.resolved_path))
    fail_at(ctx, node["path"], "controller_fmu.path", "expected an FMU file; '" + r.resolved_path + "' does not exist");
  try {
    const auto fmu = fmu::FmuComponent::load(r.resolved_path);
    for (const char* v : {"eta_measured_m", "paddle_x_m", "paddle_u_m_s"}) (void)fmu->description().variable(v);
  } catch (const std::exception& e) {
    fail_at(ctx, node["path"], "controller_fmu.path", std::string("cannot use the FMU: ") + e.what());
  }
  (void)absorption_gauge(s, ctx, node, "controller_fmu");
}

Scene assemble(SceneInput in, const LoadContext& ctx, const YAML::Node& root) {
  const std::string& file = ctx.file;
  if ((in.fluid == "sph" || in.fluid == "hybrid") && in.physics.eos.depth_ref_m == 0.0) {
    in.physics.eos.depth_ref_m = default_depth_ref(in);
    if (!(in.physics.eos.depth_ref_m > 0.0))
      fail_at(ctx, root["still_water_level_m"], "still_water_level_m",
                       "expected the still-water level above the lowest fill vertex (no depth for "
                       "the speed of sound)");
  }
  Scene s;
  s.source_file = file;
  s.name = std::move(in.name);
  s.description = std::move(in.description);
  s.end_time_s = in.end_time_s;
  s.fluid = std::move(in.fluid);
  s.linear = in.linear;
  s.hybrid = in.hybrid;
  s.d0_m = in.d0_m;
  s.d0_line = line_of(root["d0_m"]);
  s.still_water_level_m = in.still_water_level_m;
  s.geometry.domain = in.domain;
  s.geometry.walls = std::move(in.geometry.walls);
  s.geometry.fills = std::move(in.geometry.fills);
  s.geometry.wall_clearance_coef = in.geometry.wall_clearance_coef;
  s.geometry.lattice_origin_m = in.geometry.lattice_origin_m;
  if (in.geometry.paddle) {
    s.geometry.paddle = *in.geometry.paddle;
    s.geometry.paddle.present = true;
  }
  s.physics = in.physics;
  s.probes = std::move(in.probes);
  s.output = in.output;
  s.coupling = in.coupling;
  if (uses_sph(s)) {
    // The probe checks that need no fluid, here, so that `flume check` refuses what `flume run` would.
    const std::vector<sph::ProbeSpec> specs = probe_specs(s);
    for (std::size_t i = 0; i < specs.size(); ++i) {
      try {
        sph::validate(specs[i]);
      } catch (const std::invalid_argument& e) {
        fail_at(ctx, root["probes"][i], fmt::format("probes[{}]", i), e.what());
      }
    }
  }
  // After the probe checks (they name the probes as the scene lists them): the near field's probes
  // then begin with the inlet's gauge.
  if (s.fluid == "hybrid") cut_for_hybrid(s, ctx, root);
  if (in.controller && in.controller_fmu)
    fail_at(ctx, root["controller_fmu"], "controller_fmu",
                     "expected either controller or controller_fmu, not both");
  if (in.controller_fmu) {
    s.controller_fmu = std::move(in.controller_fmu);
    check_controller_fmu(*s.controller_fmu, s, ctx, root["controller_fmu"]);
  }
  if (in.controller) {
    s.controller = std::move(in.controller);
    check_controller(*s.controller, s, ctx, root["controller"]);
  }
  return s;
}

// The composed scene as one self-contained file (the run's scene.yaml: a resume reads it without
// the bases), headed by what it was composed from.
std::string composed_text(const YAML::Node& root, const std::string& file, const std::vector<SceneSetting>& settings) {
  YAML::Emitter out;
  std::string from = "composed by flume from " + file + " and its bases";
  for (const SceneSetting& s : settings) from += ", --set " + s.key_path + "=" + s.value;
  out << YAML::Comment(from) << YAML::Newline << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

namespace {

// The scene, and with `resolved` every key the schema read with its value (defaults included).
Scene load_composed(const std::string& yaml_text, const std::string& file_label,
                    const std::vector<SceneSetting>& settings, ResolvedValue* resolved) {
  SceneSources sources(file_label);
  const YAML::Node root = compose_scene(yaml_text, file_label, settings, sources);
  if (!root.IsDefined() || root.IsNull())
    throw SceneError(file_label, 0, "", "the scene is empty");
  LoadContext ctx{file_label};
  ctx.sources = &sources;
  SceneInput in;
  scene_schema().load(root, in, ctx, "");
  if (resolved) *resolved = scene_schema().resolve(in);
  Scene s = assemble(std::move(in), ctx, root);
  s.source_text = sources.composed() ? composed_text(root, file_label, settings) : yaml_text;
  return s;
}

bool plain_yaml_word(const std::string& s) {
  static const std::vector<std::string> reserved{"true", "false", "null", "yes", "no", "on", "off", "y", "n"};
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '/' || c == '-')) return false;
  std::string lower = s;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::find(reserved.begin(), reserved.end(), lower) == reserved.end();
}

bool all_scalars(const ResolvedValue& v) {
  return std::all_of(v.begin(), v.end(), [](const ResolvedValue& e) {
    return e.is_primitive() || (e.is_array() && std::all_of(e.begin(), e.end(), [](const ResolvedValue& x) { return x.is_primitive(); }));
  });
}

void emit_yaml(YAML::Emitter& out, const ResolvedValue& v) {
  if (v.is_object()) {
    out << YAML::BeginMap;
    for (const auto& [key, value] : v.items()) {
      // A non-finite default means "unset" (no limit, derived): left out, it is the default again.
      if (value.is_number_float() && !std::isfinite(value.get<double>())) continue;
      out << YAML::Key << key << YAML::Value;
      emit_yaml(out, value);
    }
    out << YAML::EndMap;
  } else if (v.is_array()) {
    out << (all_scalars(v) ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const ResolvedValue& e : v) emit_yaml(out, e);
    out << YAML::EndSeq;
  } else if (v.is_boolean()) {
    out << (v.get<bool>() ? "true" : "false");
  } else if (v.is_number_integer()) {
    out << v.get<long long>();
  } else if (v.is_number()) {
    out << fmt::format("{}", v.get<double>());   // the shortest text that reads back to the same double
  } else {
    const std::string text = v.get<std::string>();
    if (plain_yaml_word(text)) out << text;
    else out << YAML::DoubleQuoted << text;
  }
}

}  // namespace

Scene load_scene_text(const std::string& yaml_text, const std::string& file_label,
                      const std::vector<SceneSetting>& settings) {
  return load_composed(yaml_text, file_label, settings, nullptr);
}

ResolvedValue resolved_scene(const std::string& path, const std::vector<SceneSetting>& settings) {
  ResolvedValue resolved;
  (void)load_composed(read_scene_file(path), path, settings, &resolved);
  return resolved;
}

std::string resolved_scene_yaml(const ResolvedValue& resolved) {
  YAML::Emitter out;
  emit_yaml(out, resolved);
  return std::string(out.c_str()) + "\n";
}

Scene load_scene_text_with_monitors(const std::string& yaml_text, const std::string& file_label,
                                    const std::vector<std::pair<std::string, std::string>>& overrides) {
  Scene scene = load_scene_text(yaml_text, file_label);  // the text's own errors, with its lines
  if (overrides.empty()) return scene;
  // Each override is a --set of physics.monitors.KEY; a key that is not a monitor's is refused as an
  // unknown key. The text loaded above, so what fails now is an override: it is named as one.
  std::vector<SceneSetting> settings;
  for (const auto& [key, value] : overrides) settings.push_back({"physics.monitors." + key, value});
  try {
    return load_scene_text(yaml_text, file_label, settings);
  } catch (const SceneError& e) {
    throw SceneError("--monitor", 0, e.key(), e.expected());
  }
}

std::string read_scene_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw SceneError(path, 0, "", "cannot open the scene file for reading: no such file");
  if (fs::is_directory(st)) throw SceneError(path, 0, "", "expected a scene file, got a folder");
  if (!fs::is_regular_file(st))
    throw SceneError(path, 0, "", "expected a scene file, got a device, FIFO or socket (a scene is read whole "
                                  "from a regular file)");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw SceneError(path, 0, "", "cannot open the scene file for reading");
  // Read at most one byte past the bound: a file that grows while it is read is still refused.
  std::string text(kMaxSceneFileBytes + 1, '\0');
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(file.gcount()));
  if (text.size() > kMaxSceneFileBytes)
    throw SceneError(path, 0, "", fmt::format("expected a scene file of at most {} bytes ({} MiB)",
                                              kMaxSceneFileBytes, kMaxSceneFileBytes >> 20));
  return text;
}

Scene load_scene(const std::string& path, const std::vector<SceneSetting>& settings) {
  return load_scene_text(read_scene_file(path), path, settings);
}

sph::FluidSetup build_fluid_setup(const Scene& scene) {
  sph::FluidSetup setup;
  setup.domain = scene.geometry.domain;
  setup.d0_m = scene.d0_m;
  setup.still_water_level_m = scene.still_water_level_m;
  setup.physics = scene.physics;
  try {
    sph::build_initial_state(scene.geometry, setup);
  } catch (const std::invalid_argument& e) {
    // The builder names the wall or fill; the scene's geometry section is where to look.
    throw SceneError(scene.source_file, 0, "geometry", e.what());
  }
  return setup;
}

std::string scene_format_markdown() {
  // The limits the text below states.
  static_assert(kMaxSceneFileBytes == std::size_t{8} << 20 && kMaxSceneValues == 1'000'000 &&
                kMaxSceneVertices == 100'000);
  static_assert(sph::kPeakBytesPerParticle == 512.0 && sph::kBaseBytes == 64.0 * 1024 * 1024);
  static_assert(kMaxBaseDepth == 8);
  std::string out =
      "# Scene format\n\n"
      "Generated by `flume scene-format` from the declarations in "
      "`coupling/scene/scene_schema.cpp`; do not edit by hand (a test checks this file against "
      "the generator).\n\n"
      "A scene is one YAML file. Keys carry their unit in the name (`d0_m`, `end_time_s`). "
      "Unknown keys, wrong types, values out of bounds, keys that do not apply to the chosen "
      "option, missing required keys, and geometry or probes outside the domain are errors that "
      "name the file, line, key and what was expected; nothing is run or written.\n\n"
      "Limits: a scene is a regular file of at most 8 MiB; once YAML aliases are expanded it may hold "
      "at most 1,000,000 values and 100,000 wall, fill and probe-polygon vertices in all. Names are "
      "UTF-8 without control characters (probe names also without whitespace, `,`, `\"` and `/`: they "
      "head the CSV columns); polygons and wall polylines must not cross themselves. `flume check` and "
      "`flume run` estimate the particles from the geometry before building and refuse, at `d0_m`, a "
      "scene whose estimated peak memory (64 MiB + 512 bytes per particle) exceeds the available memory "
      "or `--max-memory`. Wall vertices closer than the boundary spacing are merged (docs/robustness.md).\n\n"
      "Sections with a `name` (or `kind`) key choose one registered option; keys marked with "
      "\"applies to\" are accepted only for those options. A section left out takes its "
      "defaults, which are the seed study's choices.\n\n"
      "Variants: a scene may start from another with the top-level key `base: other.yaml` (a path "
      "relative to the file that names it; a base may have its own base, at most 8 deep, no cycle). "
      "The file's keys are merged over the base's key by key: a section merges into the base's "
      "section, any other value (a number, a name, a list such as `probes` or `points_m`) replaces "
      "the base's, and a section that chooses another option (another `name`, `kind`, `signal`, `method` or "
      "`filter`) replaces the base's "
      "section whole (the base's other keys belong to its option). `flume run` and `flume check` take `--set KEY.PATH=VALUE` (repeatable, applied in "
      "order after the files; VALUE is YAML: `--set physics.kernel.name=wendland_c2`, "
      "`--set d0_m=0.005`); a `--set` of an option key to another option leaves that section the new "
      "option alone (`--set physics.walls.name=mdbc_walls` drops the old walls' keys, as a file's section "
      "choosing another option would). Errors name the file and line where the offending value was written, a "
      "base's or the `--set`'s. The run's `scene.yaml` is then the composed scene written out whole "
      "(no `base:`), so that a resume needs no other file. `flume check SCENE --resolved [--json]` prints "
      "the complete scene as loaded: bases and `--set` applied, every default filled in, only the keys "
      "of the chosen options (a key whose default means unset, such as no limit, is left out of the "
      "YAML and is null in the JSON); the YAML is itself a scene that loads to the same values.\n";
  scene_schema().document(out, "");
  return out;
}

}  // namespace coflume::scene
