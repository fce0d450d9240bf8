#include "coupling/io/time_series_writer.hpp"

#include "coupling/io/signal_name.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <unistd.h>
#include <unordered_set>

namespace coflume::io {

void validate_signals(std::span<const SignalSpec> signals) {
  std::unordered_set<std::string> names;
  for (const auto& s : signals) {
    if (!is_signal_name(s.name))
      throw std::invalid_argument(fmt::format("time series signal name '{}' must be {}", s.name, signal_name_rule));
    if (s.name == "t_s") {
      throw std::invalid_argument("time series signal name 't_s' is reserved for the time column");
    }
    if (!names.insert(s.name).second) {
      throw std::invalid_argument(fmt::format("time series signal '{}' is listed twice", s.name));
    }
    if (s.unit.empty()) {
      throw std::invalid_argument(
          fmt::format("time series signal '{}' has no unit (use \"1\" for dimensionless)", s.name));
    }
  }
}

CsvTimeSeriesWriter::CsvTimeSeriesWriter(const std::filesystem::path& path, std::vector<SignalSpec> signals,
                                         CsvWriterOptions options)
    : path_(path), signals_(std::move(signals)), options_(options) {
  validate_signals(signals_);
  if (options_.rows_per_block < 1) {
    throw std::invalid_argument("CsvWriterOptions.rows_per_block must be >= 1");
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error(fmt::format("cannot create CSV file '{}': {}", path_.string(), std::strerror(errno)));
  }
  std::string header = "t_s";
  for (const auto& s : signals_) header += "," + s.name;
  header += "\n";
  write_all(header);
}

CsvTimeSeriesWriter::~CsvTimeSeriesWriter() {
  try {
    flush();
  } catch (const std::exception& e) {
    std::cerr << "CsvTimeSeriesWriter: " << e.what() << "\n";
  }
  if (fd_ >= 0) ::close(fd_);
}

void CsvTimeSeriesWriter::append(double t_s, std::span<const double> values) {
  if (values.size() != signals_.size()) {
    throw std::invalid_argument(fmt::format("CSV '{}': append with {} values for {} signals", path_.string(),
                                            values.size(), signals_.size()));
  }
  // fmt "{}" writes the shortest decimal that reads back to the same double.
  fmt::format_to(std::back_inserter(pending_), "{}", t_s);
  for (double v : values) fmt::format_to(std::back_inserter(pending_), ",{}", v);
  pending_ += '\n';
  if (++pending_rows_ >= options_.rows_per_block) flush();
}

void CsvTimeSeriesWriter::flush() {
  if (pending_.empty()) return;
  write_all(pending_);
  pending_.clear();
  pending_rows_ = 0;
}

void CsvTimeSeriesWriter::write_all(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(fmt::format("cannot write CSV file '{}': {}", path_.string(), std::strerror(errno)));
    }
    done += static_cast<std::size_t>(n);
  }
}

TimeSeriesFanout::TimeSeriesFanout(std::vector<std::unique_ptr<TimeSeriesWriter>> writers)
    : writers_(std::move(writers)) {
  if (writers_.empty()) throw std::invalid_argument("TimeSeriesFanout needs at least one writer");
  for (const auto& w : writers_) {
    if (!w) throw std::invalid_argument("TimeSeriesFanout: a writer is null");
    const auto& a = w->signals();
    const auto& b = writers_.front()->signals();
    const bool same = a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](const auto& x, const auto& y) {
                        return x.name == y.name && x.unit == y.unit;
                      });
    if (!same) throw std::invalid_argument("TimeSeriesFanout: writers have different signals");
  }
}

void TimeSeriesFanout::append(double t_s, std::span<const double> values) {
  for (auto& w : writers_) w->append(t_s, values);
}

void TimeSeriesFanout::flush() {
  for (auto& w : writers_) w->flush();
}

const std::vector<SignalSpec>& TimeSeriesFanout::signals() const { return writers_.front()->signals(); }

std::unique_ptr<TimeSeriesWriter> make_csv_and_hdf5_writer(const std::filesystem::path& stem,
                                                           std::vector<SignalSpec> signals, CsvWriterOptions csv,
                                                           Hdf5WriterOptions hdf5) {
  std::vector<std::unique_ptr<TimeSeriesWriter>> writers;
  auto csv_path = stem;
  csv_path += ".csv";
  auto h5_path = stem;
  h5_path += ".h5";
  writers.push_back(std::make_unique<CsvTimeSeriesWriter>(csv_path, signals, csv));
  writers.push_back(std::make_unique<Hdf5TimeSeriesWriter>(h5_path, std::move(signals), hdf5));
  return std::make_unique<TimeSeriesFanout>(std::move(writers));
}

}  // namespace coflume::io
