#pragma once
// What a run records after its steps (probe series, diagnostics, particle snapshots), each at its own
// interval of simulated time, and the bookkeeping a checkpoint needs to resume them exactly: the rows
// each series holds, the samplers' next times and the snapshots written.

#include "coupling/io/snapshot_writer.hpp"
#include "coupling/io/time_series_writer.hpp"
#include "coupling/run/fluid_side.hpp"
#include "coupling/scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace coflume::run {

// Samples at a fixed interval of simulated time: due at the first step at or after each sample time
// (interval 0: every step). The row carries the step's actual time.
class IntervalSampler {
 public:
  explicit IntervalSampler(double interval_s) : interval_s_(interval_s) {}
  bool due(double t_s);
  double next_s() const { return next_s_; }
  void set_next_s(double next_s) { next_s_ = next_s; }

 private:
  double interval_s_;
  double next_s_ = 0.0;
};

// Passes rows on and counts them (a checkpoint records the count; a resume keeps that many).
class CountingWriter final : public io::TimeSeriesWriter {
 public:
  CountingWriter(std::unique_ptr<io::TimeSeriesWriter> inner, std::size_t rows = 0)
      : inner_(std::move(inner)), rows_(rows) {}
  void append(double t_s, std::span<const double> values) override {
    inner_->append(t_s, values);
    ++rows_;
  }
  void flush() override { inner_->flush(); }
  const std::vector<io::SignalSpec>& signals() const override { return inner_->signals(); }
  std::size_t rows() const { return rows_; }

 private:
  std::unique_ptr<io::TimeSeriesWriter> inner_;
  std::size_t rows_;
};

// Opens `<dir>/<name>.csv` and `.h5` fresh, or, with a checkpoint's record of the series, resumes
// them at its row count (io::resume_csv_and_hdf5_writer).
std::unique_ptr<CountingWriter> open_series(const std::filesystem::path& dir, const std::string& name,
                                            std::vector<io::SignalSpec> signals,
                                            const nlohmann::json* checkpoint_series);

// Wall time each recorder took since the Recorders were built (for the run's profile).
struct RecorderWallTimes {
  double probes_s = 0.0;       // evaluating the probes and appending their row
  double diagnostics_s = 0.0;  // the fluid's diagnostics and their row
  double snapshots_s = 0.0;    // particle snapshots (HDF5 + XDMF)
};

class Recorders {
 public:
  // `checkpoint`: the meta of the checkpoint to resume from (null: a fresh run).
  Recorders(const FluidSide& fluid, const scene::OutputRequest& out, const std::filesystem::path& dir,
            const nlohmann::json* checkpoint);

  void sample(const FluidSide& fluid, double t_s);
  void flush();
  // The checkpoint's record: {"series": {name: {"rows": n}}, "samplers": {...}, "snapshots": [...]}.
  void describe_for_checkpoint(nlohmann::json& meta) const;
  const RecorderWallTimes& wall_times() const { return wall_; }

 private:
  std::unique_ptr<CountingWriter> probes_, diagnostics_;
  std::optional<coupling::SnapshotWriter> snapshots_;
  IntervalSampler probe_clock_, diagnostic_clock_, snapshot_clock_;
  std::vector<double> probe_row_, diagnostic_row_;
  RecorderWallTimes wall_;
};

}  // namespace coflume::run
