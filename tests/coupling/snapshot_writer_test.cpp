// Particle snapshots: two snapshots read back with the HDF5 API compare exactly; the XDMF collection
// is well-formed XML (tinyxml2) whose grids reference existing datasets with the right dimensions.

#include "coupling/io/snapshot_writer.hpp"

#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace coflume::coupling {
namespace {

namespace fs = std::filesystem;
using sph::ParticleRole;

// Owns arrays with awkward values (non-round doubles, negative, subnormal-free extremes) and views them.
struct Particles {
  std::vector<double> x, z, u, w, rho, p, mass;
  std::vector<ParticleRole> role;
  std::vector<std::uint16_t> structure;
  std::vector<std::uint32_t> id;

  explicit Particles(std::size_t n, double seed) {
    for (std::size_t k = 0; k < n; ++k) {
      const double s = seed + static_cast<double>(k);
      x.push_back(0.1 * s + 1.0 / 3.0);
      z.push_back(-0.05 + 1e-7 * s * s);
      u.push_back(std::sin(s));
      w.push_back(-std::cos(s) * 1e3);
      rho.push_back(1000.0 + std::sqrt(s));
      p.push_back(9.81 * s - 12.5);
      mass.push_back(0.1 + 1e-12 * s);
      role.push_back(static_cast<ParticleRole>(k % 3));
      structure.push_back(static_cast<std::uint16_t>(65535 - k));
      id.push_back(static_cast<std::uint32_t>(4000000000u + k));
    }
  }
  sph::ParticleView view() const { return {x.size(), x, z, u, w, rho, p, mass, role, structure, id}; }
};

fs::path fresh_directory(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("coflume_snapshot_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

template <typename T>
std::vector<T> read_dataset(const H5::H5File& file, const std::string& name, const H5::PredType& type,
                            std::vector<hsize_t>& dims) {
  H5::DataSet set = file.openDataSet(name);
  H5::DataSpace space = set.getSpace();
  dims.assign(static_cast<std::size_t>(space.getSimpleExtentNdims()), 0);
  space.getSimpleExtentDims(dims.data());
  std::size_t count = 1;
  for (hsize_t d : dims) count *= d;
  std::vector<T> out(count);
  if (count > 0) set.read(out.data(), type);
  return out;
}

void expect_snapshot_equals(const fs::path& path, const Particles& expected, double time_s) {
  H5::H5File file(path.string(), H5F_ACC_RDONLY);
  const std::size_t n = expected.x.size();
  std::vector<hsize_t> dims;
  const auto geometry = read_dataset<double>(file, "geometry", H5::PredType::NATIVE_DOUBLE, dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{n, 2}));
  const auto velocity = read_dataset<double>(file, "velocity", H5::PredType::NATIVE_DOUBLE, dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{n, 3}));
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_EQ(geometry[2 * k], expected.x[k]);  // exact: doubles stored as float64
    ASSERT_EQ(geometry[2 * k + 1], expected.z[k]);
    ASSERT_EQ(velocity[3 * k], expected.u[k]);
    ASSERT_EQ(velocity[3 * k + 1], expected.w[k]);
    ASSERT_EQ(velocity[3 * k + 2], 0.0);  // out-of-plane component, for ParaView
  }
  const std::vector<std::pair<const char*, const std::vector<double>*>> scalars{
      {"density", &expected.rho}, {"pressure", &expected.p}, {"mass", &expected.mass}};
  for (const auto& [name, values] : scalars) {
    ASSERT_EQ(read_dataset<double>(file, name, H5::PredType::NATIVE_DOUBLE, dims), *values) << name;
    ASSERT_EQ(dims, std::vector<hsize_t>{n});
  }
  const auto role = read_dataset<std::uint8_t>(file, "role", H5::PredType::NATIVE_UINT8, dims);
  for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(role[k], static_cast<std::uint8_t>(expected.role[k]));
  ASSERT_EQ(read_dataset<std::uint16_t>(file, "structure", H5::PredType::NATIVE_UINT16, dims), expected.structure);
  ASSERT_EQ(read_dataset<std::uint32_t>(file, "id", H5::PredType::NATIVE_UINT32, dims), expected.id);
  double t = -1.0;
  file.openGroup("/").openAttribute("time_s").read(H5::PredType::NATIVE_DOUBLE, &t);
  EXPECT_EQ(t, time_s);
  unsigned long long count = 0;
  file.openGroup("/").openAttribute("particle_count").read(H5::PredType::NATIVE_ULLONG, &count);
  EXPECT_EQ(count, n);
}

TEST(SnapshotWriter, TwoSnapshotsReadBackExactly) {
  const fs::path dir = fresh_directory("readback");
  SnapshotWriter writer(dir);
  const Particles first(257, 0.0), second(300, 17.25);
  const double t0 = 0.0, t1 = 0.1 + 1e-9;  // a time whose decimal text is long
  const fs::path p0 = writer.write(first.view(), t0);
  const fs::path p1 = writer.write(second.view(), t1);
  EXPECT_EQ(p0, dir / "particles_000000.h5");
  EXPECT_EQ(p1, dir / "particles_000001.h5");
  EXPECT_EQ(writer.snapshots_written(), 2u);
  expect_snapshot_equals(p0, first, t0);
  expect_snapshot_equals(p1, second, t1);
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << "a temporary file was left behind: " << entry.path();
  }
  fs::remove_all(dir);
}

struct DataItemRef {
  std::string file, dataset;
  std::vector<hsize_t> dims;
};

DataItemRef parse_data_item(const tinyxml2::XMLElement* item) {
  DataItemRef ref;
  const std::string text = item->GetText();
  const auto colon = text.find(':');
  ref.file = text.substr(0, colon);
  ref.dataset = text.substr(colon + 1);
  std::istringstream dims(item->Attribute("Dimensions"));
  for (hsize_t d; dims >> d;) ref.dims.push_back(d);
  EXPECT_STREQ(item->Attribute("Format"), "HDF");
  return ref;
}

// The referenced dataset exists in the referenced file with exactly the declared dimensions.
void expect_reference_valid(const fs::path& dir, const DataItemRef& ref) {
  ASSERT_TRUE(fs::exists(dir / ref.file)) << ref.file;
  H5::H5File file((dir / ref.file).string(), H5F_ACC_RDONLY);
  H5::DataSpace space = file.openDataSet(ref.dataset).getSpace();
  std::vector<hsize_t> dims(static_cast<std::size_t>(space.getSimpleExtentNdims()));
  space.getSimpleExtentDims(dims.data());
  EXPECT_EQ(dims, ref.dims) << ref.file << ":" << ref.dataset;
}

TEST(SnapshotWriter, XdmfIsWellFormedAndReferencesTheDatasets) {
  const fs::path dir = fresh_directory("xdmf");
  SnapshotWriter writer(dir);
  const Particles first(10, 0.0), second(25, 3.0);
  const std::vector<double> times{0.0, 0.1 + 1e-9};
  for (int round = 0; round < 2; ++round) {
    writer.write(round == 0 ? first.view() : second.view(), times[static_cast<std::size_t>(round)]);
    // After every write the collection on disk is complete and lists exactly the snapshots so far.
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(writer.xdmf_path().c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
    const auto* collection = doc.FirstChildElement("Xdmf")->FirstChildElement("Domain")->FirstChildElement("Grid");
    ASSERT_NE(collection, nullptr);
    EXPECT_STREQ(collection->Attribute("GridType"), "Collection");
    EXPECT_STREQ(collection->Attribute("CollectionType"), "Temporal");
    std::size_t grids = 0;
    for (const auto* grid = collection->FirstChildElement("Grid"); grid; grid = grid->NextSiblingElement("Grid")) {
      const std::size_t n = grids == 0 ? 10 : 25;
      EXPECT_EQ(grid->FirstChildElement("Time")->DoubleAttribute("Value"), times[grids]);  // round-trip text
      const auto* topology = grid->FirstChildElement("Topology");
      EXPECT_STREQ(topology->Attribute("TopologyType"), "Polyvertex");
      EXPECT_EQ(topology->UnsignedAttribute("NumberOfElements"), n);
      // The connectivity: one vertex cell per particle, 0 .. n-1 (Xdmf3ReaderS builds no cells without it).
      const DataItemRef c = parse_data_item(topology->FirstChildElement("DataItem"));
      EXPECT_EQ(c.dims, (std::vector<hsize_t>{n}));
      expect_reference_valid(dir, c);
      {
        H5::H5File file((dir / c.file).string(), H5F_ACC_RDONLY);
        std::vector<hsize_t> dims;
        const auto cells = read_dataset<std::uint32_t>(file, "cells", H5::PredType::NATIVE_UINT32, dims);
        for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(cells[k], k);
      }
      const auto* geometry = grid->FirstChildElement("Geometry");
      EXPECT_STREQ(geometry->Attribute("GeometryType"), "XY");
      const DataItemRef g = parse_data_item(geometry->FirstChildElement("DataItem"));
      EXPECT_EQ(g.dims, (std::vector<hsize_t>{n, 2}));
      expect_reference_valid(dir, g);
      std::vector<std::string> names;
      for (const auto* a = grid->FirstChildElement("Attribute"); a; a = a->NextSiblingElement("Attribute")) {
        names.emplace_back(a->Attribute("Name"));
        const DataItemRef ref = parse_data_item(a->FirstChildElement("DataItem"));
        EXPECT_EQ(ref.dims.front(), n);
        if (names.back() == "velocity") {
          EXPECT_STREQ(a->Attribute("AttributeType"), "Vector");
          EXPECT_EQ(ref.dims, (std::vector<hsize_t>{n, 3}));
        } else {
          EXPECT_STREQ(a->Attribute("AttributeType"), "Scalar");
          EXPECT_EQ(ref.dims.size(), 1u);
        }
        expect_reference_valid(dir, ref);
      }
      EXPECT_EQ(names, (std::vector<std::string>{"velocity", "density", "pressure", "mass", "role", "structure", "id"}));
      ++grids;
    }
    EXPECT_EQ(grids, static_cast<std::size_t>(round + 1));
    EXPECT_FALSE(fs::exists(fs::path(writer.xdmf_path().string() + ".tmp")));
  }
  fs::remove_all(dir);
}

TEST(SnapshotWriter, EmptySnapshotIsValid) {
  const fs::path dir = fresh_directory("empty");
  SnapshotWriter writer(dir, "empty");
  const Particles none(0, 0.0);
  expect_snapshot_equals(writer.write(none.view(), 1.5), none, 1.5);
  fs::remove_all(dir);
}

TEST(SnapshotWriter, BadInputThrows) {
  const fs::path dir = fresh_directory("bad");
  SnapshotWriter writer(dir);
  Particles particles(5, 0.0);
  sph::ParticleView view = particles.view();
  view.p = view.p.first(4);  // one array short
  EXPECT_THROW(writer.write(view, 0.0), std::invalid_argument);
  writer.write(particles.view(), 1.0);
  EXPECT_THROW(writer.write(particles.view(), 0.5), std::invalid_argument);  // time going back
  EXPECT_THROW(writer.write(particles.view(), std::nan("")), std::invalid_argument);
  EXPECT_EQ(writer.snapshots_written(), 1u);
  // A directory that cannot be created (a regular file is in the way).
  const fs::path blocker = dir / "blocker";
  { std::ofstream(blocker) << "x"; }
  EXPECT_THROW(SnapshotWriter(blocker / "sub"), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coflume::coupling
