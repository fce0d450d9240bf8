#pragma once
// The fluid of a run, whichever the scene chose (`fluid: sph`, `linear` or `hybrid`): its
// co-simulation component and what the run samples from it after each step (probe series,
// diagnostics, particle snapshots). run_scene talks only to this interface.

#include "coupling/cosim/component.hpp"
#include "coupling/io/snapshot_writer.hpp"
#include "coupling/io/time_series_writer.hpp"
#include "coupling/scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace coflume::run {

// Wall time the fluid spent in its own steps since it was built (for the run's profile).
struct FluidStepWallTimes {
  double solver_step_s = 0.0;    // the solver's bare step (FluidState::step for SPH), of which
  double rates_s = 0.0;          //   the rate evaluations
  double neighbour_lists_s = 0.0;  //   the neighbour lists (cell sorts, thread splits)
  double monitors_s = 0.0;       // the SPH monitors after each step
};

class FluidSide {
 public:
  virtual ~FluidSide() = default;

  // The component, handed once to the master (this object keeps a view of it).
  virtual std::unique_ptr<cosim::Component> take_component() = 0;
  // The hybrid fluid's interface component (coupling/cosim/interface_component.hpp), handed once to
  // the master to stand between the controller and the near field; null for every other fluid.
  virtual std::unique_ptr<cosim::Component> take_interface() { return nullptr; }
  // The output the controller's measured elevation comes from ("" when the fluid has none); for the
  // hybrid fluid, the near field's inlet gauge (the interface's input).
  virtual std::string paddle_gauge_output() const = 0;
  // The flux through that gauge's line ("" unless the hybrid's two-signal inlet reads it).
  virtual std::string paddle_gauge_flux_output() const { return ""; }

  virtual const std::vector<io::SignalSpec>& probe_signals() const = 0;
  virtual void read_probes(std::span<double> row) const = 0;
  virtual const std::vector<io::SignalSpec>& diagnostic_signals() const = 0;
  virtual void read_diagnostics(std::span<double> row) const = 0;
  // Particle snapshot (a fluid without particles writes none).
  virtual void write_snapshot(coupling::SnapshotWriter& writer, double t_s) const = 0;

  // After a failed step: writes the last state that passed the monitors into `dir` (a snapshot) and
  // returns where and when it was; null when the fluid keeps none.
  virtual nlohmann::json write_last_good(const std::filesystem::path& dir) const = 0;

  // What the manifest records about this fluid (active physics, particle or mode count, ...).
  virtual nlohmann::json describe() const = 0;
  // Size of the model for throughput figures: particles (sph) or modes (linear).
  virtual std::size_t size() const = 0;
  // Zero for a fluid that does not time its steps (the linear surrogate: the coupling phase holds them).
  virtual FluidStepWallTimes step_wall_times() const { return {}; }
};

// What a resumed run knows about its fluid: the paddle gauge's tare its first start measured (the
// manifest's paddle_gauge_tare_m). With it the SPH fluid is built without its physics.settle_s (the
// checkpoint holds the settled state, and settling again only cost time: minutes for a large scene).
struct FluidResume {
  std::optional<double> paddle_gauge_tare_m;
};

// Builds the fluid a scene asks for; throws SceneError for a bad setup (before anything is written).
std::unique_ptr<FluidSide> make_fluid_side(const scene::Scene& scene, int threads,
                                           std::optional<FluidResume> resume = std::nullopt);

}  // namespace coflume::run
