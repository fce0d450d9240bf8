#include "coupling/io/snapshot_writer.hpp"

#include <H5Cpp.h>
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <span>
#include <stdexcept>
#include <system_error>

namespace coflume::coupling {
namespace {

namespace fs = std::filesystem;

constexpr const char* temporary_suffix = ".tmp";

// Interleaves equally long spans into an N x columns row-major buffer; columns past the spans are 0.
std::vector<double> interleave(std::span<const double> a, std::span<const double> b, std::size_t columns) {
  std::vector<double> out(columns * a.size(), 0.0);
  for (std::size_t k = 0; k < a.size(); ++k) {
    out[columns * k] = a[k];
    out[columns * k + 1] = b[k];
  }
  return out;
}

// ParaView takes a Vector attribute to have 3 components (a 2-column array is misread: meshio issue
// #507), so velocity is stored as (u, w, 0), in the same frame as the XY geometry (ParaView Y = z).
constexpr std::size_t velocity_columns = 3;

void check_view(const sph::ParticleView& v) {
  const std::size_t n = v.size;
  const std::array<std::size_t, 10> sizes{v.x.size(),    v.z.size(),    v.u.size(),         v.w.size(),
                                          v.rho.size(),  v.p.size(),    v.mass.size(),      v.role.size(),
                                          v.structure.size(), v.id.size()};
  for (const std::size_t s : sizes) {
    if (s != n) {
      throw std::invalid_argument(fmt::format("snapshot: ParticleView arrays must all hold size = {} entries, one holds {}", n, s));
    }
  }
}

template <typename T>
void write_dataset(H5::H5File& file, const char* name, const H5::PredType& type, const T* data,
                   std::initializer_list<hsize_t> dims) {
  const std::vector<hsize_t> shape(dims);
  H5::DataSpace space(static_cast<int>(shape.size()), shape.data());
  H5::DataSet set = file.createDataSet(name, type, space);
  if (shape.front() > 0) set.write(data, type);
}

void write_hdf5(const fs::path& path, const sph::ParticleView& v, double time_s) {
  const hsize_t n = v.size;
  H5::H5File file(path.string(), H5F_ACC_TRUNC);
  const std::vector<double> geometry = interleave(v.x, v.z, 2);
  const std::vector<double> velocity = interleave(v.u, v.w, velocity_columns);
  write_dataset(file, "geometry", H5::PredType::NATIVE_DOUBLE, geometry.data(), {n, 2});
  write_dataset(file, "velocity", H5::PredType::NATIVE_DOUBLE, velocity.data(), {n, velocity_columns});
  write_dataset(file, "density", H5::PredType::NATIVE_DOUBLE, v.rho.data(), {n});
  write_dataset(file, "pressure", H5::PredType::NATIVE_DOUBLE, v.p.data(), {n});
  write_dataset(file, "mass", H5::PredType::NATIVE_DOUBLE, v.mass.data(), {n});
  static_assert(sizeof(sph::ParticleRole) == 1, "role is stored as uint8");
  write_dataset(file, "role", H5::PredType::NATIVE_UINT8, v.role.data(), {n});
  write_dataset(file, "structure", H5::PredType::NATIVE_UINT16, v.structure.data(), {n});
  write_dataset(file, "id", H5::PredType::NATIVE_UINT32, v.id.data(), {n});
  // One vertex cell per particle, cell k = point k: what the Polyvertex topology's connectivity says.
  std::vector<std::uint32_t> cells(v.size);
  for (std::size_t k = 0; k < v.size; ++k) cells[k] = static_cast<std::uint32_t>(k);
  write_dataset(file, "cells", H5::PredType::NATIVE_UINT32, cells.data(), {n});
  H5::Group root = file.openGroup("/");
  const H5::DataSpace scalar(H5S_SCALAR);
  root.createAttribute("time_s", H5::PredType::NATIVE_DOUBLE, scalar).write(H5::PredType::NATIVE_DOUBLE, &time_s);
  const unsigned long long count = v.size;
  root.createAttribute("particle_count", H5::PredType::NATIVE_ULLONG, scalar).write(H5::PredType::NATIVE_ULLONG, &count);
}

// Moves a finished temporary file onto its final name (atomic on one POSIX file system).
void publish(const fs::path& temporary, const fs::path& final_path) {
  std::error_code error;
  fs::rename(temporary, final_path, error);
  if (error) {
    throw std::runtime_error(fmt::format("snapshot: cannot rename {} to {}: {}", temporary.string(),
                                         final_path.string(), error.message()));
  }
}

// One XDMF DataItem referencing dataset `name` of `file` with the given dimensions and type.
std::string data_item(const std::string& file, const char* name, const std::string& dims, const char* number_type,
                      int precision) {
  return fmt::format(R"(<DataItem Dimensions="{}" NumberType="{}" Precision="{}" Format="HDF">{}:/{}</DataItem>)",
                     dims, number_type, precision, file, name);
}

}  // namespace

SnapshotWriter::SnapshotWriter(fs::path directory, std::string stem) : directory_(std::move(directory)), stem_(std::move(stem)) {
  if (stem_.empty()) throw std::invalid_argument("snapshot: stem must not be empty");
  std::error_code error;
  fs::create_directories(directory_, error);
  if (error) {
    throw std::runtime_error(fmt::format("snapshot: cannot create directory {}: {}", directory_.string(), error.message()));
  }
  H5::Exception::dontPrint();  // errors surface as exceptions with their message, not on stderr
}

fs::path SnapshotWriter::write(const sph::ParticleView& particles, double time_s) {
  check_view(particles);
  if (!std::isfinite(time_s)) throw std::invalid_argument("snapshot: time_s must be finite");
  if (!entries_.empty() && time_s < entries_.back().time_s) {
    throw std::invalid_argument(fmt::format("snapshot: time_s = {} is before the previous snapshot's {}", time_s,
                                            entries_.back().time_s));
  }
  const std::string file_name = fmt::format("{}_{:06d}.h5", stem_, entries_.size());
  const fs::path final_path = directory_ / file_name;
  const fs::path temporary = directory_ / (file_name + temporary_suffix);
  try {
    write_hdf5(temporary, particles, time_s);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("snapshot: HDF5 failed writing {}: {} ({})", temporary.string(),
                                         e.getDetailMsg(), e.getFuncName()));
  }
  publish(temporary, final_path);
  entries_.push_back(Entry{file_name, particles.size, time_s});
  write_xdmf();
  return final_path;
}

void SnapshotWriter::resume(std::vector<Entry> entries) {
  for (const Entry& e : entries) {
    if (!fs::is_regular_file(directory_ / e.file_name))
      throw std::runtime_error(fmt::format("snapshot: cannot resume: {} is missing", (directory_ / e.file_name).string()));
  }
  // Snapshots numbered from entries.size() on were written after the checkpoint: they go.
  for (std::size_t i = entries.size();; ++i) {
    const fs::path later = directory_ / fmt::format("{}_{:06d}.h5", stem_, i);
    fs::remove(directory_ / (later.filename().string() + temporary_suffix));
    if (!fs::remove(later)) break;
  }
  entries_ = std::move(entries);
  write_xdmf();
}

void SnapshotWriter::write_xdmf() const {
  std::string xml = R"(<?xml version="1.0" ?>
<!DOCTYPE Xdmf SYSTEM "Xdmf.dtd" []>
<Xdmf Version="2.0">
  <Domain>
    <Grid Name=")" + stem_ + R"(" GridType="Collection" CollectionType="Temporal">
)";
  for (const Entry& e : entries_) {
    const std::string n = std::to_string(e.particle_count);
    const std::string n2 = n + " 2";
    const std::string& f = e.file_name;
    // Time with the shortest text that reads back to the same double.
    xml += fmt::format(R"(      <Grid Name="{}" GridType="Uniform">
        <Time Value="{}"/>
        <Topology TopologyType="Polyvertex" NumberOfElements="{}" NodesPerElement="1">
          {}
        </Topology>
        <Geometry GeometryType="XY">
          {}
        </Geometry>
)",
                       f.substr(0, f.size() - 3), e.time_s, n, data_item(f, "cells", n, "UInt", 4),
                       data_item(f, "geometry", n2, "Float", 8));
    const auto attribute = [&](const char* name, const char* type, const std::string& dims, const char* number_type,
                               int precision) {
      xml += fmt::format(R"(        <Attribute Name="{}" AttributeType="{}" Center="Node">
          {}
        </Attribute>
)",
                         name, type, data_item(f, name, dims, number_type, precision));
    };
    attribute("velocity", "Vector", n + " " + std::to_string(velocity_columns), "Float", 8);
    attribute("density", "Scalar", n, "Float", 8);
    attribute("pressure", "Scalar", n, "Float", 8);
    attribute("mass", "Scalar", n, "Float", 8);
    attribute("role", "Scalar", n, "UChar", 1);
    attribute("structure", "Scalar", n, "UInt", 2);
    attribute("id", "Scalar", n, "UInt", 4);
    xml += "      </Grid>\n";
  }
  xml += "    </Grid>\n  </Domain>\n</Xdmf>\n";

  const fs::path final_path = xdmf_path();
  const fs::path temporary = fs::path(final_path.string() + temporary_suffix);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << xml;
    out.flush();
    if (!out) throw std::runtime_error("snapshot: cannot write " + temporary.string());
  }
  publish(temporary, final_path);
}

}  // namespace coflume::coupling
