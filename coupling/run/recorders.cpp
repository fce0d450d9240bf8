#include "coupling/run/recorders.hpp"

#include <chrono>

namespace coflume::run {

namespace fs = std::filesystem;
using nlohmann::json;

bool IntervalSampler::due(double t_s) {
  if (t_s + 1e-12 < next_s_) return false;
  if (interval_s_ > 0.0)
    while (next_s_ <= t_s + 1e-12) next_s_ += interval_s_;
  return true;
}

std::unique_ptr<CountingWriter> open_series(const fs::path& dir, const std::string& name,
                                            std::vector<io::SignalSpec> signals,
                                            const json* checkpoint_series) {
  if (checkpoint_series == nullptr)
    return std::make_unique<CountingWriter>(io::make_csv_and_hdf5_writer(dir / name, std::move(signals)));
  const auto rows = checkpoint_series->at(name).at("rows").get<std::size_t>();
  return std::make_unique<CountingWriter>(
      io::resume_csv_and_hdf5_writer(dir / name, std::move(signals), rows), rows);
}

Recorders::Recorders(const FluidSide& fluid, const scene::OutputRequest& out, const fs::path& dir,
                     const json* checkpoint)
    : probe_clock_(out.probe_interval_s),
      diagnostic_clock_(out.probe_interval_s),
      snapshot_clock_(out.snapshot_interval_s),
      probe_row_(fluid.probe_signals().size()),
      diagnostic_row_(fluid.diagnostic_signals().size()) {
  const json* series = checkpoint ? &checkpoint->at("series") : nullptr;
  if (!fluid.probe_signals().empty()) probes_ = open_series(dir, "probes", fluid.probe_signals(), series);
  diagnostics_ = open_series(dir, "diagnostics", fluid.diagnostic_signals(), series);
  if (out.snapshot_interval_s > 0.0) snapshots_.emplace(dir / "snapshots");
  if (!checkpoint) return;
  const json& clocks = checkpoint->at("samplers");
  probe_clock_.set_next_s(clocks.at("probes").get<double>());
  diagnostic_clock_.set_next_s(clocks.at("diagnostics").get<double>());
  snapshot_clock_.set_next_s(clocks.at("snapshots").get<double>());
  if (snapshots_) {
    std::vector<coupling::SnapshotWriter::Entry> entries;
    for (const json& e : checkpoint->at("snapshots"))
      entries.push_back({e.at("file").get<std::string>(), e.at("particles").get<std::size_t>(),
                         e.at("time_s").get<double>()});
    snapshots_->resume(std::move(entries));
  }
}

void Recorders::sample(const FluidSide& fluid, double t_s) {
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  if (probes_ && probe_clock_.due(t_s)) {
    const auto start = Clock::now();
    fluid.read_probes(probe_row_);
    probes_->append(t_s, probe_row_);
    wall_.probes_s += seconds_since(start);
  }
  if (diagnostic_clock_.due(t_s)) {
    const auto start = Clock::now();
    fluid.read_diagnostics(diagnostic_row_);
    diagnostics_->append(t_s, diagnostic_row_);
    wall_.diagnostics_s += seconds_since(start);
  }
  if (snapshots_ && snapshot_clock_.due(t_s)) {
    const auto start = Clock::now();
    fluid.write_snapshot(*snapshots_, t_s);
    wall_.snapshots_s += seconds_since(start);
  }
}

void Recorders::flush() {
  if (probes_) probes_->flush();
  diagnostics_->flush();
}

void Recorders::describe_for_checkpoint(json& meta) const {
  if (probes_) meta["series"]["probes"] = {{"rows", probes_->rows()}};
  meta["series"]["diagnostics"] = {{"rows", diagnostics_->rows()}};
  meta["samplers"] = {{"probes", probe_clock_.next_s()},
                      {"diagnostics", diagnostic_clock_.next_s()},
                      {"snapshots", snapshot_clock_.next_s()}};
  meta["snapshots"] = json::array();
  if (snapshots_)
    for (const auto& e : snapshots_->entries())
      meta["snapshots"].push_back({{"file", e.file_name}, {"particles", e.particle_count}, {"time_s", e.time_s}});
}

}  // namespace coflume::run
