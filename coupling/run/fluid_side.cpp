#include "coupling/run/fluid_side.hpp"

#include "coupling/cosim/interface_component.hpp"
#include "coupling/cosim/linear_flume_component.hpp"
#include "coupling/cosim/sph_fluid_component.hpp"
#include "coupling/scene/hybrid_cut.hpp"
#include "coupling/scene/scene_error.hpp"

#include <array>

namespace coflume::run {

namespace {

// --- the SPH fluid ---------------------------------------------------------------------------

std::vector<io::SignalSpec> probe_signals_of(const std::vector<sph::ProbeSpec>& specs) {
  std::vector<io::SignalSpec> signals;
  for (const auto& s : specs) {
    const std::string unit(sph::probe_unit(s));
    signals.push_back({sph::probe_name(s) + "_" + unit, unit});
  }
  return signals;
}

std::optional<sph::PaddleSurfaceElevationSpec> paddle_gauge(const std::vector<sph::ProbeSpec>& specs) {
  for (const auto& s : specs)
    if (const auto* g = std::get_if<sph::PaddleSurfaceElevationSpec>(&s)) return *g;
  return std::nullopt;
}

class SphSide final : public FluidSide {
 public:
  SphSide(const scene::Scene& scene, int threads, const std::optional<FluidResume>& resume)
      : probes_(scene::probe_specs(scene)), rest_x_m_(scene.geometry.paddle.rest_x_m) {
    sph::FluidSetup setup = scene::build_fluid_setup(scene);
    if (threads > 0) setup.physics.threads = threads;
    particles_ = setup.particles.size();
    const bool tare = scene.coupling.tare_paddle_gauge && paddle_gauge(probes_).has_value();
    // A resume restores the settled state from its checkpoint: settle only when the tare must be
    // measured again (a manifest from before the tare was recorded).
    const bool skip_settle = resume && (!tare || resume->paddle_gauge_tare_m.has_value());
    if (skip_settle) setup.physics.settle_s = 0.0;
    gauge_flux_ = scene.fluid == "hybrid" && scene.hybrid.inlet.absorber == "two_signal";
    made_ = cosim::make_sph_fluid_component(std::move(setup), paddle_gauge(probes_), rest_x_m_,
                                            scene.coupling.tare_paddle_gauge,
                                            skip_settle ? resume->paddle_gauge_tare_m : std::nullopt, gauge_flux_);
    fluid_ = made_.component.get();
    const sph::ProbeContext context = cosim::probe_context(fluid_->fluid(), rest_x_m_);
    for (const auto& p : probes_) sph::validate(p, context);
    probe_signals_ = probe_signals_of(probes_);
  }

  std::unique_ptr<cosim::Component> take_component() override { return std::move(made_.component); }
  std::string paddle_gauge_output() const override {
    return paddle_gauge(probes_) ? "eta_paddle_m" : "";
  }
  std::string paddle_gauge_flux_output() const override { return gauge_flux_ ? "q_paddle_m2_per_s" : ""; }
  const std::vector<io::SignalSpec>& probe_signals() const override { return probe_signals_; }
  void read_probes(std::span<double> row) const override {
    const sph::ProbeContext context = cosim::probe_context(fluid_->fluid(), rest_x_m_);
    for (std::size_t i = 0; i < probes_.size(); ++i) row[i] = sph::evaluate(probes_[i], context);
  }
  const std::vector<io::SignalSpec>& diagnostic_signals() const override {
    static const std::vector<io::SignalSpec> signals{
        {"dt_s", "s"},
        {"fluid_mass_kg_per_m", "kg/m"},
        {"kinetic_energy_J_per_m", "J/m"},
        {"potential_energy_J_per_m", "J/m"},
        {"rho_min_kg_m3", "kg/m3"},
        {"rho_max_kg_m3", "kg/m3"},
        {"particles_lost", "1"},
        {"particles_in_walls", "1"},
    };
    return signals;
  }
  void read_diagnostics(std::span<double> row) const override {
    const sph::Diagnostics d = fluid_->fluid().diagnostics();
    const std::array<double, 8> values{d.last_dt_s,          d.fluid_mass_kg_m,
                                       d.kinetic_energy_J_m, d.potential_energy_J_m,
                                       d.rho_min_kg_m3,      d.rho_max_kg_m3,
                                       static_cast<double>(d.particles_lost),
                                       static_cast<double>(d.particles_in_walls)};
    std::copy(values.begin(), values.end(), row.begin());
  }
  void write_snapshot(coupling::SnapshotWriter& writer, double t_s) const override {
    writer.write(fluid_->fluid().particles(), t_s);
  }
  nlohmann::json write_last_good(const std::filesystem::path& dir) const override {
    const sph::Fluid& f = fluid_->fluid();
    if (f.last_good_step() < 0) return nullptr;
    coupling::SnapshotWriter writer(dir, "last_good");
    const std::filesystem::path file = writer.write(f.last_good_particles(), f.last_good_time_s());
    return {{"step", f.last_good_step()}, {"time_s", f.last_good_time_s()},
            {"snapshot", file.string()}, {"xdmf", writer.xdmf_path().string()}};
  }
  nlohmann::json describe() const override {
    nlohmann::json j{{"active_physics", fluid_->fluid().active_physics()},
                     {"particles", particles_},
                     {"memory_bytes", fluid_->fluid().memory_bytes()}};
    if (paddle_gauge(probes_)) j["paddle_gauge_tare_m"] = made_.paddle_gauge_tare_m;
    return j;
  }
  std::size_t size() const override { return particles_; }
  FluidStepWallTimes step_wall_times() const override {
    const sph::StepWallTimes t = fluid_->fluid().step_wall_times();
    return {t.state_step_s, t.rates_s, t.neighbour_lists_s, t.monitors_s};
  }

 private:
  std::vector<sph::ProbeSpec> probes_;
  double rest_x_m_;
  bool gauge_flux_ = false;
  std::size_t particles_ = 0;
  cosim::SphFluidComponentResult made_;
  const cosim::SphFluidComponent* fluid_ = nullptr;
  std::vector<io::SignalSpec> probe_signals_;
};

// --- the linear flume surrogate ---------------------------------------------------------------

// A modal flume's probes (the surrogate's, the hybrid far field's): the absorption gauge sets the
// gauge distance and reads eta_paddle_gauge_m, every other probe is an elevation at a fixed x read as
// eta_<name>_m. Returns (probe column, component output) in the scene's order.
template <class FixedProbe>
std::vector<std::pair<std::string, std::string>> linear_probe_columns(const std::vector<scene::ProbeRequest>& probes,
                                                                      double& gauge_distance_m,
                                                                      std::vector<FixedProbe>& fixed) {
  std::vector<std::pair<std::string, std::string>> columns;
  for (const auto& p : probes) {
    if (p.kind == "paddle_surface_elevation") {
      gauge_distance_m = p.offset_m;
      columns.push_back({p.name + "_m", "eta_paddle_gauge_m"});
    } else {
      fixed.push_back({p.name, p.x_m});
      columns.push_back({p.name + "_m", "eta_" + p.name + "_m"});
    }
  }
  return columns;
}

class LinearSide final : public FluidSide {
 public:
  explicit LinearSide(const scene::Scene& scene) : request_(scene.linear) {
    cosim::LinearFlumeComponentConfig c;
    c.flume = {scene.linear.depth_m, scene.linear.length_m, scene.linear.mode_count,
               scene.controller ? scene.controller->gravity_m_per_s2 : 9.81};
    c.paddle_gauge_moves = scene.linear.paddle_gauge_moves;
    c.max_step = cosim::to_duration(scene.linear.max_step_s);
    columns_ = linear_probe_columns(scene.probes, c.paddle_gauge_distance_m, c.probes);
    try {
      component_ = std::make_unique<cosim::LinearFlumeComponent>(c);
    } catch (const std::invalid_argument& e) {
      throw scene::SceneError(scene.source_file, 0, "linear_flume", e.what());
    }
    flume_ = component_.get();
    for (const auto& [column, output] : columns_) {
      probe_signals_.push_back({column, "m"});
      references_.push_back(flume_->description().variable(output).reference);
    }
  }

  std::unique_ptr<cosim::Component> take_component() override { return std::move(component_); }
  std::string paddle_gauge_output() const override { return "eta_paddle_gauge_m"; }
  const std::vector<io::SignalSpec>& probe_signals() const override { return probe_signals_; }
  void read_probes(std::span<double> row) const override { flume_->get_real(references_, row); }
  const std::vector<io::SignalSpec>& diagnostic_signals() const override {
    static const std::vector<io::SignalSpec> signals{{"wave_energy_J_per_m", "J/m"},
                                                     {"paddle_x_m", "m"}};
    return signals;
  }
  void read_diagnostics(std::span<double> row) const override {
    row[0] = flume_->flume().wave_energy();
    row[1] = flume_->flume().paddle_position_m();
  }
  void write_snapshot(coupling::SnapshotWriter&, double) const override {}
  nlohmann::json write_last_good(const std::filesystem::path&) const override { return nullptr; }
  nlohmann::json describe() const override {
    return {{"active_physics", {"fluid=linear_flume"}},
            {"modes", request_.mode_count},
            {"length_m", request_.length_m},
            {"depth_m", request_.depth_m}};
  }
  std::size_t size() const override { return static_cast<std::size_t>(request_.mode_count); }

 private:
  scene::LinearFlumeRequest request_;
  std::unique_ptr<cosim::LinearFlumeComponent> component_;
  const cosim::LinearFlumeComponent* flume_ = nullptr;
  std::vector<std::pair<std::string, std::string>> columns_;  // probe column, component output
  std::vector<io::SignalSpec> probe_signals_;
  std::vector<cosim::ValueReference> references_;
};

// --- the hybrid fluid: the linear far field and the SPH near field ----------------------------

class HybridSide final : public FluidSide {
 public:
  HybridSide(const scene::Scene& scene, int threads, const std::optional<FluidResume>& resume)
      : near_(scene, threads, resume), request_(scene.hybrid) {
    const scene::HybridRequest& h = scene.hybrid;
    cosim::InterfaceComponentConfig c;
    c.far_field = scene::far_field_config(scene);
    columns_ = linear_probe_columns(h.far_probes, c.paddle_gauge_distance_m, c.probes);
    c.inlet = scene::inlet_controller_request(h.inlet);
    if (h.inlet.absorber == "two_signal") c.two_signal = scene::two_signal_inlet_config(scene);
    try {
      interface_ = std::make_unique<cosim::InterfaceComponent>(c);
    } catch (const std::invalid_argument& e) {
      throw scene::SceneError(scene.source_file, 0, "hybrid", e.what());
    }
    iface_ = interface_.get();
    for (const auto& [column, output] : columns_) {
      probe_signals_.push_back({column, "m"});
      references_.push_back(iface_->description().variable(output).reference);
    }
    for (const auto& signal : near_.probe_signals()) probe_signals_.push_back(signal);
    diagnostic_signals_ = near_.diagnostic_signals();
    for (const char* name : {"eta_incident_m", "eta_returned_m"}) {
      diagnostic_signals_.push_back({std::string("interface_") + name, "m"});
      diagnostic_references_.push_back(iface_->description().variable(name).reference);
    }
  }

  std::unique_ptr<cosim::Component> take_component() override { return near_.take_component(); }
  std::unique_ptr<cosim::Component> take_interface() override { return std::move(interface_); }
  std::string paddle_gauge_output() const override { return near_.paddle_gauge_output(); }
  std::string paddle_gauge_flux_output() const override { return near_.paddle_gauge_flux_output(); }
  const std::vector<io::SignalSpec>& probe_signals() const override { return probe_signals_; }
  void read_probes(std::span<double> row) const override {
    iface_->get_real(references_, row.first(references_.size()));
    near_.read_probes(row.subspan(references_.size()));
  }
  const std::vector<io::SignalSpec>& diagnostic_signals() const override { return diagnostic_signals_; }
  void read_diagnostics(std::span<double> row) const override {
    const std::size_t n = near_.diagnostic_signals().size();
    near_.read_diagnostics(row.first(n));
    iface_->get_real(diagnostic_references_, row.subspan(n));
  }
  void write_snapshot(coupling::SnapshotWriter& writer, double t_s) const override { near_.write_snapshot(writer, t_s); }
  nlohmann::json write_last_good(const std::filesystem::path& dir) const override { return near_.write_last_good(dir); }
  nlohmann::json describe() const override {
    nlohmann::json j = near_.describe();
    j["hybrid"] = {{"interface_x_m", request_.interface_x_m},
                   {"far_depth_m", request_.far_depth_m},
                   {"far_field_modes", iface_->far_field().far_field().mode_count()},
                   {"face_model_modes", iface_->far_field().face_model().mode_count()},
                   {"face_model_length_m", iface_->far_field().face_model().config().length_m},
                   {"inlet_gauge_distance_m", request_.inlet_gauge_distance_m},
                   {"inlet_absorber", request_.inlet.absorber}};
    return j;
  }
  std::size_t size() const override { return near_.size(); }
  FluidStepWallTimes step_wall_times() const override { return near_.step_wall_times(); }

 private:
  SphSide near_;
  scene::HybridRequest request_;
  std::unique_ptr<cosim::InterfaceComponent> interface_;
  const cosim::InterfaceComponent* iface_ = nullptr;
  std::vector<std::pair<std::string, std::string>> columns_;  // far probe column, interface output
  std::vector<io::SignalSpec> probe_signals_, diagnostic_signals_;
  std::vector<cosim::ValueReference> references_, diagnostic_references_;
};

}  // namespace

std::unique_ptr<FluidSide> make_fluid_side(const scene::Scene& scene, int threads,
                                           std::optional<FluidResume> resume) {
  if (scene.fluid == "linear") return std::make_unique<LinearSide>(scene);
  if (scene.fluid == "hybrid") return std::make_unique<HybridSide>(scene, threads, resume);
  return std::make_unique<SphSide>(scene, threads, resume);
}

}  // namespace coflume::run
