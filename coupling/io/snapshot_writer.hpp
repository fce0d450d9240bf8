#pragma once
// Particle snapshots as HDF5 files plus one XDMF collection that ParaView opens (File > Open
// particles.xdmf, any of its XDMF readers; each snapshot is a time step; scripts/paraview_view.py).
//
// Layout (docs/geometry_and_probes.md): in `directory`, one HDF5 file per snapshot,
// <stem>_NNNNNN.h5 (NNNNNN = 0, 1, 2, ... in writing order), holding at its root
//   geometry   float64 [N][2]  (x, z) [m]          -> XDMF Geometry "XY"
//   velocity   float64 [N][3]  (u, w, 0) [m/s]      -> Attribute Vector (ParaView wants 3 components)
//   density    float64 [N]     [kg/m^3]             -> Attribute Scalar
//   pressure   float64 [N]     [Pa]                 -> Attribute Scalar
//   mass       float64 [N]     [kg per m of width]  -> Attribute Scalar
//   role       uint8   [N]     0 fluid, 1 wall, 2 paddle (sph::ParticleRole)
//   structure  uint16  [N]     index into the setup's structure_names
//   id         uint32  [N]     stable particle identity
//   cells      uint32  [N]     0, 1, ..., N-1: one vertex cell per particle -> XDMF Topology
//                              (Polyvertex with its connectivity, so that every ParaView XDMF reader,
//                              Xdmf3ReaderS included, builds one cell per particle)
// and the attributes time_s (float64) and particle_count (uint64) on the root group; and
// <stem>.xdmf, an XDMF 2 Temporal collection with one Uniform grid (Polyvertex topology) per
// snapshot pointing at those datasets.
//
// Life cycle: construct (creates the directory; starts a new, empty collection: an existing
// <stem>.xdmf is replaced at the first write), then write(view, t) any number of times with
// non-decreasing t. Each write puts the HDF5 file under a temporary name (<file>.tmp) and renames it,
// then rewrites the XDMF the same way, so at every moment both files on disk are complete and the
// XDMF references only finished snapshots. Not thread-safe; one writer per directory and stem.
//
// Errors: std::invalid_argument for a view whose arrays differ in length, a non-finite time or a time
// before the previous snapshot's; std::runtime_error (naming the file) when HDF5 or the file system
// fails.

#include "sph/fluid.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace coflume::coupling {

class SnapshotWriter {
 public:
  struct Entry {
    std::string file_name;  // relative to directory(), as the XDMF references it
    std::size_t particle_count;
    double time_s;
  };

  explicit SnapshotWriter(std::filesystem::path directory, std::string stem = "particles");

  // Writes one snapshot of `particles` at time_s and updates the collection; returns the HDF5 path.
  std::filesystem::path write(const sph::ParticleView& particles, double time_s);

  std::size_t snapshots_written() const { return entries_.size(); }
  // The snapshots of the collection so far (a checkpoint records them).
  const std::vector<Entry>& entries() const { return entries_; }
  // Resuming a run: the collection becomes `entries` (those recorded at the checkpoint; their files
  // must exist), snapshot files of this stem written after them are removed, and the XDMF is
  // rewritten. Throws std::runtime_error naming a missing file.
  void resume(std::vector<Entry> entries);
  std::filesystem::path xdmf_path() const { return directory_ / (stem_ + ".xdmf"); }
  const std::filesystem::path& directory() const { return directory_; }

 private:
  void write_xdmf() const;

  std::filesystem::path directory_;
  std::string stem_;
  std::vector<Entry> entries_;
};

}  // namespace coflume::coupling
